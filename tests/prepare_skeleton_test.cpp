// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/prepare_skeleton.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/skeleton_arcs.h"
#include "skelhex/mesh/skeleton_check.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/stages/clean_skeleton.h"
#include "skelhex/stages/move_nodes_inside.h"
#include "skelhex/stages/resample_skeleton.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;

// ---- analytic surfaces ---------------------------------------------------------------------

/// Signed volume enclosed by a triangle surface (positive when it faces outward).
double signed_volume(const TriMesh& mesh)
{
    double volume = 0;
    for (const auto& [a, b, c] : mesh.triangles) {
        volume += mesh.points[a].dot(mesh.points[b].cross(mesh.points[c])) / 6;
    }
    return volume;
}

TriMesh outward(TriMesh mesh)
{
    if (signed_volume(mesh) < 0) {
        for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    }
    return mesh;
}

/// The surface swept by revolving a profile (z, rho) about the z axis; the profile starts and
/// ends on the axis (rho = 0), where it closes with a single pole point.
TriMesh revolve(const std::vector<std::pair<double, double>>& profile, int n_around)
{
    TriMesh mesh;
    std::vector<int> ring_start;
    for (const auto& [z, rho] : profile) {
        ring_start.push_back(static_cast<int>(mesh.points.size()));
        const int n = rho > 0 ? n_around : 1;
        for (int j = 0; j < n; ++j) {
            const double angle = 2 * pi * j / n_around;
            mesh.points.emplace_back(rho * std::cos(angle), rho * std::sin(angle), z);
        }
    }
    for (size_t i = 0; i + 1 < profile.size(); ++i) {
        const bool pole_i = profile[i].second <= 0, pole_n = profile[i + 1].second <= 0;
        for (int j = 0; j < n_around; ++j) {
            const int j1 = (j + 1) % n_around;
            const int a = ring_start[i] + (pole_i ? 0 : j), b = ring_start[i] + (pole_i ? 0 : j1);
            const int c = ring_start[i + 1] + (pole_n ? 0 : j1);
            const int d = ring_start[i + 1] + (pole_n ? 0 : j);
            if (!pole_i) mesh.triangles.push_back({a, b, c});
            if (!pole_n) mesh.triangles.push_back({a, c, d});
        }
    }
    return outward(std::move(mesh));
}

/// A capsule: a cylinder of radius r on the z axis from 0 to length, with hemispherical caps.
TriMesh capsule(double length, double r, int n_around = 48)
{
    std::vector<std::pair<double, double>> profile;
    const int n_cap = 12;
    for (int k = 0; k <= n_cap; ++k) {
        const double angle = -pi / 2 + pi / 2 * k / n_cap;
        profile.emplace_back(r * std::sin(angle), r * std::cos(angle));
    }
    const int n_body = static_cast<int>(std::ceil(length / (0.5 * r)));
    for (int k = 1; k < n_body; ++k) profile.emplace_back(length * k / n_body, r);
    for (int k = 0; k <= n_cap; ++k) {
        const double angle = pi / 2 * k / n_cap;
        profile.emplace_back(length + r * std::sin(angle), r * std::cos(angle));
    }
    profile.front().second = profile.back().second = 0;
    return revolve(profile, n_around);
}

/// A cone frustum on the z axis from 0 (radius r0) to length (radius r1), with flat caps.
TriMesh frustum(double length, double r0, double r1, int n_around = 48)
{
    std::vector<std::pair<double, double>> profile = {{0, 0}};
    const int n_body = 40;
    for (int k = 0; k <= n_body; ++k) {
        const double w = static_cast<double>(k) / n_body;
        profile.emplace_back(length * w, (1 - w) * r0 + w * r1);
    }
    profile.emplace_back(length, 0);
    return revolve(profile, n_around);
}

/// A sphere of radius r about the origin.
TriMesh sphere(double r, int n_around = 32)
{
    std::vector<std::pair<double, double>> profile;
    for (int k = 0; k <= n_around / 2; ++k) {
        const double angle = -pi / 2 + pi * k / (n_around / 2);
        profile.emplace_back(r * std::sin(angle), r * std::cos(angle));
    }
    profile.front().second = profile.back().second = 0;
    return revolve(profile, n_around);
}

