// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/grade_structure.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "skelhex/mesh/hex_topology.h"
#include "skelhex/stages/cone_templates.h"
#include "skelhex/stages/refine_structure.h"
#include "skelhex/stages/split_levels.h"

namespace skelhex {
namespace {

struct PlacedCone {
    int hex = no_index;
    int tip = no_index;   ///< the coarse hex at its tip
    int base = no_index;  ///< ... at its base
    bool base_at_end = true;
    double ratio = 0;
};

// The coarse hex of every tube slab: (arc, slab) -> hex.
std::map<std::pair<int, int>, int> tube_hexes(const TubularStructure& coarse)
{
    std::map<std::pair<int, int>, int> hexes;
    for (size_t h = 0; h < coarse.labels.size(); ++h) {
        const HexLabel& label = coarse.labels[h];
        if (label.block == no_index && label.arc != no_index) hexes[{label.arc, label.slab}] = static_cast<int>(h);
    }
    return hexes;
}

std::vector<PlacedCone> place_cones(const TubularStructure& coarse, const std::vector<Cone>& cones)
{
    const auto hexes = tube_hexes(coarse);
    std::vector<PlacedCone> placed;
    for (const Cone& c : cones) {
        const auto self = hexes.find({c.arc, c.slab});
        const auto before = hexes.find({c.arc, c.slab - 1});
        const auto after = hexes.find({c.arc, c.slab + 1});
        if (self == hexes.end() || before == hexes.end() || after == hexes.end()) continue;
        placed.push_back({self->second, c.base_at_end ? before->second : after->second,
                          c.base_at_end ? after->second : before->second, c.base_at_end, c.ratio});
    }
    return placed;
}

// Least levels with the cones; the cone hexes take the level of their tip.
std::vector<int> least_levels(const TubularStructure& coarse, const HexTopology& topology,
                              const std::vector<PlacedCone>& cones)
{
    std::vector<bool> is_cone(coarse.mesh.hexes.size(), false);
    for (const PlacedCone& c : cones) is_cone[c.hex] = true;
    std::vector<LevelConstraint> constraints;
    for (size_t h = 0; h < topology.opposite.size(); ++h) {
        for (int code : topology.opposite[h]) {
            const int g = code == no_index ? no_index : code / 6;
            if (g == no_index || g < static_cast<int>(h) || is_cone[h] || is_cone[g]) continue;
            constraints.push_back({static_cast<int>(h), g, 0});
        }
    }
    for (const PlacedCone& c : cones) {
        constraints.push_back({c.tip, c.base, 1});
        constraints.push_back({c.tip, c.hex, 0});
    }
    return solve_split_levels(static_cast<int>(coarse.mesh.hexes.size()), constraints);
}

// Builds the graded mesh: points are keyed by their trilinear weights on the coarse corners,
// which neighbours agree on along shared faces and edges.
class GradedBuilder {
public:
    explicit GradedBuilder(const TubularStructure& coarse) : coarse_(coarse)
    {
        out_.arcs = coarse.arcs;
        out_.stats = coarse.stats;
    }

    void add_regular(int h, int splits)
    {
        const int n = 1 << splits;
        const auto& hex = coarse_.mesh.hexes[h];
        auto id = [&](int i, int j, int k) { return point(hex, Vec3(double(i) / n, double(j) / n, double(k) / n)); };
        for (int k = 0; k < n; ++k) {
            for (int j = 0; j < n; ++j) {
                for (int i = 0; i < n; ++i) {
                    out_.mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                               id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                               id(i, j + 1, k + 1)});
                    HexLabel label = coarse_.labels[h];
                    label.level = splits;
                    label.sector = 0;
                    for (int bit = splits - 1; bit >= 0; --bit) {
                        label.sector = 8 * label.sector + ((i >> bit) & 1) + 2 * ((j >> bit) & 1) + 4 * ((k >> bit) & 1);
                    }
                    out_.labels.push_back(label);
                }
            }
        }
    }

    // The cone template with its tip at the bottom face of the coarse hex, or at its top.
    void add_cone(int h, int tip_splits, bool base_at_end)
    {
        std::array<int, 8> hex = coarse_.mesh.hexes[h];
        if (!base_at_end) hex = {hex[4], hex[7], hex[6], hex[5], hex[0], hex[3], hex[2], hex[1]};
        std::array<Vec3, 8> corners;
        for (int c = 0; c < 8; ++c) corners[c] = coarse_.mesh.points[hex[c]];
        const ConeTemplate pattern = cone_template(corners, 1 << tip_splits);
        std::vector<int> ids;
        for (const Vec3& uvw : pattern.uvw) ids.push_back(point(hex, uvw));
        for (size_t t = 0; t < pattern.hexes.size(); ++t) {
            std::array<int, 8> sub;
            for (int c = 0; c < 8; ++c) sub[c] = ids[pattern.hexes[t][c]];
            out_.mesh.hexes.push_back(sub);
            HexLabel label = coarse_.labels[h];
            label.level = tip_splits + 1;
            label.sector = static_cast<int>(t);
            out_.labels.push_back(label);
        }
    }

