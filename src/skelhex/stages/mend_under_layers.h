// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/stages/add_boundary_layers.h"
#include "skelhex/stages/raise_worst.h"
#include "skelhex/stages/untangle.h"

namespace skelhex {

/// Where the mesh had too little room under the wall for the boundary layers, they leave the
/// hexes above them inverted; where the wall is concave and tighter than the layers are deep,
/// the offsets cross and invert layer hexes too. Both are untangled and optimised: every point
/// off the layers, and the layer points off the wall within `free_rings` of an inverted layer
/// hex (which then lose their thickness there); the rest of the layers and the wall stay.
struct MendUnderLayersOptions {
    int free_rings = 2;
    UntangleOptions untangle;
    RaiseWorstOptions raise_worst;
};

struct MendedLayers {
    HexMesh mesh;  ///< the points moved, the hexes as they were
    struct Stats {
        int n_inverted_before = 0;
        int n_inverted_after = 0;
        int n_layer_points_freed = 0;  ///< around inverted layer hexes
        double min_sj_after = 0;
    } stats;
};

MendedLayers mend_under_layers(const BoundaryLayers& layered, const MendUnderLayersOptions& options = {});

}  // namespace skelhex
