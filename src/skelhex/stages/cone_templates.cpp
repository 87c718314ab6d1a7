// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/cone_templates.h"

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "skelhex/core/error.h"

namespace skelhex {
namespace {

using Point2 = std::array<double, 2>;
using Quad2 = std::array<Point2, 4>;

// The 2D 1 -> 2 transition on the unit square (s along the refined edge, t across): bottom
// edge whole, top edge split at its middle, the right edge split at right_split, one inner
// point.
struct Transition2d {
    double aspect;       ///< height over width of the panel it was tuned for
    double right_split;  ///< t of the split point of the right edge
    Point2 inner;
};

// Positions that maximise the smallest corner sine of the panel (0.58 at aspect 0.5, 0.71 at
// 1 and 2) with no edge shorter than a fifth of the width.
constexpr std::array<Transition2d, 3> tuned_transitions = {{
    {0.5, 0.6, {0.4375, 0.625}},
    {1.0, 0.36, {0.5, 0.5}},
    {2.0, 0.25, {0.5, 0.25}},
}};

std::array<Quad2, 3> transition_quads(double aspect)
{
    const Transition2d* best = &tuned_transitions[0];
    for (const Transition2d& t : tuned_transitions) {
        if (std::abs(std::log(t.aspect / aspect)) < std::abs(std::log(best->aspect / aspect))) best = &t;
    }
    const Point2 split{1, best->right_split}, inner = best->inner;
    return {{
        {{{0, 0}, {1, 0}, split, inner}},
        {{inner, split, {1, 1}, {0.5, 1}}},
        {{{0, 0}, inner, {0.5, 1}, {0, 1}}},
    }};
}

// Height of the layer boundary inside a cell: below it u is doubled, above it v.
constexpr double layer_height = 0.5;

// One 1 x 1 -> 2 x 2 cell as parametric hexes in its unit cube, for a template of the given
// number of cells across (which sets the shape of the transition panels on a cube).
std::vector<std::array<Vec3, 8>> cell_hexes(int tip_cells)
{
    const std::array<Quad2, 3> transition_2d = transition_quads(layer_height * tip_cells);
    std::vector<std::array<Vec3, 8>> hexes;
    // The 2D transition in (s, t), swept along the third axis from e0 to e1.
    auto sweep = [&](const std::function<Vec3(double s, double t, double e)>& embed, double e0, double e1) {
        for (const Quad2& quad : transition_2d) {
            std::array<Vec3, 8> hex;
            for (int c = 0; c < 4; ++c) {
                hex[c] = embed(quad[c][0], quad[c][1], e0);
                hex[c + 4] = embed(quad[c][0], quad[c][1], e1);
            }
            hexes.push_back(hex);
        }
    };
    sweep([](double s, double t, double v) { return Vec3(s, v, layer_height * t); }, 0, 1);
    for (int half = 0; half < 2; ++half) {
        sweep([](double s, double t, double u) { return Vec3(u, s, layer_height + (1 - layer_height) * t); },
              0.5 * half, 0.5 * (half + 1));
    }
    return hexes;
}

double corner_determinant(const std::array<Vec3, 8>& hex)
{
    return (hex[1] - hex[0]).cross(hex[3] - hex[0]).dot(hex[4] - hex[0]);
}

// Integer key of a parametric position, for sharing points between the hexes.
std::array<long long, 3> position_key(const Vec3& uvw)
{
    constexpr double scale = 1 << 24;
    return {std::llround(uvw.x() * scale), std::llround(uvw.y() * scale), std::llround(uvw.z() * scale)};
}

}  // namespace

Vec3 trilinear(const std::array<Vec3, 8>& corners, const Vec3& uvw)
{
    const double u = uvw.x(), v = uvw.y(), w = uvw.z();
    const Vec3 bottom = (1 - v) * ((1 - u) * corners[0] + u * corners[1]) + v * ((1 - u) * corners[3] + u * corners[2]);
    const Vec3 top = (1 - v) * ((1 - u) * corners[4] + u * corners[5]) + v * ((1 - u) * corners[7] + u * corners[6]);
    return (1 - w) * bottom + w * top;
}

ConeTemplate cone_template(const std::array<Vec3, 8>& corners, int tip_cells)
{
    if (tip_cells < 1) throw InputError("cone template: tip_cells must be >= 1, got " + std::to_string(tip_cells));
    const std::vector<std::array<Vec3, 8>> cell = cell_hexes(tip_cells);
    ConeTemplate result;
    std::map<std::array<long long, 3>, int> point_ids;
    auto point_id = [&](const Vec3& uvw) {
        const auto [it, inserted] = point_ids.try_emplace(position_key(uvw), static_cast<int>(result.uvw.size()));
        if (inserted) {
            result.uvw.push_back(uvw);
            result.points.push_back(trilinear(corners, uvw));
        }
        return it->second;
    };
    const double k = tip_cells;
    for (int j = 0; j < tip_cells; ++j) {
        for (int i = 0; i < tip_cells; ++i) {
            for (std::array<Vec3, 8> hex : cell) {
                for (Vec3& p : hex) {
                    const double u = i % 2 ? 1 - p.x() : p.x();
                    const double v = j % 2 ? 1 - p.y() : p.y();
                    p = Vec3((i + u) / k, (j + v) / k, p.z());
                }
                // A mirrored column turns its prisms inside out; swapping their ends turns them back.
                if (corner_determinant(hex) < 0) {
                    for (int c = 0; c < 4; ++c) std::swap(hex[c], hex[c + 4]);
                }
                std::array<int, 8> ids;
                for (int c = 0; c < 8; ++c) ids[c] = point_id(hex[c]);
                result.hexes.push_back(ids);
            }
        }
    }
    return result;
}

}  // namespace skelhex
