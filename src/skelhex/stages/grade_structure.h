// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/detect_cones.h"

namespace skelhex {

/// What resolution scaling did.
struct GradingStats {
    int n_cones_1x1_to_2x2 = 0;  ///< cones placed whose tip is one cell across
    int n_cones_2x2_to_4x4 = 0;  ///< ... two cells across
    int n_cones_finer = 0;       ///< ... more
    int n_cones_dropped = 0;     ///< detected, but left out to keep every level in 0 .. level
};

/// A structure gridded with resolution scaling (paper Sec. 5): every coarse hex split 2x2x2
/// as many times as its level, cones subdivided with the templates of cone_templates.h.
struct GradedStructure {
    TubularStructure structure;      ///< level = the largest level; labels carry each hex's own
    std::vector<int> coarse_levels;  ///< per coarse hex: its splits (a cone: those of its tip)
    GradingStats stats;
};

/// Grids a coarse structure (level 0) at `level` (>= 0) with the given cones: the levels are
/// the least solution of the split propagation system (split_levels.h; equal levels across
/// regular faces, a cone's base one above its tip) shifted so that the finest elements get
/// `level`; cones that would need a level below 0 are dropped, weakest ratio first. Point
/// origins are interpolated as refine_structure does. Without cones, or on a structure that
/// is already gridded, it is refine_structure.
GradedStructure grade_structure(const TubularStructure& coarse, std::vector<Cone> cones, int level);

}  // namespace skelhex
