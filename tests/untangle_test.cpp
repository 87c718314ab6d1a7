// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/triangle_bvh.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {
namespace {

double min_sj(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return sj.empty() ? 1 : *std::min_element(sj.begin(), sj.end());
}

int n_inverted(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return static_cast<int>(std::count_if(sj.begin(), sj.end(), [](double q) { return q <= 0; }));
}

std::vector<bool> boundary_points(const HexMesh& mesh)
{
    std::vector<bool> is_boundary(mesh.points.size(), false);
    for (const BoundaryQuad& quad : build_topology(mesh).boundary) {
        for (int v : quad.corners) is_boundary[v] = true;
    }
    return is_boundary;
}

/// A grid whose interior points are jittered by up to `amount` and whose boundary is kept.
HexMesh interior_jittered(int n, double amount, std::uint64_t seed)
{
    const HexMesh grid = test::hex_grid(n, n, n);
    HexMesh mesh = test::jittered(grid, amount, seed);
    const std::vector<bool> is_boundary = boundary_points(grid);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (is_boundary[v]) mesh.points[v] = grid.points[v];
    }
    return mesh;
}

void report(const std::string& name, const UntangleStats& s)
{
    std::printf(
        "[ stats    ] %s: inverted %d -> %d, min SJ %.3f -> %.3f (untangled %.3f), mean %.3f, "
        "%d outer + %d smooth, %d L-BFGS its, %d evals, %d polish moves, %.3f s\n",
        name.c_str(), s.n_inverted_before, s.n_inverted_after, s.min_sj_before, s.min_sj_after,
        s.min_sj_untangled, s.mean_sj_after, s.n_outer_iterations, s.n_smooth_iterations,
        s.n_lbfgs_iterations, s.n_evaluations, s.n_polish_moves, s.seconds);
}

/// A cube grid of n^3 hexes whose boundary points are mapped radially onto the inscribed sphere,
/// the interior left on the grid (or jittered): the hexes near the cube's corners are tangled.
struct Ball {
    HexMesh mesh;
    std::vector<bool> is_boundary;
    Vec3 centre;
    double radius = 0;
};

Ball tangled_ball(int n, double interior_jitter = 0, std::uint64_t seed = 1)
{
    Ball ball;
    ball.mesh = test::hex_grid(n, n, n);
    ball.is_boundary = boundary_points(ball.mesh);
    ball.centre = Vec3::Constant(0.5 * n);
    ball.radius = 0.5 * n;
    for (size_t v = 0; v < ball.mesh.points.size(); ++v) {
        Vec3& p = ball.mesh.points[v];
        if (ball.is_boundary[v]) p = ball.centre + ball.radius * (p - ball.centre).normalized();
    }
    const HexMesh jittered = test::jittered(ball.mesh, interior_jitter, seed);
    for (size_t v = 0; v < ball.mesh.points.size(); ++v) {
        if (!ball.is_boundary[v]) ball.mesh.points[v] = jittered.points[v];
    }
    return ball;
}

/// One padding layer: every boundary point b gets a copy b' in place, b moves `thickness`
/// towards the centre, and each boundary quad (a, b, c, d) becomes the hex (a, b, c, d, a', b',
/// c', d'). The copies are the new boundary.
Ball pillowed(const Ball& ball, double thickness)
{
    Ball result = ball;
    const std::vector<BoundaryQuad> boundary = build_topology(ball.mesh).boundary;
    std::vector<int> copy(ball.mesh.points.size(), no_index);
    result.is_boundary.assign(ball.mesh.points.size(), false);
    for (size_t v = 0; v < ball.mesh.points.size(); ++v) {
        if (!ball.is_boundary[v]) continue;
        copy[v] = static_cast<int>(result.mesh.points.size());
        const Vec3 p = ball.mesh.points[v];
        result.mesh.points.push_back(p);
        result.is_boundary.push_back(true);
        result.mesh.points[v] = ball.centre + (p - ball.centre) * (1 - thickness / ball.radius);
    }
    for (const BoundaryQuad& quad : boundary) {
        const auto& c = quad.corners;
        result.mesh.hexes.push_back(
            {c[0], c[1], c[2], c[3], copy[c[0]], copy[c[1]], copy[c[2]], copy[c[3]]});
    }
    return result;
}

