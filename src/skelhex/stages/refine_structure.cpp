// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/refine_structure.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>

namespace skelhex {
namespace {

// VTK corner i of the reference hex at parametric position (u, v, w) in {0, 1}^3.
constexpr std::array<std::array<int, 3>, 8> corner_uvw = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

/// The key of a point of a hex's subgrid on an edge or a face: its corners' ids and integer
/// weights, sorted, so that the hexes sharing the edge or face find the same point.
struct SubgridKey {
    std::array<std::int64_t, 4> entries{
        {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
         std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max()}};
    bool operator==(const SubgridKey&) const = default;
};

struct SubgridKeyHash {
    size_t operator()(const SubgridKey& key) const
    {
        std::uint64_t h = 1469598103934665603ull;
        for (std::int64_t e : key.entries) h = (h ^ static_cast<std::uint64_t>(e)) * 1099511628211ull;
        return static_cast<size_t>(h);
    }
};

TubularStructure split_once(const TubularStructure& in)
{
    TubularStructure out;
    out.mesh.points = in.mesh.points;
    out.point_origin = in.point_origin;
    out.arcs = in.arcs;
    out.stats = in.stats;
    out.level = in.level + 1;
    std::unordered_map<std::uint64_t, int> edge_points;
    std::map<std::array<int, 4>, int> face_points;

    // The new point at the average of the given coarse points, created once per edge or face.
    auto average = [&](const std::vector<int>& ids) {
        Vec3 p = Vec3::Zero(), o = Vec3::Zero();
        for (int id : ids) {
            p += in.mesh.points[id];
            o += in.point_origin[id];
        }
        out.mesh.points.push_back(p / static_cast<double>(ids.size()));
        out.point_origin.push_back(o / static_cast<double>(ids.size()));
        return static_cast<int>(out.mesh.points.size()) - 1;
    };
    auto shared = [&](std::vector<int> ids) {
        std::sort(ids.begin(), ids.end());
        if (ids.size() == 1) return ids[0];
        if (ids.size() == 2) {
            const std::uint64_t key = (static_cast<std::uint64_t>(ids[0]) << 32) | static_cast<std::uint32_t>(ids[1]);
            auto it = edge_points.find(key);
            if (it != edge_points.end()) return it->second;
            return edge_points[key] = average(ids);
        }
        if (ids.size() == 4) {
            const std::array<int, 4> key{ids[0], ids[1], ids[2], ids[3]};
            auto it = face_points.find(key);
            if (it != face_points.end()) return it->second;
            return face_points[key] = average(ids);
        }
        return average(ids);
    };

    for (size_t h = 0; h < in.mesh.hexes.size(); ++h) {
        const auto& hex = in.mesh.hexes[h];
        // Points of the 3 x 3 x 3 subgrid: each averages the coarse corners it spans.
        std::array<int, 27> grid;
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 3; ++j) {
                for (int i = 0; i < 3; ++i) {
                    std::vector<int> ids;
                    for (int c = 0; c < 8; ++c) {
                        const auto& [u, v, w] = corner_uvw[c];
                        if ((i == 1 || i == 2 * u) && (j == 1 || j == 2 * v) && (k == 1 || k == 2 * w)) {
                            ids.push_back(hex[c]);
                        }
                    }
                    grid[i + 3 * j + 9 * k] = shared(ids);
                }
            }
        }
        for (int child = 0; child < 8; ++child) {
            const int a = child & 1, b = (child >> 1) & 1, c = (child >> 2) & 1;
            std::array<int, 8> sub;
            for (int corner = 0; corner < 8; ++corner) {
                const auto& [u, v, w] = corner_uvw[corner];
                sub[corner] = grid[(a + u) + 3 * (b + v) + 9 * (c + w)];
            }
            out.mesh.hexes.push_back(sub);
            HexLabel label = in.labels[h];
            label.sector = 8 * label.sector + child;
            ++label.level;
            out.labels.push_back(label);
        }
    }
    return out;
}

}  // namespace

TubularStructure subdivide_structure(const TubularStructure& in, int n)
{
    TubularStructure out;
    out.mesh.points = in.mesh.points;
    out.point_origin = in.point_origin;
    out.arcs = in.arcs;
    out.stats = in.stats;
    out.level = in.level;
    std::unordered_map<SubgridKey, int, SubgridKeyHash> shared;
    const int side = n + 1;
    std::vector<int> grid(static_cast<size_t>(side * side * side));
    for (size_t h = 0; h < in.mesh.hexes.size(); ++h) {
        const auto& hex = in.mesh.hexes[h];
        for (int k = 0; k <= n; ++k) {
            for (int j = 0; j <= n; ++j) {
                for (int i = 0; i <= n; ++i) {
                    std::array<std::pair<int, int>, 8> weights;
                    int n_weights = 0;
                    for (int c = 0; c < 8; ++c) {
                        const auto& [u, v, w] = corner_uvw[c];
                        const int weight = (u ? i : n - i) * (v ? j : n - j) * (w ? k : n - k);
                        if (weight > 0) weights[static_cast<size_t>(n_weights++)] = {hex[c], weight};
                    }
                    int& id = grid[static_cast<size_t>(i + side * (j + side * k))];
                    if (n_weights == 1) {
                        id = weights[0].first;
                        continue;
                    }
                    auto add_point = [&] {
                        Vec3 p = Vec3::Zero(), o = Vec3::Zero();
                        for (int e = 0; e < n_weights; ++e) {
                            p += weights[static_cast<size_t>(e)].second * in.mesh.points[weights[static_cast<size_t>(e)].first];
                            o += weights[static_cast<size_t>(e)].second * in.point_origin[weights[static_cast<size_t>(e)].first];
                        }
                        const double total = static_cast<double>(n) * n * n;
                        out.mesh.points.push_back(p / total);
                        out.point_origin.push_back(o / total);
                        return static_cast<int>(out.mesh.points.size()) - 1;
                    };
                    if (n_weights == 8) {
                        id = add_point();
                        continue;
                    }
                    SubgridKey key;
                    for (int e = 0; e < n_weights; ++e) {
                        const auto& [vertex, weight] = weights[static_cast<size_t>(e)];
                        key.entries[static_cast<size_t>(e)] = (static_cast<std::int64_t>(vertex) << 24) | weight;
                    }
                    std::sort(key.entries.begin(), key.entries.end());
                    const auto [it, inserted] = shared.try_emplace(key, 0);
                    if (inserted) it->second = add_point();
                    id = it->second;
                }
            }
        }
        for (int k = 0; k < n; ++k) {
            for (int j = 0; j < n; ++j) {
                for (int i = 0; i < n; ++i) {
                    std::array<int, 8> sub;
                    for (int c = 0; c < 8; ++c) {
                        const auto& [u, v, w] = corner_uvw[c];
                        sub[c] = grid[static_cast<size_t>((i + u) + side * ((j + v) + side * (k + w)))];
                    }
                    out.mesh.hexes.push_back(sub);
                    out.labels.push_back(in.labels[h]);
                }
            }
        }
    }
    return out;
}

TubularStructure refine_structure(const TubularStructure& structure, int levels)
{
    TubularStructure result = structure;
    for (int level = 0; level < levels; ++level) result = split_once(result);
    return result;
}

}  // namespace skelhex
