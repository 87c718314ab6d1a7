// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/flatten_caps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace skelhex {
namespace {

struct PlaneFrame {
    Vec3 centre;
    Vec3 u;
    Vec3 v;

    explicit PlaneFrame(const OpenEnd& end) : centre(end.centre)
    {
        const Vec3 n = end.normal.normalized();
        const Vec3 any = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
        u = n.cross(any).normalized();
        v = n.cross(u);
    }

    Eigen::Vector2d local(const Vec3& p) const { return {(p - centre).dot(u), (p - centre).dot(v)}; }
    Vec3 point(const Eigen::Vector2d& q) const { return centre + q.x() * u + q.y() * v; }
};

/// Where the ray from the centre at `angle` leaves the loop (projected into the plane): its
/// farthest crossing, so that a loop not quite star-shaped still gives a point on its rim.
Eigen::Vector2d loop_at_angle(const std::vector<Eigen::Vector2d>& loop, double angle, double radius)
{
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    double best = -1;
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& a = loop[i];
        const Eigen::Vector2d& b = loop[(i + 1) % n];
        const Eigen::Vector2d e = b - a;
        const double det = d.x() * (-e.y()) + e.x() * d.y();
        if (std::abs(det) < 1e-300) continue;
        // t d = a + s e
        const double t = (a.x() * (-e.y()) + e.x() * a.y()) / det;
        const double s = (d.x() * a.y() - d.y() * a.x()) / det;
        if (s >= 0 && s <= 1 && t > best) best = t;
    }
    return (best > 0 ? best : radius) * d;
}

double wrap(double a)
{
    while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
    while (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
    return a;
}

}  // namespace

std::vector<int> cap_quads(const HexMesh& mesh,
                           const std::vector<std::array<int, 4>>& boundary,
                           const std::vector<OpenEnd>& ends,
                           double tolerance)
{
    std::vector<int> cap(boundary.size(), no_index);
    for (std::size_t q = 0; q < boundary.size(); ++q) {
        for (int e = 0; e < static_cast<int>(ends.size()) && cap[q] == no_index; ++e) {
            const OpenEnd& end = ends[e];
            const bool on = std::all_of(boundary[q].begin(), boundary[q].end(), [&](int c) {
                const Vec3 d = mesh.points[c] - end.centre;
                return std::abs(d.dot(end.normal)) <= tolerance * end.radius + 2 * end.flatness &&
                       d.norm() <= 2 * end.radius;
            });
            if (on) cap[q] = e;
        }
    }
    return cap;
}

std::vector<int> structure_cap_quads(const HexMesh& structure,
                                     const std::vector<std::array<int, 4>>& boundary,
                                     const std::vector<OpenEnd>& ends)
{
    std::vector<int> cap = cap_quads(structure, boundary, ends);
    const std::vector<int> far_face = cap_points(structure.points.size(), boundary, cap);
    for (std::size_t q = 0; q < boundary.size(); ++q) {
        if (cap[q] != no_index) continue;
        for (int k = 0; k < 4; ++k) {
            const int a = far_face[boundary[q][k]], b = far_face[boundary[q][(k + 1) % 4]];
            if (a != no_index && a == b) cap[q] = a;
        }
    }
    return cap;
}

std::vector<int> cap_points(std::size_t n_points,
                            const std::vector<std::array<int, 4>>& boundary,
                            const std::vector<int>& quad_cap)
{
    std::vector<int> cap(n_points, no_index);
    for (std::size_t q = 0; q < boundary.size(); ++q) {
        if (quad_cap[q] == no_index) continue;
        for (int c : boundary[q]) cap[c] = quad_cap[q];
    }
    return cap;
}