/// A torus about the z axis: major radius big_r, tube radius r.
TriMesh torus(double big_r, double r, int n_major = 64, int n_minor = 24)
{
    TriMesh mesh;
    for (int i = 0; i < n_major; ++i) {
        const double u = 2 * pi * i / n_major;
        for (int j = 0; j < n_minor; ++j) {
            const double v = 2 * pi * j / n_minor;
            const double rho = big_r + r * std::cos(v);
            mesh.points.emplace_back(rho * std::cos(u), rho * std::sin(u), r * std::sin(v));
        }
    }
    auto id = [&](int i, int j) { return (i % n_major) * n_minor + (j % n_minor); };
    for (int i = 0; i < n_major; ++i) {
        for (int j = 0; j < n_minor; ++j) {
            mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
    return outward(std::move(mesh));
}

// ---- synthetic skeletons --------------------------------------------------------------------

/// Appends a path of nodes from `from` (an existing node) through `points`; returns its last node.
int add_path(Skeleton& s,
             int from,
             const std::vector<Vec3>& points,
             const std::vector<double>& radii)
{
    int previous = from;
    for (size_t k = 0; k < points.size(); ++k) {
        s.points.push_back(points[k]);
        s.radii.push_back(radii[k]);
        const int v = static_cast<int>(s.points.size()) - 1;
        if (previous != no_index) s.edges.push_back({previous, v});
        previous = v;
    }
    return previous;
}

int add_node(Skeleton& s, const Vec3& p, double r)
{
    return add_path(s, no_index, {p}, {r});
}

/// n_steps nodes from a (excluded) to b (included) on a straight line, constant radius.
std::pair<std::vector<Vec3>, std::vector<double>> segment(const Vec3& a,
                                                          const Vec3& b,
                                                          int n_steps,
                                                          double r)
{
    std::vector<Vec3> points;
    for (int k = 1; k <= n_steps; ++k) points.push_back(a + (b - a) * k / n_steps);
    return {points, std::vector<double>(n_steps, r)};
}

int add_segment(Skeleton& s, int from, const Vec3& to, int n_steps, double r)
{
    const auto [points, radii] = segment(s.points[from], to, n_steps, r);
    return add_path(s, from, points, radii);
}

/// A straight chain on the z axis from z0 to z1 with n + 1 nodes.
Skeleton axis_chain(double z0, double z1, int n, double r)
{
    Skeleton s;
    add_node(s, Vec3(0, 0, z0), r);
    add_segment(s, 0, Vec3(0, 0, z1), n, r);
    return s;
}

/// Unit directions spread over the sphere (a Fibonacci spiral).
std::vector<Vec3> spread_directions(int n)
{
    std::vector<Vec3> dirs;
    for (int k = 0; k < n; ++k) {
        const double z = 1 - (2.0 * k + 1) / n;
        const double angle = k * pi * (3 - std::sqrt(5.0));
        const double rho = std::sqrt(1 - z * z);
        dirs.emplace_back(rho * std::cos(angle), rho * std::sin(angle), z);
    }
    return dirs;
}

/// A star: n_arms arms of `length` with n_steps samples each, from a centre of radius r_centre;
/// radii taper from 0.8 r_centre to 0.4 r_centre.
Skeleton star(int n_arms, double length = 3, int n_steps = 20, double r_centre = 0.3)
{
    Skeleton s;
    add_node(s, Vec3::Zero(), r_centre);
    for (const Vec3& dir : spread_directions(n_arms)) {
        std::vector<Vec3> points;
        std::vector<double> radii;
        for (int k = 1; k <= n_steps; ++k) {
            const double w = static_cast<double>(k) / n_steps;
            points.push_back(length * w * dir);
            radii.push_back(r_centre * (0.8 - 0.4 * w));
        }
        add_path(s, 0, points, radii);
    }
    return s;
}

/// n points on a circle of radius rho in the plane z = 0 about centre, starting at angle a0.
std::vector<Vec3> circle_points(const Vec3& centre, double rho, int n, double a0, bool skip_first)
{
    std::vector<Vec3> points;
    for (int k = skip_first ? 1 : 0; k < n; ++k) {
        const double angle = a0 + 2 * pi * k / n;
        points.push_back(centre + rho * Vec3(std::cos(angle), std::sin(angle), 0));
    }
    return points;
}

/// A pure cycle: n nodes on a circle of radius rho, radius r.
Skeleton ring(double rho, int n, double r)
{
    Skeleton s;
    const std::vector<Vec3> points = circle_points(Vec3::Zero(), rho, n, 0, false);
    add_path(s, no_index, points, std::vector<double>(n, r));
    s.edges.push_back({n - 1, 0});
    return s;
}

/// Two loops of n nodes each (circles of radius rho) sharing node 0, at the origin.
Skeleton figure_eight(double rho, int n, double r)
{
    Skeleton s;
    add_node(s, Vec3::Zero(), r);
    for (const double side : {-1.0, 1.0}) {
        const Vec3 centre(side * rho, 0, 0);
        const auto points = circle_points(centre, rho, n, side < 0 ? 0 : pi, true);
        const int last = add_path(s, 0, points, std::vector<double>(points.size(), r));
        s.edges.push_back({last, 0});
    }
    return s;
}

/// Two junctions (0, 0, -h) and (0, 0, h) joined by three arcs: the straight one and two half
/// ellipses in the x z plane, each with n_steps samples, radius r.
Skeleton theta(double h, double width, int n_steps, double r)
{
    Skeleton s;
    const int a = add_node(s, Vec3(0, 0, -h), r);
    const int b = add_node(s, Vec3(0, 0, h), r);
    const int last = add_segment(s, a, Vec3(0, 0, h - 2 * h / n_steps), n_steps - 1, r);
    s.edges.push_back({last, b});
    for (const double side : {-1.0, 1.0}) {
        std::vector<Vec3> points;
        for (int k = 1; k < n_steps; ++k) {
            const double angle = pi * k / n_steps;
            points.emplace_back(side * width * std::sin(angle), 0, -h * std::cos(angle));
        }
        const int end = add_path(s, a, points, std::vector<double>(points.size(), r));
        s.edges.push_back({end, b});
    }
    return s;
}

// ---- checks ---------------------------------------------------------------------------------

std::vector<int> sorted_valences(const Skeleton& s)
{
    std::vector<int> valence = skeleton_valences(s);
    std::sort(valence.begin(), valence.end());
    return valence;
}

int count_valence(const Skeleton& s, int k)
{
    const std::vector<int> valence = skeleton_valences(s);
    return static_cast<int>(std::count(valence.begin(), valence.end(), k));
}

bool same_skeleton(const Skeleton& a, const Skeleton& b)
{
    return a.points == b.points && a.radii == b.radii && a.edges == b.edges;
}

/// The same graph, positions and radii within tol.
bool near_skeleton(const Skeleton& a, const Skeleton& b, double tol)
{
    if (a.points.size() != b.points.size() || a.edges != b.edges) return false;
    for (size_t v = 0; v < a.points.size(); ++v) {
        if ((a.points[v] - b.points[v]).norm() > tol || std::abs(a.radii[v] - b.radii[v]) > tol) {
            return false;
        }
    }
    return true;
}

/// A valid output: passes the checker unchanged, connected, cycles kept, nodes inside, radii > 0.
void expect_valid(const Skeleton& out, int n_cycles, const SurfaceIndex& surface)
{
    const CheckedSkeleton checked = check_skeleton(out);
    EXPECT_TRUE(checked.warnings.empty());
    EXPECT_EQ(checked.n_missing_radii, 0);
    EXPECT_EQ(skeleton_components(out), 1);
    EXPECT_EQ(skeleton_cycles(out), n_cycles);
    EXPECT_TRUE(nodes_outside(out, surface).empty());
    for (const double r : out.radii) EXPECT_GT(r, 0);
}

/// Distances between consecutive nodes of a chain skeleton, walked from its first leaf.
std::vector<double> chain_spacings(const Skeleton& s)
{
    const auto arcs = skeleton_arcs(s);
    EXPECT_EQ(arcs.size(), 1u);
    std::vector<double> spacing;
    for (size_t k = 0; k + 1 < arcs[0].nodes.size(); ++k) {
        spacing.push_back((s.points[arcs[0].nodes[k + 1]] - s.points[arcs[0].nodes[k]]).norm());
    }
    return spacing;
}

// ---- SkeletonArcs -----------------------------------------------------------------------------

/// Every edge lies on exactly one arc; arc ends have valence != 2, inner nodes valence 2.
void expect_arcs_partition_edges(const Skeleton& s)
{
    const auto arcs = skeleton_arcs(s);
    const std::vector<int> valence = skeleton_valences(s);
    std::multiset<std::pair<int, int>> covered;
    for (const SkeletonArc& arc : arcs) {
        ASSERT_GE(arc.nodes.size(), 2u);
        for (size_t k = 0; k + 1 < arc.nodes.size(); ++k) {
            const int a = arc.nodes[k], b = arc.nodes[k + 1];
            covered.insert({std::min(a, b), std::max(a, b)});
        }
        for (size_t k = 1; k + 1 < arc.nodes.size(); ++k) EXPECT_EQ(valence[arc.nodes[k]], 2);
        if (!arc.is_cycle() || valence[arc.nodes.front()] != 2) {
            EXPECT_NE(valence[arc.nodes.front()], 2);
            EXPECT_NE(valence[arc.nodes.back()], 2);
        }
    }
    std::multiset<std::pair<int, int>> edges;
    for (const auto& [a, b] : s.edges) edges.insert({std::min(a, b), std::max(a, b)});
    EXPECT_EQ(covered, edges);
}

TEST(SkeletonArcs, a_star_has_one_arc_per_arm)
{
    const Skeleton s = star(5);
    const auto arcs = skeleton_arcs(s);
    ASSERT_EQ(arcs.size(), 5u);
    for (const SkeletonArc& arc : arcs) {
        EXPECT_EQ(arc.nodes.front(), 0);
        EXPECT_EQ(arc.nodes.size(), 21u);
        EXPECT_FALSE(arc.is_cycle());
    }
    expect_arcs_partition_edges(s);
}

TEST(SkeletonArcs, a_ring_is_one_closed_arc)
{
    const Skeleton s = ring(2, 12, 0.5);
    const auto arcs = skeleton_arcs(s);
    ASSERT_EQ(arcs.size(), 1u);
    EXPECT_TRUE(arcs[0].is_cycle());
    EXPECT_EQ(arcs[0].nodes.size(), 13u);
    expect_arcs_partition_edges(s);
}

TEST(SkeletonArcs, a_figure_eight_has_two_loops_at_its_junction)
{
    const Skeleton s = figure_eight(1, 10, 0.2);
    const auto arcs = skeleton_arcs(s);
    ASSERT_EQ(arcs.size(), 2u);
    for (const SkeletonArc& arc : arcs) {
        EXPECT_TRUE(arc.is_cycle());
        EXPECT_EQ(arc.nodes.front(), 0);
    }
    expect_arcs_partition_edges(s);
}

TEST(SkeletonArcs, a_theta_graph_has_three_parallel_arcs)
{
    const Skeleton s = theta(1, 1, 8, 0.1);
    const auto arcs = skeleton_arcs(s);
    ASSERT_EQ(arcs.size(), 3u);
    for (const SkeletonArc& arc : arcs) {
        EXPECT_EQ(arc.nodes.front(), 0);
        EXPECT_EQ(arc.nodes.back(), 1);
    }
    expect_arcs_partition_edges(s);
    EXPECT_EQ(detail::arc_min_inner_nodes(arcs), (std::vector<int>{1, 1, 1}));
}

TEST(SkeletonArcs, single_edges_between_junctions_are_arcs)
{
    // Two triangles sharing edge 0-1: junctions 0 and 1 (valence 3), 2 and 3 of valence 2.
    Skeleton s;
    for (int v = 0; v < 4; ++v) add_node(s, Vec3(v, v * v, 0), 1);
    s.edges = {{0, 1}, {0, 2}, {2, 1}, {1, 3}, {3, 0}};
    const auto arcs = skeleton_arcs(s);
    ASSERT_EQ(arcs.size(), 3u);
    expect_arcs_partition_edges(s);
    EXPECT_EQ(detail::arc_min_inner_nodes(arcs), (std::vector<int>{0, 1, 1}));
}

// ---- clean-up operators ---------------------------------------------------------------------

/// Two junctions 0.5 apart (radius 0.4) joined by an arc of 4 inner samples, two arms each.
Skeleton two_close_junctions()
{
    Skeleton s;
    const int a = add_node(s, Vec3(0, 0, 0), 0.4);
    const int b = add_node(s, Vec3(0.5, 0, 0), 0.4);
    const int last = add_segment(s, a, Vec3(0.4, 0, 0), 4, 0.3);
    s.edges.push_back({last, b});
    add_segment(s, a, Vec3(-2, 2, 0), 10, 0.2);
    add_segment(s, a, Vec3(-2, -2, 0), 10, 0.2);
    add_segment(s, b, Vec3(2.5, 2, 0), 10, 0.2);
    add_segment(s, b, Vec3(2.5, -2, 0), 10, 0.2);
    return s;
}

TEST(PrepareSkeleton, merging_two_close_junctions_gives_one_junction_of_valence_four)
{
    const Skeleton s = two_close_junctions();
    const CleanedSkeleton merged = merge_close_junctions(s);
    EXPECT_EQ(merged.n_changes, 1);
    EXPECT_EQ(merged.n_refused, 0);
    const Skeleton& out = merged.skeleton;
    EXPECT_EQ(out.points.size(), s.points.size() - 5);  // b and the 4 inner samples
    EXPECT_EQ(count_valence(out, 4), 1);
    EXPECT_EQ(count_valence(out, 3), 0);
    EXPECT_EQ(count_valence(out, 1), 4);
    EXPECT_EQ(skeleton_cycles(out), 0);
    EXPECT_NO_THROW(check_skeleton(out));
    EXPECT_TRUE(out.points[0].isApprox(Vec3(0.25, 0, 0)));
    EXPECT_DOUBLE_EQ(out.radii[0], 0.4);
    // Idempotent.
    const CleanedSkeleton again = merge_close_junctions(out);
    EXPECT_EQ(again.n_changes, 0);
    EXPECT_TRUE(same_skeleton(again.skeleton, out));
}

TEST(PrepareSkeleton, merging_stops_at_junctions_whose_spheres_do_not_overlap)
{
    const CleanedSkeleton merged = merge_close_junctions(two_close_junctions(), 0.6);  // 0.5 > 0.48
    EXPECT_EQ(merged.n_changes, 0);
    EXPECT_TRUE(same_skeleton(merged.skeleton, two_close_junctions()));
}

TEST(PrepareSkeleton, merging_cascades_through_a_chain_of_close_junctions)
{
    // Three junctions 0.3 apart in a row, each with two arms: one valence-6 node at the end.
    Skeleton s;
    const int a = add_node(s, Vec3(0, 0, 0), 0.3);
    const int b = add_segment(s, a, Vec3(0.3, 0, 0), 2, 0.3);
    const int c = add_segment(s, b, Vec3(0.6, 0, 0), 2, 0.3);
    for (const int j : {a, b, c}) {
        add_segment(s, j, s.points[j] + Vec3(0, 3, 1), 6, 0.1);
        add_segment(s, j, s.points[j] + Vec3(0, -3, 1), 6, 0.1);
    }
    add_segment(s, a, Vec3(-3, 0, 0), 6, 0.1);
    add_segment(s, c, Vec3(3.6, 0, 0), 6, 0.1);
    const CleanedSkeleton merged = merge_close_junctions(s);
    EXPECT_EQ(merged.n_changes, 2);
    EXPECT_EQ(sorted_valences(merged.skeleton).back(), 8);
    EXPECT_EQ(count_valence(merged.skeleton, 1), 8);
    EXPECT_EQ(merge_close_junctions(merged.skeleton).n_changes, 0);
}

TEST(PrepareSkeleton, merging_is_refused_when_it_would_collapse_a_cycle)
{
    // Theta graph: the two junctions are joined by three arcs.
    const Skeleton th = theta(0.5, 1, 6, 0.6);
    const CleanedSkeleton merged = merge_close_junctions(th);
    EXPECT_EQ(merged.n_changes, 0);
    EXPECT_EQ(merged.n_refused, 3);
    EXPECT_TRUE(same_skeleton(merged.skeleton, th));

    // A triangle of junctions (single edges) with one arm each: a and b share neighbour c.
    Skeleton tri;
    for (int k = 0; k < 3; ++k)
        add_node(tri, 0.3 * Vec3(std::cos(2 * pi * k / 3), std::sin(2 * pi * k / 3), 0), 0.5);
    tri.edges = {{0, 1}, {1, 2}, {2, 0}};
    for (int k = 0; k < 3; ++k) add_segment(tri, k, 4 * tri.points[k], 5, 0.1);
    const CleanedSkeleton merged_tri = merge_close_junctions(tri);
    EXPECT_EQ(merged_tri.n_changes, 0);
    EXPECT_EQ(merged_tri.n_refused, 3);
    EXPECT_EQ(skeleton_cycles(merged_tri.skeleton), 1);

    // A junction with a loop of its own (figure-eight): a loop is never collapsed.
    const Skeleton eight = figure_eight(0.2, 6, 0.5);
    const CleanedSkeleton merged_eight = merge_close_junctions(eight);
    EXPECT_EQ(merged_eight.n_changes, 0);
    EXPECT_EQ(skeleton_cycles(merged_eight.skeleton), 2);
}

TEST(PrepareSkeleton, a_merge_that_keeps_every_cycle_is_done_in_a_graph_with_cycles)
{
    // Two close junctions a, b on a ring (a square loop through a and b via long arcs on
    // both sides would be parallel), so build: ring through a, with b hanging two arms.
    Skeleton s;
    const int a = add_node(s, Vec3(0, 0, 0), 0.4);
    const auto loop = circle_points(Vec3(-2, 0, 0), 2, 16, 0, true);
    const int end = add_path(s, a, loop, std::vector<double>(loop.size(), 0.2));
    s.edges.push_back({end, a});
    const int b = add_segment(s, a, Vec3(0.6, 0, 0), 3, 0.4);
    add_segment(s, b, Vec3(3, 2, 0), 8, 0.2);
    add_segment(s, b, Vec3(3, -2, 0), 8, 0.2);
    ASSERT_EQ(skeleton_cycles(s), 1);
    const CleanedSkeleton merged = merge_close_junctions(s);
    EXPECT_EQ(merged.n_changes, 1);
    EXPECT_EQ(merged.n_refused, 1);  // the loop at a, tested every round
    EXPECT_EQ(skeleton_cycles(merged.skeleton), 1);
    EXPECT_EQ(sorted_valences(merged.skeleton).back(), 4);
    EXPECT_NO_THROW(check_skeleton(merged.skeleton));
}

TEST(PrepareSkeleton, a_twig_inside_its_junction_sphere_is_removed_and_the_junction_becomes_inner)
{
    // A chain with a short side branch of 2 samples ending 0.5 from the junction (r = 0.6).
    Skeleton s = axis_chain(0, 10, 20, 0.6);
    const int j = 10;  // at z = 5
    add_segment(s, j, Vec3(0.5, 0, 5), 2, 0.3);
    ASSERT_EQ(count_valence(s, 3), 1);
    const CleanedSkeleton pruned = remove_twigs(s);
    EXPECT_EQ(pruned.n_changes, 1);
    EXPECT_EQ(count_valence(pruned.skeleton, 3), 0);
    EXPECT_EQ(count_valence(pruned.skeleton, 1), 2);
    EXPECT_EQ(pruned.skeleton.points.size(), s.points.size() - 2);
    EXPECT_TRUE(same_skeleton(pruned.skeleton, axis_chain(0, 10, 20, 0.6)));
    EXPECT_EQ(remove_twigs(pruned.skeleton).n_changes, 0);
}

TEST(PrepareSkeleton, a_twig_whose_leaf_is_kept_stays)
{
    // The same short side branch, its leaf at an open end.
    Skeleton s = axis_chain(0, 10, 20, 0.6);
    add_segment(s, 10, Vec3(0.5, 0, 5), 2, 0.3);
    const auto at_the_end = [](const Vec3& leaf) { return (leaf - Vec3(0.5, 0, 5)).norm() < 1e-9; };
    const CleanedSkeleton kept = remove_twigs(s, 1.0, at_the_end);
    EXPECT_EQ(kept.n_changes, 0);
    EXPECT_EQ(count_valence(kept.skeleton, 3), 1);
}

TEST(PrepareSkeleton, twig_removal_keeps_long_branches_and_stops_once_the_junction_is_gone)
{
    // Three arms all within the sphere (radius 2): the shortest goes, then there is no junction.
    Skeleton s;
    add_node(s, Vec3::Zero(), 2);
    add_segment(s, 0, Vec3(1.5, 0, 0), 3, 0.5);
    add_segment(s, 0, Vec3(0, 1.0, 0), 3, 0.5);
    add_segment(s, 0, Vec3(0, 0, 1.8), 3, 0.5);
    const CleanedSkeleton pruned = remove_twigs(s);
    EXPECT_EQ(pruned.n_changes, 1);
    EXPECT_EQ(count_valence(pruned.skeleton, 1), 2);
    EXPECT_EQ(pruned.skeleton.points.size(), 7u);
    EXPECT_EQ(skeleton_components(pruned.skeleton), 1);
    // A star with long arms keeps them all.
    EXPECT_EQ(remove_twigs(star(6)).n_changes, 0);
}

TEST(PrepareSkeleton, a_pointed_tip_is_cut_back_to_a_thick_enough_node_and_round_ends_stay)
{
    // A cylinder of radius 1 along z in [0, 10] whose last 3 units narrow to a sharp point.
    Skeleton s;
    for (int k = 0; k <= 26; ++k) {
        const double z = 0.5 * k;
        add_node(s, Vec3(0, 0, z), z <= 10 ? 1.0 : std::max(1e-3, (13 - z) / 6));
        if (k > 0) s.edges.push_back({k - 1, k});
    }
    const CleanedSkeleton blunted = blunt_tips(s);
    EXPECT_EQ(blunted.n_changes, 1);
    // The new leaf is the first node (from the tip) whose radius reaches a quarter of its
    // distance to the tip: none on the cone (r = d / 6), the cylinder's end at z = 10.
    const Skeleton& b = blunted.skeleton;
    ASSERT_EQ(b.points.size(), 21u);
    EXPECT_NEAR(b.points.back().z(), 10.0, 1e-12);
    EXPECT_EQ(count_valence(b, 1), 2);
    // The base is a round end (radius 1 one unit inside the flat cap): it stays.
    EXPECT_NEAR(b.points.front().z(), 0.0, 1e-12);
    // Cylinders and stars have nothing to cut.
    EXPECT_EQ(blunt_tips(axis_chain(0, 10, 20, 0.6)).n_changes, 0);
    EXPECT_EQ(blunt_tips(star(6)).n_changes, 0);
    EXPECT_EQ(blunt_tips(ring(3, 24, 0.5)).n_changes, 0);
}

TEST(PrepareSkeleton, crowded_samples_are_cleared_walking_away_from_a_junction)
{
    // Junction r = 1 at the origin, one arm along x with samples every 0.25 (r = 1), two others.
    Skeleton s;
    add_node(s, Vec3::Zero(), 1);
    add_segment(s, 0, Vec3(10, 0, 0), 40, 1);
    add_segment(s, 0, Vec3(0, 10, 0), 40, 1);
    add_segment(s, 0, Vec3(0, 0, 10), 40, 1);
    const CleanedSkeleton cleared = clear_crowded_samples(s);
    // First step (k = 0.85): samples closer than 1.7 go; 1.75 stays. Next (k = 0.5): closer
    // than 1 to 1.75 go; 2.75 stays, and its sphere no longer meets the junction's: stop.
    const auto arcs = skeleton_arcs(cleared.skeleton);
    ASSERT_EQ(arcs.size(), 3u);
    for (const SkeletonArc& arc : arcs) {
        std::vector<double> along;
        for (size_t k = 0; k < 4; ++k)
            along.push_back(cleared.skeleton.points[arc.nodes[k]].norm());
        EXPECT_NEAR(along[0], 0, 1e-12);
        EXPECT_NEAR(along[1], 1.75, 1e-12);
        EXPECT_NEAR(along[2], 2.75, 1e-12);
        EXPECT_NEAR(along[3], 3.0, 1e-12);
        EXPECT_EQ(arc.nodes.size(), 41u - 9u);
    }
    EXPECT_EQ(cleared.n_changes, 3 * 9);
    EXPECT_EQ(count_valence(cleared.skeleton, 3), 1);
    EXPECT_EQ(count_valence(cleared.skeleton, 1), 3);
    const CleanedSkeleton again = clear_crowded_samples(cleared.skeleton);
    EXPECT_EQ(again.n_changes, 0);
    EXPECT_TRUE(same_skeleton(again.skeleton, cleared.skeleton));
}

TEST(PrepareSkeleton, crowd_clearing_keeps_loops_and_parallel_arcs_simple)
{
    // Figure-eight with tiny loops of 5 samples inside the junction sphere: 2 samples stay.
    const Skeleton eight = figure_eight(0.2, 6, 1.0);
    const CleanedSkeleton cleared = clear_crowded_samples(eight);
    EXPECT_EQ(cleared.skeleton.points.size(), 5u);
    EXPECT_EQ(skeleton_cycles(cleared.skeleton), 2);
    EXPECT_NO_THROW(check_skeleton(cleared.skeleton));
    EXPECT_GT(cleared.n_refused, 0);
    EXPECT_EQ(clear_crowded_samples(cleared.skeleton).n_changes, 0);
    // Theta graph with crowded arcs: every arc keeps one sample at least.
    const Skeleton th = theta(0.5, 0.5, 8, 1.0);
    const CleanedSkeleton cleared_th = clear_crowded_samples(th);
    EXPECT_EQ(cleared_th.skeleton.points.size(), 5u);
    EXPECT_EQ(skeleton_cycles(cleared_th.skeleton), 2);
    EXPECT_NO_THROW(check_skeleton(cleared_th.skeleton));
    EXPECT_EQ(clear_crowded_samples(cleared_th.skeleton).n_changes, 0);
}

TEST(PrepareSkeleton, junction_clearance_drops_samples_inside_the_junction_sphere)
{
    Skeleton s;
    add_node(s, Vec3::Zero(), 1);
    add_segment(s, 0, Vec3(5, 0, 0), 20, 0.5);
    add_segment(s, 0, Vec3(0, 5, 0), 20, 0.5);
    add_segment(s, 0, Vec3(0, 0, 1.0), 4, 0.5);  // ends inside 1.15 r: only the leaf stays
    const CleanedSkeleton cleared = enforce_junction_clearance(s);
    EXPECT_EQ(cleared.n_changes, 4 + 4 + 3);  // 0.25 .. 1.0 on the long arms
    const auto arcs = skeleton_arcs(cleared.skeleton);
    const Skeleton& out = cleared.skeleton;
    for (const SkeletonArc& arc : arcs) {
        const double first = (out.points[arc.nodes[1]] - out.points[arc.nodes[0]]).norm();
        if (arc.nodes.size() > 2) {
            EXPECT_GE(first, 1.15);
        } else {
            EXPECT_NEAR(first, 1.0, 1e-12);  // the leaf, kept
        }
    }
    EXPECT_EQ(count_valence(out, 1), 3);
    EXPECT_EQ(enforce_junction_clearance(out).n_changes, 0);
}

// ---- resampling -----------------------------------------------------------------------------

TEST(PrepareSkeleton, resampling_a_cylinder_spaces_nodes_between_two_and_four_radii)
{
    // The stop rule on a constant radius r: [a, b] of length L is not split when L / 2 < 2 r.
    // Splits halve L, so the final spacing is L0 / 2^k with 2 r <= L < 4 r, all equal.
    for (const double r : {0.1, 0.25, 0.37, 0.5, 1.0}) {
        const Skeleton s = axis_chain(0, 10, 200, r);
        const Skeleton out = resample_skeleton(s);
        const std::vector<double> spacing = chain_spacings(out);
        double expected = 10;
        while (expected >= 4 * r) expected /= 2;
        for (const double d : spacing) {
            EXPECT_NEAR(d, expected, 1e-9);
            EXPECT_GE(d, 2 * r);
            EXPECT_LT(d, 4 * r);
        }
        EXPECT_TRUE(near_skeleton(resample_skeleton(out), out, 1e-9));  // a fixed point
    }
}

TEST(PrepareSkeleton, resampling_a_cone_gives_spacings_that_follow_the_radius)
{
    // Radius from 0.1 to 1.0 along 20: spacing / local radius stays in [2 (1 - ...), 4) and
    // log spacing grows like log radius (the dyadic splits make each spacing L0 / 2^k).
    const int n = 400;
    std::vector<Vec3> points;
    std::vector<double> radii;
    for (int k = 0; k <= n; ++k) {
        points.emplace_back(0, 0, 20.0 * k / n);
        radii.push_back(0.1 + 0.9 * k / n);
    }
    const std::vector<ArcSample> kept = resample_arc(points, radii);
    std::vector<ArcSample> all = {{0, points.front(), radii.front()}};
    all.insert(all.end(), kept.begin(), kept.end());
    all.push_back({1, points.back(), radii.back()});
    ASSERT_GE(all.size(), 8u);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t k = 0; k + 1 < all.size(); ++k) {
        const ArcSample& a = all[k];
        const ArcSample& b = all[k + 1];
        const double length = (b.point - a.point).norm();
        const double r_mid = 0.5 * (a.radius + b.radius);
        // The stop rule held here: the midpoint sphere meets both end spheres.
        EXPECT_LT(0.5 * length, r_mid + std::min(a.radius, b.radius) + 1e-12);
        // And it failed on the parent interval (twice as long), whose radii are at most
        // r_max = max radius within length of [a, b]: length >= 2 r_min over the parent.
        const double r_min_parent = std::max(0.1, std::min(a.radius, b.radius) - 0.045 * length);
        EXPECT_GE(length, 2 * r_min_parent - 1e-12);
        EXPECT_LT(length, 4 * std::max(a.radius, b.radius));
        sx += std::log(r_mid);
        sy += std::log(length);
        sxx += std::log(r_mid) * std::log(r_mid);
        sxy += std::log(r_mid) * std::log(length);
        if (k + 2 < all.size()) {
            const double next = (all[k + 2].point - b.point).norm();
            EXPECT_GE(next, length * 0.99);  // non-decreasing from the thin end
            EXPECT_LE(next, length * 2.01);
        }
    }
    const double m = static_cast<double>(all.size() - 1);
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    std::cout << "cone: " << all.size() << " nodes, log-log slope of spacing vs radius " << slope
              << "\n";
    EXPECT_GT(slope, 0.75);
    EXPECT_LT(slope, 1.25);
}

TEST(PrepareSkeleton, resampling_keeps_arc_ends_and_at_least_one_segment_per_arc)
{
    // A star with big radii: the rule would keep no sample; arms become single edges.
    const Skeleton s = star(4, 1.0, 10, 2.0);
    const Skeleton out = resample_skeleton(s);
    EXPECT_EQ(out.points.size(), 5u);
    EXPECT_EQ(out.edges.size(), 4u);
    EXPECT_EQ(out.points[0], s.points[0]);
    EXPECT_EQ(out.radii[0], s.radii[0]);
    // A ring keeps 3 nodes at least; a figure-eight 2 inner nodes per loop; a theta 1 per arc.
    EXPECT_EQ(resample_skeleton(ring(1, 30, 5.0)).points.size(), 3u);
    EXPECT_EQ(resample_skeleton(figure_eight(1, 30, 5.0)).points.size(), 5u);
    EXPECT_EQ(resample_skeleton(theta(1, 1, 10, 5.0)).points.size(), 5u);
    for (const Skeleton& g : {ring(1, 30, 5.0), figure_eight(1, 30, 5.0), theta(1, 1, 10, 5.0)}) {
        EXPECT_NO_THROW(check_skeleton(resample_skeleton(g)));
        EXPECT_EQ(skeleton_cycles(resample_skeleton(g)), skeleton_cycles(g));
    }
}

// ---- moving nodes inside, radii ---------------------------------------------------------------

TEST(PrepareSkeleton, nodes_outside_a_capsule_move_to_its_axis)
{
    const double r = 1;
    const SurfaceIndex surface(capsule(10, r));
    Skeleton s = axis_chain(0, 10, 20, r);
    for (const int v : {5, 6, 7}) s.points[v].x() = 1.3;  // beside the tube
    s.points[12] = Vec3(0.6, 0.9, 6);                     // outside, diagonally
    add_segment(s, 0, Vec3(0, 0, -1.4), 1, 0.2);          // a leaf beyond the cap tip
    ASSERT_EQ(nodes_outside(s, surface).size(), 5u);
    const PreparedSkeleton prepared =
        prepare_skeleton(s, surface, {.clean = false, .resample = false});
    EXPECT_EQ(prepared.stats.n_nodes_moved_inside, 5);
    EXPECT_EQ(prepared.stats.n_nodes_dropped, 0);
    const Skeleton& out = prepared.skeleton;
    ASSERT_EQ(out.points.size(), s.points.size());
    for (const int v : {5, 6, 7, 12}) {
        EXPECT_LT(out.points[v].head<2>().norm(), 0.05 * r) << "node " << v;
        EXPECT_NEAR(out.points[v].z(), s.points[v].z(), 0.05 * r);
        EXPECT_NEAR(out.radii[v], r, 0.05 * r);
    }
    // The leaf goes to the centre of the cap's sphere.
    EXPECT_LT((out.points.back() - Vec3(0, 0, 0)).norm(), 0.05 * r);
    EXPECT_NEAR(out.radii.back(), r, 0.05 * r);
    expect_valid(out, 0, surface);
}

TEST(PrepareSkeleton, a_skeleton_in_another_frame_is_refused_not_moved_inside)
{
    // A skeleton in another frame (SANTA's, the data README) lies far outside: moving its nodes
    // to the nearest part of the shape would mesh a piece of it and call that a result.
    const SurfaceIndex surface(capsule(10, 1));
    Skeleton s = axis_chain(0, 10, 20, 1);
    for (Vec3& p : s.points) p.y() += 3;  // 2 outside the tube: 16 % of the diagonal
    try {
        move_nodes_inside(s, surface);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("skeleton node 0 at (0, 3, 0)"), std::string::npos) << message;
        EXPECT_NE(message.find("16."), std::string::npos) << message;
        EXPECT_NE(message.find("frame and scale"), std::string::npos) << message;
    }
    // 0.5 outside (4 % of the diagonal) is still a node to move inside.
    for (Vec3& p : s.points) p.y() -= 1.5;
    EXPECT_EQ(move_nodes_inside(s, surface).n_moved, 21);
}

