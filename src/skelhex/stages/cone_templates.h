// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/core/types.h"

namespace skelhex {

/// The all-hex subdivision of one cone hex (paper Sec. 5, Fig. 7): its bottom face 0-1-2-3 (the
/// tip) split k x k, its top face 4-5-6-7 (the base) split 2k x 2k, so the section resolution
/// grows by 4 in area from the tip to the base.
///
/// Each of the k x k columns is one 1 x 1 -> 2 x 2 cell of 9 hexes in two layers: the lower
/// layer doubles the u resolution (a 2D 1 -> 2 transition of 3 quads swept along v), the upper
/// one doubles v (the same transition swept along u, once per u half). The 2D transition splits
/// one side edge of the layer, which parity makes unavoidable, so the side faces of a cell are
/// refined unevenly. Columns are mirrored in a checkerboard (odd i mirrors u, odd j mirrors v),
/// which makes neighbouring columns conform; for even k two templates side by side conform too.
/// The outer side faces are meant as boundary (tube sections are one hex wide before gridding).
struct ConeTemplate {
    std::vector<Vec3> points;
    std::vector<Vec3> uvw;                  ///< per point: its position in the parametric cube
    std::vector<std::array<int, 8>> hexes;  ///< VTK order, positive on a positive input hex
};

/// Subdivides the hex of the given VTK corners (possibly tapered) with a bottom face split
/// tip_cells x tip_cells (>= 1); the points are the trilinear image of the parametric ones, so
/// the bottom and top faces match a regular split of the same corners.
ConeTemplate cone_template(const std::array<Vec3, 8>& corners, int tip_cells);

/// Paper Fig. 7, third pattern: 1 x 1 -> 2 x 2 (9 hexes).
inline ConeTemplate cone_1x1_to_2x2(const std::array<Vec3, 8>& corners) { return cone_template(corners, 1); }

/// Paper Fig. 7, fourth pattern: 2 x 2 -> 4 x 4 (36 hexes).
inline ConeTemplate cone_2x2_to_4x4(const std::array<Vec3, 8>& corners) { return cone_template(corners, 2); }

/// Trilinear map of the parametric cube onto the hex of the given VTK corners.
Vec3 trilinear(const std::array<Vec3, 8>& corners, const Vec3& uvw);

}  // namespace skelhex
