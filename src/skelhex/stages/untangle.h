// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <vector>

#include "skelhex/core/progress.h"
#include "skelhex/core/types.h"
#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

/// The untangler (docs/design.md; replaces the paper's edge-cone rectification): moves the free
/// points of a hex mesh until every hex has a positive scaled Jacobian, by minimising the
/// foldover-free regularised Winslow-type energy of Garanzha et al. 2021 on the 8 corner frames
/// (and the centre frame) of every hex with L-BFGS under a decreasing regulariser ε; then smooths
/// at ε ≈ 0 and raises the minimum scaled Jacobian of the worst hexes by local vertex moves.

/// The closest point of the target surface to a query point, and the surface normal there.
struct UntangleSurfacePoint {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();  ///< any length (normalised here); zero: use the query direction
};

/// Boundary attraction (docs/design.md): the points flagged `on_surface` (and not locked)
/// move freely but are pulled to a surface S by
/// `w Σ ((x − π)·n)² / h² + w_t Σ |x − π|² / h²`, where π and n are the closest point and normal
/// that `closest_on_surface(x)` returns, refreshed once per outer iteration, and h is the target
/// size of the point. When the returned normal is zero, n is the direction x − π, or, when x is
/// on S already, the area-weighted normal of the hex mesh's boundary quads at the point.
struct SurfaceAttraction {
    std::function<UntangleSurfacePoint(const Vec3&)> closest_on_surface;  ///< must be deterministic
    std::vector<bool> on_surface;  ///< one per point; empty means "no point"
    /// Points of S the boundary must keep covering (UntangleOptions::polish_coverage); empty:
    /// none.
    std::vector<Vec3> coverage_samples;
};

/// Parameters of untangle(). Lengths are relative to the per-point target size h.
struct UntangleOptions {
    int max_outer_iterations = 100;  ///< ε updates of the untangling phase
    double initial_epsilon = 1;      ///< ε of the first one (a tenth without any anchor)
    int stall_iterations = 20;       ///< surface mode: or once the count of inverted hexes has
                                     ///< not fallen below its lowest for this many outer
                                     ///< iterations (a release round follows),
    int slow_iterations = 20;        ///< or once it has fallen by less than slow_gain over this
    double slow_gain = 0.1;          ///< many, while at least slow_min_inverted hexes are
    int slow_min_inverted = 10;      ///< inverted (held points that cannot untangle them)
    int max_lbfgs_iterations = 300;  ///< L-BFGS iterations per outer iteration
    double theta = 0.5;              ///< shape (0) vs volume (1) balance of the energy
    double min_sj_target = 0.0;      ///< untangling ends once every hex has scaled Jacobian above
    bool use_centre_frame = true;    ///< put Verdict's centre frame in the energy as a 9th corner
    double gradient_tol = 1e-3;      ///< an L-BFGS run ends when the RMS gradient (per free
                                     ///< coordinate, in units of 1/h) falls below this,
    double energy_tol = 1e-5;        ///< or when the energy fell by less than this fraction per
                                     ///< iteration over the last 10 iterations
    int smooth_iterations = 1;       ///< outer iterations at ε = 1e-10 after untangling
    int polish_all_sweeps = 2;       ///< sweeps of the local max-min scaled Jacobian vertex update
                                     ///< over every hex, then
    int polish_mean_sweeps = 10;     ///< sweeps over every hex of a local update that raises the
                                     ///< sum of the scaled Jacobians (not below their minimum), then
    int polish_iterations = 8;       ///< sweeps of it over the worst hexes (raises the minimum)
    double polish_fraction = 0.01;   ///< fraction of the hexes, worst first, whose free points a
                                     ///< sweep moves (at least one hex)
    double polish_min_edge = 0.25;   ///< no polish move of a point whose hexes are all valid
                                     ///< shortens an edge below this fraction of the target size
                                     ///< (mean of its two ends); the scaled Jacobian does not see
                                     ///< an edge collapse. 0: no such limit
    double polish_coverage = 0.015;  ///< surface mode: no polish move of a surface point takes a
                                     ///< coverage sample farther from the boundary quad closest
                                     ///< to it when the polish starts than it was then, or than
                                     ///< this fraction of the samples' bbox diagonal, whichever
                                     ///< is larger: the polish keeps the fit the projection
                                     ///< made (tips, ridges). Negative: no such limit
    double surface_normal_weight = 100;  ///< w of SurfaceAttraction
    double surface_tangent_weight = 1;   ///< w_t of SurfaceAttraction
    int release_rounds = 3;  ///< surface mode: the on-surface points start held on S; each
                             ///< round releases those near the hexes still inverted (2, 4, 8 rings)
    double release_below_sj = 0.2;  ///< surface mode: a valid result whose minimum scaled Jacobian
                                    ///< is below this gets one more run with the surface points
                                    ///< near its poor hexes released (kept if the minimum rises)
    bool final_projection = true;  ///< surface mode, when the releases fail and every on-surface
                                   ///< point was freed: snap them onto S and re-run with them held
                                   ///< (kept unless it leaves more hexes inverted)
    Progress progress = {};  ///< told the energy evaluations so far, of an unknown total
};

