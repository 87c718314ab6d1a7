// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/tube_surface.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "skelhex/core/error.h"

namespace skelhex {
namespace {

/// Whether every edge is in exactly two triangles, once in each direction (closed, manifold
/// along edges and consistently oriented).
bool closed_and_oriented(const TriMesh& mesh)
{
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    }
    for (const auto& [edge, n] : directed) {
        if (n != 1) return false;
        const auto twin = directed.find({edge.second, edge.first});
        if (twin == directed.end() || twin->second != 1) return false;
    }
    return true;
}

double volume(const TriMesh& mesh)
{
    double v = 0;
    for (const auto& t : mesh.triangles) v += mesh.points[t[0]].dot(mesh.points[t[1]].cross(mesh.points[t[2]])) / 6;
    return v;
}

int euler_characteristic(const TriMesh& mesh)
{
    return static_cast<int>(mesh.points.size()) - static_cast<int>(mesh.triangles.size()) / 2;
}

double longest_edge(const TriMesh& mesh)
{
    double longest = 0;
    for (const auto& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) longest = std::max(longest, (mesh.points[t[k]] - mesh.points[t[(k + 1) % 3]]).norm());
    }
    return longest;
}

Skeleton straight(double length, double radius, int n_nodes)
{
    Skeleton s;
    for (int i = 0; i < n_nodes; ++i) {
        s.points.emplace_back(length * i / (n_nodes - 1), 0, 0);
        s.radii.push_back(radius);
        if (i > 0) s.edges.push_back({i - 1, i});
    }
    return s;
}

/// A Y: a trunk of radius 2 from the origin up to (0, 0, 10), two branches of radius 0.5 to
/// (+-6, 0, 16).
Skeleton y_tree()
{
    Skeleton s;
    s.points = {Vec3(0, 0, 0), Vec3(0, 0, 5), Vec3(0, 0, 10), Vec3(3, 0, 13), Vec3(6, 0, 16), Vec3(-3, 0, 13), Vec3(-6, 0, 16)};
    s.radii = {2, 2, 2, 0.5, 0.5, 0.5, 0.5};
    s.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {2, 5}, {5, 6}};
    return s;
}

TEST(TubeSurface, a_straight_tube_is_a_closed_outward_capsule_of_its_radius)
{
    const double length = 20, radius = 1.25;
    const TriMesh mesh = tube_surface(straight(length, radius, 10));
    ASSERT_TRUE(closed_and_oriented(mesh));
    EXPECT_EQ(euler_characteristic(mesh), 2);
    const double capsule = std::numbers::pi * radius * radius * (length + 4 * radius / 3);
    EXPECT_NEAR(volume(mesh), capsule, 0.03 * capsule);
    for (const Vec3& p : mesh.points) {
        const double along = std::clamp(p.x(), 0.0, length);
        EXPECT_NEAR((p - Vec3(along, 0, 0)).norm(), radius, 0.05 * radius);
    }
    EXPECT_LT(longest_edge(mesh), 1.8 * radius / TubeSurfaceOptions{}.cells_per_radius);
}

TEST(TubeSurface, a_tree_is_one_sphere_whose_thin_branches_keep_their_radius)
{
    const TriMesh mesh = tube_surface(y_tree());
    ASSERT_TRUE(closed_and_oriented(mesh));
    EXPECT_EQ(euler_characteristic(mesh), 2);  // one component of genus 0
    EXPECT_GT(volume(mesh), 0);
    // Points of the thin branches, away from the junction, lie at their radius from the axis.
    const Vec3 a(3, 0, 13), b(6, 0, 16);
    int n_branch = 0;
    for (const Vec3& p : mesh.points) {
        const double t = (p - a).dot(b - a) / (b - a).squaredNorm();
        if (t < 0.2 || t > 0.8 || p.x() < 0) continue;
        ++n_branch;
        EXPECT_NEAR((p - (a + t * (b - a))).norm(), 0.5, 0.05);
    }
    EXPECT_GT(n_branch, 50);
}

TEST(TubeSurface, coarsening_keeps_a_closed_outward_surface_with_edges_bounded_by_the_local_radius)
{
    Skeleton cone = straight(6, 1, 2);
    cone.radii = {2, 0.5};
    const TriMesh grid = tube_surface(cone);
    const TriMesh coarse = tube_surface(cone, {.max_edge_ratio = 0.3});
    ASSERT_TRUE(closed_and_oriented(coarse));
    EXPECT_EQ(euler_characteristic(coarse), 2);
    EXPECT_NEAR(volume(coarse), volume(grid), 0.03 * volume(grid));
    EXPECT_LT(coarse.triangles.size(), grid.triangles.size() / 3);
    // Edges are those of the grid (under 1.8 cells) or stay within about 0.3 local radii.
    const double grid_edge = 1.8 * 0.5 / TubeSurfaceOptions{}.cells_per_radius;
    for (const auto& t : coarse.triangles) {
        for (int k = 0; k < 3; ++k) {
            const Vec3& a = coarse.points[t[k]];
            const Vec3& b = coarse.points[t[(k + 1) % 3]];
            const double x = std::clamp(std::min(a.x(), b.x()), 0.0, 6.0);
            const double local = 2 + (0.5 - 2) * x / 6;
            EXPECT_LT((a - b).norm(), std::max(grid_edge, 0.3 * local * 1.6)) << a.transpose() << " " << b.transpose();
        }
    }
}

TEST(TubeSurface, a_ring_is_a_torus_and_a_coarser_grid_gives_fewer_triangles)
{
    Skeleton ring;
    for (int i = 0; i < 12; ++i) {
        const double a = 2 * std::numbers::pi * i / 12;
        ring.points.emplace_back(5 * std::cos(a), 5 * std::sin(a), 0);
        ring.radii.push_back(1);
        ring.edges.push_back({i, (i + 1) % 12});
    }
    const TriMesh fine = tube_surface(ring, {.max_edge_ratio = 0});
    ASSERT_TRUE(closed_and_oriented(fine));
    EXPECT_EQ(euler_characteristic(fine), 0);  // genus 1
    const TriMesh coarse = tube_surface(ring, {.grid_spacing = 0.5, .max_edge_ratio = 0});
    ASSERT_TRUE(closed_and_oriented(coarse));
    EXPECT_EQ(euler_characteristic(coarse), 0);
    EXPECT_LT(coarse.triangles.size(), fine.triangles.size() / 2);
}

TEST(TubeSurface, unknown_radii_are_taken_from_the_nearest_known_nodes)
{
    Skeleton s = straight(10, 1, 6);
    s.radii = {0, 1, 1, 3, 0, 0};
    const Skeleton filled = with_known_radii(s);
    EXPECT_EQ(filled.radii, (std::vector<double>{1, 1, 1, 3, 3, 3}));
    s.radii.assign(6, 0.0);
    EXPECT_THROW(with_known_radii(s), InputError);
    EXPECT_THROW(tube_surface(Skeleton{}), InputError);
}

TEST(TubeSurface, refuses_a_skeleton_that_needs_too_fine_a_grid)
{
    Skeleton s = straight(1000, 1, 3);
    s.radii[1] = 1e-3;
    try {
        tube_surface(s);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("grid points"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace skelhex
