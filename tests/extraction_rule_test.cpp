// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// The extraction's rule on side branches, and the bound on its output that the surface's size
// sets (WarrantedBranches).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "skelhex/mesh/skeleton_arcs.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/tube_surface.h"
#include "skelhex/stages/extract_skeleton.h"
#include "skelhex/stages/warranted_branches.h"

namespace skelhex {
namespace {

/// A straight branch of `radius` from `start` along `direction`, nodes half a radius apart.
void add_branch(Skeleton& s, int start_node, const Vec3& direction, double length, double radius)
{
    const int n_steps = static_cast<int>(std::ceil(length / (0.5 * radius)));
    int previous = start_node;
    for (int k = 1; k <= n_steps; ++k) {
        s.points.push_back(s.points[start_node] + direction * (length * k / n_steps));
        s.radii.push_back(radius);
        s.edges.push_back({previous, static_cast<int>(s.points.size()) - 1});
        previous = static_cast<int>(s.points.size()) - 1;
    }
}

/// A side branch of the comb below: its radius and how far it reaches out of the trunk.
struct Tooth {
    double radius;
    double protrusion;
    bool kept;  ///< by the rule: radius >= trunk / 5 and protrusion >= 2 radius
};

constexpr double trunk_radius = 1;
constexpr double tooth_spacing = 4;
const std::vector<Tooth> teeth = {
    {0.5, 3.0, true},     // 6 radii out
    {0.35, 2.1, true},    // 6 radii out, a third of the trunk
    {0.5, 0.5, false},    // a bump: 1 radius out
    {0.12, 0.36, false},  // 3 radii out, but under a fifth of the trunk
    {0.6, 0.8, false},    // 1.3 radii out
};

/// A trunk along z with the teeth at right angles, each `tooth_spacing` further, turning by 90
/// degrees about the trunk: a tooth's tube ends (its cap's tip) `protrusion` beyond the trunk.
Skeleton comb()
{
    Skeleton s;
    s.points.push_back(Vec3::Zero());
    s.radii.push_back(trunk_radius);
    int previous = 0;
    for (std::size_t k = 0; k < teeth.size(); ++k) {
        add_branch(s, previous, Vec3::UnitZ(), tooth_spacing, trunk_radius);
        previous = static_cast<int>(s.points.size()) - 1;
        const double angle = 0.5 * std::numbers::pi * static_cast<double>(k);
        const Vec3 out(std::cos(angle), std::sin(angle), 0);
        const Tooth& t = teeth[k];
        add_branch(s, previous, out, trunk_radius + t.protrusion - t.radius, t.radius);
    }
    add_branch(s, previous, Vec3::UnitZ(), tooth_spacing, trunk_radius);
    return s;
}

const TriMesh& comb_surface()
{
    static const TriMesh surface = tube_surface(comb(), {.grid_spacing = 0.12});
    return surface;
}

/// A capsule of radius r along x, 12 long between its caps' centres.
TriMesh capsule(double radius)
{
    Skeleton s;
    s.points = {Vec3::Zero()};
    s.radii = {radius};
    add_branch(s, 0, Vec3::UnitX(), 12, radius);
    return tube_surface(s, {.cells_per_radius = 4});
}

/// Whether some leaf of `s` lies in tooth k's tube beyond the trunk.
bool tooth_ends_in_a_leaf(const Skeleton& s, std::size_t k)
{
    const double angle = 0.5 * std::numbers::pi * static_cast<double>(k);
    const Vec3 out(std::cos(angle), std::sin(angle), 0);
    const Vec3 base(0, 0, tooth_spacing * static_cast<double>(k + 1));
    const auto valence = skeleton_valences(s);
    for (std::size_t v = 0; v < s.points.size(); ++v) {
        if (valence[v] != 1) continue;
        const Vec3 offset = s.points[v] - base;
        const double along = offset.dot(out);
        const double across = (offset - along * out).norm();
        if (along > trunk_radius && along <= trunk_radius + teeth[k].protrusion &&
            across <= teeth[k].radius)
            return true;
    }
    return false;
}

TEST(ExtractionRule, a_side_branch_is_kept_exactly_when_the_rule_keeps_it)
{
    const ExtractedSkeleton extracted = extract_skeleton(comb_surface());
    for (std::size_t k = 0; k < teeth.size(); ++k)
        EXPECT_EQ(tooth_ends_in_a_leaf(extracted.skeleton, k), teeth[k].kept)
            << "tooth " << k << ": radius " << teeth[k].radius << ", " << teeth[k].protrusion
            << " out of the trunk";
    const auto valence = skeleton_valences(extracted.skeleton);
    EXPECT_EQ(std::count(valence.begin(), valence.end(), 1), 4);  // 2 teeth, 2 trunk ends
}

TEST(ExtractionRule, past_the_warranted_arcs_side_branches_are_pruned)
{
    // The comb keeps 5 arcs (3 pieces of trunk, 2 teeth): a bound of 3.5 takes a side branch.
    const TriMesh& surface = comb_surface();
    const SurfaceIndex index(surface);
    const double warranted = warranted_branches(surface, index).count;
    ASSERT_GT(warranted, 5);
    ExtractSkeletonOptions options;
    options.warranted_arc_factor = 3.5 / warranted;
    const ExtractedSkeleton extracted = extract_skeleton(surface, index, options);
    EXPECT_LE(skeleton_arcs(extracted.skeleton).size(), 3u);
    EXPECT_GE(extracted.stats.n_branches_over_budget, 1);
    EXPECT_EQ(skeleton_components(extracted.skeleton), 1);
}

TEST(WarrantedBranches, a_tube_warrants_its_length_over_its_diameter)
{
    // A capsule of radius r and length L: area 2 pi r L + 4 pi r^2, so W = L / 2r + 1.
    for (const double radius : {1.0, 0.5}) {
        const TriMesh surface = capsule(radius);
        const WarrantedBranches w = warranted_branches(surface, SurfaceIndex(surface));
        EXPECT_NEAR(w.count, 12 / (2 * radius) + 1, 0.1 * (12 / (2 * radius) + 1)) << radius;
        EXPECT_NEAR(w.area,
                    2 * std::numbers::pi * radius * 12 + 4 * std::numbers::pi * radius * radius,
                    0.05 * w.area);
        EXPECT_GT(w.n_samples, 0);
    }
}

TEST(WarrantedBranches, a_surface_of_many_branches_gets_more_triangles_for_the_flow)
{
    const TriMesh surface = capsule(0.5);
    ASSERT_GT(surface.triangles.size(), 3000u);
    const SurfaceIndex index(surface);
    const double warranted = warranted_branches(surface, index).count;
    ExtractSkeletonOptions options;
    options.max_triangles = 500;
    options.triangles_per_warranted_branch = 2000 / warranted;
    const ExtractedSkeleton extracted = extract_skeleton(surface, index, options);
    EXPECT_NEAR(extracted.stats.n_triangles_used, 2000, 200);
    EXPECT_NEAR(extracted.stats.warranted_branches, warranted, 1e-9 * warranted);
    options.max_flow_triangles = 1000;
    EXPECT_LE(extract_skeleton(surface, index, options).stats.n_triangles_used, 1000);
}

}  // namespace
}  // namespace skelhex
