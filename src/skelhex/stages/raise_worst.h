// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/core/progress.h"
#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/stages/untangle.h"

namespace skelhex {

struct RaiseWorstOptions {
    double fraction = 0.01;    ///< the worst hexes (at least one) whose neighbourhood moves
    int max_worst = 300;       ///< but at most this many: on a 235 000-hex vessel tree, 1 % of
                               ///< the hexes made one soft minimum over 2 350 of them that took
                               ///< 20-30 s to optimise and raised the minimum less (.606) than
                               ///< the worst 300 did in 1 s (.624)
    int rings = 2;             ///< rings of hexes around them whose points move with them
    int rounds = 3;            ///< each round picks the worst hexes again
    int max_iterations = 100;  ///< L-BFGS iterations per round
    double sharpness = 50;     ///< β of the soft minima, per unit of scaled Jacobian
    double mean_weight = 3;    ///< weight of the mean of the hexes' soft minima against the
                               ///< soft minimum over all of them
    double surface_band = 0.1;  ///< how far the surface points of the worst hexes and of the
                                ///< ring around them may leave the surface (a penalty keeps
                                ///< them near it), as a fraction of their mean edge length
                                ///< (0: they stay on it)
    double min_edge = 0.1;  ///< a penalty keeps every edge above this fraction of the mean edge
                            ///< length at its ends in the input mesh (pushing one already shorter
                            ///< up to it), and above half its length at the start of a round
    double surface_anchor = 0.03;  ///< weight of the squared distance a surface point moves in a
                                   ///< round, in units of its mean edge length: the fit to the
                                   ///< surface is not traded for scaled Jacobian (0: no such term)
    Progress progress = {};  ///< told the energy evaluations so far, of an unknown total
};

struct RaiseWorstStats {
    double min_sj_before = 0;
    double min_sj_after = 0;
    double mean_sj_before = 0;
    double mean_sj_after = 0;
    int n_rounds_kept = 0;   ///< rounds that raised the minimum
    int n_moved_points = 0;  ///< over the kept rounds
};

struct RaiseWorstResult {
    HexMesh mesh;
    RaiseWorstStats stats;
};

/// Raises the smallest scaled Jacobians of a valid `mesh`, keeping its fit to a surface. The
/// points around the worst hexes move together, by L-BFGS on an energy of the scaled Jacobians
/// of every frame (Verdict's 8 corners and centre) of the hexes they touch: minus their soft
/// minimum, minus `mean_weight` times the mean over the hexes of each hex's soft minimum.
/// Where a vertex-by-vertex max-min update is stuck, because raising one hex lowers a
/// neighbour, moving the points together can still raise both. The points flagged
/// `surface.on_surface` move on the tangent plane at their foot on the surface, then back onto
/// it; those of the worst hexes and of the ring around them move in space instead, kept by a
/// penalty within `surface_band` of that plane, and so do those the untangling left off the
/// surface (released), within their distance to it; `surface_anchor` holds every surface point
/// near where the round found it. A round is kept only if it does not lower
/// the minimum over the hexes it moves and raises min + mean_weight * mean, so the minimum of
/// the mesh never falls.
/// \param is_locked one per point; locked points do not move.
/// \param surface `closest_on_surface` must be set when any point is on the surface.
RaiseWorstResult raise_worst(const HexMesh& mesh,
                             const std::vector<bool>& is_locked,
                             const SurfaceAttraction& surface,
                             const RaiseWorstOptions& options = {});

}  // namespace skelhex
