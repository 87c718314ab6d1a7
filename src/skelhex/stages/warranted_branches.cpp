// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/warranted_branches.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "skelhex/core/parallel.h"

namespace skelhex {
namespace {

/// Area of the triangle and half the shape's thickness behind it (0 when the inward ray from
/// its centre meets nothing, which only a degenerate or open surface gives).
struct ThicknessSample {
    double area = 0;
    double radius = 0;
};

ThicknessSample thickness_at(const TriMesh& surface, const SurfaceIndex& index, int t)
{
    const auto& tri = surface.triangles[t];
    const Vec3& a = surface.points[tri[0]];
    const Vec3& b = surface.points[tri[1]];
    const Vec3& c = surface.points[tri[2]];
    ThicknessSample sample;
    sample.area = 0.5 * (b - a).cross(c - a).norm();
    if (!(sample.area > 0)) return sample;
    const Vec3 centre = (a + b + c) / 3;
    const auto hit = index.first_hit(centre, -index.triangle_normal(t));
    if (hit) sample.radius = 0.5 * (hit->point - centre).norm();
    return sample;
}

/// The radius below which only the thinnest one percent of the samples lie: a crease or two
/// sheets nearly touching give a ray a tiny thickness, which would count as thousands of
/// branches.
double low_radius(const std::vector<ThicknessSample>& samples)
{
    std::vector<double> radii;
    for (const ThicknessSample& s : samples)
        if (s.radius > 0) radii.push_back(s.radius);
    if (radii.empty()) return 0;
    const auto at = radii.begin() + static_cast<std::ptrdiff_t>(radii.size() / 100);
    std::nth_element(radii.begin(), at, radii.end());
    return *at;
}

}  // namespace

WarrantedBranches warranted_branches(const TriMesh& surface,
                                     const SurfaceIndex& index,
                                     int max_samples)
{
    const std::size_t n = surface.triangles.size();
    const std::size_t stride = std::max<std::size_t>(1, n / std::max(max_samples, 1));
    const std::size_t n_samples = (n + stride - 1) / stride;
    std::vector<ThicknessSample> samples(n_samples);
    parallel_for(n_samples, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k)
            samples[k] = thickness_at(surface, index, static_cast<int>(k * stride));
    });

    WarrantedBranches out;
    out.n_samples = static_cast<int>(n_samples);
    const double weight =
        static_cast<double>(n) / static_cast<double>(std::max<std::size_t>(n_samples, 1));
    const double floor = low_radius(samples);
    for (const ThicknessSample& s : samples) {
        out.area += weight * s.area;
        const double r = std::max(s.radius, floor);
        if (r > 0) out.count += weight * s.area / (4 * std::numbers::pi * r * r);
    }
    return out;
}

}  // namespace skelhex
