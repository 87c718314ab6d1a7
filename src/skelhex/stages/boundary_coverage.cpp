// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/boundary_coverage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "skelhex/core/parallel.h"
#include "skelhex/mesh/closest_on_triangle.h"
#include "skelhex/mesh/triangle_bvh.h"

namespace skelhex {
namespace {

Vec3 point_at(const std::vector<double>& pos, int v)
{
    return Vec3(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
}

/// The four triangles of a quad around its centre, as hexcheck and surface_distance see it.
std::array<std::array<Vec3, 3>, 4> fan(const std::array<int, 4>& quad,
                                       const std::vector<double>& pos)
{
    std::array<Vec3, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = point_at(pos, quad[i]);
    const Vec3 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    return {{{c[0], c[1], centre},
             {c[1], c[2], centre},
             {c[2], c[3], centre},
             {c[3], c[0], centre}}};
}

double squared_distance(const Vec3& p, const std::array<std::array<Vec3, 3>, 4>& triangles)
{
    double d = INFINITY;
    for (const auto& [a, b, c] : triangles)
        d = std::min(d, (geometry::closest_on_triangle(p, a, b, c) - p).squaredNorm());
    return d;
}

}  // namespace

BoundaryCoverage::BoundaryCoverage(const std::vector<BoundaryQuad>& boundary,
                                   const std::vector<double>& pos,
                                   const std::vector<Vec3>& samples,
                                   double tolerance)
    : start_(pos)
{
    std::vector<BvhTriangle> triangles;
    for (size_t q = 0; q < boundary.size(); ++q) {
        quads_.push_back(boundary[q].corners);
        for (const auto& [a, b, c] : fan(boundary[q].corners, pos)) {
            if ((b - a).cross(c - a).squaredNorm() > 0)
                triangles.push_back({{a, b, c}, static_cast<int>(q)});
        }
    }
    const TriangleBvh bvh(std::move(triangles));
    std::vector<int> quad_of(samples.size());
    std::vector<double> distance(samples.size());
    // The previous sample's quad is only a hint, which changes no answer: chunks are independent.
    parallel_for(samples.size(), [&](size_t begin, size_t end) {
        int hint = no_index;
        for (size_t s = begin; s < end; ++s) {
            const BvhHit hit = bvh.closest(samples[s], hint);
            hint = quad_of[s] = hit.id;
            distance[s] = hit.squared_distance;
        }
    });
    first_sample_.assign(quads_.size() + 1, 0);
    for (int q : quad_of) {
        if (q >= 0) ++first_sample_[q + 1];
    }
    for (size_t q = 0; q < quads_.size(); ++q) first_sample_[q + 1] += first_sample_[q];
    samples_.resize(first_sample_.back());
    squared_allowance_.resize(first_sample_.back());
    slack_.assign(quads_.size(), INFINITY);
    std::vector<int> next(first_sample_.begin(), first_sample_.end() - 1);
    for (size_t s = 0; s < samples.size(); ++s) {
        const int q = quad_of[s];
        if (q < 0) continue;
        const int slot = next[q]++;
        samples_[slot] = samples[s];
        squared_allowance_[slot] = std::max(distance[s], tolerance * tolerance);
        slack_[q] =
            std::min(slack_[q], std::sqrt(squared_allowance_[slot]) - std::sqrt(distance[s]));
    }

    const size_t n_points = pos.size() / 3;
    first_quad_.assign(n_points + 1, 0);
    for (const auto& quad : quads_) {
        for (int v : quad) ++first_quad_[v + 1];
    }
    for (size_t v = 0; v < n_points; ++v) first_quad_[v + 1] += first_quad_[v];
    quads_at_.resize(first_quad_.back());
    std::vector<int> at(first_quad_.begin(), first_quad_.end() - 1);
    for (size_t q = 0; q < quads_.size(); ++q) {
        for (int v : quads_[q]) quads_at_[at[v]++] = static_cast<int>(q);
    }
}

bool BoundaryCoverage::holds_at(const std::vector<double>& pos, int v) const
{
    if (first_quad_.empty()) return true;
    for (int k = first_quad_[v]; k < first_quad_[v + 1]; ++k) {
        const int q = quads_at_[k];
        double moved = 0;
        for (int c : quads_[q])
            moved = std::max(moved, (point_at(pos, c) - point_at(start_, c)).norm());
        if (moved <= slack_[q]) continue;
        const auto triangles = fan(quads_[q], pos);
        for (int s = first_sample_[q]; s < first_sample_[q + 1]; ++s) {
            if (squared_distance(samples_[s], triangles) > squared_allowance_[s]) return false;
        }
    }
    return true;
}

}  // namespace skelhex