TEST(PrepareSkeleton, nodes_inside_near_the_surface_are_recentred_and_centred_ones_stay)
{
    const SurfaceIndex surface(capsule(10, 1));
    Skeleton s = axis_chain(0, 10, 20, 1);
    s.points[8] = Vec3(0.95, 0, 4);    // 0.05 from the wall: re-centred
    s.points[12] = Vec3(0, -0.97, 6);  // idem
    s.points[14].x() = 0.3;            // a little off the axis: kept
    const MovedInside moved = move_nodes_inside(s, surface, 0.5);
    EXPECT_EQ(moved.n_moved, 0);
    EXPECT_EQ(moved.n_recentred, 2);
    for (const int v : {8, 12}) {
        EXPECT_LT(moved.skeleton.points[v].head<2>().norm(), 0.05) << "node " << v;
        EXPECT_NEAR(moved.skeleton.radii[v], 1, 0.05);
    }
    EXPECT_EQ(moved.skeleton.points[14], s.points[14]);
    EXPECT_EQ(moved.skeleton.radii[14], s.radii[14]);
    EXPECT_EQ(move_nodes_inside(s, surface, 0).n_recentred, 0);
    EXPECT_EQ(move_nodes_inside(moved.skeleton, surface, 0.5).n_recentred, 0);
}

