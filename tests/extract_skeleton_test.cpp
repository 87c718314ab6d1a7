// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/extract_skeleton.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/skeleton_arcs.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/surface_repair.h"

namespace skelhex {
namespace {

/// Leaves, junctions (valence >= 3) and independent cycles of a skeleton.
struct Topology {
    int leaves = 0;
    int junctions = 0;
    int cycles = 0;
};

Topology topology(const Skeleton& s)
{
    Topology t;
    for (int d : skeleton_valences(s)) {
        t.leaves += d == 1;
        t.junctions += d >= 3;
    }
    t.cycles = skeleton_cycles(s);
    return t;
}

/// The largest, over the nodes of `extracted`, of the distance to the polyline of `truth`
/// divided by the true radius at the closest point (interpolated along the edge).
double max_distance_over_radius(const Skeleton& extracted, const Skeleton& truth)
{
    double worst = 0;
    for (const Vec3& p : extracted.points) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [a, b] : truth.edges) {
            const Vec3 d = truth.points[b] - truth.points[a];
            const double t =
                d.squaredNorm() > 0 ? std::clamp((p - truth.points[a]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            const double r = (1 - t) * truth.radii[a] + t * truth.radii[b];
            best = std::min(best, (p - (truth.points[a] + t * d)).norm() / r);
        }
        worst = std::max(worst, best);
    }
    return worst;
}

/// A capsule along z: a cylinder of the given radius and length with hemispherical caps.
TriMesh capsule(double radius, double length, int n_around = 32, int n_cap = 8, int n_body = 16)
{
    TriMesh m;
    const double half = 0.5 * length;
    m.points.push_back(Vec3(0, 0, -half - radius));  // bottom pole
    std::vector<std::pair<double, double>> rings;    // (z, ring radius), bottom to top
    for (int k = 1; k <= n_cap; ++k) {
        const double a = -std::numbers::pi / 2 + (std::numbers::pi / 2) * k / n_cap;
        rings.push_back({-half + radius * std::sin(a), radius * std::cos(a)});
    }
    for (int k = 1; k < n_body; ++k) rings.push_back({-half + length * k / n_body, radius});
    for (int k = 0; k < n_cap; ++k) {
        const double a = (std::numbers::pi / 2) * k / n_cap;
        rings.push_back({half + radius * std::sin(a), radius * std::cos(a)});
    }
    for (const auto& [z, r] : rings)
        for (int i = 0; i < n_around; ++i) {
            const double phi = 2 * std::numbers::pi * i / n_around;
            m.points.push_back(Vec3(r * std::cos(phi), r * std::sin(phi), z));
        }
    const int top = static_cast<int>(m.points.size());
    m.points.push_back(Vec3(0, 0, half + radius));
    auto at = [&](int ring, int i) { return 1 + ring * n_around + (i % n_around); };
    for (int i = 0; i < n_around; ++i) m.triangles.push_back({0, at(0, i + 1), at(0, i)});
    for (int ring = 0; ring + 1 < static_cast<int>(rings.size()); ++ring)
        for (int i = 0; i < n_around; ++i) {
            m.triangles.push_back({at(ring, i), at(ring, i + 1), at(ring + 1, i + 1)});
            m.triangles.push_back({at(ring, i), at(ring + 1, i + 1), at(ring + 1, i)});
        }
    const int last = static_cast<int>(rings.size()) - 1;
    for (int i = 0; i < n_around; ++i) m.triangles.push_back({top, at(last, i), at(last, i + 1)});
    return m;
}

/// Checks the extracted skeleton of synthetic/<name>.obj against synthetic/<name>.skel.
void expect_like_true_skeleton(const std::string& name, const ExtractSkeletonOptions& options = {})
{
    const auto surface_path = test::shared_data("synthetic/" + name + ".obj");
    const auto skeleton_path = test::shared_data("synthetic/" + name + ".skel");
    if (!surface_path || !skeleton_path) SKELHEX_SKIP_WITHOUT("shared data not found");
    const TriMesh surface = repair_surface(read_tri_mesh(*surface_path).mesh).mesh;
    const Skeleton truth = read_skeleton(*skeleton_path).skeleton;

    const ExtractedSkeleton extracted = extract_skeleton(surface, options);
    const Topology want = topology(truth);
    const Topology got = topology(extracted.skeleton);
    EXPECT_EQ(got.leaves, want.leaves);
    EXPECT_EQ(got.junctions, want.junctions);
    EXPECT_EQ(got.cycles, want.cycles);
    EXPECT_EQ(extracted.stats.n_leaves, got.leaves);
    EXPECT_EQ(extracted.stats.n_junctions, got.junctions);
    EXPECT_EQ(extracted.stats.n_cycles, got.cycles);
    EXPECT_EQ(extracted.stats.genus, want.cycles);
    EXPECT_EQ(skeleton_components(extracted.skeleton), 1);
    EXPECT_LE(max_distance_over_radius(extracted.skeleton, truth), 0.5);
    for (double r : extracted.skeleton.radii) EXPECT_GT(r, 0);
}

TEST(ExtractSkeleton, capsule_has_two_leaves_and_no_junction)
{
    const TriMesh surface = capsule(1.0, 6.0);
    const ExtractedSkeleton extracted = extract_skeleton(surface);
    const Skeleton& s = extracted.skeleton;
    const Topology t = topology(s);
    EXPECT_EQ(t.leaves, 2);
    EXPECT_EQ(t.junctions, 0);
    EXPECT_EQ(t.cycles, 0);
    EXPECT_EQ(extracted.stats.genus, 0);
    ASSERT_EQ(s.radii.size(), s.points.size());
    for (size_t v = 0; v < s.points.size(); ++v) {
        const Vec3& p = s.points[v];
        EXPECT_LT(std::hypot(p.x(), p.y()), 0.2) << "node " << v << " is off the axis";
        EXPECT_LT(std::abs(p.z()), 4.0) << "node " << v << " is outside the capsule";
        EXPECT_GT(s.radii[v], 0) << "node " << v;
        EXPECT_LE(s.radii[v], 1.0 + 1e-9) << "node " << v;
    }
    // The capsule's straight part is covered: the skeleton spans most of the cylinder.
    double z_min = 0, z_max = 0;
    for (const Vec3& p : s.points) {
        z_min = std::min(z_min, p.z());
        z_max = std::max(z_max, p.z());
    }
    EXPECT_LT(z_min, -2.0);
    EXPECT_GT(z_max, 2.0);
    // Nodes are at most about half a radius apart.
    for (const auto& [a, b] : s.edges)
        EXPECT_LE((s.points[a] - s.points[b]).norm(), 0.5 * std::min(s.radii[a], s.radii[b]) + 1e-9);
}

TEST(ExtractSkeleton, capsule_extraction_is_deterministic)
{
    const TriMesh surface = capsule(1.0, 6.0);
    const ExtractedSkeleton first = extract_skeleton(surface);
    const ExtractedSkeleton second = extract_skeleton(surface);
    EXPECT_EQ(first.skeleton.points, second.skeleton.points);
    EXPECT_EQ(first.skeleton.radii, second.skeleton.radii);
    EXPECT_EQ(first.skeleton.edges, second.skeleton.edges);
}

// The caller's index of the surface (the pipeline's) gives the same skeleton, bit for bit, even
// when the surface has a point no triangle uses, which the extraction's own check drops.
TEST(ExtractSkeleton, an_index_given_by_the_caller_gives_the_same_skeleton)
{
    TriMesh surface = capsule(1.0, 6.0);
    surface.points.insert(surface.points.begin(), Vec3(9, 9, 9));
    for (auto& t : surface.triangles)
        for (int& c : t) ++c;
    const ExtractedSkeleton own = extract_skeleton(surface);
    const ExtractedSkeleton given = extract_skeleton(surface, SurfaceIndex(surface));
    EXPECT_EQ(given.skeleton.points, own.skeleton.points);
    EXPECT_EQ(given.skeleton.radii, own.skeleton.radii);
    EXPECT_EQ(given.skeleton.edges, own.skeleton.edges);
    EXPECT_GT(own.skeleton.points.size(), 2u);
}

TEST(ExtractSkeleton, large_capsule_is_decimated_before_the_flow)
{
    const TriMesh surface = capsule(1.0, 6.0, 96, 24, 48);  // 18240 triangles
    ASSERT_GT(surface.triangles.size(), 12000u);
    const ExtractedSkeleton extracted = extract_skeleton(surface, {.max_triangles = 5000});
    EXPECT_LE(extracted.stats.n_triangles_used, 5000);
    const Topology t = topology(extracted.skeleton);
    EXPECT_EQ(t.leaves, 2);
    EXPECT_EQ(t.junctions, 0);
}

TEST(ExtractSkeleton, cube_of_twelve_triangles_gives_a_small_skeleton)
{
    TriMesh cube;
    for (int k = 0; k < 8; ++k) cube.points.push_back(Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
    cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    const ExtractedSkeleton extracted = extract_skeleton(cube);
    ASSERT_FALSE(extracted.skeleton.points.empty());
    EXPECT_EQ(skeleton_cycles(extracted.skeleton), 0);
    EXPECT_EQ(skeleton_components(extracted.skeleton), 1);
}

TEST(ExtractSkeleton, open_surface_throws_input_error)
{
    TriMesh surface = capsule(1.0, 6.0);
    surface.triangles.pop_back();
    EXPECT_THROW(extract_skeleton(surface), InputError);
}

TEST(ExtractSkeleton, duplicated_triangle_throws_input_error)
{
    TriMesh surface = capsule(1.0, 6.0);
    surface.triangles.push_back(surface.triangles.front());
    EXPECT_THROW(extract_skeleton(surface), InputError);
}

TEST(ExtractSkeleton, two_spheres_touching_at_a_point_throw_input_error)
{
    // Two capsules sharing their bottom pole: closed, every edge manifold, the pole is not.
    const TriMesh a = capsule(1.0, 2.0, 8, 3, 2);
    TriMesh b = a;
    for (Vec3& p : b.points) p = Vec3(p.x(), p.y(), -p.z() - 2 * (1.0 + 1.0));
    for (auto& tri : b.triangles) std::swap(tri[1], tri[2]);
    TriMesh both = a;
    const int offset = static_cast<int>(a.points.size());
    both.points.insert(both.points.end(), b.points.begin(), b.points.end());
    for (auto tri : b.triangles) {
        for (int& c : tri) c = c == 0 ? 0 : c + offset;  // share point 0, the bottom pole
        both.triangles.push_back(tri);
    }
    EXPECT_THROW(extract_skeleton(both), InputError);
}

TEST(ExtractSkeleton, empty_surface_throws_input_error)
{
    EXPECT_THROW(extract_skeleton(TriMesh{}), InputError);
}

TEST(ExtractSkeleton, index_out_of_range_throws_input_error)
{
    TriMesh surface = capsule(1.0, 6.0);
    surface.triangles.front()[0] = static_cast<int>(surface.points.size());
    EXPECT_THROW(extract_skeleton(surface), InputError);
}

TEST(ExtractSkeleton, star3_has_three_leaves_and_one_junction) { expect_like_true_skeleton("star3"); }
TEST(ExtractSkeleton, star4_has_four_leaves_and_one_junction) { expect_like_true_skeleton("star4"); }
TEST(ExtractSkeleton, star6_has_six_leaves_and_one_junction) { expect_like_true_skeleton("star6"); }
TEST(ExtractSkeleton, torus_has_one_cycle_and_no_junction) { expect_like_true_skeleton("torus"); }
TEST(ExtractSkeleton, pretzel2_has_two_cycles_and_one_junction) { expect_like_true_skeleton("pretzel2"); }
TEST(ExtractSkeleton, tree3_has_five_leaves_and_three_junctions) { expect_like_true_skeleton("tree3"); }
TEST(ExtractSkeleton, humanoid_has_five_leaves_and_two_junctions) { expect_like_true_skeleton("humanoid"); }
TEST(ExtractSkeleton, cone_has_two_leaves_and_no_junction) { expect_like_true_skeleton("cone"); }

// The pipeline's retry smooths the flow's paths before recentring (pipeline.h): the skeleton
// must keep the shape's topology and stay near the true one, cycles included.
ExtractSkeletonOptions with_smoothed_paths()
{
    ExtractSkeletonOptions options;
    options.path_smoothing_rounds = 2;
    return options;
}
TEST(ExtractSkeleton, humanoid_with_smoothed_paths_is_like_its_true_skeleton)
{
    expect_like_true_skeleton("humanoid", with_smoothed_paths());
}
TEST(ExtractSkeleton, pretzel2_with_smoothed_paths_is_like_its_true_skeleton)
{
    expect_like_true_skeleton("pretzel2", with_smoothed_paths());
}

// The retry refines the first extraction's cleaned graph instead of running the flow again: the
// same skeleton, bit for bit, as a whole extraction with the retry's options.
TEST(ExtractSkeleton, refining_the_cleaned_graph_gives_the_whole_extraction)
{
    const TriMesh surface = capsule(1.0, 6.0);
    const SurfaceIndex index(surface);
    const ExtractedSkeleton first = extract_skeleton(surface, index);
    const ExtractedSkeleton whole = extract_skeleton(surface, index, with_smoothed_paths());
    const Skeleton refined = refine_extracted_skeleton(first.cleaned, index, with_smoothed_paths());
    EXPECT_EQ(refined.points, whole.skeleton.points);
    EXPECT_EQ(refined.radii, whole.skeleton.radii);
    EXPECT_EQ(refined.edges, whole.skeleton.edges);
    EXPECT_EQ(refine_extracted_skeleton(first.cleaned, index, {}).points, first.skeleton.points);
    EXPECT_NE(refined.points, first.skeleton.points);
}

TEST(ExtractSkeleton, rockerarm_has_exactly_one_cycle)
{
    const auto path = test::shared_data("surfaces/rockerarm.obj");
    if (!path) SKELHEX_SKIP_WITHOUT("shared data not found");
    const TriMesh surface = repair_surface(read_tri_mesh(*path).mesh).mesh;
    const ExtractedSkeleton extracted = extract_skeleton(surface);
    EXPECT_EQ(extracted.stats.genus, 1);
    EXPECT_EQ(skeleton_cycles(extracted.skeleton), 1);
    EXPECT_EQ(skeleton_components(extracted.skeleton), 1);
}

// The flow's loop goes round the hole, its thin side included: the two junctions it joins are
// no split crossing to merge (merged, they sat in the hole, and the loop lay on one side of it).
TEST(ExtractSkeleton, rockerarm_loop_goes_round_the_hole)
{
    const auto path = test::shared_data("surfaces/rockerarm.obj");
    if (!path) SKELHEX_SKIP_WITHOUT("shared data not found");
    const TriMesh surface = repair_surface(read_tri_mesh(*path).mesh).mesh;
    const SurfaceIndex index(surface);
    const Skeleton s = extract_skeleton(surface).skeleton;
    double worst_outside = 0;
    for (const Vec3& p : s.points) {
        if (!index.contains(p)) worst_outside = std::max(worst_outside, index.distance(p));
    }
    // The merged node sat 0.096 diagonals outside, in the hole; the thin side's nodes are within
    // 0.015 of the wall.
    EXPECT_LT(worst_outside, 0.03 * index.bbox_diagonal());
}

}  // namespace
}  // namespace skelhex
