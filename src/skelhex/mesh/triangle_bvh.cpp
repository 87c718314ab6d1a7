// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/triangle_bvh.h"

#include <algorithm>
#include <array>
#include <utility>

#include "skelhex/mesh/closest_on_triangle.h"

namespace skelhex {
namespace {

using geometry::closest_on_triangle;

constexpr int leaf_size = 4;

double squared_distance_to_box(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
    return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

}  // namespace

TriangleBvh::TriangleBvh(std::vector<BvhTriangle> triangles) : triangles_(std::move(triangles))
{
    const int n = static_cast<int>(triangles_.size());
    if (n == 0) return;

    struct Range {
        int node, begin, end;
    };

    std::vector<Range> todo = {{0, 0, n}};
    nodes_.emplace_back();
    while (!todo.empty()) {
        const Range r = todo.back();
        todo.pop_back();
        Vec3 lo = Vec3::Constant(INFINITY);
        Vec3 hi = Vec3::Constant(-INFINITY);
        Vec3 centroid_lo = lo;
        Vec3 centroid_hi = hi;
        for (int i = r.begin; i < r.end; ++i) {
            const auto& [a, b, c] = triangles_[i].corners;
            lo = lo.cwiseMin(a).cwiseMin(b).cwiseMin(c);
            hi = hi.cwiseMax(a).cwiseMax(b).cwiseMax(c);
            const Vec3 centroid = (a + b + c) / 3;
            centroid_lo = centroid_lo.cwiseMin(centroid);
            centroid_hi = centroid_hi.cwiseMax(centroid);
        }
        nodes_[r.node].lo = lo;
        nodes_[r.node].hi = hi;
        if (r.end - r.begin <= leaf_size) {
            nodes_[r.node].first = r.begin;
            nodes_[r.node].count = r.end - r.begin;
            continue;
        }
        int axis = 0;
        (centroid_hi - centroid_lo).maxCoeff(&axis);
        // Halving the count keeps the tree balanced, so its depth is at most 32.
        const int mid = r.begin + (r.end - r.begin) / 2;
        std::nth_element(triangles_.begin() + r.begin, triangles_.begin() + mid,
                         triangles_.begin() + r.end,
                         [axis](const BvhTriangle& s, const BvhTriangle& t) {
                             const auto& [sa, sb, sc] = s.corners;
                             const auto& [ta, tb, tc] = t.corners;
                             return sa[axis] + sb[axis] + sc[axis] < ta[axis] + tb[axis] + tc[axis];
                         });
        const int left = static_cast<int>(nodes_.size());
        nodes_[r.node].first = left;
        nodes_.emplace_back();
        nodes_.emplace_back();
        todo.push_back({left + 1, mid, r.end});
        todo.push_back({left, r.begin, mid});
    }
    for (int i = 0; i < n; ++i) {
        const int id = triangles_[i].id;
        if (id < 0) continue;
        if (static_cast<size_t>(id) >= slot_of_id_.size()) slot_of_id_.resize(id + 1, no_index);
        slot_of_id_[id] = i;
    }
}

BvhHit TriangleBvh::closest(const Vec3& p, int hint) const
{
    if (nodes_.empty()) return {};
    // The hint's distance bounds the answer's: boxes beyond it are skipped. The margin, far
    // above rounding, keeps every box that could hold a triangle at the answer's distance, so
    // the same triangle wins as without the hint.
    double bound = INFINITY;
    if (hint >= 0 && static_cast<size_t>(hint) < slot_of_id_.size() && slot_of_id_[hint] >= 0) {
        const auto& [a, b, c] = triangles_[slot_of_id_[hint]].corners;
        bound = (1 + 1e-9) * (closest_on_triangle(p, a, b, c) - p).squaredNorm() + 1e-300;
    }
    // The best so far in locals, which stay in registers; in the returned struct they went
    // through memory on every comparison.
    double best_distance = INFINITY;
    Vec3 best_point = Vec3::Zero();
    int best_slot = -1;
    // Far children still to visit with the squared distance from p to their box; the nearer
    // child is visited at once. Each level of the tree leaves at most one node behind, so 64
    // entries are plenty. (Entry is trivial, so the stack is not zeroed on every query, which
    // a std::pair would be.)
    struct Entry {
        int node;
        double box_distance;
    };
    std::array<Entry, 64> stack;
    int top = 0;
    int index = 0;
    double box_distance = squared_distance_to_box(p, nodes_[0].lo, nodes_[0].hi);
    for (;;) {
        if (box_distance < best_distance && box_distance <= bound) {
            const Node& node = nodes_[index];
            if (node.count == 0) {
                int near = node.first;
                int far = node.first + 1;
                double near_distance = squared_distance_to_box(p, nodes_[near].lo, nodes_[near].hi);
                double far_distance = squared_distance_to_box(p, nodes_[far].lo, nodes_[far].hi);
                if (far_distance < near_distance) {
                    std::swap(near, far);
                    std::swap(near_distance, far_distance);
                }
                if (far_distance < best_distance && far_distance <= bound)
                    stack[top++] = {far, far_distance};
                index = near;
                box_distance = near_distance;
                continue;
            }
            for (int i = node.first; i < node.first + node.count; ++i) {
                const auto& [a, b, c] = triangles_[i].corners;
                const Vec3 q = closest_on_triangle(p, a, b, c);
                const double d = (q - p).squaredNorm();
                if (d < best_distance) {
                    best_distance = d;
                    best_point = q;
                    best_slot = i;
                }
            }
        }
        if (top == 0) break;
        --top;
        index = stack[top].node;
        box_distance = stack[top].box_distance;
    }
    if (best_slot < 0) return {};
    return {best_point, best_distance, triangles_[best_slot].id};
}

}  // namespace skelhex