/// Uniform target size: the edge of a cube with the ball's volume divided by the hex count.
std::vector<double> ball_sizes(const Ball& ball)
{
    const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(ball.radius, 3);
    return std::vector<double>(ball.mesh.points.size(),
                               std::cbrt(volume / static_cast<double>(ball.mesh.hexes.size())));
}

TEST(Untangle, energy_gradient_matches_finite_differences)
{
    HexMesh mesh = test::jittered(test::hex_grid(2, 2, 1), 0.3, 7);
    mesh.points[4] += Vec3(0.1, 0.2, 1.3);  // the centre of the bottom, pushed through the top
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> size(0.7, 1.3);
    std::vector<double> target(mesh.points.size());
    for (double& h : target) h = size(random);
    for (const bool centre : {true, false}) {
        for (const double eps : {1.0, 0.05, 1e-3}) {
            UntangleOptions options;
            options.use_centre_frame = centre;
            options.theta = 0.3;
            const detail::UntangleEnergy at = detail::untangle_energy(mesh, target, eps, options);
            ASSERT_LT(at.min_det, 0) << "the configuration should contain inverted corners";
            constexpr double step = 1e-6;
            double max_error = 0, max_gradient = 0;
            for (size_t i = 0; i < at.gradient.size(); ++i) {
                HexMesh plus = mesh, minus = mesh;
                plus.points[i / 3][i % 3] += step;
                minus.points[i / 3][i % 3] -= step;
                const double fd = (detail::untangle_energy(plus, target, eps, options).energy -
                                   detail::untangle_energy(minus, target, eps, options).energy) /
                                  (2 * step);
                max_error = std::max(max_error, std::abs(fd - at.gradient[i]));
                max_gradient = std::max(max_gradient, std::abs(at.gradient[i]));
            }
            EXPECT_LT(max_error, 1e-6 * std::max(1.0, max_gradient))
                << "eps " << eps << " centre " << centre << " |g| " << max_gradient;
        }
    }
}

TEST(Untangle, energy_of_a_cube_is_its_minimum_value)
{
    const HexMesh cube = test::hex_grid(1, 1, 1);
    const detail::UntangleEnergy at =
        detail::untangle_energy(cube, std::vector<double>(8, 1.0), 1e-10, {});
    EXPECT_NEAR(at.energy, 9 * (0.5 * 3 + 0.5 * 2), 1e-8);  // 9 frames, f = 3, g = 2
    for (double g : at.gradient) EXPECT_NEAR(g, 0, 1e-8);
    EXPECT_NEAR(at.min_det, 1, 1e-12);
}

TEST(Untangle, hex_with_a_bowtie_top_face_becomes_a_cube)
{
    // Corners 6 and 7 swapped: the top face is twisted into a bowtie.
    HexMesh hex = test::hex_grid(1, 1, 1);
    std::swap(hex.points[hex.hexes[0][6]], hex.points[hex.hexes[0][7]]);
    ASSERT_GT(n_inverted(hex), 0);
    const std::vector<double> size(8, 1.0);
    const UntangleResult free = untangle(hex, std::vector<bool>(8, false), size);
    report("bowtie hex, free", free.stats);
    EXPECT_EQ(free.stats.n_inverted_after, 0);
    EXPECT_GT(min_sj(free.mesh), 0.99);

    std::vector<bool> bottom_locked(8, false);
    for (int i = 0; i < 4; ++i) bottom_locked[hex.hexes[0][i]] = true;
    const UntangleResult held = untangle(hex, bottom_locked, size);
    report("bowtie hex, bottom locked", held.stats);
    EXPECT_EQ(held.stats.n_inverted_after, 0);
    EXPECT_GT(min_sj(held.mesh), 0.99);
}

