// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/build_tubular_structure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <limits>
#include <numbers>
#include <optional>

#include "skelhex/core/assert.h"
#include "skelhex/core/error.h"
#include "skelhex/stages/build_junction_block.h"
#include "skelhex/stages/terminal_cubes.h"

namespace skelhex {
namespace {

constexpr double quarter_turn = std::numbers::pi / 2;

// Angle in (-pi, pi].
double wrap(double angle)
{
    angle = std::fmod(angle + std::numbers::pi, 2 * std::numbers::pi);
    if (angle < 0) angle += 2 * std::numbers::pi;
    return angle - std::numbers::pi;
}

Vec3 rotate(const Vec3& r, const Vec3& axis, double angle)
{
    return std::cos(angle) * r + std::sin(angle) * axis.cross(r);
}

Vec3 any_perpendicular(const Vec3& t)
{
    const int axis = t.cwiseAbs().minCoeff() == std::abs(t.x()) ? 0 : (t.cwiseAbs().minCoeff() == std::abs(t.y()) ? 1 : 2);
    return t.cross(Vec3::Unit(axis)).normalized();
}

Vec3 perpendicular_part(const Vec3& v, const Vec3& t) { return v - v.dot(t) * t; }

// Signed angle of v about the axis t, measured from the reference direction r (both ⟂ t).
double azimuth(const Vec3& v, const Vec3& r, const Vec3& t)
{
    const Vec3 w = perpendicular_part(v, t);
    return std::atan2(r.cross(w).dot(t), r.dot(w));
}

// Where an arc meets a junction block: the block quad, wound outward from the junction.
using Quad = std::array<int, 4>;

struct ArcEnds {
    std::optional<Quad> start;
    std::optional<Quad> end;
};

class Builder {
public:
    Builder(const Skeleton& skeleton, const TubularStructureOptions& options)
        : s_(skeleton), options_(options), valence_(skeleton_valences(skeleton))
    {
        result_.arcs = skeleton_arcs(skeleton);
        ends_.resize(result_.arcs.size());
    }

    TubularStructure build()
    {
        for (int v = 0; v < static_cast<int>(s_.points.size()); ++v) {
            if (valence_[v] >= 3) add_block(v);
        }
        for (int a = 0; a < static_cast<int>(result_.arcs.size()); ++a) add_tube(a);
        return std::move(result_);
    }

private:
    int add_point(const Vec3& p, const Vec3& origin)
    {
        result_.mesh.points.push_back(p);
        result_.point_origin.push_back(origin);
        return static_cast<int>(result_.mesh.points.size()) - 1;
    }

    void add_hex(const std::array<int, 8>& hex, const HexLabel& label)
    {
        result_.mesh.hexes.push_back(hex);
        result_.labels.push_back(label);
    }

    void add_block(int v)
    {
        struct End {
            int arc;
            bool is_start;
        };
        std::vector<End> incident;
        std::vector<Vec3> directions;
        for (int a = 0; a < static_cast<int>(result_.arcs.size()); ++a) {
            const auto& nodes = result_.arcs[a].nodes;
            if (nodes.front() == v) {
                incident.push_back({a, true});
                directions.push_back((s_.points[nodes[1]] - s_.points[v]).normalized());
            }
            if (nodes.back() == v) {
                incident.push_back({a, false});
                directions.push_back((s_.points[nodes[nodes.size() - 2]] - s_.points[v]).normalized());
            }
        }
        const JunctionBlock block =
            build_junction_block(s_.points[v], options_.block_scale * s_.radii[v], directions);
        std::vector<int> global(block.points.size());
        for (size_t i = 0; i < block.points.size(); ++i) global[i] = add_point(block.points[i], s_.points[v]);
        for (const auto& hex : block.hexes) {
            std::array<int, 8> g;
            for (int i = 0; i < 8; ++i) g[i] = global[hex[i]];
            add_hex(g, {.block = v});
        }
        for (size_t i = 0; i < incident.size(); ++i) {
            Quad quad;
            for (int k = 0; k < 4; ++k) quad[k] = global[block.arc_quads[i][k]];
            (incident[i].is_start ? ends_[incident[i].arc].start : ends_[incident[i].arc].end) = quad;
        }
        auto& stats = result_.stats;
        ++stats.n_junctions;
        stats.n_block_hexes += static_cast<int>(block.hexes.size());
        stats.n_refined_blocks += block.hexes.size() > 1;
        stats.n_uncontained_junctions += block.containment <= 0;
    }

