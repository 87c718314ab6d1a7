// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"

namespace skelhex {
namespace {

/// A double in [0, 1) from the top 53 bits of the generator, the same on every standard library.
double uniform(std::mt19937_64& random)
{
    return static_cast<double>(random() >> 11) * 0x1.0p-53;
}

Vec3 uniform_in_box(std::mt19937_64& random, double lo, double hi)
{
    const double x = uniform(random);
    const double y = uniform(random);
    const double z = uniform(random);
    return Vec3::Constant(lo) + (hi - lo) * Vec3(x, y, z);
}

Vec3 on_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    return a + std::clamp(ab.dot(p - a) / ab.squaredNorm(), 0.0, 1.0) * ab;
}

/// Barycentric coordinates of the projection of p into the plane of abc.
Vec3 barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    return {(c - b).cross(p - b).dot(n) / area2, (a - c).cross(p - c).dot(n) / area2,
            (b - a).cross(p - a).dot(n) / area2};
}

/// The closest point of a triangle, found differently from TriangleBvh: the projection into the
/// plane when it falls inside, else the nearest of the three edges' closest points.
Vec3 reference_closest(const Vec3& p, const BvhTriangle& t)
{
    const auto& [a, b, c] = t.corners;
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 in_plane = p - n.dot(p - a) * n;
    if (barycentric(in_plane, a, b, c).minCoeff() >= 0) return in_plane;
    Vec3 best = on_segment(p, a, b);
    for (const Vec3& q : {on_segment(p, b, c), on_segment(p, c, a)}) {
        if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    }
    return best;
}

double brute_force_distance(const std::vector<BvhTriangle>& triangles, const Vec3& p)
{
    double best = INFINITY;
    for (const BvhTriangle& t : triangles) {
        best = std::min(best, (reference_closest(p, t) - p).norm());
    }
    return best;
}

/// Checks every query against brute force; `scale` is the size of the scene, the unit of the
/// tolerance for points on or near the surface.
void expect_matches_brute_force(const std::vector<BvhTriangle>& triangles,
                                const std::vector<Vec3>& queries,
                                double scale)
{
    const TriangleBvh bvh(triangles);
    for (const Vec3& p : queries) {
        const BvhHit hit = bvh.closest(p);
        ASSERT_GE(hit.id, 0);
        ASSERT_LT(hit.id, static_cast<int>(triangles.size()));
        const double expected = brute_force_distance(triangles, p);
        const double distance = std::sqrt(hit.squared_distance);
        EXPECT_NEAR(distance, expected, 1e-12 * std::max(expected, scale)) << p.transpose();
        EXPECT_EQ(hit.squared_distance, (hit.point - p).squaredNorm());

        const auto& [a, b, c] = triangles[hit.id].corners;
        const Vec3 n = (b - a).cross(c - a).normalized();
        EXPECT_NEAR(n.dot(hit.point - a), 0, 1e-12 * scale) << p.transpose();
        EXPECT_GE(barycentric(hit.point, a, b, c).minCoeff(), -1e-12) << p.transpose();
    }
}

/// Corners, points on edges, points in the triangles' planes and points near and far.
std::vector<Vec3> queries_around(const std::vector<BvhTriangle>& triangles,
                                 double lo,
                                 double hi,
                                 std::mt19937_64& random)
{
    std::vector<Vec3> queries;
    for (const BvhTriangle& t : triangles) {
        const auto& [a, b, c] = t.corners;
        queries.push_back(a);
        const double s = uniform(random);
        queries.push_back((1 - s) * a + s * b);
        queries.push_back(0.5 * (b + c));
        // In the plane, inside or outside the triangle.
        const double u = 3 * uniform(random) - 1;
        const double v = 3 * uniform(random) - 1;
        queries.push_back(a + u * (b - a) + v * (c - a));
    }
    for (int i = 0; i < 3000; ++i) queries.push_back(uniform_in_box(random, lo, hi));
    for (int i = 0; i < 200; ++i) queries.push_back(uniform_in_box(random, -1e4, 1e4));
    return queries;
}

std::vector<BvhTriangle> triangles_of(const TriMesh& mesh)
{
    std::vector<BvhTriangle> triangles;
    for (const auto& t : mesh.triangles) {
        triangles.push_back({{mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]},
                             static_cast<int>(triangles.size())});
    }
    return triangles;
}

