// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <array>

#include "skelhex/core/types.h"

// Closest points on segments and triangles, inline for the inner loops that call them (the
// TriangleBvh's traversal, the polish's coverage check).

namespace skelhex::geometry {

/// n / d for 0 <= n <= d, and 0 when d is 0, which rounding can give at a corner.
inline double fraction(double n, double d)
{
    return d > 0 ? n / d : 0.0;
}

inline Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    return a + std::clamp(fraction(ab.dot(p - a), ab.squaredNorm()), 0.0, 1.0) * ab;
}

/// The point of triangle abc closest to p. The signs of a few dot products tell which Voronoi
/// region of the triangle (a corner, an edge or the face) holds p; see Ericson, Real-Time
/// Collision Detection, 5.1.5.
[[gnu::always_inline]] inline Vec3 closest_on_triangle(const Vec3& p, const Vec3& a,
                                                     const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a;
    const Vec3 ac = c - a;
    const Vec3 ap = p - a;
    const double ab_ap = ab.dot(ap);
    const double ac_ap = ac.dot(ap);
    if (ab_ap <= 0 && ac_ap <= 0) return a;

    const Vec3 bp = p - b;
    const double ab_bp = ab.dot(bp);
    const double ac_bp = ac.dot(bp);
    if (ab_bp >= 0 && ac_bp <= ab_bp) return b;

    const Vec3 cp = p - c;
    const double ab_cp = ab.dot(cp);
    const double ac_cp = ac.dot(cp);
    if (ac_cp >= 0 && ab_cp <= ac_cp) return c;

    // The barycentric coordinates of the projection of p into the plane, times |ab x ac|^2: a
    // non-positive one puts p outside the edge opposite its corner.
    const double wc = ab_ap * ac_bp - ab_bp * ac_ap;
    if (wc <= 0 && ab_ap >= 0 && ab_bp <= 0) return a + fraction(ab_ap, ab_ap - ab_bp) * ab;

    const double wb = ab_cp * ac_ap - ab_ap * ac_cp;
    if (wb <= 0 && ac_ap >= 0 && ac_cp <= 0) return a + fraction(ac_ap, ac_ap - ac_cp) * ac;

    const double wa = ab_bp * ac_cp - ab_cp * ac_bp;
    const double bc_bp = ac_bp - ab_bp;  // (c - b).(p - b)
    const double cb_cp = ab_cp - ac_cp;  // (b - c).(p - c)
    if (wa <= 0 && bc_bp >= 0 && cb_cp >= 0) {
        return b + fraction(bc_bp, bc_bp + cb_cp) * (c - b);
    }

    const double sum = wa + wb + wc;
    if (!(sum > 0)) {
        // Rounding on a sliver triangle left no region: its closest point is on an edge.
        const std::array<Vec3, 3> on_edge = {
            closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)};
        return *std::min_element(on_edge.begin(), on_edge.end(), [&](const Vec3& s, const Vec3& t) {
            return (s - p).squaredNorm() < (t - p).squaredNorm();
        });
    }
    return a + (wb / sum) * ab + (wc / sum) * ac;
}

}  // namespace skelhex::geometry
