// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/core/types.h"

namespace skelhex {

/// Quads with corners on the unit sphere, quad i for direction i, as a junction's block and its
/// contact surface make them: quad i contains direction s when s lies on the inner side of each
/// of its four great-circle sides, det(c_k, c_k+1, s) > 0 for the corners c_k in order.

/// min over directions i and quad sides k of det(c_k, c_k+1, s_i): positive when every quad
/// contains its direction.
double containment(const std::vector<Vec3>& corners,
                   const std::vector<std::array<int, 4>>& quads,
                   const std::vector<Vec3>& directions);

struct ContainmentRelaxation {
    double margin = 0.15;       ///< wanted containment of every quad side
    int max_iterations = 2000;
    int patience = 500;         ///< iterations without progress (a gain of 1e-4) before giving up
    /// Umbrella smoothing also while some quad misses its direction. On tangled quads the
    /// smoothing collapses corners onto one point, where the hinge gradient vanishes; on fair
    /// quads (a fitted block) it keeps them fair.
    bool smooth_while_uncontained = false;
    /// End at the best state met, progress being a gain over it; else end at the last state,
    /// progress being a gain over the state at the last progress.
    bool keep_best = true;
};

/// Moves the movable corners on the sphere until every quad contains its direction with the
/// margin: projected gradient on the squared hinge max(0, margin - det(c_k, c_k+1, s)), plus
/// umbrella smoothing over `neighbours`.
void relax_containment(std::vector<Vec3>& corners,
                       const std::vector<std::array<int, 4>>& quads,
                       const std::vector<Vec3>& directions,
                       const std::vector<std::vector<int>>& neighbours,
                       const std::vector<bool>& movable,
                       const ContainmentRelaxation& relaxation);

/// The corners joined by a side of some quad, per corner, as relax_containment smooths over.
std::vector<std::vector<int>> quad_neighbours(int n_corners, const std::vector<std::array<int, 4>>& quads);

}  // namespace skelhex
