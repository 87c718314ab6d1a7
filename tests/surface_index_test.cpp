// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/surface_index.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"

#include "skelhex/core/error.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/surface_distance.h"
#include "skelhex/mesh/surface_repair.h"

namespace skelhex {
namespace {

/// The cube [0, 1]^3, scaled about its centre; every face is split along a diagonal.
TriMesh cube(double scale = 1.0)
{
    TriMesh m;
    for (int k = 0; k < 8; ++k) {
        const Vec3 corner(k & 1, (k >> 1) & 1, (k >> 2) & 1);
        m.points.push_back(Vec3::Constant(0.5) + scale * (corner - Vec3::Constant(0.5)));
    }
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}

/// An icosahedron refined `levels` times and pushed onto the unit sphere.
TriMesh icosphere(int levels)
{
    const double g = (1 + std::sqrt(5.0)) / 2;
    TriMesh m;
    m.points = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    for (Vec3& p : m.points) p.normalize();
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    return test::subdivided_on_unit_sphere(std::move(m), levels);
}

TEST(SurfaceIndex, finds_the_closest_point_on_a_cube)
{
    const SurfaceIndex index(cube());
    const SurfacePoint above = index.closest_point(Vec3(0.3, 0.4, 2.0));
    EXPECT_NEAR((above.point - Vec3(0.3, 0.4, 1.0)).norm(), 0, 1e-12);
    ASSERT_GE(above.triangle, 0);
    EXPECT_NEAR(index.triangle_normal(above.triangle).z(), 1, 1e-12);
    EXPECT_NEAR(index.distance(Vec3(0.3, 0.4, 2.0)), 1.0, 1e-12);
    EXPECT_NEAR(index.distance(Vec3(2, 2, 2)), std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(index.distance(Vec3(0.5, 0.5, 0.5)), 0.5, 1e-12);
    EXPECT_NEAR(index.bbox_diagonal(), std::sqrt(3.0), 1e-12);
}

TEST(SurfaceIndex, gives_outward_unit_normals)
{
    const TriMesh c = cube();
    const SurfaceIndex index(c);
    for (int t = 0; t < static_cast<int>(c.triangles.size()); ++t) {
        const Vec3 n = index.triangle_normal(t);
        const Vec3 centroid = (c.points[c.triangles[t][0]] + c.points[c.triangles[t][1]] +
                               c.points[c.triangles[t][2]]) /
                              3;
        EXPECT_NEAR(n.norm(), 1, 1e-12);
        EXPECT_GT(n.dot(centroid - Vec3::Constant(0.5)), 0) << "triangle " << t;
    }
}

TEST(SurfaceIndex, tells_inside_from_outside_even_next_to_the_surface)
{
    const SurfaceIndex index(cube());
    // The vertical ray from the centre runs through the diagonals that split the faces.
    EXPECT_TRUE(index.contains(Vec3(0.5, 0.5, 0.5)));
    EXPECT_FALSE(index.contains(Vec3(5, 5, 5)));
    EXPECT_FALSE(index.contains(Vec3(0.5, 0.5, 1.5)));
    EXPECT_TRUE(index.contains(Vec3(0.25, 0.25, 1 - 1e-12)));
    EXPECT_FALSE(index.contains(Vec3(0.25, 0.25, 1 + 1e-12)));
    EXPECT_TRUE(index.contains(Vec3(1e-12, 1e-12, 1e-12)));
    EXPECT_FALSE(index.contains(Vec3(-1e-12, 0.5, 0.5)));
    // On the surface is not strictly inside.
    EXPECT_FALSE(index.contains(Vec3(1, 0.5, 0.5)));
    EXPECT_FALSE(index.contains(Vec3(1, 1, 1)));
}

TEST(SurfaceIndex, finds_the_first_hit_of_a_ray)
{
    const SurfaceIndex index(cube());
    const auto hit = index.first_hit(Vec3(0.5, 0.5, 0.5), Vec3(2, 0, 0));
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR((hit->point - Vec3(1, 0.5, 0.5)).norm(), 0, 1e-12);
    EXPECT_NEAR(index.triangle_normal(hit->triangle).x(), 1, 1e-12);
    const auto from_outside = index.first_hit(Vec3(-1, 0.2, 0.3), Vec3(1, 0, 0));
    ASSERT_TRUE(from_outside.has_value());
    EXPECT_NEAR((from_outside->point - Vec3(0, 0.2, 0.3)).norm(), 0, 1e-12);
    EXPECT_FALSE(index.first_hit(Vec3(-1, 0.2, 0.3), Vec3(-1, 0, 0)).has_value());
    EXPECT_FALSE(index.first_hit(Vec3(0.5, 0.5, 0.5), Vec3::Zero()).has_value());
}

TEST(SurfaceIndex, ignores_the_hit_at_the_origin_of_a_ray_leaving_the_surface)
{
    const SurfaceIndex index(cube());
    const auto through = index.first_hit(Vec3(0, 0.5, 0.5), Vec3(1, 0, 0));
    ASSERT_TRUE(through.has_value());
    EXPECT_NEAR(through->point.x(), 1, 1e-12);
    EXPECT_FALSE(index.first_hit(Vec3(0, 0.5, 0.5), Vec3(-1, 0, 0)).has_value());
}

TEST(SurfaceIndex, answers_queries_from_several_threads_at_once)
{
    const TriMesh sphere = icosphere(4);
    const SurfaceIndex index(sphere);
    std::vector<Vec3> queries;
    for (int i = 0; i < 2000; ++i) {
        const double t = 0.01 * i;
        queries.emplace_back(1.3 * std::cos(t) * std::sin(3 * t), 1.3 * std::sin(t),
                             std::cos(5 * t) * 0.9);
    }
    std::vector<double> serial;
    std::vector<char> serial_inside;
    for (const Vec3& q : queries) {
        serial.push_back(index.distance(q));
        serial_inside.push_back(index.contains(q));
    }
    std::vector<std::vector<double>> parallel(4, std::vector<double>(queries.size()));
    std::vector<std::vector<char>> parallel_inside(4, std::vector<char>(queries.size()));
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k) {
        threads.emplace_back([&, k] {
            for (std::size_t i = 0; i < queries.size(); ++i) {
                parallel[k][i] = index.distance(queries[i]);
                parallel_inside[k][i] = index.contains(queries[i]);
            }
        });
    }
    for (std::thread& t : threads) t.join();
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(parallel[k], serial);
        EXPECT_EQ(parallel_inside[k], serial_inside);
    }
}

TEST(SurfaceIndex, skips_zero_area_triangles_and_rejects_empty_surfaces)
{
    TriMesh c = cube();
    c.points.emplace_back(0.5, 0, 0);
    c.triangles.push_back({0, 8, 1});
    const SurfaceIndex index(c);
    EXPECT_TRUE(index.contains(Vec3(0.5, 0.5, 0.5)));
    EXPECT_EQ(index.triangle_normal(12), Vec3::Zero());
    EXPECT_THROW(SurfaceIndex(TriMesh{}), InputError);
    TriMesh bad = cube();
    bad.triangles[0][0] = 99;
    EXPECT_THROW(SurfaceIndex{bad}, InputError);
}

TEST(SurfaceIndex, tells_inside_from_outside_on_the_repaired_dinosaur)
{
    const std::string path = SKELHEX_SHARED_DATA "/surfaces/dinosaur.obj";
    if (!std::filesystem::exists(path)) SKELHEX_SKIP_WITHOUT("shared data not found: " << path);
    const TriMesh dinosaur = repair_surface(read_tri_mesh(path).mesh).mesh;
    const SurfaceIndex index(dinosaur);
    Vec3 lo = dinosaur.points[0];
    Vec3 hi = dinosaur.points[0];
    for (const Vec3& p : dinosaur.points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    EXPECT_FALSE(index.contains(hi + (hi - lo)));
    EXPECT_FALSE(index.contains(lo));
    const double step = 1e-4 * index.bbox_diagonal();
    for (int t = 0; t < static_cast<int>(dinosaur.triangles.size()); t += 997) {
        const auto& tri = dinosaur.triangles[t];
        const Vec3 centroid =
            (dinosaur.points[tri[0]] + dinosaur.points[tri[1]] + dinosaur.points[tri[2]]) / 3;
        const Vec3 n = index.triangle_normal(t);
        // Skip thin spots where a step inward would come out on the other side.
        if (index.distance(centroid - step * n) < 0.5 * step) continue;
        EXPECT_TRUE(index.contains(centroid - step * n)) << "triangle " << t;
        EXPECT_FALSE(index.contains(centroid + step * n)) << "triangle " << t;
        const auto hit = index.first_hit(centroid - step * n, n);
        ASSERT_TRUE(hit.has_value());
        EXPECT_NEAR((hit->point - centroid).norm(), 0, 10 * step);
    }
}

TEST(SurfaceDistance, is_zero_between_identical_surfaces)
{
    const TriMesh sphere = icosphere(3);
    SurfaceDistanceOptions options;
    options.n_samples = 5000;
    const SurfaceDistance d = surface_distance(sphere, sphere, options);
    EXPECT_LT(d.hausdorff, 1e-12);
    EXPECT_LT(d.mean_a_to_b, 1e-12);
    EXPECT_LT(d.mean_b_to_a, 1e-12);
    EXPECT_NEAR(d.diagonal, 2 * std::sqrt(3.0), 1e-2);
}

TEST(SurfaceDistance, matches_the_analytic_distance_between_nested_cubes)
{
    SurfaceDistanceOptions options;
    options.n_samples = 20000;
    const SurfaceDistance d = surface_distance(cube(), cube(1.1), options);
    // Every point of the inner cube is 0.05 from the outer one; the outer corners are
    // 0.05 sqrt(3) from the inner cube.
    EXPECT_NEAR(d.mean_a_to_b, 0.05, 1e-12);
    EXPECT_NEAR(d.max_a_to_b, 0.05, 1e-12);
    EXPECT_NEAR(d.max_b_to_a, 0.05 * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(d.hausdorff, 0.05 * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(d.diagonal, 1.1 * std::sqrt(3.0), 1e-12);
    // On an outer face of side 1.1, the distance exceeds 0.05 only in a rim 0.05 wide;
    // the exact mean over the face is 0.05134.
    EXPECT_GT(d.mean_b_to_a, 0.0511);
    EXPECT_LT(d.mean_b_to_a, 0.0516);
}

/// icosphere(2) with its points pushed out by 0, 1 or 2 %.
TriMesh bumpy_sphere()
{
    TriMesh bumpy = icosphere(2);
    for (std::size_t i = 0; i < bumpy.points.size(); ++i) bumpy.points[i] *= 1 + 0.01 * (i % 3);
    return bumpy;
}

TEST(SurfaceDistance, is_reproducible_for_a_seed)
{
    const TriMesh sphere = icosphere(2);
    const TriMesh bumpy = bumpy_sphere();
    SurfaceDistanceOptions options;
    options.n_samples = 3000;
    const SurfaceDistance a = surface_distance(sphere, bumpy, options);
    const SurfaceDistance b = surface_distance(sphere, bumpy, options);
    EXPECT_EQ(a.mean_a_to_b, b.mean_a_to_b);
    EXPECT_EQ(a.mean_b_to_a, b.mean_b_to_a);
    EXPECT_EQ(a.hausdorff, b.hausdorff);
    options.seed = 12345;
    const SurfaceDistance c = surface_distance(sphere, bumpy, options);
    EXPECT_NE(a.mean_a_to_b, c.mean_a_to_b);
    EXPECT_NEAR(a.mean_a_to_b, c.mean_a_to_b, 0.2 * a.mean_a_to_b);
}

TEST(SurfaceDistance, an_index_built_beforehand_gives_the_same_bits)
{
    const TriMesh sphere = icosphere(2);
    const TriMesh bumpy = bumpy_sphere();
    SurfaceDistanceOptions options;
    options.n_samples = 3000;
    const SurfaceDistance a = surface_distance(sphere, bumpy, options);
    const SurfaceDistance b = surface_distance(sphere, bumpy, SurfaceIndex(bumpy), options);
    EXPECT_EQ(a.mean_a_to_b, b.mean_a_to_b);
    EXPECT_EQ(a.mean_b_to_a, b.mean_b_to_a);
    EXPECT_EQ(a.max_a_to_b, b.max_a_to_b);
    EXPECT_EQ(a.max_b_to_a, b.max_b_to_a);
    EXPECT_EQ(a.diagonal, b.diagonal);
    EXPECT_GT(a.hausdorff, 0);
}

TEST(SurfaceDistance, rejects_surfaces_without_triangles)
{
    EXPECT_THROW(surface_distance(TriMesh{}, cube()), InputError);
    EXPECT_THROW(surface_distance(cube(), TriMesh{}), InputError);
}

}  // namespace
}  // namespace skelhex
