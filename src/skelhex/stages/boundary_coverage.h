// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/core/types.h"
#include "skelhex/mesh/hex_topology.h"

namespace skelhex {

/// Points of a surface the boundary of a hex mesh was fitted to, each tied to the boundary quad
/// closest to it when built, with an allowance: how far from that quad it may end. A move of a
/// boundary point that takes one of them beyond its allowance would uncover the surface (a tip,
/// a ridge) that the quads around the point cover.
class BoundaryCoverage {
public:
    BoundaryCoverage() = default;  ///< guards nothing

    /// `pos` holds xyz per point. A sample's allowance is the larger of its distance to its quad
    /// now and `tolerance`.
    BoundaryCoverage(const std::vector<BoundaryQuad>& boundary,
                     const std::vector<double>& pos,
                     const std::vector<Vec3>& samples,
                     double tolerance);

    /// Whether every sample tied to a boundary quad at point v is within its allowance of its
    /// quad, the points at `pos`. Reads only the corners of those quads.
    bool holds_at(const std::vector<double>& pos, int v) const;

private:
    std::vector<double> start_;  ///< the points when built
    std::vector<std::array<int, 4>> quads_;
    /// Per quad, how far its corners may move from start_ before a sample of it could leave its
    /// allowance: no point of the quad moves farther than its farthest corner.
    std::vector<double> slack_;
    std::vector<int> first_sample_;  ///< per quad, into samples_ and allowance_ (CSR)
    std::vector<Vec3> samples_;
    std::vector<double> squared_allowance_;
    std::vector<int> first_quad_;  ///< per point, into quads_at_ (CSR)
    std::vector<int> quads_at_;
};

}  // namespace skelhex
