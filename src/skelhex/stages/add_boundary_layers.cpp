// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/add_boundary_layers.h"

#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>

#include "skelhex/core/assert.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {
namespace {

Vec3 unit_normal(const HexMesh& mesh, const std::array<int, 4>& c)
{
    const Vec3 n = (mesh.points[c[2]] - mesh.points[c[0]]).cross(mesh.points[c[3]] - mesh.points[c[1]]);
    const double length = n.norm();
    return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

/// Per point, the inward move per unit of depth: minus the mean m of the unit normals of its
/// boundary quads, over |m|^2, so that each of those quads moves by that depth along its own
/// normal; at most max_stretch long. Zero off the boundary.
std::vector<Vec3> offset_directions(const HexMesh& mesh,
                                    const std::vector<BoundaryQuad>& boundary,
                                    double max_stretch)
{
    std::vector<Vec3> sum(mesh.points.size(), Vec3::Zero());
    std::vector<int> count(mesh.points.size(), 0);
    for (const BoundaryQuad& quad : boundary) {
        const Vec3 n = unit_normal(mesh, quad.corners);
        for (int v : quad.corners) {
            sum[v] += n;
            ++count[v];
        }
    }
    std::vector<Vec3> offset(mesh.points.size(), Vec3::Zero());
    for (size_t v = 0; v < offset.size(); ++v) {
        if (count[v] == 0) continue;
        const Vec3 mean = sum[v] / count[v];
        const double length2 = std::max(mean.squaredNorm(), 1 / (max_stretch * max_stretch));
        offset[v] = -mean / length2;
    }
    return offset;
}

}  // namespace

double layers_depth(double first, double growth, int k)
{
    if (std::abs(growth - 1) < 1e-12) return first * k;
    return first * (std::pow(growth, k) - 1) / (growth - 1);
}

double first_layer_at(const BoundaryLayerOptions& options, double radius)
{
    return options.relative_to_radius ? options.first_thickness * radius : options.first_thickness;
}

std::optional<std::string> layers_too_deep(const BoundaryLayerOptions& options, double largest_radius)
{
    if (options.count <= 0) return std::nullopt;
    const double depth = layers_depth(options.first_thickness, options.growth, options.count);
    std::ostringstream why;
    why.imbue(std::locale::classic());
    why.precision(3);
    if (options.relative_to_radius && depth >= 1) {
        why << "the " << options.count << " boundary layers would be " << depth
            << " times the local radius deep: they must stay under 1";
    } else if (!options.relative_to_radius && depth >= largest_radius) {
        why << "the " << options.count << " boundary layers would be " << depth
            << " deep, as deep as the skeleton's largest radius (" << largest_radius << ") or deeper";
    } else {
        return std::nullopt;
    }
    return why.str();
}

BoundaryLayers add_boundary_layers(const HexMesh& mesh,
                                   const std::vector<double>& local_radius,
                                   const BoundaryLayerOptions& options)
{
    SKH_ASSERT(!options.relative_to_radius || local_radius.size() == mesh.points.size());
    const int n = std::max(options.count, 0);
    BoundaryLayers result{mesh, {}, {}, {}, {}, {}, {}, options, {}};
    const std::vector<BoundaryQuad> boundary = build_topology(mesh).boundary;
    const std::vector<Vec3> offset = offset_directions(mesh, boundary, options.max_offset_stretch);

    // copy[k][v]: point v at depth k; the input's point itself at depth n.
    std::vector<std::vector<int>> copy(static_cast<size_t>(n) + 1, std::vector<int>(mesh.points.size(), no_index));
    std::vector<double> first(mesh.points.size(), 0);
    for (const BoundaryQuad& quad : boundary) {
        for (int v : quad.corners) {
            if (copy[static_cast<size_t>(n)][v] != no_index) continue;
            copy[static_cast<size_t>(n)][v] = v;
            first[v] = first_layer_at(options, options.relative_to_radius ? local_radius[v] : 0);
            ++result.stats.n_wall_points;
            result.stats.max_stretch = std::max(result.stats.max_stretch, offset[v].norm());
        }
    }
    if (n == 0) return result;
    for (int k = 0; k < n; ++k) {
        for (size_t v = 0; v < mesh.points.size(); ++v) {
            if (copy[static_cast<size_t>(n)][v] == no_index) continue;
            copy[static_cast<size_t>(k)][v] = static_cast<int>(result.mesh.points.size());
            result.mesh.points.push_back(mesh.points[v] + layers_depth(first[v], options.growth, k) * offset[v]);
        }
    }
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (copy[static_cast<size_t>(n)][v] != no_index)
            result.mesh.points[v] += layers_depth(first[v], options.growth, n) * offset[v];
    }

    for (int k = 0; k < n; ++k) {
        const auto& outer = copy[static_cast<size_t>(k)];
        const auto& inner = copy[static_cast<size_t>(k) + 1];
        for (const BoundaryQuad& quad : boundary) {
            const auto& c = quad.corners;
            result.mesh.hexes.push_back({inner[c[0]], inner[c[1]], inner[c[2]], inner[c[3]],
                                         outer[c[0]], outer[c[1]], outer[c[2]], outer[c[3]]});
            result.layer.push_back(k);
            result.layer_owner.push_back(quad.hex);
            result.owner_face.push_back(quad.local_face);
            double asked = 0;
            for (int v : c) asked += first[v];
            result.asked.push_back(asked / 4 * std::pow(options.growth, k));
        }
    }
    result.on_wall.assign(result.mesh.points.size(), false);
    result.in_layers.assign(result.mesh.points.size(), false);
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (copy[0][v] == no_index) continue;
        result.on_wall[copy[0][v]] = true;
        for (const auto& depth : copy) result.in_layers[depth[v]] = true;
    }
    const std::vector<double> sj = scaled_jacobians(result.mesh);
    result.stats.n_inverted = static_cast<int>(std::count_if(sj.begin(), sj.end(), [](double q) { return q <= 0; }));
    result.stats.min_sj = sj.empty() ? 1 : *std::min_element(sj.begin(), sj.end());
    return result;
}

}  // namespace skelhex
