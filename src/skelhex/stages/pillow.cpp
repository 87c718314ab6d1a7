// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/pillow.h"

#include <algorithm>

#include "skelhex/mesh/hex_topology.h"

namespace skelhex {

PillowResult pillow(const HexMesh& mesh, const PillowOptions& options)
{
    const std::vector<BoundaryQuad> boundary = build_topology(mesh).boundary;
    PillowResult result{mesh, {}, std::vector<int>(mesh.points.size(), no_index)};
    for (const BoundaryQuad& quad : boundary) {
        for (int v : quad.corners) {
            if (result.point_copy[v] != no_index) continue;
            result.point_copy[v] = static_cast<int>(result.mesh.points.size());
            result.mesh.points.push_back(mesh.points[v]);
        }
    }

    // Inward direction and length scale of every old boundary point.
    std::vector<Vec3> normal(mesh.points.size(), Vec3::Zero());
    std::vector<double> edge_sum(mesh.points.size(), 0);
    std::vector<int> edge_count(mesh.points.size(), 0);
    for (const BoundaryQuad& quad : boundary) {
        const auto& c = quad.corners;
        const Vec3 n = (mesh.points[c[2]] - mesh.points[c[0]]).cross(mesh.points[c[3]] - mesh.points[c[1]]);
        for (int i = 0; i < 4; ++i) {
            normal[c[i]] += n;
            edge_sum[c[i]] += (mesh.points[c[(i + 1) % 4]] - mesh.points[c[i]]).norm() +
                              (mesh.points[c[(i + 3) % 4]] - mesh.points[c[i]]).norm();
            edge_count[c[i]] += 2;
        }
        result.mesh.hexes.push_back({c[0], c[1], c[2], c[3], result.point_copy[c[0]],
                                     result.point_copy[c[1]], result.point_copy[c[2]],
                                     result.point_copy[c[3]]});
        result.layer_owner.push_back(quad.hex);
    }
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        if (result.point_copy[v] == no_index || normal[v].norm() == 0) continue;
        const double mean_edge = edge_sum[v] / edge_count[v];
        double move = options.thickness * mean_edge;
        if (!options.min_thickness.empty()) move = std::max(move, options.min_thickness[v]);
        result.mesh.points[v] -= move * normal[v].normalized();
    }
    return result;
}

}  // namespace skelhex
