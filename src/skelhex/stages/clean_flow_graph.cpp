// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/clean_flow_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

namespace skelhex {

Skeleton compact(const Skeleton& s,
                 const std::vector<bool>& remove,
                 const std::vector<int>& redirect)
{
    const int n = static_cast<int>(s.points.size());
    std::vector<int> target(n);
    for (int v = 0; v < n; ++v) target[v] = redirect.empty() ? v : redirect[v];
    std::vector<int> index(n, no_index);
    Skeleton out;
    for (int v = 0; v < n; ++v)
        if (!remove[v]) {
            index[v] = static_cast<int>(out.points.size());
            out.points.push_back(s.points[v]);
            out.radii.push_back(s.radii[v]);
        }
    for (const auto& [a0, b0] : s.edges) {
        const int a = target[a0], b = target[b0];
        if (remove[a] || remove[b] || a == b) continue;
        out.edges.push_back({std::min(index[a], index[b]), std::max(index[a], index[b])});
    }
    std::sort(out.edges.begin(), out.edges.end());
    out.edges.erase(std::unique(out.edges.begin(), out.edges.end()), out.edges.end());
    return out;
}

Skeleton largest_component(const Skeleton& s)
{
    const int n = static_cast<int>(s.points.size());
    const auto adjacency = skeleton_adjacency(s);
    std::vector<int> component(n, no_index);
    std::vector<int> size;
    for (int v = 0; v < n; ++v) {
        if (component[v] != no_index) continue;
        const int c = static_cast<int>(size.size());
        size.push_back(0);
        std::vector<int> stack{v};
        component[v] = c;
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            ++size[c];
            for (int w : adjacency[u])
                if (component[w] == no_index) {
                    component[w] = c;
                    stack.push_back(w);
                }
        }
    }
    if (size.size() <= 1) return s;
    const int keep = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<bool> remove(n);
    for (int v = 0; v < n; ++v) remove[v] = component[v] != keep;
    return compact(s, remove, {});
}

std::vector<double> node_scales(const Skeleton& s)
{
    const auto adjacency = skeleton_adjacency(s);
    std::vector<double> scale = s.radii;
    std::vector<int> stamp(s.points.size(), no_index);
    for (int j = 0; j < static_cast<int>(s.points.size()); ++j) {
        if (adjacency[j].size() < 3) continue;
        for (int round = 0; round < 8; ++round) {
            const double reach = 1.5 * scale[j];
            double largest = scale[j];
            std::vector<int> stack{j};
            stamp[j] = j * 8 + round;
            while (!stack.empty()) {
                const int u = stack.back();
                stack.pop_back();
                largest = std::max(largest, s.radii[u]);
                for (int w : adjacency[u])
                    if (stamp[w] != j * 8 + round && (s.points[w] - s.points[j]).norm() < reach) {
                        stamp[w] = j * 8 + round;
                        stack.push_back(w);
                    }
            }
            if (largest <= scale[j]) break;
            scale[j] = largest;
        }
    }
    return scale;
}

std::vector<std::vector<int>> arcs_leaving(const std::vector<SkeletonArc>& arcs, int j)
{
    std::vector<std::vector<int>> out;
    for (const auto& arc : arcs) {
        if (arc.nodes.front() == j) out.push_back(arc.nodes);
        if (arc.nodes.back() == j) out.emplace_back(arc.nodes.rbegin(), arc.nodes.rend());
    }
    return out;
}

