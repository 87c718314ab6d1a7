// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fixtures.h"
#include "skelhex/mesh/open_ends.h"
#include "skelhex/mesh/plane_cut.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/mesh/tube_surface.h"
#include "skelhex/pipeline.h"
#include "skelhex/stages/choose_open_ends.h"

namespace skelhex {
namespace {

constexpr double length = 6;

/// The axis of a tube of radius 1 along z from 0 to `length`.
Skeleton straight_axis()
{
    Skeleton s;
    const int n_nodes = 25;
    for (int i = 0; i < n_nodes; ++i) {
        s.points.emplace_back(0, 0, length * i / (n_nodes - 1));
        s.radii.push_back(1);
        if (i > 0) s.edges.push_back({i - 1, i});
    }
    return s;
}

/// A cylinder of radius 1 open at both ends, as CFD surfaces come: the tubes of the axis cut flat.
TriMesh open_cylinder()
{
    return tube_surface(straight_axis(), {.open_ends = true});
}

std::vector<Vec3> circle(int n, double radius, double z)
{
    std::vector<Vec3> loop;
    for (int j = 0; j < n; ++j) {
        const double theta = 2 * std::numbers::pi * j / n;
        loop.emplace_back(radius * std::cos(theta), radius * std::sin(theta), z);
    }
    return loop;
}

/// The area of an open end's loop, in its plane.
double polygon_area(const OpenEnd& end)
{
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < end.loop.size(); ++i) sum += end.loop[i].cross(end.loop[(i + 1) % end.loop.size()]);
    return 0.5 * std::abs(sum.dot(end.normal));
}

TEST(MayBeOpenEnd, a_large_round_flat_loop_is_a_candidate_a_small_a_slit_or_a_crumpled_one_is_not)
{
    const double diagonal = 10;
    EXPECT_TRUE(may_be_open_end(circle(24, 1, 0), diagonal));
    EXPECT_FALSE(may_be_open_end(circle(8, 1, 0), diagonal));       // too few points
    EXPECT_FALSE(may_be_open_end(circle(24, 0.04, 0), diagonal));   // 0.4 % of the diagonal
    std::vector<Vec3> slit = circle(24, 1, 0);
    for (Vec3& p : slit) p.y() *= 0.3;
    EXPECT_FALSE(may_be_open_end(slit, diagonal));
    std::vector<Vec3> crumpled = circle(24, 1, 0);
    for (std::size_t j = 0; j < crumpled.size(); ++j) crumpled[j].z() = j % 2 == 0 ? 0.4 : -0.4;
    EXPECT_FALSE(may_be_open_end(crumpled, diagonal));
}

TEST(ChooseOpenEnds, a_closed_surface_is_repaired_as_any_and_nothing_is_extracted)
{
    const test::Example closed = test::revolved([](double) { return 1.0; }, 4);
    const ChosenOpenEnds chosen = choose_open_ends(closed.surface, std::nullopt);
    EXPECT_TRUE(chosen.ends.empty());
    EXPECT_FALSE(chosen.extracted);
    EXPECT_EQ(chosen.stats.n_extractions, 0);
    EXPECT_EQ(chosen.surface.mesh.points, repair_surface(closed.surface).mesh.points);
}

TEST(ChooseOpenEnds, with_a_skeleton_the_holes_at_its_leaves_stay_open)
{
    const ChosenOpenEnds chosen = choose_open_ends(open_cylinder(), straight_axis());
    ASSERT_EQ(chosen.ends.size(), 2u);
    EXPECT_EQ(chosen.ends[0].leaf, 0);
    EXPECT_EQ(chosen.ends[1].leaf, 24);
    EXPECT_FALSE(chosen.extracted);
}

TEST(ChooseOpenEnds, an_open_cylinder_keeps_both_ends_open_at_the_leaves_of_its_extracted_skeleton)
{
    const ChosenOpenEnds chosen = choose_open_ends(open_cylinder(), std::nullopt);
    EXPECT_EQ(chosen.stats.n_holes, 2);
    EXPECT_EQ(chosen.stats.n_candidates, 2);
    EXPECT_EQ(chosen.stats.n_extractions, 1);
    ASSERT_TRUE(chosen.extracted);
    ASSERT_EQ(chosen.ends.size(), 2u);
    const Skeleton& s = chosen.extracted->skeleton;
    const std::vector<int> valence = skeleton_valences(s);
    for (const OpenEnd& end : chosen.ends) {
        EXPECT_EQ(valence[end.leaf], 1);
        EXPECT_NEAR(end.radius, 1, 0.05);
        EXPECT_LT(end.flatness, 1e-9);
        EXPECT_NEAR(std::abs(end.normal.z()), 1, 1e-9);
    }
    // The patches are flat: no dome past the ends.
    for (const Vec3& p : chosen.surface.mesh.points) {
        EXPECT_GT(p.z(), -1e-9);
        EXPECT_LT(p.z(), length + 1e-9);
    }
}

TEST(ChooseOpenEnds, a_y_cut_open_at_its_three_leaves_keeps_its_three_ends_by_extraction)
{
    Skeleton y;
    y.points = {Vec3(0, 0, 0), Vec3(0, 0, 2), Vec3(0, 0, 4), Vec3(0, 0, 6), Vec3(1.5, 0, 7.5), Vec3(3, 0, 9),
                Vec3(-1.5, 0, 7.5), Vec3(-3, 0, 9)};
    y.radii = {1, 1, 1, 1, 0.7, 0.7, 0.7, 0.7};
    y.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {3, 6}, {6, 7}};
    const ChosenOpenEnds chosen = choose_open_ends(tube_surface(y, {.open_ends = true}), std::nullopt);
    EXPECT_EQ(chosen.stats.n_candidates, 3);
    ASSERT_EQ(chosen.ends.size(), 3u);
    for (const OpenEnd& end : chosen.ends) {
        const double nearest = std::min({(end.centre - y.points[0]).norm(), (end.centre - y.points[5]).norm(),
                                         (end.centre - y.points[7]).norm()});
        EXPECT_LT(nearest, 0.05);
        EXPECT_LT(end.flatness, 1e-9);
    }
}

