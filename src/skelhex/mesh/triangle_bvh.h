// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "skelhex/core/types.h"

namespace skelhex {

/// A triangle of a TriangleBvh: its corners and the caller's id for it.
struct BvhTriangle {
    std::array<Vec3, 3> corners;
    int id = no_index;
};

/// The closest point of a TriangleBvh to a query point.
struct BvhHit {
    Vec3 point = Vec3::Zero();
    double squared_distance = INFINITY;
    int id = no_index;  ///< of the triangle the point lies on
};

/// A bounding-volume hierarchy of boxes over triangles, for closest-point queries. Queries are
/// deterministic (between triangles at equal distance the first in traversal order wins) and
/// only read, so concurrent queries are safe.
class TriangleBvh {
public:
    TriangleBvh() = default;

    /// The triangles must be non-degenerate and have finite corners.
    explicit TriangleBvh(std::vector<BvhTriangle> triangles);

    /// The closest point to p of all the triangles; the default hit when there is none.
    /// `hint`, the id of a triangle likely near the answer (say, the previous answer of a nearby
    /// query), only bounds the search: the answer is the same, bit for bit, but comes sooner.
    BvhHit closest(const Vec3& p, int hint = no_index) const;

private:
    /// Inner nodes have `count` 0 and children `first` and `first + 1`; leaves hold the
    /// triangles [first, first + count) of `triangles_`.
    struct Node {
        Vec3 lo;
        Vec3 hi;
        int first = 0;
        int count = 0;
    };

    std::vector<Node> nodes_;
    std::vector<BvhTriangle> triangles_;  ///< in leaf order
    std::vector<int> slot_of_id_;         ///< per id, its index in triangles_ (or no_index)
};

}  // namespace skelhex