TEST(Untangle, hex_with_one_free_point_pushed_through_a_face_becomes_valid)
{
    HexMesh hex = test::hex_grid(1, 1, 1);
    std::vector<bool> locked(8, true);
    const int v = hex.hexes[0][6];
    locked[v] = false;
    hex.points[v] = Vec3(0.2, 0.3, 0.25);
    ASSERT_GT(n_inverted(hex), 0);
    const UntangleResult r = untangle(hex, locked, std::vector<double>(8, 1.0));
    report("one free point", r.stats);
    EXPECT_EQ(r.stats.n_inverted_after, 0);
    EXPECT_GT(min_sj(r.mesh), 0.95);
    for (int i = 0; i < 8; ++i) {
        if (hex.hexes[0][i] != v) {
            EXPECT_EQ(r.mesh.points[hex.hexes[0][i]], hex.points[hex.hexes[0][i]]);
        }
    }
}

TEST(Untangle, two_hex_column_folded_and_twisted_unwinds)
{
    // Bottom and top squares locked, the top turned by 90 degrees. The free middle square starts
    // above the top and turned by -45 degrees: the upper hex is inverted and twisted by 135. The
    // answer is the middle square back between them, turned by about +45 degrees.
    HexMesh mesh = test::hex_grid(1, 1, 2);
    auto turn = [](const Vec3& p, double angle) {
        const Vec3 q = p - Vec3(0.5, 0.5, 0);
        return Vec3(0.5 + std::cos(angle) * q.x() - std::sin(angle) * q.y(),
                    0.5 + std::sin(angle) * q.x() + std::cos(angle) * q.y(), p.z());
    };
    std::vector<bool> locked(mesh.points.size(), false);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        const double z = mesh.points[v].z();
        if (z == 2) mesh.points[v] = turn(mesh.points[v], std::numbers::pi / 2);
        if (z == 1) mesh.points[v] = turn(mesh.points[v], -std::numbers::pi / 4) + Vec3(0, 0, 1.5);
        locked[v] = z != 1;
    }
    ASSERT_EQ(n_inverted(mesh), 1);
    ASSERT_LT(min_sj(mesh), -0.1);
    const UntangleResult r = untangle(mesh, locked, std::vector<double>(mesh.points.size(), 1.0));
    report("two-hex fold", r.stats);
    EXPECT_EQ(r.stats.n_inverted_after, 0);
    EXPECT_GT(r.stats.min_sj_after, 0.5);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (locked[v]) continue;
        const Vec3 q = r.mesh.points[v] - Vec3(0.5, 0.5, 0);
        const Vec3 start = test::hex_grid(1, 1, 2).points[v] - Vec3(0.5, 0.5, 0);
        const double angle = std::atan2(start.x() * q.y() - start.y() * q.x(),
                                        start.x() * q.x() + start.y() * q.y());
        EXPECT_NEAR(angle, std::numbers::pi / 4, 0.1);
        EXPECT_NEAR(q.z(), 1, 0.1);
    }
}

TEST(Untangle, jittered_grid_with_locked_boundary_becomes_valid)
{
    const HexMesh mesh = interior_jittered(8, 0.6, 11);
    const UntangleResult r =
        untangle(mesh, boundary_points(mesh), std::vector<double>(mesh.points.size(), 1.0));
    report("8^3 jitter 0.6", r.stats);
    EXPECT_GT(r.stats.n_inverted_before, 0);
    EXPECT_EQ(r.stats.n_inverted_after, 0);
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_GT(r.stats.min_sj_after, 0.95);
    EXPECT_DOUBLE_EQ(r.stats.min_sj_after, min_sj(r.mesh));
}