TEST(PrepareSkeleton, missing_radii_are_estimated_as_the_distance_to_the_surface)
{
    const SurfaceIndex surface(capsule(10, 1));
    Skeleton s = axis_chain(0, 10, 20, 0.7);
    s.radii[3] = 0;
    s.radii[4] = -1;
    s.radii[5] = std::nan("");
    s.radii[6] = std::numeric_limits<double>::infinity();
    s.points[7].x() = 0.5;
    const PreparedSkeleton kept = prepare_skeleton(s, surface, {.clean = false, .resample = false});
    EXPECT_EQ(kept.stats.n_radii_estimated, 4);
    for (const int v : {3, 4, 5, 6}) EXPECT_NEAR(kept.skeleton.radii[v], 1.0, 5e-3);
    EXPECT_DOUBLE_EQ(kept.skeleton.radii[7], 0.7);
    const PreparedSkeleton recomputed =
        prepare_skeleton(s, surface, {.recompute_radii = true, .clean = false, .resample = false});
    EXPECT_EQ(recomputed.stats.n_radii_estimated, 21);
    EXPECT_NEAR(recomputed.skeleton.radii[7], 0.5, 5e-3);
    EXPECT_NEAR(recomputed.skeleton.radii[10], 1.0, 5e-3);
}

TEST(PrepareSkeleton, medial_point_of_a_cone_cross_section_is_on_its_axis)
{
    const SurfaceIndex surface(frustum(10, 2, 0.5));
    for (const double z : {4.0, 6.0, 8.0}) {
        const double rho = 2 - 1.5 * z / 10;
        const auto medial = medial_point_near(Vec3(rho + 0.3, 0.2, z), Vec3::UnitZ(), surface);
        ASSERT_TRUE(medial.has_value());
        EXPECT_LT(medial->point.head<2>().norm(), 0.03 * rho) << "z = " << z;
        EXPECT_NEAR(medial->radius, rho * std::cos(std::atan(0.15)), 0.05 * rho);
    }
}

