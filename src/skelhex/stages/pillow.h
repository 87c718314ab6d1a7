// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

/// Pillowing (padding), paper Sec. 6 and docs/pipeline.md: one layer of hexes over the whole
/// boundary, so that no hex keeps more than one face on the surface. The boundary points stay where
/// they are (on the surface); the old boundary points move inward.
struct PillowOptions {
    double thickness = 0.4;  ///< inward move, as a fraction of the mean incident boundary edge length
    /// Per input point, the least inward move (empty: none): room for boundary layers.
    std::vector<double> min_thickness;
};

struct PillowResult {
    HexMesh mesh;                 ///< the input hexes first (same indices), then the layer
    std::vector<int> layer_owner;  ///< per layer hex: the input hex whose boundary face it covers
    std::vector<int> point_copy;   ///< per input point: its copy on the new boundary, or no_index
};

PillowResult pillow(const HexMesh& mesh, const PillowOptions& options = {});

}  // namespace skelhex
