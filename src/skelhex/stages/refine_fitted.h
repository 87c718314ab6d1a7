// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

class SurfaceIndex;

/// Refinement of a mesh already fitted to a surface: every hex split 2 x 2 x 2 (as gridding
/// splits them), `levels` times, and after each split the new boundary points, which lie on the
/// chords and bilinear patches of the fitted boundary, moved to their closest point of the
/// surface. A fine mesh made so keeps the fit and the quality of the fitted one, where
/// projecting a fine grid from scratch folds many more quads over small features.
struct RefineFittedOptions {
    int free_rings = 3;  ///< rings of hexes around the damaged ones whose points are free
};

struct RefinedMesh {
    HexMesh mesh;                 ///< the input's points first (same indices)
    std::vector<bool> on_surface;  ///< per point: on the boundary of the refined mesh
    /// Per point: within `free_rings` of a hex that the moves left below the input's smallest
    /// scaled Jacobian, so that mending them moves these points only.
    std::vector<bool> is_free;
    struct Stats {
        int n_levels = 0;
        int n_moved_points = 0;        ///< new boundary points moved onto the surface
        double max_move_rel = 0;       ///< the largest move over the mean edge length at the point
        int n_inverted = 0;            ///< hexes with a scaled Jacobian <= 0 after the moves
        int n_damaged = 0;             ///< hexes below the input's smallest scaled Jacobian
    } stats;
};

RefinedMesh refine_fitted(const HexMesh& mesh,
                          const SurfaceIndex& index,
                          int levels,
                          const RefineFittedOptions& options = {});

}  // namespace skelhex