namespace {

double arc_length(const Skeleton& s, const SkeletonArc& arc)
{
    double length = 0;
    for (size_t k = 1; k < arc.nodes.size(); ++k)
        length += (s.points[arc.nodes[k]] - s.points[arc.nodes[k - 1]]).norm();
    return length;
}

/// Removes the leaf arc `arc` (all its nodes but the junction).
void remove_leaf_arc(Skeleton& s, const std::vector<int>& valence, const SkeletonArc& arc)
{
    const auto& nodes = arc.nodes;
    const bool front_leaf = valence[nodes.front()] == 1;
    std::vector<bool> remove(s.points.size(), false);
    for (size_t k = 0; k + 1 < nodes.size(); ++k)
        remove[front_leaf ? nodes[k] : nodes[nodes.size() - 1 - k]] = true;
    s = compact(s, remove, {});
}

/// The nodes of a leaf arc listed from its junction, or nothing for an arc that is not one
/// (a cycle, leaf to leaf: the whole skeleton, or junction to junction).
std::vector<int> path_from_junction(const std::vector<int>& valence, const SkeletonArc& arc)
{
    if (arc.is_cycle()) return {};
    const bool front_leaf = valence[arc.nodes.front()] == 1;
    if (front_leaf == (valence[arc.nodes.back()] == 1)) return {};
    if (!front_leaf) return arc.nodes;
    return {arc.nodes.rbegin(), arc.nodes.rend()};
}

/// Removes the leaf arc of least score, among those `score(arc, path, scale, bound)` gives one
/// below `bound` (the least so far; nullopt: not a candidate, or not below it). `path` runs
/// from the arc's junction to its leaf. Returns false when there is none.
template <class Score>
bool prune_least_leaf_arc(Skeleton& s, const Score& score)
{
    const auto valence = skeleton_valences(s);
    const auto arcs = skeleton_arcs(s);
    const auto scale = node_scales(s);
    int best = no_index;
    double best_score = std::numeric_limits<double>::infinity();
    for (int k = 0; k < static_cast<int>(arcs.size()); ++k) {
        const std::vector<int> path = path_from_junction(valence, arcs[k]);
        if (path.empty()) continue;
        const std::optional<double> value = score(arcs[k], path, scale, best_score);
        if (value && *value < best_score) {
            best_score = *value;
            best = k;
        }
    }
    if (best == no_index) return false;
    remove_leaf_arc(s, valence, arcs[best]);
    return true;
}

/// Removes the leaf arc whose length, relative to its junction's radius, is smallest, among
/// those shorter than twig_factor times it and the side branches that break the rule. Returns
/// false when there is none.
bool prune_one_twig(Skeleton& s, const SurfaceIndex& index, const ExtractSkeletonOptions& options)
{
    return prune_least_leaf_arc(s, [&](const SkeletonArc& arc, const std::vector<int>& path,
                                       const std::vector<double>& scale, double bound) -> std::optional<double> {
        const double ratio = arc_length(s, arc) / std::max(scale[path.front()], 1e-300);
        if (ratio >= bound) return std::nullopt;  // measuring the branch cannot make it win
        if (ratio < options.twig_factor ||
            !satisfies_side_branch_rule(measure_side_branch(s, index, scale, path), options))
            return ratio;
        return std::nullopt;
    });
}

/// Removes the side branch of least protrusion over radius. Returns false when there is none.
bool prune_weakest_side_branch(Skeleton& s, const SurfaceIndex& index)
{
    return prune_least_leaf_arc(s, [&](const SkeletonArc&, const std::vector<int>& path,
                                       const std::vector<double>& scale, double) -> std::optional<double> {
        const SideBranch branch = measure_side_branch(s, index, scale, path);
        return branch.protrusion / std::max(branch.radius, 1e-300);
    });
}

/// Unit direction from the first node of a path to its point at arc length `reach`.
Vec3 leaving_direction(const Skeleton& s, const std::vector<int>& path, double reach)
{
    double length = 0;
    for (size_t k = 1; k < path.size(); ++k) {
        const Vec3 d = s.points[path[k]] - s.points[path[k - 1]];
        const double step = d.norm();
        if (length + step >= reach && step > 0) {
            const Vec3 p = s.points[path[k - 1]] + d * ((reach - length) / step);
            return (p - s.points[path[0]]).normalized();
        }
        length += step;
    }
    return (s.points[path.back()] - s.points[path[0]]).normalized();
}

/// True when the arc a..b is one of several arcs that join a and b, and at both ends the other
/// arcs open away from it (each leaves at more than 90 degrees from it, their mean direction at
/// more than about 145 degrees): two forks facing away from each other, >-<. It is the signature
/// of two tubes that cross or touch at a shallow angle, which the flow splits into two
/// junctions along their shared stretch (the pretzel's shared node).
bool is_split_crossing(const Skeleton& s,
                       const std::vector<double>& scale,
                       const std::vector<SkeletonArc>& arcs,
                       const SkeletonArc& arc)
{
    const int a = arc.nodes.front(), b = arc.nodes.back();
    const auto n_joining = std::count_if(arcs.begin(), arcs.end(), [&](const SkeletonArc& other) {
        return (other.nodes.front() == a && other.nodes.back() == b) ||
               (other.nodes.front() == b && other.nodes.back() == a);
    });
    if (n_joining < 2) return false;
    const double length = arc_length(s, arc);
    for (const bool at_front : {true, false}) {
        const int j = at_front ? a : b;
        const double reach = 1.5 * scale[j];
        const std::vector<int> bar =
            at_front ? arc.nodes : std::vector<int>(arc.nodes.rbegin(), arc.nodes.rend());
        const Vec3 bar_direction = leaving_direction(s, bar, std::min(reach, 0.5 * length));
        Vec3 mean = Vec3::Zero();
        for (const auto& path : arcs_leaving(arcs, j)) {
            if (path == bar) continue;
            const double half = 0.5 * arc_length(s, SkeletonArc{path});
            const Vec3 d = leaving_direction(s, path, std::min(reach, half));
            if (d.dot(bar_direction) >= 0) return false;
            mean += d;
        }
        if (mean.normalized().dot(bar_direction) > -0.8) return false;
    }
    return true;
}

/// Merges the two junctions joined by the shortest arc, relative to their radius, when it is
/// below merge_factor (or below crossing_factor for a split crossing) and the merged node is
/// inside the surface. A cycle arc is never merged; parallel arcs between the pair become cycles.
bool merge_one_junction_pair(Skeleton& s,
                             const SurfaceIndex& index,
                             const ExtractSkeletonOptions& options)
{
    const auto valence = skeleton_valences(s);
    const auto arcs = skeleton_arcs(s);
    const auto scale = node_scales(s);
    int best = no_index;
    double best_ratio = std::numeric_limits<double>::infinity();
    for (int k = 0; k < static_cast<int>(arcs.size()); ++k) {
        const auto& nodes = arcs[k].nodes;
        const int a = nodes.front(), b = nodes.back();
        if (a == b || valence[a] < 3 || valence[b] < 3) continue;
        const double ratio = arc_length(s, arcs[k]) / std::max({scale[a], scale[b], 1e-300});
        const bool mergeable =
            ratio < options.merge_factor ||
            (ratio < options.crossing_factor && is_split_crossing(s, scale, arcs, arcs[k]));
        // The merged node sits half-way between the two, which for the two junctions of a ring
        // (rockerarm's boss) is in the hole.
        if (mergeable && ratio < best_ratio && index.contains(0.5 * (s.points[a] + s.points[b]))) {
            best_ratio = ratio;
            best = k;
        }
    }
    if (best == no_index) return false;
    const int a = arcs[best].nodes.front(), b = arcs[best].nodes.back();
    // A parallel arc a - x - b would become the doubled edge a - x: split x - b first, so that
    // it stays a cycle.
    for (int k = 0; k < static_cast<int>(arcs.size()); ++k) {
        const auto& other = arcs[k].nodes;
        if (k == best || other.size() != 3) continue;
        if (!((other.front() == a && other.back() == b) ||
              (other.front() == b && other.back() == a)))
            continue;
        const int x = other[1];
        const Vec3 p = 0.5 * (s.points[x] + s.points[b]);
        const int m = static_cast<int>(s.points.size());
        s.points.push_back(p);
        s.radii.push_back(index.distance(p));
        for (auto& e : s.edges)
            if (e == std::array<int, 2>{std::min(x, b), std::max(x, b)})
                e = {std::min(x, m), std::max(x, m)};
        s.edges.push_back({std::min(m, b), std::max(m, b)});
    }
    const auto& nodes = arcs[best].nodes;
    std::vector<bool> remove(s.points.size(), false);
    std::vector<int> redirect(s.points.size());
    std::iota(redirect.begin(), redirect.end(), 0);
    for (size_t k = 1; k < nodes.size(); ++k) remove[nodes[k]] = true;
    redirect[b] = a;
    s.points[a] = 0.5 * (s.points[a] + s.points[b]);
    s.radii[a] = index.distance(s.points[a]);
    s = compact(s, remove, redirect);
    return true;
}

/// While there are more independent cycles than the genus, removes the shortest cycle arc
/// (relative to the radius at its node) that is shorter than 2 pi times that radius: such a
/// loop circles a junction, it does not go around a handle.
bool remove_one_tiny_cycle(Skeleton& s, int genus)
{
    if (skeleton_cycles(s) <= genus) return false;
    const auto arcs = skeleton_arcs(s);
    int best = no_index;
    double best_ratio = 2 * std::numbers::pi;
    for (int k = 0; k < static_cast<int>(arcs.size()); ++k) {
        const auto& nodes = arcs[k].nodes;
        if (nodes.front() != nodes.back()) continue;
        double r = 0;
        for (int v : nodes) r = std::max(r, s.radii[v]);
        const double ratio = arc_length(s, arcs[k]) / std::max(r, 1e-300);
        if (ratio < best_ratio) {
            best_ratio = ratio;
            best = k;
        }
    }
    if (best == no_index) return false;
    const auto& nodes = arcs[best].nodes;
    std::vector<bool> remove(s.points.size(), false);
    for (size_t k = 1; k + 1 < nodes.size(); ++k) remove[nodes[k]] = true;
    if (nodes.size() == 2) return false;  // cannot happen: edges are simple
    s = compact(s, remove, {});
    return true;
}

}  // namespace