// ---- whole stage on synthetic graphs --------------------------------------------------------

/// For graphs in a big sphere that only contains them: re-centring would pull them to its centre.
constexpr PrepareSkeletonOptions in_container{.recentre_factor = 0};

TEST(PrepareSkeleton, resampling_a_capsule_through_the_whole_stage_spaces_nodes_evenly)
{
    const double r = 0.5;
    const SurfaceIndex surface(capsule(10, r));
    const PreparedSkeleton prepared = prepare_skeleton(axis_chain(0, 10, 100, r), surface);
    expect_valid(prepared.skeleton, 0, surface);
    EXPECT_EQ(count_valence(prepared.skeleton, 1), 2);
    EXPECT_EQ(prepared.stats.n_nodes_before, 101);
    EXPECT_EQ(prepared.stats.n_nodes_after, 9);  // 10 / 8 = 1.25: 2 r <= 1.25 < 4 r
    for (const double d : chain_spacings(prepared.skeleton)) EXPECT_NEAR(d, 1.25, 1e-9);
}

TEST(PrepareSkeleton, stars_of_three_to_eight_arms_keep_their_arms)
{
    const SurfaceIndex surface(sphere(5));
    for (int n_arms = 3; n_arms <= 8; ++n_arms) {
        const Skeleton s = star(n_arms);
        const PreparedSkeleton prepared = prepare_skeleton(s, surface, in_container);
        SCOPED_TRACE(n_arms);
        expect_valid(prepared.skeleton, 0, surface);
        EXPECT_EQ(count_valence(prepared.skeleton, 1), n_arms);
        EXPECT_EQ(count_valence(prepared.skeleton, n_arms), 1);
        EXPECT_EQ(prepared.stats.n_twigs_removed, 0);
        EXPECT_GT(prepared.stats.n_samples_cleared, 0);
        // Every arm's first sample lies outside 1.15 times the junction sphere.
        for (const SkeletonArc& arc : skeleton_arcs(prepared.skeleton)) {
            const int j = arc.nodes.front();
            const double first =
                (prepared.skeleton.points[arc.nodes[1]] - prepared.skeleton.points[j]).norm();
            EXPECT_GE(first, 1.15 * prepared.skeleton.radii[j]);
        }
    }
}

