// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/open_ends.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace skelhex {
namespace {

/// The centroid of a closed polyline, each point weighted by half its two edges.
Vec3 loop_centroid(const std::vector<Vec3>& loop)
{
    const std::size_t n = loop.size();
    Vec3 sum = Vec3::Zero();
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = 0.5 * ((loop[i] - loop[(i + n - 1) % n]).norm() + (loop[(i + 1) % n] - loop[i]).norm());
        sum += w * loop[i];
        total += w;
    }
    return total > 0 ? Vec3(sum / total) : loop.front();
}

/// The vector area of the triangles of a patch: its direction is the patch's mean normal.
Vec3 vector_area(const TriMesh& mesh, const std::vector<int>& triangles)
{
    Vec3 sum = Vec3::Zero();
    for (int t : triangles) {
        const auto& c = mesh.triangles[t];
        sum += (mesh.points[c[1]] - mesh.points[c[0]]).cross(mesh.points[c[2]] - mesh.points[c[0]]);
    }
    return 0.5 * sum;
}

}  // namespace

OpenEnd fit_loop_plane(const std::vector<Vec3>& loop, const Vec3& outward)
{
    OpenEnd end;
    end.loop = loop;
    if (loop.empty()) return end;
    end.centre = loop_centroid(loop);
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Vec3& p : loop) scatter += (p - end.centre) * (p - end.centre).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    end.normal = solver.eigenvectors().col(0).normalized();
    if (end.normal.dot(outward) < 0) end.normal = -end.normal;
    double sum = 0;
    for (const Vec3& p : loop) {
        sum += (p - end.centre).norm();
        end.flatness = std::max(end.flatness, std::abs((p - end.centre).dot(end.normal)));
    }
    end.radius = sum / static_cast<double>(loop.size());
    return end;
}

bool may_be_open_end(const std::vector<Vec3>& loop, double diagonal, const CandidateEndRule& rule)
{
    if (static_cast<int>(loop.size()) < std::max(rule.min_points, 3)) return false;
    const OpenEnd end = fit_loop_plane(loop, Vec3::UnitZ());
    double nearest = std::numeric_limits<double>::infinity(), farthest = 0;
    for (const Vec3& p : loop) {
        const double d = (p - end.centre).norm();
        nearest = std::min(nearest, d);
        farthest = std::max(farthest, d);
    }
    return end.radius >= rule.min_radius * diagonal && nearest >= rule.min_roundness * farthest &&
           end.flatness <= rule.max_flatness * end.radius;
}

int leaf_ended_by(const std::vector<Vec3>& loop, const Skeleton& skeleton, const OpenEndRule& rule)
{
    if (loop.size() < 3) return no_index;
    const OpenEnd end = fit_loop_plane(loop, Vec3::UnitZ());
    const std::vector<int> valence = skeleton_valences(skeleton);
    int leaf = no_index;
    double nearest = std::numeric_limits<double>::infinity();
    for (int v = 0; v < static_cast<int>(skeleton.points.size()); ++v) {
        if (valence[v] != 1) continue;
        const double d = (skeleton.points[v] - end.centre).norm();
        if (d < nearest) nearest = d, leaf = v;
    }
    if (leaf == no_index || !(nearest <= rule.max_centre_distance * end.radius)) return no_index;
    const double r = skeleton.radii.empty() ? 0 : skeleton.radii[leaf];
    if (r > 0 && std::max(r / end.radius, end.radius / r) > rule.max_radius_ratio) return no_index;
    return leaf;
}

std::vector<OpenEnd> find_open_ends(const RepairedSurface& surface, const Skeleton& skeleton, const OpenEndRule& rule)
{
    std::vector<OpenEnd> candidates;
    for (const FilledHole& hole : surface.holes) {
        if (!hole.flat) continue;
        std::vector<Vec3> loop;
        for (int v : hole.loop) loop.push_back(surface.mesh.points[v]);
        OpenEnd end = fit_loop_plane(loop, vector_area(surface.mesh, hole.patch));
        end.leaf = leaf_ended_by(loop, skeleton, rule);
        if (end.leaf != no_index) candidates.push_back(std::move(end));
    }
    // Each leaf ends its nearest loop only.
    std::stable_sort(candidates.begin(), candidates.end(), [&skeleton](const OpenEnd& a, const OpenEnd& b) {
        if (a.leaf != b.leaf) return a.leaf < b.leaf;
        return (a.centre - skeleton.points[a.leaf]).norm() < (b.centre - skeleton.points[b.leaf]).norm();
    });
    std::vector<OpenEnd> ends;
    for (OpenEnd& end : candidates) {
        if (!ends.empty() && ends.back().leaf == end.leaf) continue;
        ends.push_back(std::move(end));
    }
    return ends;
}

}  // namespace skelhex