SideBranch measure_side_branch(const Skeleton& s,
                               const SurfaceIndex& index,
                               const std::vector<double>& scale,
                               const std::vector<int>& path)
{
    const int j = path.front(), leaf = path.back();
    SideBranch branch;
    branch.parent_radius = s.radii[j];
    std::vector<double> outside;
    double length = 0;
    for (size_t k = 1; k < path.size(); ++k) {
        length += (s.points[path[k]] - s.points[path[k - 1]]).norm();
        if ((s.points[path[k]] - s.points[j]).norm() > scale[j])
            outside.push_back(s.radii[path[k]]);
    }
    const Vec3 on = s.points[leaf] - s.points[path[path.size() - 2]];
    double tip = s.radii[leaf];
    if (on.norm() > 0) {
        if (const auto hit = index.first_hit(s.points[leaf], on.normalized()))
            tip = (hit->point - s.points[leaf]).norm();
    }
    if (outside.empty()) {
        branch.radius = std::max(s.radii[leaf], tip);
    } else {
        const auto middle = outside.begin() + static_cast<std::ptrdiff_t>(outside.size() / 2);
        std::nth_element(outside.begin(), middle, outside.end());
        branch.radius = *middle;
    }
    branch.protrusion = length + tip - scale[j];
    return branch;
}

