// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/core/types.h"

namespace skelhex {

/// The branching block of one skeleton junction (docs/design.md, "Junction blocks"): a cube,
/// refined to a x b x c hexes when it needs more boundary quads, oriented to fit the arc
/// directions (Procrustes over assignments), every arc on its own boundary quad (Hungarian
/// assignment on 1 - cos), and the boundary relaxed on the junction sphere until every arc
/// direction passes through its quad (containment relaxation, as for the contact surface).
struct JunctionBlockOptions {
    double margin = 0.15;          ///< wanted containment det(u_k, u_k+1, s) of every quad side
    double max_angle_deg = 50;     ///< refine the block when an arc is farther from its quad
    int max_iterations = 2000;     ///< of the containment relaxation
};

struct JunctionBlock {
    std::array<int, 3> cells{1, 1, 1};       ///< a x b x c hexes
    std::vector<Vec3> points;                ///< absolute positions
    std::vector<std::array<int, 8>> hexes;   ///< VTK order, indices into points
    std::vector<std::array<int, 4>> arc_quads;  ///< per direction: its boundary quad, wound outward
    /// min over arcs and quad sides of det(u_k, u_k+1, s_i) for the unit corner directions u;
    /// positive when every arc direction lies inside its quad.
    double containment = 0;
    double max_angle_deg = 0;  ///< largest angle between an arc and its quad's centre direction
    double min_block_sj = 0;   ///< smallest scaled Jacobian of the block's own hexes

    /// Every arc direction inside its quad, and the block's hexes well shaped.
    bool is_valid() const { return containment > 0 && min_block_sj > 0.1; }
};

/// Builds the block of a junction at centre with sphere radius, for unit arc directions
/// (at least one). Deterministic.
JunctionBlock build_junction_block(const Vec3& centre,
                                   double radius,
                                   const std::vector<Vec3>& directions,
                                   const JunctionBlockOptions& options = {});

}  // namespace skelhex
