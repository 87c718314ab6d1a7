// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh_fields.h"
#include "skelhex/stages/add_boundary_layers.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/pillow.h"
#include "skelhex/stages/refine_fitted.h"

namespace skelhex {

/// The part of every hex of a (coarse or gridded) structure, from its labels: a junction
/// block (or contact-surface cone), a tube slab along an arc, or a terminal cap.
std::vector<HexOrigin> structure_origins(const TubularStructure& structure);

/// The origins after pillowing: the input hexes keep theirs, the layer is the pillow layer.
std::vector<HexOrigin> pillowed_origins(const std::vector<HexOrigin>& origin,
                                        const PillowResult& pillowed);

/// The origins after refine_fitted: every child inherits its parent's, one level more per split.
std::vector<HexOrigin> refined_origins(const std::vector<HexOrigin>& origin,
                                       const RefinedMesh& refined);

/// The origins after add_boundary_layers: the input hexes keep theirs, each layer hex is part
/// boundary_layer with its layer as index and the level of the hex it covers.
std::vector<HexOrigin> layered_origins(const std::vector<HexOrigin>& origin,
                                       const BoundaryLayers& layered);

}  // namespace skelhex
