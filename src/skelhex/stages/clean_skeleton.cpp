// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/clean_skeleton.h"

#include <algorithm>
#include <map>
#include <utility>

#include "skelhex/core/assert.h"

namespace skelhex {

namespace {

constexpr int min_junction_valence = 3;

/// A candidate change on arc `arc`, ordered by `ratio` (smaller first), then by arc.
struct Candidate {
    double ratio = 0;
    int arc = no_index;

    bool operator<(const Candidate& other) const
    {
        return ratio != other.ratio ? ratio < other.ratio : arc < other.arc;
    }
};

/// Edges of `skeleton` that touch none of the nodes flagged in `removed`.
std::vector<std::array<int, 2>> edges_avoiding(const Skeleton& skeleton,
                                               const std::vector<bool>& removed)
{
    std::vector<std::array<int, 2>> kept;
    for (const auto& [a, b] : skeleton.edges) {
        if (!removed[a] && !removed[b]) kept.push_back({a, b});
    }
    return kept;
}

/// Tries to merge the ends of `arcs[i]`; returns false (and leaves `s` alone) when refused.
bool try_merge(Skeleton& s, const std::vector<SkeletonArc>& arcs, int i)
{
    const std::vector<int>& nodes = arcs[i].nodes;
    const int a = nodes.front(), b = nodes.back();
    if (a == b) return false;
    for (int k = 0; k < static_cast<int>(arcs.size()); ++k) {
        const int f = arcs[k].nodes.front(), l = arcs[k].nodes.back();
        if (k != i && ((f == a && l == b) || (f == b && l == a))) return false;
    }
    // Neighbours of a and b outside the arc: a common one would give a repeated edge.
    const auto adjacency = skeleton_adjacency(s);
    const int a_next = nodes[1], b_next = nodes[nodes.size() - 2];
    for (const int x : adjacency[a]) {
        if (x == a_next) continue;
        for (const int y : adjacency[b]) {
            if (y != b_next && x == y) return false;
        }
    }

    std::vector<bool> removed(s.points.size(), false);
    for (size_t k = 1; k + 1 < nodes.size(); ++k) removed[nodes[k]] = true;
    std::vector<std::array<int, 2>> edges;
    for (const auto& [u, v] : edges_avoiding(s, removed)) {
        if ((u == a && v == b) || (u == b && v == a)) continue;  // the arc itself, a single edge
        edges.push_back({u == b ? a : u, v == b ? a : v});
    }
    s.edges = std::move(edges);
    s.points[a] = 0.5 * (s.points[a] + s.points[b]);
    s.radii[a] = std::max(s.radii[a], s.radii[b]);
    return true;
}

/// Walks the inner nodes of `arc` away from its end `from_back ? back : front`.
template <typename Visit>
void walk_inner(const SkeletonArc& arc, bool from_back, Visit&& visit)
{
    const int n_inner = static_cast<int>(arc.nodes.size()) - 2;
    for (int k = 0; k < n_inner; ++k) {
        const int v = arc.nodes[from_back ? n_inner - k : k + 1];
        if (!visit(v)) break;
    }
}

/// Shared frame of operators 2 and 5: `decide(junction, node, last, is_first_step)` says whether
/// the sample is deleted; `stop(junction, node)` whether the walk ends at a kept sample.
template <typename Decide, typename Stop>
CleanedSkeleton delete_near_junctions(const Skeleton& skeleton, Decide&& decide, Stop&& stop)
{
    CleanedSkeleton result;
    std::vector<SkeletonArc> arcs = skeleton_arcs(skeleton);
    const std::vector<int> valence = skeleton_valences(skeleton);
    const std::vector<int> min_inner = detail::arc_min_inner_nodes(arcs);
    std::vector<bool> removed(skeleton.points.size(), false);
    std::vector<bool> kept_by_walk(skeleton.points.size(), false);

    for (size_t i = 0; i < arcs.size(); ++i) {
        const SkeletonArc& arc = arcs[i];
        if (arc.is_cycle() && valence[arc.nodes.front()] == 2) continue;  // pure cycle
        int n_inner = static_cast<int>(arc.nodes.size()) - 2;
        for (const bool from_back : {false, true}) {
            const int j = from_back ? arc.nodes.back() : arc.nodes.front();
            if (valence[j] < min_junction_valence) continue;
            int last = j;
            walk_inner(arc, from_back, [&](int v) {
                if (kept_by_walk[v]) return false;  // the walk from the other end reached here
                if (removed[v]) return true;
                if (n_inner > min_inner[i] && decide(j, v, last, last == j)) {
                    removed[v] = true;
                    --n_inner;
                    ++result.n_changes;
                    return true;
                }
                if (n_inner <= min_inner[i] && decide(j, v, last, last == j)) ++result.n_refused;
                kept_by_walk[v] = true;
                last = v;
                return !stop(j, v);
            });
        }
    }
    if (result.n_changes == 0) {
        result.skeleton = skeleton;
        return result;
    }
    for (SkeletonArc& arc : arcs) {
        std::erase_if(arc.nodes, [&](int v) { return removed[v]; });
    }
    result.skeleton = detail::drop_isolated_nodes(detail::skeleton_from_arcs(skeleton, arcs));
    return result;
}

double distance(const Skeleton& s, int a, int b)
{
    return (s.points[a] - s.points[b]).norm();
}

}  // namespace

namespace detail {

Skeleton drop_isolated_nodes(const Skeleton& skeleton)
{
    const std::vector<int> valence = skeleton_valences(skeleton);
    std::vector<int> new_index(skeleton.points.size(), no_index);
    Skeleton out;
    for (size_t v = 0; v < skeleton.points.size(); ++v) {
        if (valence[v] == 0) continue;
        new_index[v] = static_cast<int>(out.points.size());
        out.points.push_back(skeleton.points[v]);
        out.radii.push_back(skeleton.radii[v]);
    }
    for (const auto& [a, b] : skeleton.edges) out.edges.push_back({new_index[a], new_index[b]});
    return out;
}

std::vector<int> arc_min_inner_nodes(const std::vector<SkeletonArc>& arcs)
{
    std::vector<int> min_inner(arcs.size(), 0);
    std::map<std::pair<int, int>, std::vector<int>> by_ends;
    for (size_t i = 0; i < arcs.size(); ++i) {
        const int a = arcs[i].nodes.front(), b = arcs[i].nodes.back();
        if (a == b) {
            min_inner[i] = 2;
        } else {
            by_ends[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(i));
        }
    }
    for (const auto& [ends, group] : by_ends) {
        if (group.size() < 2) continue;
        for (const int i : group) min_inner[i] = arcs[i].nodes.size() == 2 ? 0 : 1;
    }
    return min_inner;
}

Skeleton skeleton_from_arcs(const Skeleton& skeleton, const std::vector<SkeletonArc>& arcs)
{
    Skeleton out;
    out.points = skeleton.points;
    out.radii = skeleton.radii;
    for (const SkeletonArc& arc : arcs) {
        for (size_t k = 0; k + 1 < arc.nodes.size(); ++k) {
            out.edges.push_back({arc.nodes[k], arc.nodes[k + 1]});
        }
    }
    return out;
}

}  // namespace detail

CleanedSkeleton merge_close_junctions(const Skeleton& skeleton, double merge_factor)
{
    CleanedSkeleton result;
    Skeleton s = skeleton;
    while (true) {
        const std::vector<SkeletonArc> arcs = skeleton_arcs(s);
        const std::vector<int> valence = skeleton_valences(s);
        std::vector<Candidate> candidates;
        for (int i = 0; i < static_cast<int>(arcs.size()); ++i) {
            const int a = arcs[i].nodes.front(), b = arcs[i].nodes.back();
            if (valence[a] < min_junction_valence || valence[b] < min_junction_valence) continue;
            const double reach = s.radii[a] + s.radii[b];
            if (distance(s, a, b) < merge_factor * reach) {
                candidates.push_back({distance(s, a, b) / reach, i});
            }
        }
        std::sort(candidates.begin(), candidates.end());
        int n_refused = 0;
        bool merged = false;
        for (const Candidate& candidate : candidates) {
            if (try_merge(s, arcs, candidate.arc)) {
                merged = true;
                break;
            }
            ++n_refused;
        }
        if (!merged) {
            result.n_refused = n_refused;
            break;
        }
        ++result.n_changes;
    }
    result.skeleton = detail::drop_isolated_nodes(s);
    return result;
}

CleanedSkeleton remove_twigs(const Skeleton& skeleton, double twig_factor, const std::function<bool(const Vec3&)>& keeps_leaf)
{
    CleanedSkeleton result;
    Skeleton s = skeleton;
    while (true) {
        const std::vector<SkeletonArc> arcs = skeleton_arcs(s);
        const std::vector<int> valence = skeleton_valences(s);
        std::vector<Candidate> candidates;
        for (int i = 0; i < static_cast<int>(arcs.size()); ++i) {
            int j = arcs[i].nodes.front(), l = arcs[i].nodes.back();
            if (valence[j] == 1) std::swap(j, l);
            if (valence[j] < min_junction_valence || valence[l] != 1) continue;
            if (keeps_leaf && keeps_leaf(s.points[l])) continue;
            if (distance(s, j, l) < twig_factor * s.radii[j]) {
                candidates.push_back({distance(s, j, l) / s.radii[j], i});
            }
        }
        if (candidates.empty()) break;
        const SkeletonArc& twig = arcs[std::min_element(candidates.begin(), candidates.end())->arc];
        const int j = valence[twig.nodes.front()] == 1 ? twig.nodes.back() : twig.nodes.front();
        std::vector<bool> removed(s.points.size(), false);
        for (const int v : twig.nodes) removed[v] = v != j;
        s.edges = edges_avoiding(s, removed);
        SKH_ASSERT(skeleton_valences(s)[j] >= 2);
        ++result.n_changes;
    }
    result.skeleton = detail::drop_isolated_nodes(s);
    return result;
}

CleanedSkeleton clear_crowded_samples(const Skeleton& skeleton,
                                      double first_step_factor,
                                      double next_step_factor)
{
    const Skeleton& s = skeleton;
    return delete_near_junctions(
        skeleton,
        [&](int, int v, int last, bool is_first_step) {
            const double k = is_first_step ? first_step_factor : next_step_factor;
            return distance(s, last, v) < k * (s.radii[last] + s.radii[v]);
        },
        [&](int j, int v) { return distance(s, j, v) >= s.radii[j] + s.radii[v]; });
}

CleanedSkeleton enforce_junction_clearance(const Skeleton& skeleton, double clearance)
{
    const Skeleton& s = skeleton;
    return delete_near_junctions(
        skeleton,
        [&](int j, int v, int, bool) { return distance(s, j, v) < clearance * s.radii[j]; },
        [](int, int) { return true; });
}

CleanedSkeleton blunt_tips(const Skeleton& skeleton, double tip_factor)
{
    CleanedSkeleton result;
    Skeleton s = skeleton;
    const std::vector<int> valence = skeleton_valences(s);
    std::vector<bool> removed(s.points.size(), false);
    for (SkeletonArc arc : skeleton_arcs(s)) {
        if (arc.is_cycle()) continue;
        for (int side = 0; side < 2; ++side) {
            if (side == 1) std::reverse(arc.nodes.begin(), arc.nodes.end());
            const std::vector<int>& nodes = arc.nodes;
            const int leaf = nodes.front();
            // An arc between two leaves is blunted from one end only, so that a node stays.
            if (valence[leaf] != 1 || nodes.size() < 3 || removed[leaf] || removed[nodes.back()]) continue;
            const Vec3 ahead = (s.points[leaf] - s.points[nodes[1]]).normalized();
            const Vec3 tip = s.points[leaf] + s.radii[leaf] * ahead;
            size_t cut = 1;
            while (cut + 1 < nodes.size() &&
                   s.radii[nodes[cut]] < tip_factor * (s.points[nodes[cut]] - tip).norm()) {
                ++cut;
            }
            if (cut == 1 || cut + 1 == nodes.size()) continue;
            for (size_t k = 0; k < cut; ++k) removed[nodes[k]] = true;
            ++result.n_changes;
        }
    }
    s.edges = edges_avoiding(s, removed);
    result.skeleton = detail::drop_isolated_nodes(s);
    return result;
}

}  // namespace skelhex
