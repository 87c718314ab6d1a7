// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/terminal_cubes.h"

#include <array>
#include <vector>

namespace skelhex {
namespace {

// The cap sits at this fraction of the leaf radius ahead of the leaf, shrunk by cap_scale: its
// corners stay inside the maximal sphere (0.6² + (0.5 · 0.8)² < 1 for the default section).
constexpr double cap_offset = 0.6;
constexpr double cap_scale = 0.5;

}  // namespace

TubularStructure add_terminal_cubes(TubularStructure structure,
                                    const Skeleton& skeleton,
                                    const std::vector<FlatEnd>& flat_ends)
{
    std::vector<const FlatEnd*> flat_end_of(skeleton.points.size(), nullptr);
    for (const FlatEnd& end : flat_ends) flat_end_of[end.leaf] = &end;
    const std::vector<int> valence = skeleton_valences(skeleton);
    // The leaf-end hex of every arc: (arc, slab) -> hex, only for slab 0 and the last slab.
    std::vector<int> first_hex(structure.arcs.size(), no_index), last_hex(structure.arcs.size(), no_index);
    for (int h = 0; h < static_cast<int>(structure.labels.size()); ++h) {
        const HexLabel& label = structure.labels[h];
        if (label.arc == no_index) continue;
        const int m = static_cast<int>(structure.arcs[label.arc].nodes.size()) - 1;
        if (label.slab == 0) first_hex[label.arc] = h;
        if (label.slab == m - 1) last_hex[label.arc] = h;
    }
    HexMesh& mesh = structure.mesh;
    auto add_cap = [&](const std::array<int, 4>& section, int leaf, int inner) {
        const Vec3& p = skeleton.points[leaf];
        const Vec3 ahead = (p - skeleton.points[inner]).normalized();
        const double r = skeleton.radii[leaf];
        std::array<int, 4> cap;
        if (const FlatEnd* end = flat_end_of[leaf]) {
            const Vec3 origin = end->centre - 0.5 * (end->centre - p).dot(end->normal) * end->normal;
            for (int j = 0; j < 4; ++j) {
                const Vec3& s = mesh.points[section[j]];
                mesh.points.push_back(s + (end->centre - s).dot(end->normal) * end->normal);
                structure.point_origin.push_back(origin);
                cap[j] = static_cast<int>(mesh.points.size()) - 1;
            }
            return cap;
        }
        for (int j = 0; j < 4; ++j) {
            mesh.points.push_back(p + cap_offset * r * ahead + cap_scale * (mesh.points[section[j]] - p));
            structure.point_origin.push_back(p);
            cap[j] = static_cast<int>(mesh.points.size()) - 1;
        }
        return cap;
    };
    for (int a = 0; a < static_cast<int>(structure.arcs.size()); ++a) {
        const std::vector<int>& nodes = structure.arcs[a].nodes;
        const int m = static_cast<int>(nodes.size()) - 1;
        if (valence[nodes.front()] == 1) {
            const auto& hex = mesh.hexes[first_hex[a]];
            const std::array<int, 4> base{hex[0], hex[1], hex[2], hex[3]};
            const std::array<int, 4> cap = add_cap(base, nodes.front(), nodes[1]);
            mesh.hexes.push_back({cap[0], cap[1], cap[2], cap[3], base[0], base[1], base[2], base[3]});
            structure.labels.push_back({.arc = a, .slab = -1});
        }
        if (valence[nodes.back()] == 1) {
            const auto& hex = mesh.hexes[last_hex[a]];
            const std::array<int, 4> base{hex[4], hex[5], hex[6], hex[7]};
            const std::array<int, 4> cap = add_cap(base, nodes.back(), nodes[m - 1]);
            mesh.hexes.push_back({base[0], base[1], base[2], base[3], cap[0], cap[1], cap[2], cap[3]});
            structure.labels.push_back({.arc = a, .slab = m});
        }
    }
    return structure;
}

}  // namespace skelhex
