// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/split_along_arcs.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "skelhex/mesh/hex_topology.h"

namespace skelhex {
namespace {

// Per axis (u, v, w), the four edges along it, each from its corner on the low face to its
// corner on the high face; and the two faces across it (indices into hex_faces).
constexpr std::array<std::array<std::array<int, 2>, 4>, 3> axis_edges = {{
    {{{0, 1}, {3, 2}, {7, 6}, {4, 5}}},
    {{{0, 3}, {1, 2}, {5, 6}, {4, 7}}},
    {{{0, 4}, {1, 5}, {2, 6}, {3, 7}}}}};
constexpr std::array<std::array<int, 2>, 3> axis_section_faces = {{{5, 3}, {2, 4}, {0, 1}}};

std::uint64_t edge_key(int a, int b)
{
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

/// The axis whose two end faces each have one point origin, distinct from the other's: the
/// axis along the arc. no_index when no axis or several qualify.
int axis_along_arc(const TubularStructure& s, const std::array<int, 8>& hex)
{
    double size = 0;
    for (const auto& [a, b] : hex_edges) size += (s.mesh.points[hex[a]] - s.mesh.points[hex[b]]).norm();
    const double tolerance = 1e-7 * size / 12;
    int found = no_index;
    for (int axis = 0; axis < 3; ++axis) {
        bool uniform = true;
        for (int side = 0; side < 2 && uniform; ++side) {
            const Vec3& first = s.point_origin[hex[axis_edges[axis][0][side]]];
            for (const auto& edge : axis_edges[axis])
                uniform = uniform && (s.point_origin[hex[edge[side]]] - first).norm() <= tolerance;
        }
        const Vec3 step = s.point_origin[hex[axis_edges[axis][0][1]]] - s.point_origin[hex[axis_edges[axis][0][0]]];
        if (!uniform || step.norm() <= 100 * tolerance) continue;
        if (found != no_index) return no_index;
        found = axis;
    }
    return found;
}

int find_root(std::vector<int>& parent, int x)
{
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

ArcLayers find_arc_layers(const TubularStructure& s)
{
    const size_t n = s.mesh.hexes.size();
    ArcLayers result;
    result.hex_axis.assign(n, no_index);
    result.hex_layer.assign(n, no_index);
    for (size_t h = 0; h < n; ++h) {
        const HexLabel& label = s.labels[h];
        if (label.arc == no_index || label.block != no_index || label.slab < 0) continue;
        result.hex_axis[h] = axis_along_arc(s, s.mesh.hexes[h]);
    }
    // Hexes sharing an edge along the arc are in one layer.
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::unordered_map<std::uint64_t, int> along_edge_hex;
    for (size_t h = 0; h < n; ++h) {
        if (result.hex_axis[h] == no_index) continue;
        for (const auto& [lo, hi] : axis_edges[result.hex_axis[h]]) {
            const auto key = edge_key(s.mesh.hexes[h][lo], s.mesh.hexes[h][hi]);
            const auto [it, inserted] = along_edge_hex.try_emplace(key, static_cast<int>(h));
            if (!inserted) parent[find_root(parent, static_cast<int>(h))] = find_root(parent, it->second);
        }
    }
    std::vector<int> root_layer(n, no_index);
    for (size_t h = 0; h < n; ++h) {
        if (result.hex_axis[h] == no_index) {
            ++result.n_other_hexes;
            continue;
        }
        int& layer = root_layer[find_root(parent, static_cast<int>(h))];
        if (layer == no_index) {
            layer = static_cast<int>(result.layers.size());
            result.layers.emplace_back();
        }
        result.hex_layer[h] = layer;
        ArcLayers::Layer& l = result.layers[layer];
        ++l.n_hexes;
        const auto& hex = s.mesh.hexes[h];
        for (const auto& [lo, hi] : axis_edges[result.hex_axis[h]]) {
            l.along += (s.mesh.points[hex[hi]] - s.mesh.points[hex[lo]]).norm() / 4;
        }
        for (int face : axis_section_faces[result.hex_axis[h]]) {
            for (int c = 0; c < 4; ++c) {
                const Vec3 d = s.mesh.points[hex[hex_faces[face][c]]] - s.mesh.points[hex[hex_faces[face][(c + 1) % 4]]];
                l.across += d.norm() / 8;
            }
        }
    }
    for (ArcLayers::Layer& l : result.layers) {
        l.along /= l.n_hexes;
        l.across /= l.n_hexes;
    }
    // An edge along a layer's arc in a hex outside it, or across that hex's own arc, would be
    // split on one side only.
    for (size_t h = 0; h < n; ++h) {
        const auto& hex = s.mesh.hexes[h];
        for (const auto& [a, b] : hex_edges) {
            const auto it = along_edge_hex.find(edge_key(hex[a], hex[b]));
            if (it == along_edge_hex.end()) continue;
            const int layer = result.hex_layer[it->second];
            bool along_here = false;
            if (result.hex_layer[h] == layer) {
                for (const auto& [lo, hi] : axis_edges[result.hex_axis[h]])
                    along_here = along_here || edge_key(hex[lo], hex[hi]) == it->first;
            }
            if (!along_here) result.layers[layer].splittable = false;
        }
    }
    for (const BoundaryQuad& quad : build_topology(s.mesh).boundary) {
        const int layer = result.hex_layer[quad.hex];
        const bool side = layer != no_index &&
                          quad.local_face != axis_section_faces[result.hex_axis[quad.hex]][0] &&
                          quad.local_face != axis_section_faces[result.hex_axis[quad.hex]][1];
        if (side) {
            ++result.layers[layer].n_boundary_quads;
        } else {
            ++result.n_other_boundary_quads;
        }
    }
    return result;
}

std::vector<int> layer_splits(const ArcLayers& layers, double aspect)
{
    std::vector<int> splits;
    for (const ArcLayers::Layer& l : layers.layers) {
        const double m = l.splittable && l.across > 0 ? std::round(l.along / (aspect * l.across)) : 1;
        splits.push_back(static_cast<int>(std::clamp(m, 1.0, 1000.0)));
    }
    return splits;
}

SplitCounts split_counts(const ArcLayers& layers, const std::vector<int>& splits)
{
    SplitCounts counts{layers.n_other_hexes, layers.n_other_boundary_quads};
    for (size_t i = 0; i < layers.layers.size(); ++i) {
        counts.n_hexes += static_cast<std::int64_t>(splits[i]) * layers.layers[i].n_hexes;
        counts.n_boundary_quads += static_cast<std::int64_t>(splits[i]) * layers.layers[i].n_boundary_quads;
    }
    return counts;
}

TubularStructure split_along_arcs(const TubularStructure& structure,
                                  const ArcLayers& layers,
                                  const std::vector<int>& splits)
{
    TubularStructure out = structure;
    out.mesh.hexes.clear();
    out.labels.clear();
    // The m - 1 inner points of an edge, from its lower point id to its higher one.
    std::unordered_map<std::uint64_t, std::vector<int>> inner_points;
    auto point_at = [&](int lo, int hi, int step, int m) {
        if (step == 0) return lo;
        if (step == m) return hi;
        auto [it, inserted] = inner_points.try_emplace(edge_key(lo, hi));
        if (inserted) {
            const int a = std::min(lo, hi), b = std::max(lo, hi);
            for (int k = 1; k < m; ++k) {
                const double t = static_cast<double>(k) / m;
                out.mesh.points.push_back((1 - t) * structure.mesh.points[a] + t * structure.mesh.points[b]);
                out.point_origin.push_back((1 - t) * structure.point_origin[a] + t * structure.point_origin[b]);
                it->second.push_back(static_cast<int>(out.mesh.points.size()) - 1);
            }
        }
        return it->second[static_cast<size_t>(lo < hi ? step - 1 : m - 1 - step)];
    };
    for (size_t h = 0; h < structure.mesh.hexes.size(); ++h) {
        const auto& hex = structure.mesh.hexes[h];
        const int layer = layers.hex_layer[h];
        const int m = layer == no_index ? 1 : splits[layer];
        if (m == 1) {
            out.mesh.hexes.push_back(hex);
            out.labels.push_back(structure.labels[h]);
            continue;
        }
        for (int j = 0; j < m; ++j) {
            std::array<int, 8> sub;
            for (const auto& [lo, hi] : axis_edges[layers.hex_axis[h]]) {
                sub[lo] = point_at(hex[lo], hex[hi], j, m);
                sub[hi] = point_at(hex[lo], hex[hi], j + 1, m);
            }
            out.mesh.hexes.push_back(sub);
            out.labels.push_back(structure.labels[h]);
        }
    }
    return out;
}

}  // namespace skelhex
