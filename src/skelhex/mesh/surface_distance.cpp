// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/surface_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/mesh/surface_index.h"

namespace skelhex {
namespace {

/// A double in [0, 1) from the top 53 bits of the generator, the same on every standard library.
double uniform(std::mt19937_64& generator)
{
    return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

struct Samples {
    std::vector<Vec3> points;  ///< the area samples first, then every point a triangle uses
    std::size_t n_area = 0;
};

Samples sample_surface(const TriMesh& mesh, int n_samples, std::mt19937_64& generator)
{
    std::vector<double> cumulative_area;
    cumulative_area.reserve(mesh.triangles.size());
    double total = 0;
    for (const auto& t : mesh.triangles) {
        const Vec3& a = mesh.points[t[0]];
        total += 0.5 * (mesh.points[t[1]] - a).cross(mesh.points[t[2]] - a).norm();
        cumulative_area.push_back(total);
    }
    Samples result;
    std::vector<Vec3>& samples = result.points;
    if (total > 0) {
        // The random numbers in sequence, the samples from them in parallel.
        const std::size_t n = static_cast<std::size_t>(std::max(n_samples, 0));
        std::vector<std::array<double, 3>> draws(n);
        for (auto& [pick, r1, r2] : draws) {
            pick = uniform(generator) * total;
            r1 = std::sqrt(uniform(generator));
            r2 = uniform(generator);
        }
        samples.reserve(n + mesh.points.size());
        samples.resize(n);
        parallel_for(n, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const auto& [pick, r1, r2] = draws[i];
                const auto it =
                    std::upper_bound(cumulative_area.begin(), cumulative_area.end(), pick);
                const auto& t = mesh.triangles[std::min<std::size_t>(
                    it - cumulative_area.begin(), mesh.triangles.size() - 1)];
                samples[i] = (1 - r1) * mesh.points[t[0]] + r1 * (1 - r2) * mesh.points[t[1]] +
                             r1 * r2 * mesh.points[t[2]];
            }
        });
        result.n_area = samples.size();
    }
    std::vector<char> used(mesh.points.size(), 0);
    for (const auto& t : mesh.triangles) {
        for (int c : t) used[c] = 1;
    }
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        if (used[v]) samples.push_back(mesh.points[v]);
    }
    return result;
}

/// Interleaves the bits of three 21-bit integers.
std::uint64_t morton_code(std::uint64_t x, std::uint64_t y, std::uint64_t z)
{
    auto spread = [](std::uint64_t v) {
        v &= 0x1fffff;
        v = (v | v << 32) & 0x1f00000000ffffull;
        v = (v | v << 16) & 0x1f0000ff0000ffull;
        v = (v | v << 8) & 0x100f00f00f00f00full;
        v = (v | v << 4) & 0x10c30c30c30c30c3ull;
        v = (v | v << 2) & 0x1249249249249249ull;
        return v;
    };
    return spread(x) | spread(y) << 1 | spread(z) << 2;
}

/// The points in Z order: neighbouring queries then visit the same tree nodes, which makes
/// them about three times faster than in random order.
std::vector<int> spatial_order(const std::vector<Vec3>& points)
{
    Vec3 lo = Vec3::Constant(INFINITY);
    Vec3 hi = Vec3::Constant(-INFINITY);
    for (const Vec3& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
    const double scale = static_cast<double>((1 << 21) - 1) / extent;
    std::vector<std::pair<std::uint64_t, int>> keyed(points.size());
    parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Vec3 q = (points[i] - lo) * scale;
            keyed[i] = {
                morton_code(static_cast<std::uint64_t>(q.x()), static_cast<std::uint64_t>(q.y()),
                            static_cast<std::uint64_t>(q.z())),
                static_cast<int>(i)};
        }
    });
    std::sort(keyed.begin(), keyed.end());
    std::vector<int> order(points.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
    return order;
}

/// Distances of all points to the surface, in parallel (core/parallel.h); each distance is
/// computed alone, so the results do not depend on the number of threads.
std::vector<double> distances(const std::vector<Vec3>& points, const SurfaceIndex& surface)
{
    const std::vector<int> order = spatial_order(points);
    // The queries read the points in Z order from a copy: read in place, at random, they miss
    // the cache.
    std::vector<Vec3> ordered(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) ordered[i] = points[order[i]];
    std::vector<double> ordered_d(order.size());
    parallel_for(order.size(), [&](std::size_t begin, std::size_t end) {
        // Consecutive points are close: each query starts from the previous one's triangle.
        int hint = no_index;
        for (std::size_t i = begin; i < end; ++i) {
            const SurfacePoint q = surface.closest_point(ordered[i], hint);
            ordered_d[i] = (q.point - ordered[i]).norm();
            hint = q.triangle;
        }
    });
    std::vector<double> d(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) d[order[i]] = ordered_d[i];
    return d;
}

struct OneSided {
    double mean = 0;
    double max = 0;
};

OneSided one_sided(const TriMesh& from,
                   const SurfaceIndex& to,
                   int n_samples,
                   std::mt19937_64& generator)
{
    const Samples samples = sample_surface(from, n_samples, generator);
    const std::vector<double> d = distances(samples.points, to);
    // Without area samples (a zero-area surface, or none asked for) the vertices stand in.
    const std::size_t n_mean = samples.n_area > 0 ? samples.n_area : d.size();
    OneSided result;
    double sum = 0;
    for (std::size_t i = 0; i < n_mean; ++i) sum += d[i];
    if (n_mean > 0) result.mean = sum / static_cast<double>(n_mean);
    for (double x : d) result.max = std::max(result.max, x);
    return result;
}

}  // namespace

SurfaceDistance surface_distance(const TriMesh& a,
                                 const TriMesh& b,
                                 const SurfaceDistanceOptions& options)
{
    if (a.triangles.empty() || b.triangles.empty()) {
        throw InputError("surface_distance: a surface has no triangles");
    }
    return surface_distance(a, b, SurfaceIndex(b), options);
}

SurfaceDistance surface_distance(const TriMesh& a,
                                 const TriMesh& b,
                                 const SurfaceIndex& index_b,
                                 const SurfaceDistanceOptions& options)
{
    if (a.triangles.empty() || b.triangles.empty()) {
        throw InputError("surface_distance: a surface has no triangles");
    }
    const SurfaceIndex index_a(a);
    std::mt19937_64 generator(options.seed);
    const OneSided ab = one_sided(a, index_b, options.n_samples, generator);
    const OneSided ba = one_sided(b, index_a, options.n_samples, generator);
    SurfaceDistance result;
    result.mean_a_to_b = ab.mean;
    result.max_a_to_b = ab.max;
    result.mean_b_to_a = ba.mean;
    result.max_b_to_a = ba.max;
    result.hausdorff = std::max(ab.max, ba.max);
    result.diagonal = index_b.bbox_diagonal();
    return result;
}

}  // namespace skelhex
