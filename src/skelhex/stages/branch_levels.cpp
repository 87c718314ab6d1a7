// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/branch_levels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "skelhex/mesh/hex_topology.h"

namespace skelhex {
namespace {

constexpr int no_wish = std::numeric_limits<int>::min() / 2;

double quad_area(const HexMesh& mesh, const std::array<int, 8>& hex, int first_corner)
{
    const auto& p = mesh.points;
    const int c = first_corner;
    return 0.5 * (p[hex[c + 2]] - p[hex[c]]).cross(p[hex[c + 3]] - p[hex[c + 1]]).norm();
}

bool is_terminal_cube(const TubularStructure& coarse, const HexLabel& label)
{
    return label.block == no_index && label.arc != no_index &&
           (label.slab < 0 || label.slab >= static_cast<int>(coarse.arcs[label.arc].nodes.size()) - 1);
}

/// The width a coarse hex's cells divide: the side of its sections for a tube slab (faces
/// 0-1-2-3 and 4-5-6-7), the mean edge for a block hex; 0 for a terminal cube, which follows
/// its slab.
double coarse_width(const TubularStructure& coarse, int h)
{
    const HexLabel& label = coarse.labels[h];
    const auto& hex = coarse.mesh.hexes[h];
    if (label.block != no_index) {
        double sum = 0;
        for (const auto& [a, b] : hex_edges) sum += (coarse.mesh.points[hex[a]] - coarse.mesh.points[hex[b]]).norm();
        return sum / 12;
    }
    if (is_terminal_cube(coarse, label)) return 0;
    return std::sqrt(0.5 * (quad_area(coarse.mesh, hex, 0) + quad_area(coarse.mesh, hex, 4)));
}

/// Cells across wished for a width at a cell size: at least options.min_cells (a section too
/// thin for 2 x 2 cells of that size gets 2 x 2).
double wished_cells(double width, double cell_size, const BranchLevelOptions& options)
{
    return std::max(options.min_cells, options.width_scale * width / cell_size);
}

/// One arc's tube hexes by position: slab + 1, from the terminal cube at slab -1 (position 0)
/// to the one at slab m (position m + 1); no_index where there is none.
struct ArcRun {
    std::vector<int> hex;
    int start_block = no_index;  ///< junction variable at slab 0, or none (a leaf)
    int end_block = no_index;    ///< ... at slab m - 1
};

/// The least levels along one arc that reach every wish, drop by at most one level per
/// `separation` slabs away from a finer source (a cone at the first slab past it, then every
/// `separation`), and change only through valid cones: a step between neighbours is one
/// level, its coarser side is the cone and needs a regular slab of its own level beyond it.
/// A source is added where a step is not valid, until every step is.
std::vector<int> arc_profile(const ArcRun& run, const std::vector<int>& wish, int start_level, int end_level,
                             int separation)
{
    const int n = static_cast<int>(run.hex.size());
    std::vector<std::pair<int, int>> sources;  // (position, level)
    for (int p = 0; p < n; ++p) {
        if (run.hex[p] != no_index && wish[p] != no_wish) sources.push_back({p, wish[p]});
    }
    if (start_level != no_wish) sources.push_back({1, start_level});
    if (end_level != no_wish) sources.push_back({n - 2, end_level});
    auto exists = [&](int p) { return p >= 0 && p < n && run.hex[p] != no_index; };
    std::vector<int> level(n, no_wish);
    while (true) {
        for (int p = 0; p < n; ++p) {
            if (!exists(p)) continue;
            level[p] = no_wish;
            for (const auto& [q, l] : sources) {
                const int d = std::abs(p - q);
                level[p] = std::max(level[p], l - (d == 0 ? 0 : (d - 1) / separation + 1));
            }
        }
        int fix = no_index;
        for (int p = 0; p + 1 < n && fix == no_index; ++p) {
            if (!exists(p) || !exists(p + 1) || level[p] == level[p + 1]) continue;
            const int cone = level[p] < level[p + 1] ? p : p + 1;
            const int base = cone == p ? p + 1 : p;
            const int tip = 2 * cone - base;
            const int beyond = 2 * tip - cone;
            const bool valid = std::abs(level[p] - level[p + 1]) == 1 && exists(tip) && level[tip] == level[cone] &&
                               !(exists(beyond) && level[beyond] == level[tip] + 1);
            if (!valid) fix = cone;
        }
        if (fix == no_index) return level;
        sources.push_back({fix, level[fix] + 1});
    }
}

}  // namespace

BranchLevels branch_levels(const TubularStructure& coarse, double cell_size, const BranchLevelOptions& options)
{
    const int n_hexes = static_cast<int>(coarse.mesh.hexes.size());
    BranchLevels result;
    result.wished.assign(n_hexes, no_wish);
    for (int h = 0; h < n_hexes; ++h) {
        const double width = coarse_width(coarse, h);
        if (!(width > 0)) continue;
        const int wish = static_cast<int>(std::lround(std::log2(wished_cells(width, cell_size, options))));
        result.wished[h] = std::clamp(wish, options.min_level, options.max_level);
    }

    // Junction variables, and each arc's run of tube hexes.
    std::map<int, int> block_of_node;
    std::vector<int> block_level;
    for (int h = 0; h < n_hexes; ++h) {
        const int node = coarse.labels[h].block;
        if (node == no_index) continue;
        const auto [it, inserted] = block_of_node.try_emplace(node, static_cast<int>(block_level.size()));
        if (inserted) block_level.push_back(options.min_level);
        block_level[it->second] = std::max(block_level[it->second], result.wished[h]);
    }
    std::vector<ArcRun> runs(coarse.arcs.size());
    for (size_t a = 0; a < coarse.arcs.size(); ++a) {
        const auto& nodes = coarse.arcs[a].nodes;
        runs[a].hex.assign(nodes.size() + 1, no_index);
        const auto start = block_of_node.find(nodes.front()), end = block_of_node.find(nodes.back());
        if (start != block_of_node.end()) runs[a].start_block = start->second;
        if (end != block_of_node.end()) runs[a].end_block = end->second;
    }
    for (int h = 0; h < n_hexes; ++h) {
        const HexLabel& label = coarse.labels[h];
        if (label.block != no_index || label.arc == no_index) continue;
        ArcRun& run = runs[label.arc];
        const int p = label.slab + 1;
        if (p >= 0 && p < static_cast<int>(run.hex.size())) run.hex[p] = h;
    }
    auto run_wishes = [&](const ArcRun& run) {
        std::vector<int> wish(run.hex.size(), no_wish);
        for (size_t p = 0; p < run.hex.size(); ++p) {
            if (run.hex[p] != no_index) wish[p] = result.wished[run.hex[p]];
        }
        return wish;
    };
    auto level_of = [&](int block) { return block == no_index ? no_wish : block_level[block]; };
    const int separation = std::max(2, options.min_separation);

    // Raise the junctions until every arc's least profile meets them at its ends.
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t a = 0; a < runs.size(); ++a) {
            const ArcRun& run = runs[a];
            if (run.start_block == no_index && run.end_block == no_index) continue;
            const std::vector<int> level =
                arc_profile(run, run_wishes(run), level_of(run.start_block), level_of(run.end_block), separation);
            const int last = static_cast<int>(run.hex.size()) - 2;
            for (const auto& [block, p] : {std::pair{run.start_block, 1}, std::pair{run.end_block, last}}) {
                if (block != no_index && run.hex[p] != no_index && level[p] > block_level[block]) {
                    block_level[block] = level[p];
                    changed = true;
                }
            }
        }
    }

    result.levels.assign(n_hexes, options.min_level);
    for (int h = 0; h < n_hexes; ++h) {
        if (coarse.labels[h].block != no_index) result.levels[h] = block_level[block_of_node.at(coarse.labels[h].block)];
    }
    for (size_t a = 0; a < runs.size(); ++a) {
        const ArcRun& run = runs[a];
        const std::vector<int> wish = run_wishes(run);
        std::vector<int> level;
        if (run.start_block == no_index && run.end_block == no_index) {
            // A ring, or a lone arc: one level, its finest wish (no cone on a ring).
            const int finest = *std::max_element(wish.begin(), wish.end());
            level.assign(run.hex.size(), std::max(finest, options.min_level));
            if (!coarse.arcs[a].is_cycle()) level = arc_profile(run, wish, no_wish, no_wish, separation);
        } else {
            level = arc_profile(run, wish, level_of(run.start_block), level_of(run.end_block), separation);
        }
        for (size_t p = 0; p < run.hex.size(); ++p) {
            if (run.hex[p] != no_index) result.levels[run.hex[p]] = std::max(level[p], options.min_level);
        }
        for (size_t p = 0; p + 1 < run.hex.size(); ++p) {
            if (run.hex[p] == no_index || run.hex[p + 1] == no_index || level[p] == level[p + 1]) continue;
            const bool cone_first = level[p] < level[p + 1];
            const int slab = static_cast<int>(cone_first ? p : p + 1) - 1;
            result.cones.push_back({static_cast<int>(a), slab, 4.0, cone_first,
                                    std::min(level[p], level[p + 1]) == 0 ? ConeKind::one_to_two : ConeKind::two_to_four});
        }
    }
    for (int h = 0; h < n_hexes; ++h) result.max_level = std::max(result.max_level, result.levels[h]);
    return result;
}