HexMesh onto_cap_planes(HexMesh mesh, const std::vector<int>& point_cap, const std::vector<OpenEnd>& ends)
{
    for (std::size_t v = 0; v < point_cap.size(); ++v) {
        if (point_cap[v] == no_index) continue;
        const OpenEnd& end = ends[point_cap[v]];
        mesh.points[v] -= (mesh.points[v] - end.centre).dot(end.normal) * end.normal;
    }
    return mesh;
}

FlattenedCaps flatten_caps(const HexMesh& mesh,
                           const std::vector<std::array<int, 4>>& boundary,
                           const std::vector<int>& quad_cap,
                           const std::vector<OpenEnd>& ends,
                           const FlattenCapsOptions& options)
{
    FlattenedCaps result{mesh, cap_points(mesh.points.size(), boundary, quad_cap), {}};
    for (int e = 0; e < static_cast<int>(ends.size()); ++e) {
        const OpenEnd& end = ends[e];
        const PlaneFrame frame(end);
        // Edges of the cap's quads, counted: those of one quad are the rim.
        std::map<std::pair<int, int>, int> edge_count;
        for (std::size_t q = 0; q < boundary.size(); ++q) {
            if (quad_cap[q] != e) continue;
            for (int k = 0; k < 4; ++k) {
                const int a = boundary[q][k], b = boundary[q][(k + 1) % 4];
                ++edge_count[{std::min(a, b), std::max(a, b)}];
            }
        }
        if (edge_count.empty()) continue;
        ++result.stats.n_caps;
        std::map<int, std::vector<int>> neighbours;
        std::vector<int> rim;
        for (const auto& [edge, count] : edge_count) {
            neighbours[edge.first].push_back(edge.second);
            neighbours[edge.second].push_back(edge.first);
            if (count == 1) rim.push_back(edge.first), rim.push_back(edge.second);
        }
        std::sort(rim.begin(), rim.end());
        rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
        if (rim.empty()) continue;
        std::vector<Eigen::Vector2d> loop;
        for (const Vec3& p : end.loop) loop.push_back(frame.local(p));

        // Rim points in their cyclic order around the centre, spread evenly by angle.
        std::vector<std::pair<double, int>> by_angle;
        for (int p : rim) {
            const Eigen::Vector2d q = frame.local(mesh.points[p]);
            by_angle.push_back({std::atan2(q.y(), q.x()), p});
        }
        std::sort(by_angle.begin(), by_angle.end());
        const int n_rim = static_cast<int>(by_angle.size());
        const double step = 2 * std::numbers::pi / n_rim;
        double sin_sum = 0, cos_sum = 0;
        for (int k = 0; k < n_rim; ++k) {
            const double offset = wrap(by_angle[k].first - k * step);
            sin_sum += std::sin(offset);
            cos_sum += std::cos(offset);
        }
        const double start = std::atan2(sin_sum, cos_sum);
        std::map<int, Eigen::Vector2d> position;
        for (const auto& [p, nbrs] : neighbours) position[p] = frame.local(mesh.points[p]);
        for (int k = 0; k < n_rim; ++k) position[by_angle[k].second] = loop_at_angle(loop, start + k * step, end.radius);

        std::vector<bool> is_rim(mesh.points.size(), false);
        for (int p : rim) is_rim[p] = true;
        for (int it = 0; it < options.smoothing_iterations; ++it) {
            for (const auto& [p, nbrs] : neighbours) {
                if (is_rim[p]) continue;
                Eigen::Vector2d sum = Eigen::Vector2d::Zero();
                for (int n : nbrs) sum += position[n];
                position[p] = sum / static_cast<double>(nbrs.size());
            }
        }
        for (const auto& [p, q] : position) {
            const Vec3 moved = frame.point(q);
            result.stats.max_move = std::max(result.stats.max_move, (moved - mesh.points[p]).norm() / end.radius);
            result.mesh.points[p] = moved;
        }
        result.stats.n_rim_points += n_rim;
        result.stats.n_cap_points += static_cast<int>(neighbours.size());
    }
    return result;
}

}  // namespace skelhex