TEST(TriangleBvh, finds_each_region_of_a_single_triangle)
{
    const TriangleBvh bvh({{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, 7}});

    struct Case {
        Vec3 query;
        Vec3 closest;
    };

    const std::vector<Case> cases = {
        {{0.2, 0.3, 5}, {0.2, 0.3, 0}},       // face, above
        {{0.25, 0.25, -2}, {0.25, 0.25, 0}},  // face, below
        {{0.2, 0.3, 0}, {0.2, 0.3, 0}},       // on the face
        {{-1, -1, 0}, {0, 0, 0}},             // corners
        {{2, -1, 3}, {1, 0, 0}},
        {{-1, 2, -1}, {0, 1, 0}},
        {{0.5, -1, 0}, {0.5, 0, 0}},  // edges, in the plane
        {{-1, 0.5, 2}, {0, 0.5, 0}},
        {{1, 1, 0}, {0.5, 0.5, 0}},
        {{0.5, 0.5, 0}, {0.5, 0.5, 0}},  // on an edge
        {{1, 0, 0}, {1, 0, 0}},          // on a corner
    };
    for (const Case& c : cases) {
        const BvhHit hit = bvh.closest(c.query);
        EXPECT_EQ(hit.id, 7);
        EXPECT_NEAR((hit.point - c.closest).norm(), 0, 1e-15) << c.query.transpose();
        EXPECT_NEAR(hit.squared_distance, (c.query - c.closest).squaredNorm(), 1e-15);
    }
    const BvhHit far = bvh.closest(Vec3(1e6, 1e6, 1e6));
    EXPECT_NEAR((far.point - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-12);
}

TEST(TriangleBvh, without_triangles_finds_nothing)
{
    const BvhHit hit = TriangleBvh(std::vector<BvhTriangle>{}).closest(Vec3(1, 2, 3));
    EXPECT_EQ(hit.id, no_index);
    EXPECT_EQ(hit.squared_distance, INFINITY);
}

TEST(TriangleBvh, matches_brute_force_on_a_triangle_soup)
{
    std::mt19937_64 random(20260312);
    std::vector<BvhTriangle> soup;
    for (int i = 0; i < 400; ++i) {
        // Sizes from a hundredth to a half of the unit box, so boxes overlap at every level.
        const Vec3 centre = uniform_in_box(random, 0, 1);
        const double size = 0.01 + 0.5 * uniform(random) * uniform(random);
        std::array<Vec3, 3> corners;
        for (Vec3& corner : corners) corner = centre + uniform_in_box(random, -size, size);
        if ((corners[1] - corners[0]).cross(corners[2] - corners[0]).norm() < 1e-6) continue;
        soup.push_back({corners, static_cast<int>(soup.size())});
    }
    expect_matches_brute_force(soup, queries_around(soup, -0.5, 1.5, random), 1.0);
}

TEST(TriangleBvh, matches_brute_force_on_a_sphere)
{
    std::mt19937_64 random(77);
    const std::vector<BvhTriangle> sphere = triangles_of(test::octahedron_sphere(4));
    std::vector<Vec3> queries = queries_around(sphere, -1.5, 1.5, random);
    // Inside and outside, just off the surface.
    for (int i = 0; i < 2000; ++i) {
        const Vec3 direction = uniform_in_box(random, -1, 1).normalized();
        queries.push_back((0.98 + 0.04 * uniform(random)) * direction);
    }
    queries.push_back(Vec3::Zero());
    expect_matches_brute_force(sphere, queries, 1.0);
}

// A hint (any triangle, near the answer or not, or an id no triangle has) speeds a query up
// without changing its answer, bit for bit, even where several triangles are at the same
// distance (queries at shared corners and on shared edges of the sphere).
TEST(TriangleBvh, a_hint_does_not_change_the_answer)
{
    std::mt19937_64 random(11);
    const std::vector<BvhTriangle> sphere = triangles_of(test::octahedron_sphere(3));
    const TriangleBvh bvh(sphere);
    const int n = static_cast<int>(sphere.size());
    const std::vector<Vec3> queries = queries_around(sphere, -1.5, 1.5, random);
    int n_hinted_elsewhere = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
        const BvhHit plain = bvh.closest(queries[i]);
        const int near = plain.id;
        const int elsewhere = static_cast<int>(random() % n);
        n_hinted_elsewhere += elsewhere != near;
        for (int hint : {near, elsewhere, n, no_index}) {
            const BvhHit hinted = bvh.closest(queries[i], hint);
            ASSERT_EQ(hinted.id, plain.id) << "query " << i << ", hint " << hint;
            ASSERT_EQ(hinted.squared_distance, plain.squared_distance);
            ASSERT_EQ(hinted.point, plain.point);
        }
    }
    EXPECT_GT(n_hinted_elsewhere, 1000);
}

TEST(TriangleBvh, is_deterministic_and_safe_for_concurrent_queries)
{
    std::mt19937_64 random(5);
    const std::vector<BvhTriangle> sphere = triangles_of(test::octahedron_sphere(3));
    std::vector<Vec3> queries;
    for (int i = 0; i < 4000; ++i) queries.push_back(uniform_in_box(random, -2, 2));
    const TriangleBvh bvh(sphere);
    const TriangleBvh again(sphere);
    std::vector<BvhHit> serial;
    for (const Vec3& p : queries) serial.push_back(bvh.closest(p));

    std::vector<BvhHit> concurrent(queries.size());
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            for (std::size_t i = t; i < queries.size(); i += 4) {
                concurrent[i] = again.closest(queries[i]);
            }
        });
    }
    for (std::thread& thread : threads) thread.join();
    for (std::size_t i = 0; i < queries.size(); ++i) {
        EXPECT_EQ(concurrent[i].id, serial[i].id);
        EXPECT_EQ(concurrent[i].squared_distance, serial[i].squared_distance);
        EXPECT_EQ(concurrent[i].point, serial[i].point);
    }
}

}  // namespace
}  // namespace skelhex
