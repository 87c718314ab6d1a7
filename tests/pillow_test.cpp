// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/pillow.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/smooth_interior.h"

namespace skelhex {
namespace {

int faces_on_boundary(const HexTopology& topology, int hex)
{
    int n = 0;
    for (int slot : topology.opposite[hex]) n += slot == no_index;
    return n;
}

TEST(Pillow, adds_one_layer_hex_per_boundary_quad)
{
    const HexMesh grid = test::hex_grid(3, 2, 4);
    const size_t n_boundary = build_topology(grid).boundary.size();
    const PillowResult padded = pillow(grid);
    EXPECT_EQ(padded.mesh.hexes.size(), grid.hexes.size() + n_boundary);
    EXPECT_EQ(padded.layer_owner.size(), n_boundary);
    const QualityReport r = evaluate_quality(padded.mesh);
    EXPECT_TRUE(r.is_valid());
    EXPECT_EQ(r.boundary.n_quads, static_cast<int>(n_boundary));
    EXPECT_EQ(r.boundary.euler, 2);
}

TEST(Pillow, keeps_the_boundary_in_place_and_leaves_no_hex_with_two_boundary_faces)
{
    const HexMesh grid = test::hex_grid(3, 3, 3);
    const PillowResult padded = pillow(grid);
    for (size_t v = 0; v < grid.points.size(); ++v) {
        if (padded.point_copy[v] != no_index) {
            EXPECT_EQ(padded.mesh.points[padded.point_copy[v]], grid.points[v]);
        }
    }
    const HexTopology topology = build_topology(padded.mesh);
    int n_with_two = 0;
    for (size_t h = 0; h < padded.mesh.hexes.size(); ++h)
        n_with_two += faces_on_boundary(topology, static_cast<int>(h)) >= 2;
    EXPECT_EQ(n_with_two, 0);
}

TEST(Pillow, keeps_the_genus_of_a_ring)
{
    const QualityReport r = evaluate_quality(pillow(test::hex_ring(12)).mesh);
    EXPECT_TRUE(r.is_conforming());
    EXPECT_EQ(r.boundary.genus, 1);
    EXPECT_EQ(r.n_inverted, 0);
}

TEST(SmoothInterior, restores_a_grid_from_jittered_interior_points)
{
    const HexMesh grid = test::hex_grid(4, 4, 4);
    const HexMesh jittered = test::jittered(grid, 0.3, 5);
    std::vector<bool> is_fixed(grid.points.size(), false);
    HexMesh start = jittered;
    for (const BoundaryQuad& quad : build_topology(grid).boundary) {
        for (int v : quad.corners) {
            is_fixed[v] = true;
            start.points[v] = grid.points[v];
        }
    }
    const HexMesh smoothed = smooth_interior(start, is_fixed);
    for (size_t v = 0; v < grid.points.size(); ++v)
        EXPECT_LT((smoothed.points[v] - grid.points[v]).norm(), 1e-9);
}

TEST(SmoothInterior, iterative_solve_agrees_with_the_factorisation)
{
    const HexMesh grid = test::hex_grid(12, 10, 9);
    HexMesh start = test::jittered(grid, 0.3, 7);
    std::vector<bool> is_fixed(grid.points.size(), false);
    for (const BoundaryQuad& quad : build_topology(grid).boundary) {
        for (int v : quad.corners) is_fixed[v] = true;
    }
    const HexMesh direct = smooth_interior(start, is_fixed);
    const HexMesh iterative = smooth_interior(start, is_fixed, {.max_direct_unknowns = 0});
    double largest = 0, moved = 0;
    for (size_t v = 0; v < grid.points.size(); ++v) {
        largest = std::max(largest, (direct.points[v] - iterative.points[v]).norm());
        moved = std::max(moved, (direct.points[v] - start.points[v]).norm());
    }
    EXPECT_GT(moved, 0.05);
    EXPECT_LT(largest, 1e-6);
}

TEST(SmoothInterior, iterative_solve_refuses_a_group_without_a_fixed_point)
{
    const HexMesh grid = test::hex_grid(3, 3, 3);
    const std::vector<bool> nothing_fixed(grid.points.size(), false);
    EXPECT_THROW(smooth_interior(grid, nothing_fixed, {.max_direct_unknowns = 0}), SolverError);
    EXPECT_THROW(smooth_interior(grid, nothing_fixed), SolverError);
}

}  // namespace
}  // namespace skelhex