TEST(PrepareSkeleton, a_ring_in_a_torus_stays_one_cycle)
{
    const SurfaceIndex surface(torus(2, 0.5));
    const PreparedSkeleton prepared = prepare_skeleton(ring(2, 60, 0.5), surface);
    expect_valid(prepared.skeleton, 1, surface);
    EXPECT_EQ(count_valence(prepared.skeleton, 2),
              static_cast<int>(prepared.skeleton.points.size()));
    EXPECT_GE(prepared.skeleton.points.size(), 3u);
    EXPECT_LE(prepared.skeleton.points.size(), 12u);  // length 4 pi, spacing >= 2 r (chords)
}

TEST(PrepareSkeleton, figure_eight_and_theta_graphs_keep_their_cycles)
{
    const SurfaceIndex surface(sphere(5));
    for (const double r : {0.1, 0.4, 1.5}) {
        SCOPED_TRACE(r);
        const PreparedSkeleton eight =
            prepare_skeleton(figure_eight(1.5, 40, r), surface, in_container);
        expect_valid(eight.skeleton, 2, surface);
        EXPECT_EQ(count_valence(eight.skeleton, 4), 1);
        const PreparedSkeleton th = prepare_skeleton(theta(1.0, 1.5, 30, r), surface, in_container);
        expect_valid(th.skeleton, 2, surface);
        EXPECT_EQ(count_valence(th.skeleton, 3), 2);
    }
}

