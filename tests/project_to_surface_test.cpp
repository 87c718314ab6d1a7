// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/project_to_surface.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_distance.h"
#include "skelhex/mesh/surface_index.h"

namespace skelhex {
namespace {

// A 2x2x2 grid of half-size `half` centred on the origin, shifted by `shift`.
HexMesh small_grid(double half, const Vec3& shift)
{
    HexMesh grid = test::hex_grid(2, 2, 2);
    for (Vec3& p : grid.points) p = (p - Vec3(1, 1, 1)) * half + shift;
    return grid;
}

// A 4x4x4 grid of hexes of edge `spacing` centred near the origin (slightly off it, so that no
// ray from the origin runs along an edge of the surface).
HexMesh grid_near_origin(double spacing)
{
    HexMesh grid = test::hex_grid(4, 4, 4);
    for (Vec3& p : grid.points) p = (p - Vec3(2, 2, 2)) * spacing + Vec3(0.001, 0.0013, 0);
    return grid;
}

ProjectionOptions rays_only()
{
    ProjectionOptions options;
    options.relax_iterations = 0;
    options.match_iterations = 0;
    return options;
}

int index_of(const HexMesh& mesh, const Vec3& p)
{
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if ((mesh.points[v] - p).norm() < 1e-12) return static_cast<int>(v);
    }
    return -1;
}

TEST(ProjectToSurface, rays_reach_a_surface_far_from_a_small_structure)
{
    // The boundary points are a tenth of the way from the skeleton to the surface: every ray
    // is kept, however far it goes, because its neighbours go as far.
    const TriMesh sphere = test::octahedron_sphere(4);
    const SurfaceIndex index(sphere);
    const HexMesh grid = small_grid(0.1, Vec3::Zero());
    const std::vector<Vec3> origin(grid.points.size(), Vec3::Zero());
    const ProjectedMesh projected = project_to_surface(grid, origin, sphere, index, rays_only());

    EXPECT_EQ(projected.stats.n_boundary_points, 26);
    EXPECT_EQ(projected.stats.n_closest_fallbacks, 0);
    for (size_t v = 0; v < grid.points.size(); ++v) {
        const Vec3& before = grid.points[v];
        const Vec3& after = projected.mesh.points[v];
        if (!projected.is_boundary[v]) {
            EXPECT_EQ(after, before);
            continue;
        }
        EXPECT_NEAR(after.norm(), 1, 0.01) << v;
        EXPECT_GT(after.normalized().dot(before.normalized()), 1 - 1e-9) << v;
    }
}

TEST(ProjectToSurface, a_ray_that_runs_up_a_spike_is_replaced)
{
    // The north pole pulled out to z = 5 makes a thin spike. The ray of the top centre point
    // runs up it to about z = 3, three times as far as its neighbours': it lands near the foot
    // of the spike instead.
    TriMesh spiked = test::octahedron_sphere(4);
    for (Vec3& p : spiked.points) {
        if ((p - Vec3(0, 0, 1)).norm() < 1e-12) p = Vec3(0, 0, 5);
    }
    const SurfaceIndex index(spiked);
    const Vec3 shift(0.001, 0.0013, 0);
    const HexMesh grid = small_grid(0.1, shift);
    const std::vector<Vec3> origin(grid.points.size(), Vec3::Zero());
    const ProjectedMesh projected = project_to_surface(grid, origin, spiked, index, rays_only());

    EXPECT_EQ(projected.stats.n_closest_fallbacks, 1);
    const int top = index_of(grid, shift + Vec3(0, 0, 0.1));
    ASSERT_GE(top, 0);
    const Vec3& landed = projected.mesh.points[top];
    EXPECT_LT(landed.z(), 1.3);
    EXPECT_GT(landed.z(), 0.9);
    EXPECT_NEAR((landed - index.closest_point(landed).point).norm(), 0, 1e-9);
}

// Farthest point of the surface from the boundary of the mesh.
double surface_to_boundary(const HexMesh& mesh, const TriMesh& surface)
{
    const TriMesh boundary = boundary_triangles(mesh, build_topology(mesh).boundary);
    return surface_distance(surface, boundary).max_a_to_b;
}

// The 4x4x4 grid of spacing 0.2 about the origin projected onto the surface, rays from the
// origin.
ProjectedMesh project_grid(const TriMesh& surface, const SurfaceIndex& index,
                           const ProjectionOptions& options = {})
{
    const HexMesh grid = grid_near_origin(0.2);
    return project_to_surface(grid, std::vector<Vec3>(grid.points.size(), Vec3::Zero()), surface,
                              index, options);
}

TEST(ProjectToSurface, far_samples_pull_the_boundary_up_a_spike)
{
    // The pole of the sphere pulled out to z = 2: the matching draws the boundary of a 4x4x4
    // grid up the spike, and farther up when samples weigh by their distance to the boundary.
    TriMesh spiked = test::octahedron_sphere(3);
    for (Vec3& p : spiked.points) {
        if ((p - Vec3(0, 0, 1)).norm() < 1e-12) p = Vec3(0, 0, 2);
    }
    const SurfaceIndex index(spiked);
    ProjectionOptions even;
    even.far_pull = 0;
    const ProjectedMesh plain = project_grid(spiked, index, even);
    const ProjectedMesh pulled = project_grid(spiked, index);
    const double gap_plain = surface_to_boundary(plain.mesh, spiked);
    const double gap_pulled = surface_to_boundary(pulled.mesh, spiked);
    EXPECT_LT(gap_pulled, 0.95 * gap_plain) << gap_plain << " " << gap_pulled;
}

TEST(ProjectToSurface, a_fine_surface_is_matched_as_closely_through_merged_samples)
{
    // A sphere of 32768 triangles with a cone on top, a 4x4x4 grid (192 boundary triangles): the
    // matching merges the surface's triangles into about 8 samples per boundary triangle, and
    // the boundary still goes as far up the cone as with one sample per triangle.
    TriMesh spiked = test::octahedron_sphere(6);
    for (Vec3& p : spiked.points) {
        if (p.z() > 0) p.z() += 0.8 * std::max(0.0, 1 - p.head<2>().norm() / 0.35);
    }
    const SurfaceIndex index(spiked);
    ProjectionOptions every;
    every.match_samples_per_triangle = 0;
    const ProjectedMesh all = project_grid(spiked, index, every);
    const ProjectedMesh merged = project_grid(spiked, index);
    EXPECT_EQ(all.stats.n_match_samples, static_cast<int>(spiked.triangles.size()));
    EXPECT_GT(merged.stats.n_match_samples, 4 * 192);
    EXPECT_LT(merged.stats.n_match_samples, 16 * 192);
    const double gap_all = surface_to_boundary(all.mesh, spiked);
    const double gap_merged = surface_to_boundary(merged.mesh, spiked);
    EXPECT_LT(gap_merged, 1.05 * gap_all) << gap_all << " " << gap_merged;
    // The matching is what draws the boundary up the cone here (gaps .83 without, .58 with,
    // .74 with only 8 samples in all).
    ProjectionOptions unmatched;
    unmatched.match_iterations = 0;
    const double gap_unmatched =
        surface_to_boundary(project_grid(spiked, index, unmatched).mesh, spiked);
    EXPECT_LT(gap_all, 0.8 * gap_unmatched);
}

TEST(ProjectToSurface, quads_folded_by_the_rays_are_relaxed_flat)
{
    // One boundary point of a 4x4x4 grid pushed across its neighbour: its ray lands beyond
    // that neighbour's and folds the quads around it over the sphere. Relaxing the points
    // around folded quads unfolds them; the points stay on the sphere.
    const TriMesh sphere = test::octahedron_sphere(4);
    const SurfaceIndex index(sphere);
    HexMesh grid = grid_near_origin(0.1);
    const int pushed = index_of(grid, Vec3(0.001, 0.0013, 0) + Vec3(0, 0, 0.2));
    ASSERT_GE(pushed, 0);
    grid.points[pushed] += Vec3(0.12, 0.07, 0);
    const std::vector<Vec3> origin(grid.points.size(), Vec3::Zero());

    ProjectionOptions no_unfolding = rays_only();
    no_unfolding.unfold_iterations = 0;
    const ProjectedMesh folded = project_to_surface(grid, origin, sphere, index, no_unfolding);
    EXPECT_GT(folded.stats.n_folded_quads, 0);
    EXPECT_EQ(folded.stats.n_folded_quads_left, folded.stats.n_folded_quads);

    const ProjectedMesh unfolded = project_to_surface(grid, origin, sphere, index, rays_only());
    EXPECT_EQ(unfolded.stats.n_folded_quads, folded.stats.n_folded_quads);
    EXPECT_EQ(unfolded.stats.n_folded_quads_left, 0);
    for (size_t v = 0; v < grid.points.size(); ++v) {
        if (!unfolded.is_boundary[v]) continue;
        const Vec3& p = unfolded.mesh.points[v];
        EXPECT_NEAR((p - index.closest_point(p).point).norm(), 0, 1e-12) << v;
    }
    // Only the points around the fold moved.
    int n_moved = 0;
    for (size_t v = 0; v < grid.points.size(); ++v)
        n_moved += unfolded.mesh.points[v] != folded.mesh.points[v];
    EXPECT_GT(n_moved, 0);
    EXPECT_LT(n_moved, unfolded.stats.n_boundary_points / 4);
}

}  // namespace
}  // namespace skelhex
