// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "skelhex/mesh/skeleton.h"
#include "skelhex/stages/build_tubular_structure.h"

namespace skelhex {

/// Closes every tube that ends at a leaf with a terminal cube (paper Sec. 3): one hex on the
/// leaf section, whose far quad is a smaller copy of the section moved forward along the arc,
/// well inside the leaf's maximal sphere. Its points are projected from the leaf, so the
/// cap reaches the tip of the limb instead of leaving it uncovered. The cube beyond the first
/// node of an arc has slab -1, the one beyond the last node (node m) has slab m.
///
/// The cube of a leaf in `flat_ends` is a prism instead: its far quad is the leaf section moved
/// along the plane's normal into the plane, the cap of an open end. Its far points are
/// projected from the plane's centre, half-way back to the leaf, so that the rays of its sides
/// run across the tube and meet the wall before the plane.
TubularStructure add_terminal_cubes(TubularStructure structure,
                                    const Skeleton& skeleton,
                                    const std::vector<FlatEnd>& flat_ends = {});

}  // namespace skelhex
