// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

/// The thickness of one boundary layer, measured on a mesh over its hexes: of each hex, the
/// distance from the centroid of its inner face (corners 0..3) to the plane of its outer face
/// (corners 4..7) through that face's centroid, along the outer face's normal. At a crease
/// this is the depth under each quad along its own normal, which the layers' offsets keep.
struct LayerThickness {
    int layer = 0;  ///< 0 at the wall
    int n_hexes = 0;
    double asked_median = 0;  ///< of the thicknesses asked
    double median = 0, min = 0, max = 0;  ///< measured, absolute
    double ratio_median = 0, ratio_min = 0, ratio_max = 0;  ///< measured over asked, per hex
};

/// Per layer 0 .. n - 1, from the hexes `first_hex` .. of `mesh`, the layer `layer[i]` and
/// the thickness asked `asked[i]` of hex first_hex + i.
std::vector<LayerThickness> measure_boundary_layers(const HexMesh& mesh,
                                                    size_t first_hex,
                                                    const std::vector<int>& layer,
                                                    const std::vector<double>& asked);

/// Whether every layer's median thickness is within `tolerance` (relative) of the one asked.
bool layers_within(const std::vector<LayerThickness>& layers, double tolerance);

}  // namespace skelhex