TEST(PrepareSkeleton, clean_up_alone_is_idempotent_and_the_stage_is_deterministic)
{
    const SurfaceIndex surface(sphere(6));
    Skeleton s = two_close_junctions();
    add_segment(s, 20, s.points[20] + Vec3(0.05, 0.05, 0), 1, 0.05);  // a twig on an arm
    add_segment(s, 20, s.points[20] + Vec3(0, 0, 2), 8, 0.1);
    const PrepareSkeletonOptions no_resampling{.recentre_factor = 0, .resample = false};
    const PreparedSkeleton once = prepare_skeleton(s, surface, no_resampling);
    EXPECT_EQ(once.stats.n_junctions_merged, 1);
    EXPECT_EQ(once.stats.n_twigs_removed, 1);
    const PreparedSkeleton twice = prepare_skeleton(once.skeleton, surface, no_resampling);
    EXPECT_TRUE(same_skeleton(once.skeleton, twice.skeleton));
    EXPECT_EQ(twice.stats.n_junctions_merged + twice.stats.n_twigs_removed +
                  twice.stats.n_samples_cleared + twice.stats.n_clearance_removed,
              0);
    EXPECT_TRUE(same_skeleton(prepare_skeleton(s, surface, in_container).skeleton,
                              prepare_skeleton(s, surface, in_container).skeleton));
}

