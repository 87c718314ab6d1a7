// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "vessel_tree.h"

#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/tube_surface.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/prepare_skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace skelhex {
namespace {

int count_leaves(const Skeleton& s)
{
    int n = 0;
    for (int v : skeleton_valences(s)) n += v == 1;
    return n;
}

TEST(VesselTree, has_the_leaves_asked_for_and_is_one_tree)
{
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Skeleton tree = test::vessel_tree({.seed = seed});
        EXPECT_EQ(skeleton_components(tree), 1) << seed;
        EXPECT_EQ(skeleton_cycles(tree), 0) << seed;
        const int leaves = count_leaves(tree) - 1;  // the trunk's root is a leaf too
        EXPECT_GE(leaves, 100) << seed;
        EXPECT_LE(leaves, 300) << seed;
    }
}

/// At every branch point: the neighbour on the parent's side has the branch point's own radius,
/// the others are the children.
TEST(VesselTree, branch_points_follow_murrays_law_and_the_branching_angles)
{
    int n_trifurcations = 0, n_close = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Skeleton tree = test::vessel_tree({.seed = seed});
        const std::vector<int> valence = skeleton_valences(tree);
        std::vector<std::vector<int>> neighbours(tree.points.size());
        for (const auto& [a, b] : tree.edges) {
            neighbours[a].push_back(b);
            neighbours[b].push_back(a);
        }
        for (size_t j = 0; j < tree.points.size(); ++j) {
            if (valence[j] < 3) continue;
            n_trifurcations += valence[j] == 4;
            int parent = -1;
            double children_cubed = 0;
            for (int n : neighbours[j]) {
                if (tree.radii[n] == tree.radii[j]) parent = n;
                else children_cubed += std::pow(tree.radii[n], 3);
            }
            ASSERT_GE(parent, 0) << "seed " << seed << " node " << j;
            EXPECT_NEAR(children_cubed, std::pow(tree.radii[j], 3), 1e-9) << "seed " << seed << " node " << j;
            const Vec3 axis = (tree.points[j] - tree.points[parent]).normalized();
            for (int n : neighbours[j]) {
                if (n == parent) continue;
                const double angle = std::acos((tree.points[n] - tree.points[j]).normalized().dot(axis)) * 180 / std::numbers::pi;
                EXPECT_GE(angle, 30 - 1e-6);
                EXPECT_LE(angle, 90 + 1e-6);
                // a branch point closer to the one before it than that one's radius
                int previous = static_cast<int>(j), at = n;
                while (valence[at] == 2) {
                    const int next = neighbours[at][0] == previous ? neighbours[at][1] : neighbours[at][0];
                    previous = std::exchange(at, next);
                }
                if (valence[at] >= 3 && (tree.points[at] - tree.points[j]).norm() < tree.radii[j]) ++n_close;
            }
        }
    }
    EXPECT_GT(n_trifurcations, 0);
    EXPECT_GT(n_close, 0);
}

TEST(VesselTree, is_deterministic_in_its_seed)
{
    const Skeleton a = test::vessel_tree({.seed = 7});
    const Skeleton b = test::vessel_tree({.seed = 7});
    const Skeleton c = test::vessel_tree({.seed = 8});
    EXPECT_EQ(a.points, b.points);
    EXPECT_NE(a.points.size() == c.points.size() && a.points == c.points, true);
}

}  // namespace
}  // namespace skelhex

namespace skelhex {
namespace {

// Tree 4 has a two-slab arc between two skewed junction blocks: its middle section takes both
// end quads' shapes, whose radial factors once added up to a section turned inside out
// (non-finite points, "the tubular structure is degenerate").
TEST(VesselTree, a_short_arc_between_skewed_blocks_keeps_a_proper_section)
{
    const Skeleton tree = test::vessel_tree({.max_leaves = 140, .seed = 4});
    const TriMesh surface = tube_surface(tree, {.cells_per_radius = 1.2});
    const PreparedSkeleton prepared = prepare_skeleton(tree, SurfaceIndex(surface));
    const TubularStructure structure = build_tubular_structure(prepared.skeleton);
    for (const Vec3& p : structure.mesh.points) ASSERT_TRUE(p.allFinite());
    const std::vector<double> sj = scaled_jacobians(structure.mesh);
    EXPECT_GT(*std::min_element(sj.begin(), sj.end()), 0);
}

}  // namespace
}  // namespace skelhex
