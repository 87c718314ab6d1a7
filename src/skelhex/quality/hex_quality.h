// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

/// Scaled Jacobian of one hex, as Verdict's hex_scaled_jacobian computes it: the minimum over
/// the centre frame (principal axes) and the 8 corner frames of det[a, b, c] / (|a| |b| |c|).
/// One deliberate difference, shared with ../shared/tools/hexcheck: where Verdict returns 1e30
/// for a null edge or axis (squared length <= 2.22e-15 times the squared bbox diagonal of the
/// hex), this returns 0, so that a collapsed hex counts as invalid.
struct HexJacobian {
    double scaled = 0;        ///< in [-1, 1]; 1 for a cube
    bool is_degenerate = false;
};

/// Scaled Jacobian of the hex with corners p (VTK order).
HexJacobian scaled_jacobian(const std::array<Vec3, 8>& p);

/// The 9 frames in a bit mask: bit 0 the centre frame, bit c + 1 the frame of corner c.
constexpr unsigned all_frames = 0x1ff;

/// What some frames of a hex contribute to its scaled Jacobian.
struct FramesBound {
    double min_sj = INFINITY;         ///< smallest det[a, b, c] / (|a| |b| |c|)
    double min_length_sq = INFINITY;  ///< smallest squared edge or axis length
};

FramesBound frames_bound(const std::array<Vec3, 8>& p, unsigned frames);

/// scaled_jacobian(p), bit for bit, from the frames in `frames` and the bound of the others:
/// a caller that moves one corner need not recompute the frames that do not contain it.
HexJacobian scaled_jacobian(const std::array<Vec3, 8>& p, unsigned frames,
                            const FramesBound& others);

/// Scaled Jacobian of every hex of a mesh.
std::vector<double> scaled_jacobians(const HexMesh& mesh);

}  // namespace skelhex
