// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/raise_worst.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {
namespace {

double min_sj(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return *std::min_element(sj.begin(), sj.end());
}

double mean_sj(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return std::accumulate(sj.begin(), sj.end(), 0.0) / static_cast<double>(sj.size());
}

std::vector<bool> boundary_points(const HexMesh& mesh)
{
    std::vector<bool> is_boundary(mesh.points.size(), false);
    for (const BoundaryQuad& quad : build_topology(mesh).boundary) {
        for (int v : quad.corners) is_boundary[v] = true;
    }
    return is_boundary;
}

/// A 4 x 4 x 4 grid whose interior points are jittered and whose boundary is kept.
HexMesh interior_jittered(double amount, std::uint64_t seed)
{
    const HexMesh grid = test::hex_grid(4, 4, 4);
    HexMesh mesh = test::jittered(grid, amount, seed);
    const std::vector<bool> is_boundary = boundary_points(grid);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (is_boundary[v]) mesh.points[v] = grid.points[v];
    }
    return mesh;
}

/// The plane z = height as a surface: every point of the top face of a grid slides on it.
SurfaceAttraction top_plane(const HexMesh& mesh, double height)
{
    SurfaceAttraction surface;
    surface.on_surface.assign(mesh.points.size(), false);
    for (size_t v = 0; v < mesh.points.size(); ++v)
        surface.on_surface[v] = mesh.points[v].z() == height;
    surface.closest_on_surface = [height](const Vec3& p) {
        return UntangleSurfacePoint{Vec3(p.x(), p.y(), height), Vec3::UnitZ()};
    };
    return surface;
}

/// A 3 x 3 x 2 grid whose top face (on the plane z = 2, free to slide on it) has its inner
/// points slid out of shape along the plane; the rest of the boundary is locked.
struct SlidTopFace {
    HexMesh mesh;
    SurfaceAttraction plane;
    std::vector<bool> locked;
};

SlidTopFace slid_top_face()
{
    SlidTopFace s{test::hex_grid(3, 3, 2), {}, {}};
    s.plane = top_plane(s.mesh, 2);
    s.locked = boundary_points(s.mesh);
    for (size_t v = 0; v < s.mesh.points.size(); ++v) {
        if (!s.plane.on_surface[v]) continue;
        s.locked[v] = false;
        const Vec3 p = s.mesh.points[v];
        if (p.x() > 0 && p.x() < 3 && p.y() > 0 && p.y() < 3) s.mesh.points[v] += Vec3(0.4, 0.3, 0);
    }
    return s;
}

TEST(RaiseWorst, at_most_max_worst_hexes_and_their_rings_move)
{
    const HexMesh grid = test::hex_grid(10, 10, 10);
    const std::vector<bool> locked = boundary_points(grid);
    HexMesh mesh = test::jittered(grid, 0.2, 7);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (locked[v]) mesh.points[v] = grid.points[v];
    }
    auto n_moved = [&](int max_worst) {
        RaiseWorstOptions options;
        options.fraction = 1;  // every hex, but for the cap
        options.max_worst = max_worst;
        options.rings = 1;
        options.rounds = 1;
        const RaiseWorstResult r = raise_worst(mesh, locked, {}, options);
        int n = 0;
        for (size_t v = 0; v < mesh.points.size(); ++v) n += r.mesh.points[v] != mesh.points[v];
        return n;
    };
    // The worst hex and one ring around it: 3 x 3 x 3 hexes, 64 points.
    const int capped = n_moved(1);
    EXPECT_GE(capped, 1);
    EXPECT_LE(capped, 64);
    EXPECT_GT(n_moved(1000), 64);
}

TEST(RaiseWorst, one_displaced_interior_point_goes_back_near_the_grid)
{
    HexMesh mesh = test::hex_grid(3, 3, 3);
    const std::vector<bool> locked = boundary_points(mesh);
    const int v = 1 + 4 * (1 + 4 * 1);  // the interior point (1, 1, 1)
    ASSERT_FALSE(locked[v]);
    mesh.points[v] += Vec3(0.35, -0.3, 0.25);
    const double before = min_sj(mesh);
    ASSERT_LT(before, 0.6);

    const RaiseWorstResult r = raise_worst(mesh, locked, {});
    EXPECT_GT(min_sj(r.mesh), 0.95);
    EXPECT_DOUBLE_EQ(r.stats.min_sj_before, before);
    EXPECT_DOUBLE_EQ(r.stats.min_sj_after, min_sj(r.mesh));
    EXPECT_GE(r.stats.n_rounds_kept, 1);
    for (size_t w = 0; w < mesh.points.size(); ++w) {
        if (locked[w]) {
            EXPECT_EQ(r.mesh.points[w], mesh.points[w]) << "point " << w;
        }
    }
}