// The corner hex is inverted by its locked points alone, so the ε iterations go on after the
// first: from then on only the points near it move, and the rest of the grid stays valid.
TEST(Untangle, a_hex_inverted_by_locked_points_leaves_the_rest_valid)
{
    HexMesh mesh = interior_jittered(8, 0.6, 11);
    mesh.points[0] = Vec3::Constant(1.5);  // the grid's corner point, inside its hex
    const UntangleResult r =
        untangle(mesh, boundary_points(mesh), std::vector<double>(mesh.points.size(), 1.0));
    report("8^3 jitter 0.6, corner hex inverted", r.stats);
    EXPECT_GT(r.stats.n_inverted_before, 1);
    EXPECT_GT(r.stats.n_outer_iterations, 1);
    EXPECT_EQ(r.stats.n_inverted_after, 1);
    const std::vector<double> sj = scaled_jacobians(r.mesh);
    EXPECT_LE(sj[0], 0);
    EXPECT_GT(*std::min_element(sj.begin() + 1, sj.end()), 0.5);
}

TEST(Untangle, strongly_jittered_larger_grid_becomes_valid)
{
    const HexMesh mesh = interior_jittered(14, 0.7, 5);
    const UntangleResult r =
        untangle(mesh, boundary_points(mesh), std::vector<double>(mesh.points.size(), 1.0));
    report("14^3 jitter 0.7", r.stats);
    EXPECT_GT(r.stats.n_inverted_before, 1000);
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_GT(r.stats.min_sj_after, 0.9);
}

TEST(Untangle, ten_thousand_mildly_tangled_hexes_untangle_quickly)
{
    const HexMesh mesh = interior_jittered(22, 0.35, 9);  // 10 648 hexes
    const UntangleResult r =
        untangle(mesh, boundary_points(mesh), std::vector<double>(mesh.points.size(), 1.0));
    report("22^3 jitter 0.35", r.stats);
    EXPECT_GT(r.stats.n_inverted_before, 0);
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_GT(r.stats.min_sj_after, 0.9);
}

TEST(Untangle, tangled_ball_with_locked_sphere_becomes_valid)
{
    const Ball ball = tangled_ball(6);
    ASSERT_GT(n_inverted(ball.mesh), 0);
    const UntangleResult r = untangle(ball.mesh, ball.is_boundary, ball_sizes(ball));
    report("ball 6^3", r.stats);
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_GT(r.stats.min_sj_after, 0.05);

    const Ball shaken = tangled_ball(6, 0.45, 3);
    const UntangleResult s = untangle(shaken.mesh, shaken.is_boundary, ball_sizes(shaken));
    report("ball 6^3, interior jitter 0.45", s.stats);
    EXPECT_GT(s.stats.n_inverted_before, r.stats.n_inverted_before);
    EXPECT_EQ(n_inverted(s.mesh), 0);
    EXPECT_GT(s.stats.min_sj_after, 0.05);
}

TEST(Untangle, pillow_layer_gives_the_tangled_ball_a_better_minimum)
{
    const Ball ball = tangled_ball(6);
    const Ball padded = pillowed(ball, 0.3);
    ASSERT_EQ(padded.mesh.hexes.size(), 216u + 216u);
    const UntangleResult plain = untangle(ball.mesh, ball.is_boundary, ball_sizes(ball));
    const UntangleResult r = untangle(padded.mesh, padded.is_boundary, ball_sizes(padded));
    report("ball 6^3 + pillow", r.stats);
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_GT(r.stats.min_sj_after, plain.stats.min_sj_after + 0.2);
}

