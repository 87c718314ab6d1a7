// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/quality/hex_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skelhex {
namespace {

// Verdict's threshold on squared lengths, relative to the squared bbox diagonal of the hex.
constexpr double null_length_sq_rel = 2.2204460492503131e-15;

// Frame i of Verdict's: 0 the centre (principal axes), c + 1 the three edges leaving corner c.
std::array<Vec3, 3> jacobian_frame(const std::array<Vec3, 8>& p, int i)
{
    if (i == 0) {
        return {(p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]),
                (p[2] - p[0]) + (p[3] - p[1]) + (p[6] - p[4]) + (p[7] - p[5]),
                (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3])};
    }
    const auto& f = hex_corner_frames[i - 1];
    return {p[f[1]] - p[f[0]], p[f[2]] - p[f[0]], p[f[3]] - p[f[0]]};
}

// Adds the frames in the mask to the bound.
void add_frames(const std::array<Vec3, 8>& p, unsigned mask, FramesBound& bound)
{
    for (int i = 0; i < 9; ++i) {
        if (!(mask >> i & 1)) continue;
        const auto [a, b, c] = jacobian_frame(p, i);
        const double la = a.squaredNorm(), lb = b.squaredNorm(), lc = c.squaredNorm();
        bound.min_length_sq = std::min({bound.min_length_sq, la, lb, lc});
        bound.max_length_sq = std::max({bound.max_length_sq, la, lb, lc});
        bound.length_sq_sum += la + lb + lc;
        bound.min_sj = std::min(bound.min_sj, a.dot(b.cross(c)) / std::sqrt(la * lb * lc));
    }
}

}  // namespace

HexJacobian scaled_jacobian(const std::array<Vec3, 8>& p)
{
    return scaled_jacobian(p, all_frames, {});
}

FramesBound frames_bound(const std::array<Vec3, 8>& p, unsigned frames)
{
    FramesBound bound;
    add_frames(p, frames, bound);
    return bound;
}

HexJacobian scaled_jacobian(const std::array<Vec3, 8>& p, unsigned frames,
                            const FramesBound& others)
{
    FramesBound bound = others;
    add_frames(p, frames, bound);
    // The 9 frames hold every edge, and any two corners are at most 3 edges apart, so the
    // squared bbox diagonal is at most 27 times the longest edge's: far above Verdict's
    // threshold, as almost always, the bbox need not be computed. (A non-finite corner makes
    // the sum non-finite.)
    if (std::isfinite(bound.length_sq_sum) &&
        bound.min_length_sq > 28 * null_length_sq_rel * bound.max_length_sq) {
        return {std::isfinite(bound.min_sj) ? bound.min_sj : 0, false};
    }
    Vec3 lo = p[0], hi = p[0];
    for (const Vec3& q : p) {
        if (!q.allFinite()) return {0, true};
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    HexJacobian result{bound.min_sj, bound.min_length_sq <= null_length_sq_rel * (hi - lo).squaredNorm()};
    if (result.is_degenerate || !std::isfinite(result.scaled)) result.scaled = 0;
    return result;
}

std::vector<double> scaled_jacobians(const HexMesh& mesh)
{
    std::vector<double> sj(mesh.hexes.size());
    for (size_t h = 0; h < mesh.hexes.size(); ++h) {
        std::array<Vec3, 8> p;
        for (int i = 0; i < 8; ++i) p[i] = mesh.points[mesh.hexes[h][i]];
        sj[h] = scaled_jacobian(p).scaled;
    }
    return sj;
}

}  // namespace skelhex
