// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/skeleton.h"
#include "skelhex/stages/build_tubular_structure.h"

namespace skelhex {

/// Which pattern of paper Fig. 7 a cone gets.
enum class ConeKind {
    one_to_two,  ///< 1 x 1 -> 2 x 2: the cone nearer the leaf when a branch has two
    two_to_four  ///< 2 x 2 -> 4 x 4: a branch's only cone, or the one nearer the junction
};

/// A tube slab where the section resolution changes (paper Sec. 5.1).
struct Cone {
    int arc = 0;
    int slab = 0;             ///< the cone hex: between arc nodes slab and slab + 1
    double ratio = 0;         ///< larger over smaller area of the far section faces of its neighbours
    bool base_at_end = true;  ///< the base (fine side) faces slab + 1, else slab - 1
    ConeKind kind = ConeKind::two_to_four;
};

struct ConeDetectionOptions {
    double min_ratio = 4;         ///< a slab is a cone above this area ratio
    int max_cones_per_branch = 2;  ///< the best-ranked candidates kept per terminal branch
    /// Slabs between two cones of a branch at least: closer ones would measure the same taper
    /// (their node windows s - 1 .. s + 2 overlap) and scale it twice.
    int min_separation = 3;
    /// No cone where the limb widens again beyond it to more than this times its thin section,
    /// in area (a head on a neck): the coarse sections would have to span the head, whose cells
    /// are then sqrt(max_regrowth) times as long as at the neck, and they bridge the shape the
    /// limb ends in. The bound trades hexes for distance; no geometric argument fixes it. It
    /// lies between the regrowth of the shared models' limbs (1.0 to 2.3) and DINOPET's head on
    /// its neck (3.0, whose coarse head came out 3.7 % of the diagonal off the surface). On
    /// generated heads on necks (ResolutionScaling tests) the cone's cost grows smoothly: the
    /// Hausdorff distance is 1.5 % with it at 1.5 and 1.7 % at 2.25, and at 6, 2.2 % with it
    /// against 1.3 % without (about 1.1 % without at 1.5 and 2.5).
    double max_regrowth = 2.5;
};

/// Area of the tube section at every arc node: per arc, nodes 0 .. m (m + 1 nodes); the sum of
/// the section faces of the slab's hexes (any level of gridding). Rings and arcs without tube
/// hexes get an empty list.
std::vector<std::vector<double>> section_areas(const TubularStructure& structure);

/// The cones of the structure built from `skeleton`: tube slab s of a terminal branch (an arc
/// with a leaf end) is a candidate when the far section faces of slabs s - 1 and s + 1 (the
/// sections at nodes s - 1 and s + 2) differ in area by more than min_ratio; per branch the
/// candidates of largest ratio are kept greedily, at most max_cones_per_branch and at least
/// min_separation slabs apart, ordered by arc then slab. A slab is no candidate when a section
/// on its thin side is more than max_regrowth times the thinner of the two.
std::vector<Cone> detect_cones(const TubularStructure& structure,
                               const Skeleton& skeleton,
                               const ConeDetectionOptions& options = {});

}  // namespace skelhex