TEST(ChooseOpenEnds, a_round_hole_that_no_leaf_ends_is_filled_faired_and_the_skeleton_extracted_from_that_surface)
{
    // A flat hole in the middle of the wall: round enough to be tried, far from the leaves.
    const TriMesh holed = cut_at_planes(open_cylinder(), {{.point = Vec3(0.85, 0, 3), .normal = Vec3::UnitX(), .reach = 0.7}});
    const ChosenOpenEnds chosen = choose_open_ends(holed, std::nullopt);
    EXPECT_EQ(chosen.stats.n_holes, 3);
    EXPECT_EQ(chosen.stats.n_candidates, 3);
    EXPECT_EQ(chosen.stats.n_extractions, 2);
    ASSERT_EQ(chosen.ends.size(), 2u);
    for (const OpenEnd& end : chosen.ends) EXPECT_NEAR(std::abs(end.normal.z()), 1, 1e-9);
    ASSERT_EQ(chosen.surface.holes.size(), 3u);
    EXPECT_EQ(std::count_if(chosen.surface.holes.begin(), chosen.surface.holes.end(), [](const FilledHole& h) { return h.flat; }), 2);
    // The faired patch bulges out past the cut's plane (x = 0.85), as the wall it replaces did.
    double reach = 0;
    for (const Vec3& p : chosen.surface.mesh.points) {
        if (std::abs(p.z() - 3) < 0.2) reach = std::max(reach, p.x());
    }
    EXPECT_GT(reach, 0.87);
    ASSERT_TRUE(chosen.extracted);
    EXPECT_EQ(chosen.extracted->skeleton.points, extract_skeleton(chosen.surface.mesh).skeleton.points);
}

TEST(ChooseOpenEnds, candidates_that_no_leaf_ends_leave_the_surface_as_without_open_ends)
{
    ChooseOpenEndsOptions strict;
    strict.extracted_rule.max_centre_distance = 0;
    const TriMesh cylinder = open_cylinder();
    const ChosenOpenEnds chosen = choose_open_ends(cylinder, std::nullopt, strict);
    EXPECT_EQ(chosen.stats.n_candidates, 2);
    EXPECT_TRUE(chosen.ends.empty());
    EXPECT_FALSE(chosen.extracted);  // the pipeline extracts from the surface as it always did
    EXPECT_EQ(chosen.surface.mesh.points, repair_surface(cylinder).mesh.points);
}

TEST(ChooseOpenEnds, an_open_cylinder_meshed_by_extraction_ends_in_two_flat_caps)
{
    const ChosenOpenEnds chosen = choose_open_ends(open_cylinder(), std::nullopt);
    ASSERT_TRUE(chosen.extracted);
    PipelineOptions options;
    options.open_ends = chosen.ends;
    const PipelineResult r = run_pipeline(chosen.surface.mesh, *chosen.extracted, options);
    EXPECT_TRUE(r.skeleton_was_extracted);
    EXPECT_EQ(r.quality.n_inverted, 0);
    EXPECT_GT(r.quality.min_sj, 0.5);
    ASSERT_EQ(r.fields.group_names, (std::vector<std::string>{"wall", "cap_0", "cap_1"}));
    ASSERT_EQ(r.caps.size(), 2u);
    const HexMesh& mesh = r.mesh();
    for (const BoundaryFace& f : r.fields.boundary) {
        if (f.group == 0) continue;
        const OpenEnd& end = chosen.ends[f.group - 1];
        for (int c : f.corners) EXPECT_NEAR((mesh.points[c] - end.centre).dot(end.normal), 0, 0.01 * end.radius);
    }
    for (std::size_t i = 0; i < r.caps.size(); ++i) {
        EXPECT_GT(r.caps[i].normal.dot(chosen.ends[i].normal), 0.9999);
        EXPECT_NEAR(r.caps[i].area, polygon_area(chosen.ends[i]), 0.03 * polygon_area(chosen.ends[i]));
    }
    double low = 0, high = 0;
    for (const Vec3& p : mesh.points) low = std::min(low, p.z()), high = std::max(high, p.z());
    EXPECT_GT(low, -0.01);
    EXPECT_LT(high, length + 0.01);
}

TEST(ChooseOpenEnds, the_pipeline_from_a_skeleton_extracted_beforehand_is_the_pipelines_own)
{
    const test::Example closed = test::revolved([](double z) { return 0.6 + 0.1 * z; }, 3);
    const TriMesh surface = repair_surface(closed.surface).mesh;
    const PipelineResult own = run_pipeline(surface, std::nullopt);
    const PipelineResult before = run_pipeline(surface, extract_skeleton(surface));
    EXPECT_EQ(before.mesh().points, own.mesh().points);
    EXPECT_EQ(before.mesh().hexes, own.mesh().hexes);
    EXPECT_EQ(before.input_skeleton.points, own.input_skeleton.points);
}

}  // namespace
}  // namespace skelhex
