// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/refine_fitted.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "fixtures.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_distance.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/pillow.h"

namespace skelhex {
namespace {

double min_sj(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return *std::min_element(sj.begin(), sj.end());
}

/// A padded 4 x 4 x 4 grid whose boundary points are pushed onto the unit sphere: a coarse
/// mesh fitted to it.
HexMesh ball_fitted_to_unit_sphere()
{
    HexMesh grid = test::hex_grid(4, 4, 4);
    for (Vec3& p : grid.points) p = 0.3 * (p - Vec3(2, 2, 2));
    PillowResult padded = pillow(grid);
    for (int copy : padded.point_copy) {
        if (copy != no_index) padded.mesh.points[copy].normalize();
    }
    return padded.mesh;
}

double boundary_hausdorff(const HexMesh& mesh, const TriMesh& surface, const SurfaceIndex& index)
{
    const TriMesh boundary = boundary_triangles(mesh, build_topology(mesh).boundary);
    return surface_distance(boundary, surface, index, {.n_samples = 0}).hausdorff;
}

TEST(RefineFitted, splits_every_hex_and_keeps_a_boundary_already_on_the_surface)
{
    const HexMesh grid = test::hex_grid(2, 3, 2);
    const TriMesh box = boundary_triangles(grid, build_topology(grid).boundary);
    const SurfaceIndex index(box);
    const RefinedMesh refined = refine_fitted(grid, index, 2);
    EXPECT_EQ(refined.mesh.hexes.size(), 64 * grid.hexes.size());
    EXPECT_EQ(refined.stats.n_levels, 2);
    for (size_t v = 0; v < grid.points.size(); ++v)
        EXPECT_EQ(refined.mesh.points[v], grid.points[v]);
    EXPECT_EQ(refined.stats.n_short_moves, 0);
    EXPECT_EQ(refined.stats.n_inverted, 0);
    EXPECT_EQ(refined.stats.n_damaged, 0);
    EXPECT_NEAR(min_sj(refined.mesh), 1, 1e-12);
    EXPECT_EQ(std::count(refined.is_free.begin(), refined.is_free.end(), true), 0);
    const size_t n_boundary = 2 * (8 * 12 + 12 * 8 + 8 * 8) + 2;  // V = E - F + 2 on the box
    EXPECT_EQ(std::count(refined.on_surface.begin(), refined.on_surface.end(), true),
              static_cast<long>(n_boundary));
}

TEST(RefineFitted, any_integer_factor_splits_every_hex_conformingly)
{
    const HexMesh grid = test::hex_grid(2, 3, 2);
    const TriMesh box = boundary_triangles(grid, build_topology(grid).boundary);
    const SurfaceIndex index(box);
    for (const std::vector<int>& factors : {std::vector<int>{3}, std::vector<int>{5}, std::vector<int>{2, 3}}) {
        int factor = 1;
        for (int f : factors) factor *= f;
        SCOPED_TRACE(factor);
        const RefinedMesh refined = refine_fitted(grid, index, factors);
        EXPECT_EQ(refined.stats.factor, factor);
        EXPECT_EQ(refined.mesh.hexes.size(), static_cast<size_t>(factor * factor * factor) * grid.hexes.size());
        // The points of a (2f x 3f x 2f) grid, each once: shared edges and faces make no copies.
        EXPECT_EQ(refined.mesh.points.size(), static_cast<size_t>((2 * factor + 1) * (3 * factor + 1) * (2 * factor + 1)));
        const HexTopology topology = build_topology(refined.mesh);
        EXPECT_EQ(topology.n_nonmanifold_faces, 0);
        EXPECT_EQ(topology.boundary.size(), static_cast<size_t>(2 * factor * factor * (6 + 6 + 4)));
        EXPECT_NEAR(min_sj(refined.mesh), 1, 1e-12);
    }
}

TEST(RefineFitted, a_factor_of_3_moves_the_new_boundary_points_onto_a_curved_surface)
{
    const HexMesh ball = ball_fitted_to_unit_sphere();
    const TriMesh sphere = test::octahedron_sphere(5);
    const SurfaceIndex index(sphere);
    const RefinedMesh refined = refine_fitted(ball, index, std::vector<int>{3});
    EXPECT_EQ(refined.mesh.hexes.size(), 27 * ball.hexes.size());
    EXPECT_LT(boundary_hausdorff(refined.mesh, sphere, index),
              0.5 * boundary_hausdorff(ball, sphere, index));
    EXPECT_EQ(refined.stats.n_inverted, 0);
    EXPECT_GT(min_sj(refined.mesh), 0.5 * min_sj(ball));
}

TEST(RefineFitted, moves_the_new_boundary_points_onto_a_curved_surface)
{
    const HexMesh ball = ball_fitted_to_unit_sphere();
    const TriMesh sphere = test::octahedron_sphere(5);
    const SurfaceIndex index(sphere);
    const RefinedMesh refined = refine_fitted(ball, index, 1);
    EXPECT_EQ(refined.mesh.hexes.size(), 8 * ball.hexes.size());
    EXPECT_EQ(refined.stats.n_short_moves, 0);
    EXPECT_GT(refined.stats.n_moved_points, 0);
    for (size_t v = ball.points.size(); v < refined.mesh.points.size(); ++v) {
        if (refined.on_surface[v]) {
            EXPECT_LT(index.distance(refined.mesh.points[v]), 1e-9);
        }
    }
    EXPECT_LT(boundary_hausdorff(refined.mesh, sphere, index),
              0.5 * boundary_hausdorff(ball, sphere, index));
    EXPECT_EQ(refined.stats.n_inverted, 0);
    EXPECT_GT(min_sj(refined.mesh), 0.5 * min_sj(ball));
}

TEST(RefineFitted, a_point_stopped_short_stays_off_the_surface_and_is_not_held_on_it)
{
    const HexMesh ball = ball_fitted_to_unit_sphere();
    const TriMesh sphere = test::octahedron_sphere(5);
    const SurfaceIndex index(sphere);
    const RefinedMesh free_moves = refine_fitted(ball, index, 1);
    const RefinedMesh held = refine_fitted(ball, index, 1, {.max_move = 0});
    EXPECT_EQ(held.stats.n_short_moves, free_moves.stats.n_moved_points);
    int n_off = 0;
    for (size_t v = ball.points.size(); v < held.mesh.points.size(); ++v) {
        if (!free_moves.on_surface[v]) continue;
        ++n_off;
        EXPECT_FALSE(held.on_surface[v]);
        EXPECT_GT(index.distance(held.mesh.points[v]), 1e-6);
    }
    EXPECT_EQ(n_off, free_moves.stats.n_moved_points);
}

TEST(RefineFitted, frees_the_points_around_the_hexes_its_moves_damaged)
{
    // A surface that bulges out of one face of the grid: the points moved onto it distort
    // the hexes below that face only.
    const HexMesh grid = test::hex_grid(3, 3, 3);
    TriMesh box = boundary_triangles(grid, build_topology(grid).boundary);
    for (Vec3& p : box.points) {
        if (p.z() == 3 && p.x() > 0 && p.x() < 3 && p.y() > 0 && p.y() < 3) p.z() += 0.1;
    }
    const SurfaceIndex index(box);
    const RefinedMesh refined = refine_fitted(grid, index, 1);
    EXPECT_GT(refined.stats.n_damaged, 0);
    EXPECT_EQ(refined.stats.n_inverted, 0);
    const long n_free = std::count(refined.is_free.begin(), refined.is_free.end(), true);
    EXPECT_GT(n_free, 0);
    EXPECT_LT(n_free, static_cast<long>(refined.mesh.points.size()));
    for (size_t v = 0; v < refined.mesh.points.size(); ++v) {
        if (refined.mesh.points[v].z() < 1) {
            EXPECT_FALSE(refined.is_free[v]);
        }
    }
}

}  // namespace
}  // namespace skelhex
