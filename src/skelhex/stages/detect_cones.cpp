// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/detect_cones.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace skelhex {
namespace {

double quad_area(const HexMesh& mesh, const std::array<int, 8>& hex, int first_corner)
{
    const auto& p = mesh.points;
    const int c = first_corner;
    return 0.5 * (p[hex[c + 2]] - p[hex[c]]).cross(p[hex[c + 3]] - p[hex[c + 1]]).norm();
}

// Where a gridded tube hex lies along its slab: -1 on the slab's first section (every split
// took a lower child), +1 on its last, 0 in between. Tube hexes go from section slab (bottom)
// to section slab + 1 (top), and child a + 2b + 4c of a split is at height c.
int height_in_slab(const HexLabel& label)
{
    bool all_low = true, all_high = true;
    int sector = label.sector;
    for (int level = 0; level < label.level; ++level, sector /= 8) {
        const bool high = (sector % 8) >= 4;
        all_low = all_low && !high;
        all_high = all_high && high;
    }
    return all_low ? -1 : all_high ? 1 : 0;
}

}  // namespace

std::vector<std::vector<double>> section_areas(const TubularStructure& structure)
{
    std::vector<std::vector<double>> areas(structure.arcs.size());
    for (size_t a = 0; a < structure.arcs.size(); ++a) {
        if (!structure.arcs[a].is_cycle()) areas[a].assign(structure.arcs[a].nodes.size(), 0.0);
    }
    for (size_t h = 0; h < structure.mesh.hexes.size(); ++h) {
        const HexLabel& label = structure.labels[h];
        if (label.block != no_index || label.arc == no_index || areas[label.arc].empty()) continue;
        const int m = static_cast<int>(areas[label.arc].size()) - 1;
        if (label.slab < 0 || label.slab >= m) continue;  // terminal cubes
        // Each section from the slab after it, the last from the slab before it.
        const int height = label.level == 0 ? 0 : height_in_slab(label);
        if (label.level == 0 || height < 0) {
            areas[label.arc][label.slab] += quad_area(structure.mesh, structure.mesh.hexes[h], 0);
        }
        if ((label.level == 0 || height > 0) && label.slab == m - 1) {
            areas[label.arc][m] += quad_area(structure.mesh, structure.mesh.hexes[h], 4);
        }
    }
    return areas;
}

std::vector<Cone> detect_cones(const TubularStructure& structure,
                               const Skeleton& skeleton,
                               const ConeDetectionOptions& options)
{
    const std::vector<int> valence = skeleton_valences(skeleton);
    const std::vector<std::vector<double>> areas = section_areas(structure);
    std::vector<Cone> cones;
    for (size_t a = 0; a < structure.arcs.size(); ++a) {
        const SkeletonArc& arc = structure.arcs[a];
        if (arc.is_cycle() || arc.nodes.size() < 2) continue;
        const bool leaf_at_start = valence[arc.nodes.front()] == 1;
        const bool leaf_at_end = valence[arc.nodes.back()] == 1;
        if (!leaf_at_start && !leaf_at_end) continue;
        const std::vector<double>& area = areas[a];
        const int m = static_cast<int>(area.size()) - 1;
        std::vector<Cone> candidates;
        for (int s = 1; s + 1 < m; ++s) {
            const double before = area[s - 1], after = area[s + 2];
            if (before <= 0 || after <= 0) continue;
            const double ratio = std::max(before, after) / std::min(before, after);
            if (!(ratio > options.min_ratio)) continue;
            // The sections on the thin side of the cone, out to the end of the arc.
            const auto thin_begin = after > before ? area.begin() : area.begin() + s + 2;
            const auto thin_end = after > before ? area.begin() + s : area.end();
            const double widest = *std::max_element(thin_begin, thin_end);
            if (widest > options.max_regrowth * std::min(before, after)) continue;
            candidates.push_back({static_cast<int>(a), s, ratio, after > before});
        }
        // Ratios equal to rounding (an even taper) rank by slab, so that gridding the
        // structure does not change the choice.
        auto rank = [](const Cone& c) { return std::llround(std::log(c.ratio) * 1e8); };
        std::stable_sort(candidates.begin(), candidates.end(),
                         [&](const Cone& x, const Cone& y) { return rank(x) > rank(y); });
        std::vector<Cone> chosen;
        for (const Cone& candidate : candidates) {
            if (static_cast<int>(chosen.size()) >= options.max_cones_per_branch) break;
            bool apart = true;
            for (const Cone& c : chosen) apart = apart && std::abs(c.slab - candidate.slab) >= options.min_separation;
            if (apart) chosen.push_back(candidate);
        }
        std::sort(chosen.begin(), chosen.end(), [](const Cone& x, const Cone& y) { return x.slab < y.slab; });
        // The body is the junction end, or the thicker end of a lone arc; the cone farthest
        // from it sees the coarsest tip and gets 1 x 1 -> 2 x 2.
        const bool body_at_end = leaf_at_start && (!leaf_at_end || area[m] > area[0]);
        if (chosen.size() >= 2) {
            Cone& far_from_body = body_at_end ? chosen.front() : chosen.back();
            far_from_body.kind = ConeKind::one_to_two;
        }
        cones.insert(cones.end(), chosen.begin(), chosen.end());
    }
    return cones;
}

}  // namespace skelhex
