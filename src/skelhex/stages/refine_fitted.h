// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/core/progress.h"
#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

class SurfaceIndex;

/// Refinement of a mesh already fitted to a surface: every hex split f x f x f for each factor
/// f of `factors` in turn (2 as gridding splits them), and after each split the new boundary points, which lie on the
/// chords and bilinear patches of the fitted boundary, moved to their closest point of the
/// surface. A fine mesh made so keeps the fit and the quality of the fitted one, where
/// projecting a fine grid from scratch folds many more quads over small features.
struct RefineFittedOptions {
    /// A new boundary point moves at most this fraction of the shortest edge at it (the
    /// pillow layer's thickness, mostly) toward its closest point: where a fitted quad bridges
    /// a crease, the closest point lies in the crease, and going all the way there inverts the
    /// hexes under the point.
    double max_move = 0.5;
    int free_rings = 3;  ///< rings of hexes around the damaged ones whose points are free
    Progress progress = {};   ///< told the hexes made so far, of the final count
};

struct RefinedMesh {
    HexMesh mesh;                 ///< the input's points first (same indices)
    /// Per point: on the boundary of the refined mesh and on the surface (not stopped short).
    std::vector<bool> on_surface;
    /// Per point: within `free_rings` of a hex that the moves left below the input's smallest
    /// scaled Jacobian, so that mending them moves these points only.
    std::vector<bool> is_free;
    /// Per point: a boundary point stopped short of the surface by max_move. The untangler,
    /// whose moves are large, should hold it; the optimiser may move it as an interior point.
    std::vector<bool> stopped_short;
    struct Stats {
        int n_levels = 0;              ///< splits made
        int factor = 1;                ///< their product: the refinement per direction
        int n_moved_points = 0;        ///< new boundary points moved onto the surface
        int n_short_moves = 0;         ///< of them, those stopped short of it by max_move
        double max_move_rel = 0;       ///< the largest distance to the closest point, over the
                                       ///< shortest edge at the point
        int n_inverted = 0;            ///< hexes with a scaled Jacobian <= 0 after the moves
        int n_damaged = 0;             ///< hexes below the input's smallest scaled Jacobian
    } stats;
};

RefinedMesh refine_fitted(const HexMesh& mesh,
                          const SurfaceIndex& index,
                          const std::vector<int>& factors,
                          const RefineFittedOptions& options = {});

/// `levels` splits 2 x 2 x 2.
RefinedMesh refine_fitted(const HexMesh& mesh,
                          const SurfaceIndex& index,
                          int levels,
                          const RefineFittedOptions& options = {});

}  // namespace skelhex
