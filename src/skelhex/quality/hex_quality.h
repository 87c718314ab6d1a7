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
    double max_length_sq = 0;         ///< largest squared edge or axis length
    double length_sq_sum = 0;         ///< of the squared lengths: not finite with a corner
};

FramesBound frames_bound(const std::array<Vec3, 8>& p, unsigned frames);

/// scaled_jacobian(p), bit for bit, from the frames in `frames` and the bound of the others:
/// a caller that moves one corner need not recompute the frames that do not contain it.
HexJacobian scaled_jacobian(const std::array<Vec3, 8>& p, unsigned frames,
                            const FramesBound& others);

/// Scaled Jacobian of every hex of a mesh.
std::vector<double> scaled_jacobians(const HexMesh& mesh);

// The pieces of a scaled Jacobian, for optimisers (bits may differ from scaled_jacobian's).

/// Signs of the 8 corners in Verdict's three principal axes (the centre frame).
// clang-format off
constexpr int hex_centre_sign[3][8] = {
    {-1,  1,  1, -1, -1,  1,  1, -1},
    {-1, -1,  1,  1, -1, -1,  1,  1},
    {-1, -1, -1, -1,  1,  1,  1,  1}};
// clang-format on

/// Verdict's principal axis k of a hex: the sum of its four edges along direction k.
inline Vec3 hex_centre_axis(const std::array<Vec3, 8>& p, int k)
{
    if (k == 0) return (p[1] + p[2] + p[5] + p[6]) - (p[0] + p[3] + p[4] + p[7]);
    if (k == 1) return (p[2] + p[3] + p[6] + p[7]) - (p[0] + p[1] + p[4] + p[5]);
    return (p[4] + p[5] + p[6] + p[7]) - (p[0] + p[1] + p[2] + p[3]);
}

/// det[a, b, c] / (|a| |b| |c|) of one frame, 0 when an edge is null; the same bits as the
/// overload with the gradient.
inline double frame_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const double l = std::sqrt(a.squaredNorm() * b.squaredNorm() * c.squaredNorm());
    return l > 0 ? a.dot(b.cross(c)) / l : 0;
}

/// det[a, b, c] / (|a| |b| |c|) and its gradient with respect to a, b, c (null with an edge).
inline double frame_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, Vec3& ga,
                                    Vec3& gb, Vec3& gc)
{
    const double la = a.squaredNorm(), lb = b.squaredNorm(), lc = c.squaredNorm();
    const double l = std::sqrt(la * lb * lc);
    if (!(l > 0)) {
        ga.setZero();
        gb.setZero();
        gc.setZero();
        return 0;
    }
    const Vec3 bc = b.cross(c);
    const double s = a.dot(bc) / l;
    ga = bc / l - s * a / la;
    gb = c.cross(a) / l - s * b / lb;
    gc = a.cross(b) / l - s * c / lc;
    return s;
}

}  // namespace skelhex
