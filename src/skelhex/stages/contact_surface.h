// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "skelhex/core/types.h"

namespace skelhex {

/// The centre-coned contact surface of a junction (docs/design.md, "The contact surface"): a quad
/// mesh on the unit sphere with exactly one quad per arc direction, the quad containing its
/// direction. Built as the dual of the convex hull of the directions after every hull vertex has
/// been brought to degree 4, then relaxed on the sphere until every quad contains its arc.
struct ContactSurfaceOptions {
    double margin = 0.15;        ///< wanted containment det(c_j, c_j+1, s) of every quad side
    int max_iterations = 2000;   ///< of the containment relaxation
    int n_attempts = 12;         ///< tie-breaking seeds tried, the best kept
    double good_enough = 0.02;   ///< stop trying seeds once the containment exceeds this
    std::uint64_t seed = 1;
};

struct ContactSurface {
    std::vector<Vec3> corners;               ///< unit contact vertices
    std::vector<std::array<int, 4>> quads;   ///< per direction, counter-clockwise seen from outside
    /// min over directions i and quad sides j of det(c_j, c_j+1, s_i); positive when every
    /// direction lies inside its quad.
    double containment = -1;
    bool is_orange = false;  ///< all directions near one great circle: lunes between two poles

    bool contains_all() const { return containment > 0; }
};

/// Builds the contact surface of at least three distinct unit directions. Deterministic.
ContactSurface build_contact_surface(const std::vector<Vec3>& directions,
                                     const ContactSurfaceOptions& options = {});

}  // namespace skelhex