TEST(RaiseWorst, never_lowers_the_minimum_and_reports_what_it_did)
{
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const HexMesh mesh = interior_jittered(0.3, seed);
        const RaiseWorstResult r = raise_worst(mesh, boundary_points(mesh), {});
        std::printf("[ stats    ] seed %d: min SJ %.3f -> %.3f, mean %.3f -> %.3f\n",
                    static_cast<int>(seed), min_sj(mesh), min_sj(r.mesh), mean_sj(mesh),
                    mean_sj(r.mesh));
        EXPECT_GE(min_sj(r.mesh), min_sj(mesh)) << "seed " << seed;
        EXPECT_GT(min_sj(r.mesh), min_sj(mesh) + 0.02) << "seed " << seed;
        EXPECT_DOUBLE_EQ(r.stats.min_sj_after, min_sj(r.mesh));
        EXPECT_NEAR(r.stats.mean_sj_after, mean_sj(r.mesh), 1e-12);
        EXPECT_NEAR(r.stats.mean_sj_before, mean_sj(mesh), 1e-12);
        EXPECT_EQ(r.mesh.hexes, mesh.hexes);
    }
}

TEST(RaiseWorst, no_edge_collapses)
{
    // A scaled Jacobian does not see an edge shrink; the energy's penalty does.
    const HexMesh mesh = interior_jittered(0.35, 7);
    const RaiseWorstResult r = raise_worst(mesh, boundary_points(mesh), {});
    for (const auto& hex : mesh.hexes) {
        for (const auto& e : hex_edges) {
            const double before = (mesh.points[hex[e[0]]] - mesh.points[hex[e[1]]]).norm();
            const double after = (r.mesh.points[hex[e[0]]] - r.mesh.points[hex[e[1]]]).norm();
            EXPECT_GT(after, 0.4 * before);
        }
    }
}

TEST(RaiseWorst, surface_points_slide_on_the_surface_and_help)
{
    // The top face of a grid slid out of shape along its plane: with the top points held the
    // interior cannot fix it; sliding on the plane can.
    const SlidTopFace slid = slid_top_face();
    const HexMesh& mesh = slid.mesh;
    const SurfaceAttraction& plane = slid.plane;
    const std::vector<bool>& locked = slid.locked;
    std::vector<bool> top_held = locked;
    for (size_t v = 0; v < mesh.points.size(); ++v)
        top_held[v] = top_held[v] || plane.on_surface[v];

    RaiseWorstOptions on_plane;
    on_plane.surface_band = 0;
    const RaiseWorstResult held = raise_worst(mesh, top_held, plane, on_plane);
    const RaiseWorstResult sliding = raise_worst(mesh, locked, plane, on_plane);
    std::printf("[ stats    ] min SJ %.3f, top held %.3f, sliding %.3f\n", min_sj(mesh),
                min_sj(held.mesh), min_sj(sliding.mesh));
    EXPECT_GT(min_sj(sliding.mesh), min_sj(held.mesh) + 0.05);
    EXPECT_GE(min_sj(held.mesh), min_sj(mesh));
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (plane.on_surface[v]) {
            EXPECT_EQ(sliding.mesh.points[v].z(), 2.0) << "point " << v;
        }
        if (locked[v]) {
            EXPECT_EQ(sliding.mesh.points[v], mesh.points[v]) << "point " << v;
        }
    }
}

TEST(RaiseWorst, the_anchor_keeps_surface_points_near_where_they_were)
{
    // As above, the top face slid out of shape: its points slide back less far with the anchor
    // than without it, and still raise the minimum.
    const SlidTopFace slid = slid_top_face();
    const HexMesh& mesh = slid.mesh;
    const SurfaceAttraction& plane = slid.plane;
    const std::vector<bool>& locked = slid.locked;
    RaiseWorstOptions free;
    free.surface_band = 0;
    free.surface_anchor = 0;
    RaiseWorstOptions anchored = free;
    anchored.surface_anchor = 0.3;
    const RaiseWorstResult loose = raise_worst(mesh, locked, plane, free);
    const RaiseWorstResult held = raise_worst(mesh, locked, plane, anchored);
    auto farthest = [&](const HexMesh& moved) {
        double d = 0;
        for (size_t v = 0; v < mesh.points.size(); ++v) {
            if (plane.on_surface[v]) d = std::max(d, (moved.points[v] - mesh.points[v]).norm());
        }
        return d;
    };
    std::printf("[ stats    ] min SJ %.3f: free %.3f (moved up to %.3f), anchored %.3f (%.3f)\n",
                min_sj(mesh), min_sj(loose.mesh), farthest(loose.mesh), min_sj(held.mesh),
                farthest(held.mesh));
    EXPECT_LT(farthest(held.mesh), 0.8 * farthest(loose.mesh));
    EXPECT_GT(min_sj(held.mesh), min_sj(mesh) + 0.05);
}