TEST(Untangle, per_point_target_sizes_keep_the_grading)
{
    // A square bar along x whose near-cubic cells have size 1 in one half and 2 in the other,
    // with a flared transition: node plane i has spacing sigma[i] across and along. Only the two
    // end faces are locked; the interior is jittered by 0.4 of the local spacing.
    const std::vector<double> sigma = {1, 1, 1, 1, 1, 1, std::sqrt(2.0), 2, 2, 2, 2, 2, 2};
    const int n_cells = static_cast<int>(sigma.size()) - 1;
    HexMesh mesh = test::hex_grid(n_cells, 4, 4);
    std::vector<double> plane_x(sigma.size(), 0.0);
    for (int i = 1; i <= n_cells; ++i)
        plane_x[i] = plane_x[i - 1] + 0.5 * (sigma[i - 1] + sigma[i]);
    std::vector<double> size(mesh.points.size());
    std::vector<bool> locked(mesh.points.size());
    std::vector<int> plane(mesh.points.size());
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        Vec3& p = mesh.points[v];
        const int i = static_cast<int>(std::lround(p.x()));
        plane[v] = i;
        p = Vec3(plane_x[i], (p.y() - 2) * sigma[i], (p.z() - 2) * sigma[i]);
        size[v] = sigma[i];
        locked[v] = i == 0 || i == n_cells;
    }
    HexMesh start = mesh;
    const HexMesh noise = test::jittered(test::hex_grid(n_cells, 4, 4), 0.4, 4);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        const Vec3 offset = noise.points[v] - test::hex_grid(n_cells, 4, 4).points[v];
        if (!locked[v]) start.points[v] += sigma[plane[v]] * offset;
    }
    // Mean cell length along the bar's axis (through the middle points) in zone 2 over zone 1.
    auto ratio = [&](const HexMesh& m) {
        std::vector<double> axis_x(sigma.size(), 0.0);
        std::vector<int> count(sigma.size(), 0);
        for (size_t v = 0; v < m.points.size(); ++v) {
            if (std::abs(mesh.points[v].y()) < 1e-9 && std::abs(mesh.points[v].z()) < 1e-9) {
                axis_x[plane[v]] += m.points[v].x();
                ++count[plane[v]];
            }
        }
        for (size_t i = 0; i < axis_x.size(); ++i) axis_x[i] /= count[i];
        return ((axis_x[12] - axis_x[7]) / 5) / ((axis_x[5] - axis_x[0]) / 5);
    };
    ASSERT_NEAR(ratio(mesh), 2.0, 1e-12);
    const UntangleResult r = untangle(start, locked, size);
    const UntangleResult flat =
        untangle(start, locked, std::vector<double>(mesh.points.size(), 1.5));
    report("graded bar", r.stats);
    std::printf("[ stats    ] zone size ratio 2 -> %.3f with per-point sizes, %.3f with one size\n",
                ratio(r.mesh), ratio(flat.mesh));
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_NEAR(ratio(r.mesh), 2.0, 0.4);
    EXPECT_LT(std::abs(ratio(r.mesh) - 2), std::abs(ratio(flat.mesh) - 2));
}

TEST(Untangle, valid_input_stays_valid_and_its_minimum_does_not_decrease)
{
    {
        const HexMesh mesh = interior_jittered(6, 0.2, 2);
        ASSERT_EQ(n_inverted(mesh), 0);
        const UntangleResult r =
            untangle(mesh, boundary_points(mesh), std::vector<double>(mesh.points.size(), 1.0));
        report("valid grid", r.stats);
        EXPECT_EQ(r.stats.n_outer_iterations, 0);
        EXPECT_EQ(n_inverted(r.mesh), 0);
        EXPECT_GE(min_sj(r.mesh), min_sj(mesh));
    }
    {
        const HexMesh ring = test::jittered(test::hex_ring(16), 0.05, 8);
        ASSERT_EQ(n_inverted(ring), 0);
        const UntangleResult r = untangle(ring, std::vector<bool>(ring.points.size(), false),
                                          std::vector<double>(ring.points.size(), 0.5));
        report("valid free ring", r.stats);
        EXPECT_EQ(n_inverted(r.mesh), 0);
        EXPECT_GE(min_sj(r.mesh), min_sj(ring));
    }
    {
        const Ball ball = tangled_ball(4);
        const UntangleResult once = untangle(ball.mesh, ball.is_boundary, ball_sizes(ball));
        ASSERT_EQ(n_inverted(once.mesh), 0);
        const UntangleResult twice = untangle(once.mesh, ball.is_boundary, ball_sizes(ball));
        EXPECT_EQ(n_inverted(twice.mesh), 0);
        EXPECT_GE(twice.stats.min_sj_after, once.stats.min_sj_after);
    }
}

