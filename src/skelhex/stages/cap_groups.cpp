// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/cap_groups.h"

#include <algorithm>
#include <cmath>

#include "skelhex/stages/flatten_caps.h"

namespace skelhex {

CapGroups assign_cap_groups(const HexMesh& mesh, HexMeshFields fields, const std::vector<OpenEnd>& ends)
{
    CapGroups result;
    if (fields.group_names.empty()) fields.group_names = {"wall"};
    std::vector<std::array<int, 4>> quads;
    for (const BoundaryFace& f : fields.boundary) quads.push_back(f.corners);
    const std::vector<int> cap = cap_quads(mesh, quads, ends);
    std::vector<int> group_of_end(ends.size(), no_index);
    for (int e = 0; e < static_cast<int>(ends.size()); ++e) {
        if (std::find(cap.begin(), cap.end(), e) == cap.end()) continue;
        CapStats stats;
        stats.name = "cap_" + std::to_string(result.caps.size());
        stats.end = e;
        stats.leaf = ends[e].leaf;
        group_of_end[e] = static_cast<int>(fields.group_names.size());
        fields.group_names.push_back(stats.name);
        result.caps.push_back(stats);
    }
    std::vector<Vec3> vector_area(ends.size(), Vec3::Zero()), moment(ends.size(), Vec3::Zero());
    for (std::size_t q = 0; q < quads.size(); ++q) {
        const int e = cap[q];
        if (e == no_index) continue;
        fields.boundary[q].group = group_of_end[e];
        CapStats& stats = result.caps[group_of_end[e] - 1];
        ++stats.n_quads;
        const auto& c = quads[q];
        for (const auto& [i, j, k] : {std::array<int, 3>{c[0], c[1], c[2]}, std::array<int, 3>{c[0], c[2], c[3]}}) {
            const Vec3 a = 0.5 * (mesh.points[j] - mesh.points[i]).cross(mesh.points[k] - mesh.points[i]);
            stats.area += a.norm();
            vector_area[e] += a;
            moment[e] += a.norm() * (mesh.points[i] + mesh.points[j] + mesh.points[k]) / 3;
        }
        for (int p : c) {
            stats.max_plane_distance = std::max(
                stats.max_plane_distance, std::abs((mesh.points[p] - ends[e].centre).dot(ends[e].normal)) / ends[e].radius);
        }
    }
    for (CapStats& stats : result.caps) {
        if (stats.area > 0) stats.centre = moment[stats.end] / stats.area;
        if (vector_area[stats.end].norm() > 0) stats.normal = vector_area[stats.end].normalized();
    }
    result.fields = std::move(fields);
    return result;
}

}  // namespace skelhex
