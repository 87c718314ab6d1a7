// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/skeleton_radius.h"

#include <algorithm>
#include <limits>

#include "skelhex/core/assert.h"
#include "skelhex/core/parallel.h"
#include "skelhex/mesh/hex_topology.h"

namespace skelhex {
namespace {

struct Nearest {
    double squared_distance = std::numeric_limits<double>::infinity();
    double radius = 0;
};

/// The closest point of edge a-b to p, as its squared distance and the radius there.
Nearest nearest_on_edge(const Skeleton& s, const std::array<int, 2>& edge, const Vec3& p)
{
    const Vec3& a = s.points[edge[0]];
    const Vec3 ab = s.points[edge[1]] - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return {(a + t * ab - p).squaredNorm(), (1 - t) * s.radii[edge[0]] + t * s.radii[edge[1]]};
}

double radius_at(const Skeleton& s, const Vec3& p)
{
    Nearest best;
    for (const auto& edge : s.edges) {
        const Nearest n = nearest_on_edge(s, edge, p);
        if (n.squared_distance < best.squared_distance) best = n;
    }
    if (!s.edges.empty()) return best.radius;
    for (size_t v = 0; v < s.points.size(); ++v) {
        const double d = (s.points[v] - p).squaredNorm();
        if (d < best.squared_distance) best = {d, s.radii[v]};
    }
    return best.radius;
}

}  // namespace

std::vector<double> skeleton_radius_at(const Skeleton& skeleton, const std::vector<Vec3>& points)
{
    SKH_ASSERT(skeleton.radii.size() == skeleton.points.size() && !skeleton.points.empty());
    std::vector<double> radius(points.size(), 0);
    parallel_for(points.size(), [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) radius[i] = radius_at(skeleton, points[i]);
    });
    return radius;
}

std::vector<double> skeleton_radius_at_boundary(const HexMesh& mesh, const Skeleton& skeleton)
{
    std::vector<int> boundary;
    std::vector<bool> seen(mesh.points.size(), false);
    for (const BoundaryQuad& quad : build_topology(mesh).boundary) {
        for (int v : quad.corners) {
            if (!seen[v]) boundary.push_back(v);
            seen[v] = true;
        }
    }
    std::vector<Vec3> points;
    points.reserve(boundary.size());
    for (int v : boundary) points.push_back(mesh.points[v]);
    const std::vector<double> at = skeleton_radius_at(skeleton, points);
    std::vector<double> radius(mesh.points.size(), 0);
    for (size_t i = 0; i < boundary.size(); ++i) radius[boundary[i]] = at[i];
    return radius;
}

}  // namespace skelhex
