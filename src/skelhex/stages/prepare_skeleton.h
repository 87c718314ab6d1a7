// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "skelhex/mesh/skeleton.h"

namespace skelhex {

class SurfaceIndex;

/// Turns a user's (or an extracted) curve-skeleton into one the tubular structure can be built on:
/// radii estimated where missing, nodes outside the surface moved inside, clean-up of junctions and
/// twigs (docs/design.md, "Skeleton clean-up"), then the paper's resampling (Sec. 4). Steps, in
/// order: radii (distance to the surface), move_nodes_inside, merge_close_junctions and
/// remove_twigs to a common fixed point, clear_crowded_samples, resample_skeleton, new samples
/// moved inside, enforce_junction_clearance (stages/clean_skeleton.h and friends).
struct PrepareSkeletonOptions {
    bool recompute_radii = false;  ///< estimate every radius, ignoring those of the file
    double recentre_factor = 0.5;  ///< inside nodes this off-centre are re-centred (0: never);
                                   ///< see move_nodes_inside
    double merge_factor = 1.0;     ///< junctions closer than factor * (r_a + r_b) are merged
    double twig_factor = 1.0;      ///< a leaf closer than factor * r_j to its junction j is dropped
    double tip_factor = 0.25;      ///< pointed tips are cut back to a node this thick (blunt_tips)
    double crowd_first_factor = 0.85;  ///< k of the first step of clear_crowded_samples
    double crowd_next_factor = 0.5;    ///< k of the next steps of clear_crowded_samples
    double clearance = 1.15;  ///< first sample of an arc at least clearance * r_junction away
    bool clean = true;        ///< run the clean-up operators (merge, twigs, crowds)
    bool resample = true;     ///< the paper's recursive half-way resampling
};

/// What each step did, for the log and the report.
struct PrepareSkeletonStats {
    int n_radii_estimated = 0;
    int n_nodes_moved_inside = 0;  ///< input nodes outside the surface moved to a medial point
    int n_nodes_dropped = 0;       ///< input nodes outside that could not be moved: removed
    int n_nodes_recentred = 0;     ///< input nodes inside but off-centre moved to the middle
    int n_junctions_merged = 0;
    int n_merges_refused = 0;  ///< merges that would have collapsed a cycle
    int n_twigs_removed = 0;
    int n_tips_blunted = 0;
    int n_samples_cleared = 0;       ///< crowded samples near junctions removed
    int n_samples_moved_inside = 0;  ///< resampled nodes outside the surface moved inside
    int n_samples_dropped = 0;       ///< resampled nodes outside that could not be moved
    int n_clearance_removed = 0;     ///< samples inside clearance * r_junction removed
    int n_nodes_before = 0;
    int n_nodes_after = 0;
    int n_leaves_before = 0;
    int n_leaves_after = 0;
    int n_cycles = 0;  ///< independent cycles, the same before and after
};

struct PreparedSkeleton {
    Skeleton skeleton;  ///< every node inside the surface, every radius positive
    PrepareSkeletonStats stats;
    std::vector<std::string> warnings;
};

/// Runs the whole skeleton stage. The input must pass check_skeleton (else InputError, as when
/// a node outside the surface can be neither moved inside nor dropped). Deterministic. Leaves
/// for which `keeps_leaf` is true are never removed as twigs: those that end a branch at an
/// open end (prepare_skeleton_for_open_ends asks it), short where an extraction's junction lies near an outlet.
PreparedSkeleton prepare_skeleton(const Skeleton& skeleton,
                                  const SurfaceIndex& surface,
                                  const PrepareSkeletonOptions& options = {},
                                  const std::function<bool(const Vec3& leaf)>& keeps_leaf = {});

}  // namespace skelhex