/// What untangle() did. A hex is inverted when its scaled Jacobian is <= 0.
struct UntangleStats {
    int n_outer_iterations = 0;      ///< ε updates of the untangling phase
    int n_smooth_iterations = 0;     ///< outer iterations at ε = 1e-10
    int n_lbfgs_iterations = 0;      ///< over all L-BFGS runs
    int n_evaluations = 0;           ///< energy + gradient evaluations
    int n_line_search_failures = 0;  ///< L-BFGS runs ended by a line-search exception
    int n_polish_moves = 0;          ///< accepted local vertex moves
    int n_inverted_before = 0;
    int n_inverted_after = 0;
    double min_sj_before = 0;
    double min_sj_untangled = 0;  ///< after the untangling phase, before smoothing and polish
    double min_sj_after = 0;
    double mean_sj_after = 0;
    double max_surface_distance_rel = 0;  ///< surface mode: max |x − π| / h over on-surface points
    int n_released_points = 0;  ///< surface mode: on-surface points not held on S in the result
    double seconds = 0;
};

/// The optimised mesh (same connectivity as the input) and the statistics.
struct UntangleResult {
    HexMesh mesh;
    UntangleStats stats;
};

/// Untangles and optimises `mesh` with the boundary held by `is_locked` (locked points do not
/// move, e.g. the projected and pillowed boundary).
/// \param is_locked one per point.
/// \param target_size one per point, > 0: the reference edge length h_c of every corner frame
/// whose origin is that point, so that grading survives (docs/design.md); the centre frame uses
/// the mean over the hex.
UntangleResult untangle(const HexMesh& mesh,
                        const std::vector<bool>& is_locked,
                        const std::vector<double>& target_size,
                        const UntangleOptions& options = {});

/// As above, with the points flagged in `surface.on_surface` kept on a surface: held on it
/// (sliding in the polish) first, then released near the hexes that stay inverted, where the
/// attraction pulls them back toward it. The runs after the first move only the points near
/// the released ones.
UntangleResult untangle(const HexMesh& mesh,
                        const std::vector<bool>& is_locked,
                        const std::vector<double>& target_size,
                        const SurfaceAttraction& surface,
                        const UntangleOptions& options = {});

namespace detail {

/// The untangling energy (docs/design.md) over all frames of all hexes (no surface term), its
/// gradient with respect to every point coordinate (x0, y0, z0, x1, ...) and the smallest
/// normalised frame determinant. Exposed for the finite-difference test.
struct UntangleEnergy {
    double energy = 0;
    std::vector<double> gradient;
    double min_det = 0;
};

UntangleEnergy untangle_energy(const HexMesh& mesh,
                               const std::vector<double>& target_size,
                               double epsilon,
                               const UntangleOptions& options = {});

}  // namespace detail

}  // namespace skelhex