BranchSize choose_branch_size(const TubularStructure& coarse, double edge_length, const BranchSizeOptions& options)
{
    BranchSize best;
    best.cost = std::numeric_limits<double>::infinity();
    const auto n_hexes = static_cast<int>(coarse.mesh.hexes.size());
    const double reference = options.reference_fitted_hexes > 0 ? options.reference_fitted_hexes : 64.0 * n_hexes;
    for (int n = 1; n <= options.max_refinement; ++n) {
        BranchLevelOptions level_options = options.levels;
        // At least 2 cells across the final sections.
        level_options.min_cells = options.levels.min_cells / n;
        BranchLevels levels = branch_levels(coarse, n * edge_length, level_options);
        double miss = 0, spread = 0, weight = 0, fitted = 0;
        for (int h = 0; h < n_hexes; ++h) {
            const double hexes = std::pow(8.0, levels.levels[h]);
            fitted += hexes;
            const double width = coarse_width(coarse, h);
            if (!(width > 0)) continue;
            const double w = hexes * n * n * n;
            const double wished = options.levels.width_scale * width / edge_length;
            weight += w;
            // A section too thin for min_cells of the size counts for less: finer than that
            // it is as the fit allows.
            const double share = wished < options.levels.min_cells ? options.thin_weight : 1.0;
            const double off =
                std::abs(std::log(n * std::pow(2.0, levels.levels[h]) / std::max(wished, options.levels.min_cells)));
            miss += share * w * std::max(0.0, off - options.tolerance);
            spread += share * w * off;
        }
        const double cost = (weight > 0 ? (miss + options.spread_weight * spread) / weight : 0) +
                            options.fit_weight * std::max(0.0, std::log(fitted / reference));
        if (!(cost < best.cost)) continue;
        best = {n, std::move(levels), cost};
    }
    return best;
}

}  // namespace skelhex
