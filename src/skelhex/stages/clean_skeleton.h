// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <vector>

#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {

/// The skeleton clean-up operators (docs/design.md, "Skeleton clean-up"; after Usai's SkeletonLab),
/// one function per operator. A junction is a node of valence >= 3. Every operator keeps the graph
/// connected and simple, never changes the number of independent cycles, keeps leaves as leaves
/// (except the twigs it removes) and is idempotent: applied to its own output it changes nothing.
/// Surviving nodes keep their order; removed ones leave no gap.

/// What one operator did.
struct CleanedSkeleton {
    Skeleton skeleton;
    int n_changes = 0;  ///< junction pairs merged, twigs removed or samples deleted
    int n_refused = 0;  ///< changes not made because they would collapse a cycle
};

/// Merging close junctions: two junctions a != b joined by an arc with |p_a - p_b| < merge_factor
/// (r_a + r_b) become one node at the midpoint with radius max(r_a, r_b); the arc's inner samples
/// go, the other arcs of a and b meet at the new node. Repeats to a fixed point, the closest pair
/// (relative to r_a + r_b) first. Refused, as it would collapse a cycle or repeat an edge: an arc
/// from a junction to itself, a pair joined by another arc too, a pair with a common neighbour.
CleanedSkeleton merge_close_junctions(const Skeleton& skeleton, double merge_factor = 1.0);

/// Removing twigs, the leaf case of the merge: drops a spurious twig, an arc from a junction j to a
/// leaf l whose leaf lies inside the junction's sphere scaled by twig_factor (|p_l - p_j| <
/// twig_factor r_j), with its inner samples. j may become a valence-2 node. Repeats to a fixed
/// point, the shortest twig (relative to r_j) first.
/// A leaf for which `keeps_leaf` is true is never a twig.
CleanedSkeleton remove_twigs(const Skeleton& skeleton,
                             double twig_factor = 1.0,
                             const std::function<bool(const Vec3& leaf)>& keeps_leaf = {});

/// Clearing crowded samples: clears the cluster of samples around junctions. Walking along each arc
/// away from each junction j, a sample s is deleted when |p_last - p_s| < k (r_last + r_s), where
/// last is the last node kept (j at first) and k = first_step_factor while last is j,
/// next_step_factor afterwards. The walk ends at the first kept sample whose sphere no longer meets
/// j's sphere (|p_s - p_j| >= r_s + r_j) and never deletes the arc's far end.
CleanedSkeleton clear_crowded_samples(const Skeleton& skeleton,
                                      double first_step_factor = 0.85,
                                      double next_step_factor = 0.5);

/// Junction clearance: the first sample of an arc leaving a junction j lies outside the junction
/// sphere, |p_1 - p_j| >= clearance r_j: closer samples are deleted (the arc's far end never is).
CleanedSkeleton enforce_junction_clearance(const Skeleton& skeleton, double clearance = 1.15);

/// Blunting pointed tips. A skeleton may run into a sharp tip, its radius going to zero at the
/// surface; the paper's resampling then splits without end toward it, and the tubes there are too
/// thin to project. Walking from each leaf l toward its arc's other end, with T = p_l + r_l t the
/// tip (t the arc direction at l): a node u is thick enough when r_u >= tip_factor |p_u - T|. When
/// the leaf's neighbour is not (a round end, whose neighbours are, is left alone), the first node
/// that is becomes the leaf and the samples beyond it go; nothing changes when no node is before
/// the arc's other end. Applied once, before resampling.
CleanedSkeleton blunt_tips(const Skeleton& skeleton, double tip_factor = 0.25);

namespace detail {

/// The skeleton without its nodes of valence 0, the others renumbered in increasing order.
Skeleton drop_isolated_nodes(const Skeleton& skeleton);

/// For each arc, the fewest inner nodes it may have for the graph to stay simple: 2 for an arc
/// from a node to itself or a pure cycle; 1 for an arc that joins the same two nodes as another
/// arc, unless it already is a single edge (then 0: at most one such arc is); else 0.
std::vector<int> arc_min_inner_nodes(const std::vector<SkeletonArc>& arcs);

/// The skeleton whose edges are the consecutive node pairs of `arcs` (points and radii kept).
Skeleton skeleton_from_arcs(const Skeleton& skeleton, const std::vector<SkeletonArc>& arcs);

}  // namespace detail

}  // namespace skelhex
