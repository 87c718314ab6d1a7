// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/hex_topology.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace skelhex {
namespace {

class UnionFind {
public:
    explicit UnionFind(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

    int find(int v)
    {
        while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
        return v;
    }

    void unite(int a, int b) { parent_[find(a)] = find(b); }

private:
    std::vector<int> parent_;
};

std::uint64_t edge_key(int a, int b)
{
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

// The quad starting at its smallest vertex, so that two windings can be compared.
std::array<int, 4> canonical(const std::array<int, 4>& q)
{
    const int s = static_cast<int>(std::min_element(q.begin(), q.end()) - q.begin());
    return {q[s], q[(s + 1) % 4], q[(s + 2) % 4], q[(s + 3) % 4]};
}

}  // namespace

HexTopology build_topology(const HexMesh& mesh)
{
    const int n_hexes = static_cast<int>(mesh.hexes.size());
    struct Face {
        std::array<int, 4> key;
        int slot;  // 6 * hex + local face
    };
    auto face_key = [&](int h, int lf) {
        std::array<int, 4> key;
        for (int i = 0; i < 4; ++i) key[i] = mesh.hexes[h][hex_faces[lf][i]];
        std::sort(key.begin(), key.end());
        return key;
    };
    // Sorted by key, then slot: bucketed by the smallest corner (a counting sort, linear in the
    // size, the slots in order within a bucket), then each small bucket sorted.
    int n_points = 0;
    for (const auto& hex : mesh.hexes)
        n_points = std::max(n_points, *std::max_element(hex.begin(), hex.end()) + 1);
    std::vector<int> first(static_cast<size_t>(n_points) + 1, 0);
    for (int h = 0; h < n_hexes; ++h) {
        for (int lf = 0; lf < 6; ++lf) ++first[face_key(h, lf)[0] + 1];
    }
    for (int v = 0; v < n_points; ++v) first[v + 1] += first[v];
    std::vector<Face> faces(6 * mesh.hexes.size());
    {
        std::vector<int> fill(first.begin(), first.end() - 1);
        for (int h = 0; h < n_hexes; ++h) {
            for (int lf = 0; lf < 6; ++lf) {
                const std::array<int, 4> key = face_key(h, lf);
                faces[fill[key[0]]++] = {key, 6 * h + lf};
            }
        }
    }
    for (int v = 0; v < n_points; ++v) {
        std::sort(faces.begin() + first[v], faces.begin() + first[v + 1],
                  [](const Face& a, const Face& b) {
                      return a.key != b.key ? a.key < b.key : a.slot < b.slot;
                  });
    }

    auto corners = [&](int slot) {
        std::array<int, 4> q;
        for (int i = 0; i < 4; ++i) q[i] = mesh.hexes[slot / 6][hex_faces[slot % 6][i]];
        return q;
    };
    HexTopology topology;
    topology.opposite.assign(mesh.hexes.size(), {no_index, no_index, no_index, no_index,
                                                 no_index, no_index});
    for (size_t i = 0; i < faces.size();) {
        size_t j = i + 1;
        while (j < faces.size() && faces[j].key == faces[i].key) ++j;
        const size_t count = j - i;
        if (count == 1) {
            const int slot = faces[i].slot;
            topology.boundary.push_back({corners(slot), slot / 6, slot % 6});
        } else if (count == 2) {
            const int a = faces[i].slot, b = faces[i + 1].slot;
            const auto qa = canonical(corners(a)), qb = canonical(corners(b));
            if (qa == qb) {
                ++topology.n_misoriented_face_pairs;
            } else if (qb[1] != qa[3] || qb[2] != qa[2] || qb[3] != qa[1]) {
                ++topology.n_mismatched_face_pairs;
            }
            topology.opposite[a / 6][a % 6] = b;
            topology.opposite[b / 6][b % 6] = a;
            ++topology.n_interior_faces;
        } else {
            ++topology.n_nonmanifold_faces;
        }
        i = j;
    }
    return topology;
}

BoundaryTopology boundary_topology(const std::vector<BoundaryQuad>& boundary)
{
    BoundaryTopology result;
    const int n_quads = static_cast<int>(boundary.size());
    result.n_quads = n_quads;

    // Half-edges u -> v, grouped by undirected edge.
    struct HalfEdge {
        std::uint64_t key;
        int corner;  // 4 * quad + position of u
    };
    std::vector<HalfEdge> half_edges;
    half_edges.reserve(4 * boundary.size());
    std::vector<int> vertices;
    for (int q = 0; q < n_quads; ++q) {
        const auto& c = boundary[q].corners;
        for (int i = 0; i < 4; ++i) {
            half_edges.push_back({edge_key(c[i], c[(i + 1) % 4]), 4 * q + i});
            vertices.push_back(c[i]);
        }
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    result.n_vertices = static_cast<int>(vertices.size());
    std::sort(half_edges.begin(), half_edges.end(), [](const HalfEdge& a, const HalfEdge& b) {
        return a.key != b.key ? a.key < b.key : a.corner < b.corner;
    });

    auto vertex_at = [&](int corner) { return boundary[corner / 4].corners[corner % 4]; };
    auto next = [](int corner) { return (corner / 4) * 4 + (corner % 4 + 1) % 4; };
    UnionFind quads(n_quads);
    UnionFind fans(4 * n_quads);  // corners joined when they meet across an edge at one vertex
    std::vector<int> edge_component;
    for (size_t i = 0; i < half_edges.size();) {
        size_t j = i + 1;
        while (j < half_edges.size() && half_edges[j].key == half_edges[i].key) ++j;
        ++result.n_edges;
        const size_t count = j - i;
        if (count == 1) ++result.n_open_edges;
        if (count > 2) ++result.n_nonmanifold_edges;
        for (size_t k = i + 1; k < j; ++k) quads.unite(half_edges[i].corner / 4, half_edges[k].corner / 4);
        if (count == 2) {
            const int a = half_edges[i].corner, b = half_edges[i + 1].corner;
            if (vertex_at(a) == vertex_at(b)) {
                ++result.n_misoriented_edges;
                fans.unite(a, b);
                fans.unite(next(a), next(b));
            } else {
                fans.unite(a, next(b));
                fans.unite(next(a), b);
            }
        }
        i = j;
    }

    std::vector<std::pair<int, int>> vertex_fan;  // (vertex, fan root)
    vertex_fan.reserve(4 * boundary.size());
    for (int corner = 0; corner < 4 * n_quads; ++corner) vertex_fan.emplace_back(vertex_at(corner), fans.find(corner));
    std::sort(vertex_fan.begin(), vertex_fan.end());
    vertex_fan.erase(std::unique(vertex_fan.begin(), vertex_fan.end()), vertex_fan.end());
    for (size_t i = 0; i + 1 < vertex_fan.size(); ++i) {
        if (vertex_fan[i].first == vertex_fan[i + 1].first &&
            (i == 0 || vertex_fan[i - 1].first != vertex_fan[i].first)) {
            ++result.n_nonmanifold_vertices;
        }
    }

    // Euler characteristic per component: V - E + F.
    std::unordered_map<int, int> chi;
    for (int q = 0; q < n_quads; ++q) ++chi[quads.find(q)];
    for (size_t i = 0; i < half_edges.size();) {
        size_t j = i + 1;
        while (j < half_edges.size() && half_edges[j].key == half_edges[i].key) ++j;
        --chi[quads.find(half_edges[i].corner / 4)];
        i = j;
    }
    std::vector<std::pair<int, int>> vertex_component;
    for (int corner = 0; corner < 4 * n_quads; ++corner) {
        vertex_component.emplace_back(quads.find(corner / 4), vertex_at(corner));
    }
    std::sort(vertex_component.begin(), vertex_component.end());
    vertex_component.erase(std::unique(vertex_component.begin(), vertex_component.end()),
                           vertex_component.end());
    for (const auto& [component, v] : vertex_component) ++chi[component];
    result.n_components = static_cast<int>(chi.size());
    for (const auto& [component, x] : chi) {
        result.euler += x;
        result.genus += (2.0 - x) / 2.0;
    }
    return result;
}

EdgeValences edge_valences(const HexMesh& mesh, const std::vector<BoundaryQuad>& boundary)
{
    std::vector<std::uint64_t> keys;
    keys.reserve(12 * mesh.hexes.size());
    for (const auto& hex : mesh.hexes) {
        for (const auto& [a, b] : hex_edges) keys.push_back(edge_key(hex[a], hex[b]));
    }
    std::sort(keys.begin(), keys.end());
    std::vector<std::uint64_t> on_boundary;
    for (const auto& quad : boundary) {
        for (int i = 0; i < 4; ++i) on_boundary.push_back(edge_key(quad.corners[i], quad.corners[(i + 1) % 4]));
    }
    std::sort(on_boundary.begin(), on_boundary.end());
    EdgeValences valences;
    for (size_t i = 0; i < keys.size();) {
        size_t j = i + 1;
        while (j < keys.size() && keys[j] == keys[i]) ++j;
        const int count = static_cast<int>(j - i);
        if (std::binary_search(on_boundary.begin(), on_boundary.end(), keys[i])) {
            valences.boundary.push_back(count);
        } else {
            valences.interior.push_back(count);
        }
        i = j;
    }
    return valences;
}

int hex_components(const HexTopology& topology)
{
    const int n_hexes = static_cast<int>(topology.opposite.size());
    UnionFind hexes(n_hexes);
    for (int h = 0; h < n_hexes; ++h) {
        for (int slot : topology.opposite[h]) {
            if (slot != no_index) hexes.unite(h, slot / 6);
        }
    }
    int n_components = 0;
    for (int h = 0; h < n_hexes; ++h) n_components += hexes.find(h) == h;
    return n_components;
}

TriMesh boundary_triangles(const HexMesh& mesh, const std::vector<BoundaryQuad>& boundary)
{
    TriMesh result;
    std::unordered_map<int, int> new_index;
    auto index_of = [&](int v) {
        auto [it, inserted] = new_index.try_emplace(v, static_cast<int>(result.points.size()));
        if (inserted) result.points.push_back(mesh.points[v]);
        return it->second;
    };
    for (const auto& quad : boundary) {
        std::array<int, 4> c;
        Vec3 centre = Vec3::Zero();
        for (int i = 0; i < 4; ++i) {
            c[i] = index_of(quad.corners[i]);
            centre += mesh.points[quad.corners[i]] / 4.0;
        }
        const int m = static_cast<int>(result.points.size());
        result.points.push_back(centre);
        for (int i = 0; i < 4; ++i) result.triangles.push_back({c[i], c[(i + 1) % 4], m});
    }
    return result;
}

PointCorners point_corners(const std::vector<std::array<int, 8>>& hexes, size_t n_points)
{
    PointCorners result;
    result.first.assign(n_points + 1, 0);
    for (const auto& hex : hexes) {
        for (int v : hex) ++result.first[v + 1];
    }
    for (size_t v = 0; v < n_points; ++v) result.first[v + 1] += result.first[v];
    result.corner.resize(result.first[n_points]);
    std::vector<int> fill(result.first.begin(), result.first.end() - 1);
    for (size_t h = 0; h < hexes.size(); ++h) {
        for (int lv = 0; lv < 8; ++lv)
            result.corner[fill[hexes[h][lv]]++] = static_cast<int>(8 * h + lv);
    }
    return result;
}

std::vector<bool> grow_by_rings(const HexMesh& mesh, std::vector<bool> points, int rings)
{
    for (int ring = 0; ring < rings; ++ring) {
        std::vector<bool> grown = points;
        for (const auto& hex : mesh.hexes) {
            if (std::none_of(hex.begin(), hex.end(), [&](int v) { return points[v]; })) continue;
            for (int v : hex) grown[v] = true;
        }
        points = std::move(grown);
    }
    return points;
}

std::vector<double> mean_edge_lengths(const HexMesh& mesh)
{
    std::vector<double> sum(mesh.points.size(), 0);
    std::vector<int> count(mesh.points.size(), 0);
    for (const auto& hex : mesh.hexes) {
        for (const auto& [a, b] : hex_edges) {
            const double length = (mesh.points[hex[a]] - mesh.points[hex[b]]).norm();
            for (int v : {hex[a], hex[b]}) {
                sum[v] += length;
                ++count[v];
            }
        }
    }
    for (size_t v = 0; v < sum.size(); ++v) sum[v] = count[v] > 0 ? sum[v] / count[v] : 1;
    return sum;
}

std::vector<double> shortest_edge_lengths(const HexMesh& mesh)
{
    std::vector<double> shortest(mesh.points.size(), std::numeric_limits<double>::infinity());
    for (const auto& hex : mesh.hexes) {
        for (const auto& [a, b] : hex_edges) {
            const double length = (mesh.points[hex[a]] - mesh.points[hex[b]]).norm();
            for (int v : {hex[a], hex[b]}) shortest[v] = std::min(shortest[v], length);
        }
    }
    for (double& length : shortest) {
        if (length == std::numeric_limits<double>::infinity()) length = 1;
    }
    return shortest;
}

}  // namespace skelhex
