// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/fit_open_ends.h"

#include <algorithm>
#include <limits>

#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {
namespace {

/// The nodes of the branch that ends at `leaf`, from it inward, up to and with the first node
/// that is not of valence 2 or is pinned, and before any removed node.
std::vector<int> branch_from(int leaf,
                             const std::vector<std::vector<int>>& adjacency,
                             const std::vector<bool>& removed,
                             const std::vector<bool>& pinned)
{
    std::vector<int> path{leaf};
    int previous = no_index;
    int node = leaf;
    while (true) {
        int next = no_index;
        for (int n : adjacency[node]) {
            if (n != previous) next = n;
        }
        if (next == no_index || removed[next] || std::find(path.begin(), path.end(), next) != path.end())
            break;
        path.push_back(next);
        if (adjacency[next].size() != 2 || pinned[next]) break;
        previous = node;
        node = next;
    }
    return path;
}

/// The leaf nearest the end's centre among those in the cylinder behind its cap that the
/// options allow.
int leaf_meeting(const Skeleton& s,
                 const std::vector<std::vector<int>>& adjacency,
                 const OpenEnd& end,
                 const std::vector<bool>& taken,
                 const FitOpenEndsOptions& options)
{
    int best = no_index;
    double nearest = std::numeric_limits<double>::infinity();
    for (int v = 0; v < static_cast<int>(s.points.size()); ++v) {
        if (adjacency[v].size() != 1 || taken[v]) continue;
        if (!lies_behind_cap(s.points[v], end, options.max_leaf_depth, options.max_leaf_offset)) continue;
        const double d = (end.centre - s.points[v]).norm();
        if (d < nearest) nearest = d, best = v;
    }
    return best;
}

}  // namespace

bool lies_behind_cap(const Vec3& p, const OpenEnd& end, double max_depth, double max_offset)
{
    const Vec3 d = end.centre - p;
    const double depth = d.dot(end.normal);
    const double offset = (d - depth * end.normal).norm();
    return depth >= -0.25 * end.radius && depth <= max_depth * end.radius && offset <= max_offset * end.radius;
}

Skeleton inset_open_end_leaves(Skeleton skeleton, const std::vector<OpenEnd>& ends, double depth)
{
    const std::vector<int> valence = skeleton_valences(skeleton);
    for (const OpenEnd& end : ends) {
        if (end.leaf < 0 || end.leaf >= static_cast<int>(skeleton.points.size()) || valence[end.leaf] != 1) continue;
        Vec3& p = skeleton.points[end.leaf];
        if ((p - end.centre).norm() > end.radius) continue;
        const double behind = (end.centre - p).dot(end.normal);
        if (behind < depth * end.radius) p -= (depth * end.radius - behind) * end.normal;
    }
    return skeleton;
}

PreparedSkeleton prepare_skeleton_for_open_ends(const Skeleton& skeleton,
                                                const SurfaceIndex& index,
                                                const PrepareSkeletonOptions& options,
                                                const std::vector<OpenEnd>& ends,
                                                const FitOpenEndsOptions& fit)
{
    if (ends.empty()) return prepare_skeleton(skeleton, index, options);
    const auto ends_a_branch = [&](const Vec3& leaf) {
        return std::any_of(ends.begin(), ends.end(), [&](const OpenEnd& end) {
            return lies_behind_cap(leaf, end, fit.max_kept_depth, fit.max_kept_offset);
        });
    };
    return prepare_skeleton(inset_open_end_leaves(skeleton, ends), index, options, ends_a_branch);
}

FittedOpenEnds fit_open_ends(const Skeleton& prepared, const std::vector<OpenEnd>& ends, const FitOpenEndsOptions& options)
{
    FittedOpenEnds result;
    result.stats.n_ends = static_cast<int>(ends.size());
    const std::vector<std::vector<int>> adjacency = skeleton_adjacency(prepared);
    const int n = static_cast<int>(prepared.points.size());
    std::vector<bool> removed(n, false), taken(n, false), pinned(n, false);
    struct NewLeaf {
        int attach;  ///< node of the prepared skeleton
        Vec3 point;
        double radius;
        int end;
    };
    std::vector<NewLeaf> new_leaves;
    for (int e = 0; e < static_cast<int>(ends.size()); ++e) {
        const OpenEnd& end = ends[e];
        const int leaf = leaf_meeting(prepared, adjacency, end, taken, options);
        if (leaf == no_index) continue;
        const std::vector<int> branch = branch_from(leaf, adjacency, removed, pinned);
        if (branch.size() < 2) continue;
        auto depth = [&](int v) { return (end.centre - prepared.points[v]).dot(end.normal); };
        double setback = options.setback * end.radius;
        std::size_t keep = 0;  // the first node of the branch kept
        while (keep + 1 < branch.size() && depth(branch[keep]) < setback + options.min_last_slab * end.radius) ++keep;
        if (depth(branch[keep]) < setback + options.min_last_slab * end.radius) setback = 0.5 * depth(branch[keep]);
        if (!(setback > 0)) continue;
        taken[leaf] = true;
        for (std::size_t i = 0; i < keep; ++i) removed[branch[i]] = true;
        result.stats.n_nodes_removed += static_cast<int>(keep);
        const int attach = branch[keep];
        pinned[attach] = true;
        new_leaves.push_back({attach, end.centre - setback * end.normal,
                              std::min(prepared.radii[attach], end.radius), e});
    }
    // A kept leaf keeps its place; a removed one is replaced by its set-back leaf, appended.
    std::vector<int> index(n, no_index);
    Skeleton& s = result.skeleton;
    for (int v = 0; v < n; ++v) {
        if (removed[v]) continue;
        index[v] = static_cast<int>(s.points.size());
        s.points.push_back(prepared.points[v]);
        s.radii.push_back(prepared.radii[v]);
    }
    for (const auto& [a, b] : prepared.edges) {
        if (index[a] != no_index && index[b] != no_index) s.edges.push_back({index[a], index[b]});
    }
    for (const NewLeaf& leaf : new_leaves) {
        const int v = static_cast<int>(s.points.size());
        s.points.push_back(leaf.point);
        s.radii.push_back(leaf.radius);
        s.edges.push_back({index[leaf.attach], v});
        const OpenEnd& end = ends[leaf.end];
        result.flat_ends.push_back({.leaf = v, .centre = end.centre, .normal = end.normal});
        result.end_of_flat_end.push_back(leaf.end);
    }
    result.stats.n_met = static_cast<int>(result.flat_ends.size());
    return result;
}

}  // namespace skelhex