TEST(RaiseWorst, surface_points_of_the_worst_hexes_may_leave_the_surface_a_little)
{
    // The top face of a grid on a small sphere: the hexes under it are bent. Its points moving
    // in space, kept near a band around the sphere by a penalty, raise the minimum more than
    // its points kept on the sphere do.
    HexMesh mesh = test::hex_grid(2, 2, 2);
    const Vec3 centre(1, 1, -0.4);
    const double radius = 2.4;
    SurfaceAttraction sphere;
    sphere.on_surface.assign(mesh.points.size(), false);
    sphere.closest_on_surface = [centre, radius](const Vec3& p) {
        const Vec3 n = (p - centre).normalized();
        return UntangleSurfacePoint{centre + radius * n, n};
    };
    std::vector<bool> locked = boundary_points(mesh);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (mesh.points[v].z() != 2) continue;
        sphere.on_surface[v] = true;
        locked[v] = false;
        mesh.points[v] = sphere.closest_on_surface(mesh.points[v]).point;
    }
    RaiseWorstOptions on_sphere;
    on_sphere.surface_band = 0;
    const RaiseWorstResult kept = raise_worst(mesh, locked, sphere, on_sphere);
    const RaiseWorstResult banded = raise_worst(mesh, locked, sphere);
    std::printf("[ stats    ] min SJ %.3f, on the sphere %.3f, in the band %.3f\n", min_sj(mesh),
                min_sj(kept.mesh), min_sj(banded.mesh));
    EXPECT_GT(min_sj(banded.mesh), min_sj(kept.mesh) + 0.01);
    const std::vector<double> h = mean_edge_lengths(mesh);
    double farthest = 0;
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (!sphere.on_surface[v]) continue;
        EXPECT_NEAR((kept.mesh.points[v] - centre).norm(), radius, 1e-12) << "point " << v;
        // Near the band around the tangent plane at its start: a penalty, not a bound.
        const Vec3 n = (mesh.points[v] - centre).normalized();
        const double off = std::abs((banded.mesh.points[v] - mesh.points[v]).dot(n)) / h[v];
        farthest = std::max(farthest, off);
        EXPECT_LE(off, 3 * 0.1) << "point " << v;
    }
    EXPECT_GT(farthest, 0.01);
}

TEST(RaiseWorst, released_points_move_but_not_away_from_the_surface)
{
    // A top point 0.2 above the plane (released by the untangling) and slid sideways: it may
    // move to raise the hexes around it, but not farther from the plane.
    HexMesh mesh = test::hex_grid(3, 3, 2);
    const SurfaceAttraction plane = top_plane(mesh, 2);
    std::vector<bool> locked = boundary_points(mesh);
    for (size_t v = 0; v < mesh.points.size(); ++v) locked[v] = locked[v] && !plane.on_surface[v];
    const int released = 1 + 4 * (1 + 4 * 2);  // the top point (1, 1, 2)
    ASSERT_TRUE(plane.on_surface[released]);
    mesh.points[released] += Vec3(0.45, 0.35, 0.2);
    RaiseWorstOptions on_plane;
    on_plane.surface_band = 0;
    const RaiseWorstResult r = raise_worst(mesh, locked, plane, on_plane);
    EXPECT_GT(min_sj(r.mesh), min_sj(mesh) + 0.05);
    EXPECT_NE(r.mesh.points[released], mesh.points[released]);
    EXPECT_LE(std::abs(r.mesh.points[released].z() - 2), 0.2 + 0.02);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (plane.on_surface[v] && static_cast<int>(v) != released) {
            EXPECT_EQ(r.mesh.points[v].z(), 2.0) << "point " << v;
        }
    }
}

TEST(RaiseWorst, zero_rounds_leave_the_mesh_alone)
{
    const HexMesh mesh = interior_jittered(0.3, 4);
    RaiseWorstOptions options;
    options.rounds = 0;
    const RaiseWorstResult r = raise_worst(mesh, boundary_points(mesh), {}, options);
    EXPECT_EQ(r.mesh.points, mesh.points);
    EXPECT_EQ(r.stats.n_rounds_kept, 0);
}

TEST(RaiseWorst, result_does_not_depend_on_the_thread_count)
{
    const HexMesh mesh = interior_jittered(0.3, 5);
    set_thread_count(1);
    const RaiseWorstResult one = raise_worst(mesh, boundary_points(mesh), {});
    set_thread_count(3);
    const RaiseWorstResult three = raise_worst(mesh, boundary_points(mesh), {});
    set_thread_count(0);
    EXPECT_EQ(one.mesh.points, three.mesh.points);
}

TEST(RaiseWorst, bad_input_is_an_input_error)
{
    const HexMesh mesh = test::hex_grid(2, 2, 2);
    const std::vector<bool> none(mesh.points.size(), false);
    EXPECT_THROW(raise_worst(mesh, std::vector<bool>(3, false), {}), InputError);
    SurfaceAttraction short_flags;
    short_flags.on_surface.assign(2, true);
    EXPECT_THROW(raise_worst(mesh, none, short_flags), InputError);
    SurfaceAttraction no_function;
    no_function.on_surface.assign(mesh.points.size(), true);
    EXPECT_THROW(raise_worst(mesh, none, no_function), InputError);
}

}  // namespace
}  // namespace skelhex
