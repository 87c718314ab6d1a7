// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/plane_cut.h"

#include <array>
#include <cstdint>
#include <unordered_map>

#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {
namespace {

TriMesh cut_at_plane(const TriMesh& mesh, const CutPlane& plane)
{
    TriMesh out;
    out.points = mesh.points;
    std::vector<double> d(mesh.points.size());
    for (std::size_t v = 0; v < d.size(); ++v) {
        const Vec3 r = mesh.points[v] - plane.point;
        d[v] = r.norm() <= plane.reach ? r.dot(plane.normal) : -1;
    }
    std::unordered_map<std::uint64_t, int> crossing;
    // The point where edge (a beyond, b kept) meets the plane; b itself when it lies in it.
    auto cut = [&](int a, int b) {
        if (d[b] == 0) return b;
        const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
        const auto found = crossing.find(key);
        if (found != crossing.end()) return found->second;
        const double t = d[a] / (d[a] - d[b]);
        Vec3 p = mesh.points[a] + t * (mesh.points[b] - mesh.points[a]);
        p -= (p - plane.point).dot(plane.normal) * plane.normal;
        out.points.push_back(p);
        const int id = static_cast<int>(out.points.size()) - 1;
        crossing.emplace(key, id);
        return id;
    };
    auto add = [&out](int a, int b, int c) {
        if (a != b && b != c && c != a) out.triangles.push_back({a, b, c});
    };
    for (const auto& t : mesh.triangles) {
        int n_beyond = 0;
        for (int c : t) n_beyond += d[c] > 0;
        if (n_beyond == 0) {
            out.triangles.push_back(t);
            continue;
        }
        if (n_beyond == 3) continue;
        for (int k = 0; k < 3; ++k) {
            const int i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
            if (n_beyond == 1 && d[i] > 0) {
                const int x_ij = cut(i, j), x_il = cut(i, l);
                add(x_ij, j, l);
                add(x_ij, l, x_il);
            }
            if (n_beyond == 2 && !(d[l] > 0) && d[i] > 0 && d[j] > 0) add(cut(j, l), l, cut(i, l));
        }
    }
    std::vector<int> index(out.points.size(), -1);
    TriMesh compact;
    for (auto& t : out.triangles) {
        for (int& c : t) {
            if (index[c] < 0) {
                index[c] = static_cast<int>(compact.points.size());
                compact.points.push_back(out.points[c]);
            }
            c = index[c];
        }
    }
    compact.triangles = std::move(out.triangles);
    return compact;
}

}  // namespace

TriMesh cut_at_planes(const TriMesh& mesh, const std::vector<CutPlane>& planes)
{
    TriMesh result = mesh;
    for (const CutPlane& plane : planes) result = cut_at_plane(result, plane);
    return result;
}

std::vector<CutPlane> leaf_planes(const Skeleton& skeleton)
{
    const std::vector<std::vector<int>> adjacency = skeleton_adjacency(skeleton);
    std::vector<CutPlane> planes;
    for (int leaf = 0; leaf < static_cast<int>(skeleton.points.size()); ++leaf) {
        if (adjacency[leaf].size() != 1) continue;
        const Vec3& p = skeleton.points[leaf];
        const double r = skeleton.radii[leaf];
        int previous = leaf, node = adjacency[leaf][0];
        while (adjacency[node].size() == 2 && (skeleton.points[node] - p).norm() < r) {
            const int next = adjacency[node][0] == previous ? adjacency[node][1] : adjacency[node][0];
            previous = node;
            node = next;
        }
        const Vec3 along = p - skeleton.points[node];
        if (!(along.norm() > 0)) continue;
        planes.push_back({.point = p, .normal = along.normalized(), .reach = 2 * r});
    }
    return planes;
}

}  // namespace skelhex