    TubularStructure finish(int level)
    {
        out_.level = level;
        return std::move(out_);
    }

private:
    int point(const std::array<int, 8>& hex, const Vec3& uvw)
    {
        std::vector<std::pair<int, long long>> key;
        std::vector<std::pair<int, double>> weights;
        for (int c = 0; c < 8; ++c) {
            const double w = (c == 1 || c == 2 || c == 5 || c == 6 ? uvw.x() : 1 - uvw.x()) *
                             (c == 2 || c == 3 || c == 6 || c == 7 ? uvw.y() : 1 - uvw.y()) *
                             (c >= 4 ? uvw.z() : 1 - uvw.z());
            const long long quantized = std::llround(w * 0x1p40);
            if (quantized != 0) {
                key.push_back({hex[c], quantized});
                weights.push_back({hex[c], w});
            }
        }
        std::sort(key.begin(), key.end());
        const auto [it, inserted] = ids_.try_emplace(key, static_cast<int>(out_.mesh.points.size()));
        if (inserted) {
            std::sort(weights.begin(), weights.end());
            Vec3 p = Vec3::Zero(), o = Vec3::Zero();
            for (const auto& [id, w] : weights) {
                p += w * coarse_.mesh.points[id];
                o += w * coarse_.point_origin[id];
            }
            out_.mesh.points.push_back(p);
            out_.point_origin.push_back(o);
        }
        return it->second;
    }

    const TubularStructure& coarse_;
    TubularStructure out_;
    std::map<std::vector<std::pair<int, long long>>, int> ids_;
};

}  // namespace

GradedStructure grade_structure(const TubularStructure& coarse, std::vector<Cone> cones, int level)
{
    GradedStructure result;
    level = std::max(0, level);
    std::vector<PlacedCone> placed = coarse.level == 0 ? place_cones(coarse, cones) : std::vector<PlacedCone>{};
    result.stats.n_cones_dropped = static_cast<int>(cones.size() - placed.size());
    const HexTopology topology = build_topology(coarse.mesh);
    std::vector<int> levels;
    while (true) {
        levels = least_levels(coarse, topology, placed);
        const int highest = levels.empty() ? 0 : *std::max_element(levels.begin(), levels.end());
        for (int& l : levels) l += level - highest;
        // Too many cones in a row for the level: drop the weakest one of a branch that ends
        // below level 0.
        std::vector<bool> too_coarse_arc(coarse.arcs.size(), false);
        for (size_t h = 0; h < levels.size(); ++h) {
            if (levels[h] < 0 && coarse.labels[h].arc != no_index) too_coarse_arc[coarse.labels[h].arc] = true;
        }
        auto weakest = placed.end();
        for (auto c = placed.begin(); c != placed.end(); ++c) {
            if (too_coarse_arc[coarse.labels[c->hex].arc] && (weakest == placed.end() || c->ratio < weakest->ratio)) {
                weakest = c;
            }
        }
        if (weakest == placed.end()) {
            // Below 0 off the coned branches (cannot happen with cones on terminal branches
            // only): keep the structure uniform.
            if (std::any_of(levels.begin(), levels.end(), [](int l) { return l < 0; })) {
                result.stats.n_cones_dropped += static_cast<int>(placed.size());
                placed.clear();
            }
            break;
        }
        placed.erase(weakest);
        ++result.stats.n_cones_dropped;
    }
    if (placed.empty()) {
        result.structure = refine_structure(coarse, std::max(0, level - coarse.level));
        result.coarse_levels.assign(coarse.mesh.hexes.size(), result.structure.level - coarse.level);
        return result;
    }
    std::vector<const PlacedCone*> cone_of(coarse.mesh.hexes.size(), nullptr);
    for (const PlacedCone& c : placed) cone_of[c.hex] = &c;
    GradedBuilder builder(coarse);
    for (size_t h = 0; h < coarse.mesh.hexes.size(); ++h) {
        if (const PlacedCone* c = cone_of[h]) {
            builder.add_cone(static_cast<int>(h), levels[h], c->base_at_end);
            if (levels[h] == 0) {
                ++result.stats.n_cones_1x1_to_2x2;
            } else if (levels[h] == 1) {
                ++result.stats.n_cones_2x2_to_4x4;
            } else {
                ++result.stats.n_cones_finer;
            }
        } else {
            builder.add_regular(static_cast<int>(h), levels[h]);
        }
    }
    result.structure = builder.finish(level);
    result.coarse_levels = std::move(levels);
    return result;
}

}  // namespace skelhex
