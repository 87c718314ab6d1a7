// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

/// Computes a curve-skeleton of a closed manifold surface when the user gives none: CGAL's mean
/// curvature flow skeletonization (Tagliasacchi et al. 2012), on a decimated copy when the
/// surface is large, then a clean-up so that the graph has the topology of the shape: one leaf
/// per limb and as many independent cycles as the surface's genus.
struct ExtractSkeletonOptions {
    /// Larger surfaces are decimated first, to about this many triangles or, for a surface
    /// that warrants many branches (WarrantedBranches), to triangles_per_warranted_branch times
    /// their count, but never to more than max_flow_triangles: fewer triangles lose thin branches.
    int max_triangles = 12000;
    double triangles_per_warranted_branch = 100;
    int max_flow_triangles = 150000;
    /// Mean curvature flow: weight of the velocity term (CGAL's quality_speed_tradeoff); lower
    /// converges in fewer iterations, to a less centred skeleton.
    double quality_speed_tradeoff = 0.1;
    /// Mean curvature flow: weight of the attraction to the Voronoi poles (CGAL's
    /// medially_centered_speed_tradeoff); higher is more medial and slower. 0 turns it off.
    double medially_centered_speed_tradeoff = 0.2;
    int max_iterations = 100;             ///< cap on the contraction iterations of the flow
    double area_variation_factor = 1e-4;  ///< flow converged when the area changes by less
                                          ///< than this fraction of the original area
    double twig_factor = 1.0;  ///< a leaf branch shorter than factor * r_junction is dropped
    /// The rule on side branches (leaf arcs): one is kept when its radius is at least
    /// side_branch_radius_ratio times its parent's and it reaches out of its parent at least
    /// side_branch_length_ratio times its radius (SideBranch); smaller ones are pruned, but for
    /// a thinner branch that reaches out limb_length_ratio times its radius: a limb.
    double side_branch_radius_ratio = 0.2;
    double side_branch_length_ratio = 2.0;
    double limb_length_ratio = 4.0;
    /// Arcs beyond warranted_arc_factor times the surface's warranted branches: the weakest
    /// side branches are pruned until there are no more.
    double warranted_arc_factor = 1.0;
    double merge_factor = 1.0;  ///< junctions joined by an arc shorter than factor * max(r_a,
                                ///< r_b) are merged into one (never removing a cycle)
    /// Two junctions joined by several arcs, each a fork opening away from the other (every
    /// other arc leaves at more than 90 degrees from the joining one, their mean direction at
    /// more than about 145), are one crossing of tubes split in two by the flow (the pretzel's
    /// shared node): merged when the arc is shorter than factor * max(r_a, r_b).
    double crossing_factor = 6.0;
    int path_smoothing_rounds = 0;   ///< Laplacian smoothing of the arcs before recentring
    bool recenter_nodes = true;      ///< move nodes to the medial ridge of their normal plane
    bool recenter_junctions = true;  ///< move junctions to where their straight arcs meet
    double max_spacing = 0.5;        ///< nodes at most this fraction of the local radius apart
};

struct ExtractSkeletonStats {
    int n_triangles_used = 0;        ///< triangles of the (decimated) surface given to the flow
    int genus = 0;                   ///< of the input surface, from its Euler characteristic
    int n_iterations = 0;            ///< contraction iterations of the flow
    int n_flow_nodes = 0;            ///< nodes of the raw skeleton of the flow
    double warranted_branches = 0;   ///< of the surface (WarrantedBranches::count)
    int n_twigs_removed = 0;         ///< spurious leaf branches and those below the rule pruned
    int n_branches_over_budget = 0;  ///< side branches pruned beyond the warranted arcs
    int n_junctions_merged = 0;      ///< junction pairs merged into one node
    int n_cycles_removed = 0;        ///< spurious tiny cycles removed (only beyond the genus)
    int n_junctions_recentred = 0;   ///< junctions moved to where their straight arcs meet
    int n_nodes_recentred = 0;       ///< nodes moved onto the medial ridge
    int n_nodes = 0;
    int n_leaves = 0;
    int n_junctions = 0;
    int n_cycles = 0;
    double seconds_decimation = 0;
    double seconds_flow = 0;
    double seconds = 0;
};

struct ExtractedSkeleton {
    Skeleton skeleton;  ///< radii = distance to the surface
    ExtractSkeletonStats stats;
    /// The flow's graph after the clean-up, before path smoothing, recentring and densifying:
    /// what refine_extracted_skeleton starts from.
    Skeleton cleaned;
};

/// Extracts a skeleton. Throws InputError when the surface is not closed and manifold, or when
/// the flow fails. Deterministic.
ExtractedSkeleton extract_skeleton(const TriMesh& surface,
                                   const ExtractSkeletonOptions& options = {});

/// The same with an index of `surface` that the caller has already built.
ExtractedSkeleton extract_skeleton(const TriMesh& surface,
                                   const SurfaceIndex& index,
                                   const ExtractSkeletonOptions& options = {});

/// The last steps of the extraction (path smoothing, recentring, densifying) on the `cleaned`
/// graph of an extract_skeleton result, with other options for them: the flow, the costly
/// part, is not run again. Gives extract_skeleton(surface, index, options).skeleton whenever
/// `options` differs from those of `cleaned` in those steps only.
Skeleton refine_extracted_skeleton(const Skeleton& cleaned,
                                   const SurfaceIndex& index,
                                   const ExtractSkeletonOptions& options);

}  // namespace skelhex
