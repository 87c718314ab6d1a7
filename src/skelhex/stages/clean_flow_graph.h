// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/skeleton_arcs.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/stages/extract_skeleton.h"

namespace skelhex {

/// The clean-up of the mean curvature flow's graph (radii = distance to the surface), so that
/// it has the topology of the shape: twigs and side branches below the extraction's rule
/// pruned, close junctions and split crossings merged, tiny cycles beyond the genus removed, and
/// no more arcs than the surface warrants (WarrantedBranches: the weakest side branches go
/// first). Fills the clean-up counts of `stats`. Deterministic.
Skeleton clean_flow_graph(Skeleton s,
                          const SurfaceIndex& index,
                          int genus,
                          double warranted_arcs,
                          const ExtractSkeletonOptions& options,
                          ExtractSkeletonStats& stats);

/// Keeps the largest connected component (by node count; the first on ties).
Skeleton largest_component(const Skeleton& s);

/// Drops the nodes marked in `remove`, renumbering the others in order, after moving every
/// edge end v to redirect[v] (none when `redirect` is empty); drops duplicate edges and loops.
Skeleton compact(const Skeleton& s,
                 const std::vector<bool>& remove,
                 const std::vector<int>& redirect);

/// The size of every node's neighbourhood: its radius, except at a junction, where it is the
/// largest radius of the nodes reachable within 1.5 times that size (grown to a fixed point).
std::vector<double> node_scales(const Skeleton& s);

/// The nodes of every arc that ends at node j, listed from j (a cycle arc at j gives two).
std::vector<std::vector<int>> arcs_leaving(const std::vector<SkeletonArc>& arcs, int j);

/// What the extraction's rule looks at on a leaf arc from junction j. Its radius: the median
/// over its nodes farther from j than the neighbourhood scale[j] (node_scales: the parent's
/// tube). Its parent's: the inscribed ball at j, which the flow puts in the fork, smaller than
/// the parent's tube, so that a branch near the bound is kept. How far it reaches out of the
/// parent: the arc's length to the leaf, plus the distance from the leaf on along the arc to
/// the surface, less scale[j].
struct SideBranch {
    double radius = 0;
    double parent_radius = 0;
    double protrusion = 0;
};

SideBranch measure_side_branch(const Skeleton& s,
                               const SurfaceIndex& index,
                               const std::vector<double>& scale,
                               const std::vector<int>& path_from_junction);

/// The rule: kept when radius >= side_branch_radius_ratio * parent_radius and protrusion >=
/// side_branch_length_ratio * radius; a thinner branch only when it reaches out at least
/// limb_length_ratio * radius (a limb, not a stub).
bool satisfies_side_branch_rule(const SideBranch& branch, const ExtractSkeletonOptions& options);

}  // namespace skelhex
