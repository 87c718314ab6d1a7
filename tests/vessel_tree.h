// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

#include "skelhex/mesh/skeleton.h"

namespace skelhex::test {

/// What a generated vessel tree looks like: a trunk that branches again and again, each branch
/// point splitting a vessel into two (sometimes three) whose radii follow Murray's law (the
/// cube of the parent's radius is the sum of the children's cubes), at 30 to 90 degrees from the
/// parent, until the tree has its leaves. Some branch points come closer to the one before them
/// than the parent's radius, as in real vessel trees, and no two branches that do not meet come
/// near each other, so the union of the tubes has no loop the skeleton lacks.
struct VesselTreeOptions {
    int min_leaves = 100;
    int max_leaves = 300;            ///< the tree grows leaves in [min_leaves, max_leaves]
    double trunk_radius = 1;
    double min_angle_deg = 30;
    double max_angle_deg = 90;
    double trifurcation_rate = 0.08;  ///< of the branch points
    double close_rate = 0.12;  ///< of the branches: shorter than their parent's radius, then branching
    double node_spacing = 0.5;  ///< skeleton nodes this many radii apart along a branch
    std::uint64_t seed = 1;
};

/// A tree as VesselTreeOptions says, its nodes carrying the tube radii: deterministic in the seed.
Skeleton vessel_tree(const VesselTreeOptions& options);

}  // namespace skelhex::test