    void add_tube(int a)
    {
        const auto& nodes = result_.arcs[a].nodes;
        const int m = static_cast<int>(nodes.size()) - 1;
        SKH_ASSERT(m >= 1);
        const bool is_ring = nodes.front() == nodes.back() && valence_[nodes.front()] == 2;
        const std::optional<Quad>& start_quad = ends_[a].start;
        const std::optional<Quad>& end_quad = ends_[a].end;
        auto p = [&](int k) -> const Vec3& { return s_.points[nodes[k]]; };
        auto r = [&](int k) { return s_.radii[nodes[k]]; };

        std::vector<double> length(m + 1, 0);
        for (int k = 1; k <= m; ++k) length[k] = length[k - 1] + (p(k) - p(k - 1)).norm();
        std::vector<Vec3> tangent(m + 1);
        for (int k = 0; k <= m; ++k) {
            const Vec3 back = k > 0 ? Vec3((p(k) - p(k - 1)).normalized())
                                    : (is_ring ? Vec3((p(m) - p(m - 1)).normalized()) : Vec3::Zero());
            const Vec3 ahead = k < m ? Vec3((p(k + 1) - p(k)).normalized())
                                     : (is_ring ? Vec3((p(1) - p(0)).normalized()) : Vec3::Zero());
            tangent[k] = (back + ahead).normalized();
        }

        // Rotation-minimising frame by double reflection (Wang et al. 2008).
        std::vector<Vec3> frame(m + 1);
        frame[0] = start_quad ? perpendicular_part(point(start_quad->at(0)) - p(0), tangent[0]).normalized()
                              : any_perpendicular(tangent[0]);
        for (int k = 1; k <= m; ++k) {
            const Vec3 v1 = p(k) - p(k - 1);
            const double c1 = v1.squaredNorm();
            const Vec3 rl = frame[k - 1] - (2 / c1) * v1.dot(frame[k - 1]) * v1;
            const Vec3 tl = tangent[k - 1] - (2 / c1) * v1.dot(tangent[k - 1]) * v1;
            const Vec3 v2 = tangent[k] - tl;
            const double c2 = v2.squaredNorm();
            const Vec3 rk = c2 < 1e-20 ? rl : Vec3(rl - (2 / c2) * v2.dot(rl) * v2);
            frame[k] = perpendicular_part(rk, tangent[k]).normalized();
        }

        // The far end: the cyclic shift of its 4 corners closest to the transported frame.
        std::array<Vec3, 4> target;  // corner directions at the far end, increasing azimuth
        bool has_target = false;
        std::array<int, 4> end_ids{};
        if (end_quad) {
            for (int j = 0; j < 4; ++j) end_ids[j] = end_quad->at((4 - j) % 4);
            for (int j = 0; j < 4; ++j) target[j] = point(end_ids[j]) - p(m);
            has_target = true;
        } else if (is_ring) {
            for (int j = 0; j < 4; ++j) target[j] = rotate(frame[0], tangent[0], j * quarter_turn);
            has_target = true;
        }
        int shift = 0;
        double twist = 0;
        if (has_target) {
            double best = std::numeric_limits<double>::infinity();
            for (int k = 0; k < 4; ++k) {
                const double alpha = azimuth(target[k], frame[m], tangent[m]);
                if (std::abs(alpha) < best - 1e-12) {
                    best = std::abs(alpha);
                    shift = k;
                    twist = alpha;
                }
            }
            for (int k = 0; k <= m; ++k) frame[k] = rotate(frame[k], tangent[k], twist * length[k] / length[m]);
            result_.stats.max_twist_deg = std::max(result_.stats.max_twist_deg, std::abs(twist) * 180 / std::numbers::pi);
        }

        // Section shapes of the two ends, as azimuth offsets and radial factors per corner.
        struct Shape {
            std::array<double, 4> azimuth_offset{};
            std::array<double, 4> radial{1, 1, 1, 1};
        };
        auto shape_of = [&](const std::array<Vec3, 4>& corners, int k) {
            Shape shape;
            std::array<double, 4> sine;
            for (int j = 0; j < 4; ++j) {
                shape.azimuth_offset[j] = wrap(azimuth(corners[j], frame[k], tangent[k]) - j * quarter_turn);
                sine[j] = corners[j].normalized().cross(tangent[k]).norm();
            }
            const double largest = *std::max_element(sine.begin(), sine.end());
            for (int j = 0; j < 4; ++j) shape.radial[j] = sine[j] / largest;
            return shape;
        };
        Shape start_shape, end_shape;
        if (start_quad) {
            std::array<Vec3, 4> corners;
            for (int j = 0; j < 4; ++j) corners[j] = point(start_quad->at(j)) - p(0);
            start_shape = shape_of(corners, 0);
        }
        if (end_quad) {
            std::array<Vec3, 4> corners;
            for (int j = 0; j < 4; ++j) corners[j] = point(end_ids[(shift + j) % 4]) - p(m);
            end_shape = shape_of(corners, m);
        }
        const double blend_length = std::min(length[m] / 2, 2.5 * std::max(r(0), r(m)));

        auto section = [&](int k) {
            double w0 = 1, w1 = 1;
            if (start_quad && m > 1) w0 = std::min(1.0, (length[k] - length[1]) / blend_length);
            if (end_quad && m > 1) w1 = std::min(1.0, (length[m - 1] - length[k]) / blend_length);
            Quad ids;
            for (int j = 0; j < 4; ++j) {
                const double angle = j * quarter_turn + (1 - w0) * start_shape.azimuth_offset[j] +
                                     (1 - w1) * end_shape.azimuth_offset[j];
                const double rho = options_.section_scale * r(k) *
                                   (1 + (1 - w0) * (start_shape.radial[j] - 1) + (1 - w1) * (end_shape.radial[j] - 1));
                ids[j] = add_point(p(k) + rho * rotate(frame[k], tangent[k], angle), p(k));
            }
            return ids;
        };

        std::vector<Quad> sections(m + 1);
        sections[0] = start_quad ? *start_quad : section(0);
        for (int k = 1; k < m; ++k) sections[k] = section(k);
        if (end_quad) {
            for (int j = 0; j < 4; ++j) sections[m][j] = end_ids[(shift + j) % 4];
        } else if (is_ring) {
            for (int j = 0; j < 4; ++j) sections[m][j] = sections[0][(shift + j) % 4];
        } else {
            sections[m] = section(m);
        }
        for (int k = 0; k < m; ++k) {
            const Quad& b = sections[k];
            const Quad& t = sections[k + 1];
            add_hex({b[0], b[1], b[2], b[3], t[0], t[1], t[2], t[3]}, {.arc = a, .slab = k});
            ++result_.stats.n_tube_hexes;
        }
    }

    const Vec3& point(int id) const { return result_.mesh.points[id]; }

    const Skeleton& s_;
    const TubularStructureOptions& options_;
    std::vector<int> valence_;
    std::vector<ArcEnds> ends_;
    TubularStructure result_;
};

}  // namespace

TubularStructure build_tubular_structure(const Skeleton& skeleton, const TubularStructureOptions& options)
{
    if (skeleton.points.size() < 2 || skeleton.edges.empty()) {
        throw InputError("the skeleton needs at least one edge to build a tubular structure");
    }
    for (size_t v = 0; v < skeleton.points.size(); ++v) {
        if (!(skeleton.radii[v] > 0)) {
            throw InputError("skeleton node " + std::to_string(v) + " has no positive radius");
        }
    }
    return add_terminal_cubes(Builder(skeleton, options).build(), skeleton);
}

}  // namespace skelhex