TEST(PrepareSkeleton, rejects_an_invalid_skeleton)
{
    const SurfaceIndex surface(sphere(1));
    Skeleton s = axis_chain(0, 0.5, 5, 0.1);
    s.edges.push_back({2, 2});
    EXPECT_THROW(prepare_skeleton(s, surface), InputError);
}

// ---- real and synthetic models of ../shared/data ---------------------------------------------

struct ModelCase {
    std::string name, skeleton, surface;
    bool repair = false;
};

std::vector<ModelCase> model_cases()
{
    std::vector<ModelCase> cases = {
        {"armadillo", "skeletons/armadillo.skel", "surfaces/armadillo.obj"},
        {"big_buddy", "skeletons/big_buddy.skel", "surfaces/big_buddy.obj"},
        {"cactus", "skeletons/cactus.skel", "surfaces/cactus.obj"},
        {"dinopet", "skeletons/dinopet.skel", "surfaces/dinopet.obj"},
        {"dinosaur", "skeletons/dinosaur.skel", "surfaces/dinosaur.obj", true},
        {"santa", "skeletons/santa_edited.skel", "surfaces/derived/santa_in_skel_frame.obj"},
        {"block", "skeletons/block.skel", "surfaces/derived/block_hexboundary.obj"},
    };
    for (const char* name :
         {"cone", "humanoid", "pretzel2", "star3", "star4", "star6", "torus", "tree3"}) {
        cases.push_back({std::string("synthetic/") + name,
                         std::string("synthetic/") + name + ".skel",
                         std::string("synthetic/") + name + ".obj"});
    }
    return cases;
}

TEST(PrepareSkeleton, shared_models_end_inside_with_cycles_and_leaves_kept)
{
    const fs::path data = SKELHEX_SHARED_DATA;
    if (!fs::exists(data / "skeletons")) SKELHEX_SKIP_WITHOUT("shared data not found");
    std::cout << std::left << std::setw(20) << "model"
              << " nodes before -> after, outside moved,"
              << " recentred, merges (refused), twigs, cleared, clearance, leaves, cycles, ms\n";
    for (const ModelCase& model : model_cases()) {
        SCOPED_TRACE(model.name);
        const auto start = std::chrono::steady_clock::now();
        const Skeleton input = read_skeleton(data / model.skeleton).skeleton;
        TriMesh mesh = read_tri_mesh(data / model.surface).mesh;
        if (model.repair) mesh = repair_surface(mesh).mesh;
        const SurfaceIndex surface(mesh);
        const int n_outside =
            static_cast<int>(nodes_outside(check_skeleton(input).skeleton, surface).size());
        const PreparedSkeleton prepared = prepare_skeleton(input, surface);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        const PrepareSkeletonStats& st = prepared.stats;
        expect_valid(prepared.skeleton, skeleton_cycles(check_skeleton(input).skeleton), surface);
        EXPECT_GE(st.n_nodes_moved_inside + st.n_nodes_dropped, n_outside);
        if (st.n_nodes_dropped == 0) {
            EXPECT_EQ(st.n_leaves_after, st.n_leaves_before - st.n_twigs_removed);
        }
        std::cout << std::setw(20) << model.name << " " << st.n_nodes_before << " -> "
                  << st.n_nodes_after << ", " << n_outside << " out / " << st.n_nodes_moved_inside
                  << " moved / " << st.n_nodes_dropped << " dropped, " << st.n_nodes_recentred
                  << ", " << st.n_junctions_merged << " (" << st.n_merges_refused << "), "
                  << st.n_twigs_removed << ", " << st.n_samples_cleared << ", "
                  << st.n_clearance_removed << ", " << st.n_leaves_before << " -> "
                  << st.n_leaves_after << ", " << st.n_cycles << ", " << std::fixed
                  << std::setprecision(0) << ms << std::defaultfloat << "\n";
        RecordProperty(model.name + "_nodes",
                       std::to_string(st.n_nodes_before) + "->" + std::to_string(st.n_nodes_after));
        for (const std::string& warning : prepared.warnings)
            std::cout << "  warning: " << warning << "\n";
    }
}

TEST(PrepareSkeleton, every_armadillo_node_outside_the_surface_is_moved_inside)
{
    const auto skel = fs::path(SKELHEX_SHARED_DATA) / "skeletons/armadillo.skel";
    const auto obj = fs::path(SKELHEX_SHARED_DATA) / "surfaces/armadillo.obj";
    if (!fs::exists(skel) || !fs::exists(obj)) SKELHEX_SKIP_WITHOUT("shared data not found");
    const Skeleton input = check_skeleton(read_skeleton(skel).skeleton).skeleton;
    const SurfaceIndex surface(read_tri_mesh(obj).mesh);
    const std::vector<int> outside = nodes_outside(input, surface);
    EXPECT_GE(outside.size(), 20u);  // about 16 % of 158
    const MovedInside moved = move_nodes_inside(input, surface);
    EXPECT_EQ(moved.n_moved, static_cast<int>(outside.size()));
    EXPECT_EQ(moved.n_dropped, 0);
    EXPECT_TRUE(nodes_outside(moved.skeleton, surface).empty());
    EXPECT_EQ(moved.skeleton.edges, input.edges);
    // Moved nodes stay near where they were: within a few radii.
    double worst = 0;
    for (const int v : outside) {
        worst = std::max(
            worst, (moved.skeleton.points[v] - input.points[v]).norm() / surface.bbox_diagonal());
    }
    std::cout << "armadillo: " << outside.size() << " of " << input.points.size()
              << " nodes outside, all moved inside; largest move " << worst << " of the diagonal\n";
    EXPECT_LT(worst, 0.05);
}

TEST(PrepareSkeleton, the_armadillo_clean_up_is_idempotent)
{
    const auto skel = fs::path(SKELHEX_SHARED_DATA) / "skeletons/armadillo.skel";
    const auto obj = fs::path(SKELHEX_SHARED_DATA) / "surfaces/armadillo.obj";
    if (!fs::exists(skel) || !fs::exists(obj)) SKELHEX_SKIP_WITHOUT("shared data not found");
    const SurfaceIndex surface(read_tri_mesh(obj).mesh);
    const PrepareSkeletonOptions no_resampling{.resample = false};
    const PreparedSkeleton once =
        prepare_skeleton(read_skeleton(skel).skeleton, surface, no_resampling);
    const PreparedSkeleton twice = prepare_skeleton(once.skeleton, surface, no_resampling);
    EXPECT_TRUE(same_skeleton(once.skeleton, twice.skeleton));
    EXPECT_EQ(twice.stats.n_nodes_moved_inside + twice.stats.n_nodes_recentred, 0);
}

}  // namespace
}  // namespace skelhex