TEST(Untangle, mean_sweeps_raise_the_mean_and_keep_the_minimum)
{
    // Without the worst-hex sweeps after them, the mean sweeps start from the minimum the
    // other sweeps leave and may not go below it.
    const Ball ball = tangled_ball(6);
    UntangleOptions without;
    without.polish_mean_sweeps = 0;
    without.polish_iterations = 0;
    UntangleOptions with = without;
    with.polish_mean_sweeps = 10;
    const UntangleResult a = untangle(ball.mesh, ball.is_boundary, ball_sizes(ball), without);
    const UntangleResult b = untangle(ball.mesh, ball.is_boundary, ball_sizes(ball), with);
    report("ball, no mean sweeps", a.stats);
    report("ball, mean sweeps", b.stats);
    EXPECT_EQ(n_inverted(b.mesh), 0);
    EXPECT_GE(b.stats.min_sj_after, a.stats.min_sj_after);
    EXPECT_GT(b.stats.mean_sj_after, a.stats.mean_sj_after + 0.005);
}

TEST(Untangle, result_is_deterministic)
{
    const Ball ball = tangled_ball(5);
    const UntangleResult a = untangle(ball.mesh, ball.is_boundary, ball_sizes(ball));
    const UntangleResult b = untangle(ball.mesh, ball.is_boundary, ball_sizes(ball));
    ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
    for (size_t v = 0; v < a.mesh.points.size(); ++v) EXPECT_EQ(a.mesh.points[v], b.mesh.points[v]);
    EXPECT_EQ(a.stats.n_evaluations, b.stats.n_evaluations);
}

/// The ball's boundary points attracted to its sphere.
SurfaceAttraction sphere_attraction(const Ball& ball)
{
    SurfaceAttraction surface;
    surface.on_surface = ball.is_boundary;
    surface.closest_on_surface = [centre = ball.centre, radius = ball.radius](const Vec3& x) {
        const Vec3 n = (x - centre).normalized();
        return UntangleSurfacePoint{centre + radius * n, n};
    };
    return surface;
}

TEST(Untangle, surface_attraction_brings_a_free_boundary_onto_the_sphere)
{
    // The ball with its boundary free: it starts on the cube and is attracted to the sphere.
    const Ball ball = tangled_ball(6);
    HexMesh cube = test::hex_grid(6, 6, 6);
    const SurfaceAttraction surface = sphere_attraction(ball);
    const std::vector<bool> locked(cube.points.size(), false);
    const UntangleResult r = untangle(cube, locked, ball_sizes(ball), surface);
    report("ball, attracted boundary", r.stats);
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_GT(r.stats.min_sj_after, 0.1);
    for (size_t v = 0; v < cube.points.size(); ++v) {
        if (ball.is_boundary[v]) {
            EXPECT_NEAR((r.mesh.points[v] - ball.centre).norm(), ball.radius, 1e-9);
        }
    }
}

TEST(Untangle, surface_points_stay_on_the_surface_where_they_can)
{
    // A pillowed tangled ball whose boundary lies on the sphere: the boundary is held there,
    // sliding on the sphere only, so it stays on it exactly while the interior untangles.
    const Ball ball = pillowed(tangled_ball(6, 0.6, 3), 0.3);
    ASSERT_GT(n_inverted(ball.mesh), 0);
    const SurfaceAttraction surface = sphere_attraction(ball);
    const std::vector<bool> locked(ball.mesh.points.size(), false);
    const UntangleResult r = untangle(ball.mesh, locked, ball_sizes(ball), surface);
    report("pillowed ball, held boundary", r.stats);
    EXPECT_EQ(n_inverted(r.mesh), 0);
    EXPECT_GT(r.stats.n_inverted_before, 0);
    for (size_t v = 0; v < ball.mesh.points.size(); ++v) {
        if (ball.is_boundary[v]) {
            EXPECT_NEAR((r.mesh.points[v] - ball.centre).norm(), ball.radius, 1e-12);
        }
    }
}

