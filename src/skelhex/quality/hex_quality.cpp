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

// a.squaredNorm() and a.dot(b.cross(c)) in scalars, with Eigen's order of operations (the
// same bits): Eigen's packed dot of a cross product stored just before stalls on the store.
inline double squared_norm(const Vec3& a)
{
    return a.x() * a.x() + a.y() * a.y() + a.z() * a.z();
}

inline double triple_product(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const double x = b.y() * c.z() - b.z() * c.y();
    const double y = b.z() * c.x() - b.x() * c.z();
    const double z = b.x() * c.y() - b.y() * c.x();
    return a.x() * x + a.y() * y + a.z() * z;
}

// Adds the frames in the mask to the bound.
void add_frames(const std::array<Vec3, 8>& p, unsigned mask, FramesBound& bound)
{
    FramesBound b = bound;  // in registers, not through the reference
    for (int i = 0; i < 9; ++i) {
        if (!(mask >> i & 1)) continue;
        const auto [e0, e1, e2] = jacobian_frame(p, i);
        const double l0 = squared_norm(e0), l1 = squared_norm(e1), l2 = squared_norm(e2);
        b.min_length_sq = std::min({b.min_length_sq, l0, l1, l2});
        b.max_length_sq = std::max({b.max_length_sq, l0, l1, l2});
        b.length_sq_sum += l0 + l1 + l2;
        b.min_sj = std::min(b.min_sj, triple_product(e0, e1, e2) / std::sqrt(l0 * l1 * l2));
    }
    bound = b;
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
