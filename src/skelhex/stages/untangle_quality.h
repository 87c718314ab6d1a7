// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/stages/untangle.h"

/// How the untangler measures a state (the scaled Jacobians of its hexes), compares two, and
/// finds the points near the hexes that still need work.
namespace skelhex::detail {

/// Per-hex scaled Jacobians of the scaled positions.
std::vector<double> hex_sjs(const std::vector<std::array<int, 8>>& hexes,
                            const std::vector<double>& pos);

struct SjSummary {
    int n_inverted = 0;
    double min = 1;
    double mean = 0;
};

SjSummary summarise(const std::vector<double>& sj);

/// Is state a (n_inverted, min SJ) at least as good as state b?
bool not_worse(const SjSummary& a, const SjSummary& b);

bool not_worse(const UntangleStats& a, const UntangleStats& b);

/// The points of the `hexes` (of mesh) whose `sj` is <= threshold and of the hexes of mesh within
/// `rings` rings of them.
std::vector<bool> near_poor(const HexMesh& mesh,
                            const std::vector<std::array<int, 8>>& hexes,
                            const std::vector<double>& sj,
                            double threshold,
                            int rings);

/// The points of the hexes of mesh of scaled Jacobian <= threshold and of the hexes within
/// `rings` rings of them.
std::vector<bool> near_poor(const HexMesh& mesh, int rings, double threshold);

}  // namespace skelhex::detail