bool satisfies_side_branch_rule(const SideBranch& branch, const ExtractSkeletonOptions& options)
{
    // A thin branch that reaches far out is a limb, not a stub: ARMADILLO's thin limbs (6.9 to
    // 12 of their radii out), pruned, left its mesh 6 to 8 % of the diagonal off the surface.
    const bool thick = branch.radius >= options.side_branch_radius_ratio * branch.parent_radius ||
                       branch.protrusion >= options.limb_length_ratio * branch.radius;
    return thick && branch.protrusion >= options.side_branch_length_ratio * branch.radius;
}

Skeleton clean_flow_graph(Skeleton s,
                          const SurfaceIndex& index,
                          int genus,
                          double warranted_arcs,
                          const ExtractSkeletonOptions& options,
                          ExtractSkeletonStats& stats)
{
    // To a fixed point: twigs first, then close junctions, then tiny extra cycles, then the
    // weakest side branches while there are more arcs than the surface warrants.
    while (true) {
        if (prune_one_twig(s, index, options)) {
            ++stats.n_twigs_removed;
        } else if (merge_one_junction_pair(s, index, options)) {
            ++stats.n_junctions_merged;
        } else if (remove_one_tiny_cycle(s, genus)) {
            ++stats.n_cycles_removed;
        } else if (static_cast<double>(skeleton_arcs(s).size()) > warranted_arcs &&
                   prune_weakest_side_branch(s, index)) {
            ++stats.n_branches_over_budget;
        } else {
            break;
        }
    }
    return s;
}

}  // namespace skelhex
