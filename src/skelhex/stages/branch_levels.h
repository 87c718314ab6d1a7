// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/detect_cones.h"

namespace skelhex {

struct BranchLevelOptions {
    /// Cells across a section per unit of its coarse side over the cell size: the coarse
    /// section (corners at 0.8 of the radius) grows by about this much when projected onto the
    /// surface (measured on tubes of radius 1 and 4).
    double width_scale = 1.3;
    /// Cells across at least, in cells of the size asked (a thinner section gets this many).
    double min_cells = 2;
    /// Levels of the fitted structure in min_level .. max_level. Sections of 1 x 1 cells fit
    /// the surface poorly, and sections finer than the default's 4 x 4 fold quads when
    /// projected (DINOPET with its trunk at 8 x 8: min SJ .11, 8.5 % of the diagonal off).
    int min_level = 1;
    int max_level = 2;
    /// Slabs between two cones of an arc at least, so that a template never borders another.
    int min_separation = 3;
};

/// Levels of a coarse structure (level 0) for an even cell size: each coarse hex wishes the
/// level whose 2^level cells across its section (a block hex: its mean edge) are nearest
/// `cell_size`, clamped to the options' range. The levels are the least that reach every wish
/// with the paper's rules: equal across regular faces (a block and the ends of its arcs), a
/// change of one per cone, cones on tube slabs with a regular slab on either side. `cones` are
/// what grade_structure needs to make exactly these levels.
struct BranchLevels {
    std::vector<int> wished;  ///< per coarse hex
    std::vector<int> levels;  ///< per coarse hex (a cone: the level of its tip)
    std::vector<Cone> cones;
    int max_level = 0;
};

BranchLevels branch_levels(const TubularStructure& coarse, double cell_size,
                           const BranchLevelOptions& options = {});

/// The refinement of the fitted mesh and its branch levels for a final edge length: among
/// factors 1 .. max_refinement, the one whose cells come nearest the length: per coarse hex
/// weighted by its final hexes, how far (in |ln|) its cells across are beyond `tolerance` of
/// the length, plus spread_weight times that distance, plus fit_weight per unit of ln that the
/// fitted mesh is finer than `reference_fitted_hexes` (fitting finer grids folds more quads
/// over small features). Sections too thin for min_cells of the length wish min_cells and count
/// thin_weight times as much.
struct BranchSize {
    int refinement = 1;
    BranchLevels levels;
    double cost = 0;
};

struct BranchSizeOptions {
    BranchLevelOptions levels;
    int max_refinement = 4;
    double tolerance = 0.35;     ///< ln of sqrt(2): what rounding to a level costs at most
    double spread_weight = 0.1;
    double thin_weight = 0.3;
    double fit_weight = 0.2;
    double reference_fitted_hexes = 0;  ///< 0: 64 per coarse hex (level 2 everywhere)
};

BranchSize choose_branch_size(const TubularStructure& coarse, double edge_length,
                              const BranchSizeOptions& options = {});

}  // namespace skelhex