/// Points spread evenly over the ball's sphere (a Fibonacci lattice).
std::vector<Vec3> sphere_samples(const Ball& ball, int n)
{
    std::vector<Vec3> samples;
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1 - (2 * i + 1.0) / n;
        const double r = std::sqrt(1 - z * z);
        samples.push_back(ball.centre + ball.radius * Vec3(r * std::cos(golden * i),
                                                           r * std::sin(golden * i), z));
    }
    return samples;
}

/// The distance from each sample to the mesh's boundary (its quads as four triangles each).
std::vector<double> boundary_distances(const HexMesh& mesh, const std::vector<Vec3>& samples)
{
    const TriMesh boundary = boundary_triangles(mesh, build_topology(mesh).boundary);
    std::vector<BvhTriangle> triangles;
    for (const auto& [a, b, c] : boundary.triangles)
        triangles.push_back({{boundary.points[a], boundary.points[b], boundary.points[c]}});
    const TriangleBvh bvh(std::move(triangles));
    std::vector<double> distance;
    for (const Vec3& s : samples) distance.push_back(std::sqrt(bvh.closest(s).squared_distance));
    return distance;
}

TEST(Untangle, the_polish_does_not_uncover_the_surface)
{
    // A valid pillowed ball whose boundary slides on the sphere: the sum-raising sweeps even
    // its quads out and leave some of the sphere farther from the boundary than it was. With no
    // tolerance, no sample may end farther than it started.
    const Ball tangled = pillowed(tangled_ball(6, 0.6, 3), 0.3);
    SurfaceAttraction surface = sphere_attraction(tangled);
    const std::vector<bool> locked(tangled.mesh.points.size(), false);
    UntangleOptions no_limit;
    no_limit.polish_coverage = -1;
    const HexMesh valid =
        untangle(tangled.mesh, locked, ball_sizes(tangled), surface, no_limit).mesh;
    ASSERT_EQ(n_inverted(valid), 0);

    surface.coverage_samples = sphere_samples(tangled, 4000);
    UntangleOptions options;
    options.smooth_iterations = 0;  // the polish starts from the input
    options.polish_coverage = 0;
    no_limit.smooth_iterations = 0;
    const UntangleResult guarded = untangle(valid, locked, ball_sizes(tangled), surface, options);
    const UntangleResult free = untangle(valid, locked, ball_sizes(tangled), surface, no_limit);
    report("valid pillowed ball, coverage kept", guarded.stats);
    report("valid pillowed ball, no coverage limit", free.stats);
    EXPECT_EQ(n_inverted(guarded.mesh), 0);
    EXPECT_GT(guarded.stats.n_polish_moves, 0);

    const std::vector<double> before = boundary_distances(valid, surface.coverage_samples);
    const std::vector<double> kept = boundary_distances(guarded.mesh, surface.coverage_samples);
    const std::vector<double> lost = boundary_distances(free.mesh, surface.coverage_samples);
    int n_uncovered_kept = 0, n_uncovered_lost = 0;
    for (size_t s = 0; s < before.size(); ++s) {
        n_uncovered_kept += kept[s] > before[s] + 1e-12;
        n_uncovered_lost += lost[s] > before[s] + 1e-12;
    }
    EXPECT_EQ(n_uncovered_kept, 0);
    EXPECT_GT(n_uncovered_lost, 0);
    EXPECT_LE(*std::max_element(kept.begin(), kept.end()),
              *std::max_element(before.begin(), before.end()) + 1e-12);
}

TEST(Untangle, bad_input_is_an_input_error)
{
    const HexMesh mesh = test::hex_grid(1, 1, 1);
    EXPECT_THROW(untangle(mesh, std::vector<bool>(7, false), std::vector<double>(8, 1.0)),
                 InputError);
    EXPECT_THROW(untangle(mesh, std::vector<bool>(8, false), std::vector<double>(8, 0.0)),
                 InputError);
}

}  // namespace
}  // namespace skelhex
