// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/open_ends.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/prepare_skeleton.h"

namespace skelhex {

struct FitOpenEndsOptions {
    /// The leaf is set back this many cap radii behind the cap's plane, on the line through the
    /// cap's centre along its normal: the length of the terminal prism.
    double setback = 1.0;
    /// and the node before it at least this many cap radii farther back.
    double min_last_slab = 0.5;
    /// A leaf meets an open end when it lies behind the cap's plane by at most max_leaf_depth
    /// cap radii (or ahead of it by a quarter radius), within max_leaf_offset radii of the
    /// line through the centre along the normal: the preparation shortens a branch that ends
    /// at a flat cap, whose nodes near it have small spheres (the internal-carotid tree's
    /// thinnest leaf comes out 4 radii behind its cap).
    double max_leaf_depth = 6.0;
    double max_leaf_offset = 1.5;
    /// A leaf this near behind a cap (within max_kept_depth cap radii behind the plane, or a
    /// quarter ahead, and max_kept_offset off the axis) ends the branch there, and the
    /// preparation keeps it even when it is near its junction.
    double max_kept_depth = 2.0;
    double max_kept_offset = 0.5;
};

/// Whether `p` lies in the cylinder behind the cap of `end`: at most `max_depth` cap radii behind
/// its plane (or a quarter radius ahead), within `max_offset` radii of its axis.
bool lies_behind_cap(const Vec3& p, const OpenEnd& end, double max_depth, double max_offset);

struct FittedOpenEnds {
    Skeleton skeleton;  ///< the nodes between each cap and its set-back leaf removed
    /// One per open end met by a leaf, in the order of the ends: the leaf and its cap's plane.
    std::vector<FlatEnd> flat_ends;
    std::vector<int> end_of_flat_end;  ///< per flat end, its index into the open ends
    struct Stats {
        int n_ends = 0;           ///< open ends asked
        int n_met = 0;            ///< met by a leaf
        int n_nodes_removed = 0;  ///< between the caps and their leaves
    } stats;
};

/// The skeleton with each open end's leaf (OpenEnd::leaf, when it is a leaf of this skeleton
/// within a cap radius of the centre) moved back along the cap's normal to `depth` cap radii
/// behind the plane when it lies nearer or beyond: a leaf on its cap counts as outside the
/// surface, and the preparation would move it to a medial point, which on a short branch can
/// fall within the junction's sphere and drop the branch as a twig (the VMTK centerlines' tubes
/// cut open lost an outlet so).
Skeleton inset_open_end_leaves(Skeleton skeleton, const std::vector<OpenEnd>& ends, double depth = 0.25);

/// prepare_skeleton for a surface open at `ends`: their leaves inset behind the caps
/// (inset_open_end_leaves), and a leaf close behind a cap (max_kept_depth, max_kept_offset)
/// kept as the end of its branch, never removed as a twig. No ends: prepare_skeleton itself.
PreparedSkeleton prepare_skeleton_for_open_ends(const Skeleton& skeleton,
                                                const SurfaceIndex& index,
                                                const PrepareSkeletonOptions& options,
                                                const std::vector<OpenEnd>& ends,
                                                const FitOpenEndsOptions& fit = {});

/// The prepared skeleton's leaves at the open ends moved where the terminal prism of each can
/// end in its cap's plane: every node of the leaf's branch less than setback + min_last_slab
/// cap radii behind the plane goes, and the leaf is put back at setback radii behind the
/// centre (nearer, half the depth of the branch's first junction, when the branch is that
/// short), with the radius of the node before it. An end that no leaf meets stays unmet.
FittedOpenEnds fit_open_ends(const Skeleton& prepared,
                             const std::vector<OpenEnd>& ends,
                             const FitOpenEndsOptions& options = {});

}  // namespace skelhex
