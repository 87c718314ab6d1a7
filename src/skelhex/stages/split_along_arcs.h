// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

#include "skelhex/stages/build_tubular_structure.h"

namespace skelhex {

/// The layers of a gridded structure along its arcs: a tube hex has one axis along the arc
/// (its two faces across it are sections, each built from one skeleton point, so their
/// corners share a point origin), and the tube hexes that share edges along that axis form a
/// layer, one ring of cells between two sections. A layer can be split into m thinner layers
/// without touching its sections, so the structure stays conforming with any m per layer.
struct ArcLayers {
    struct Layer {
        int n_hexes = 0;
        int n_boundary_quads = 0;  ///< of its hexes' side faces (split along with the layer)
        double along = 0;          ///< mean length of its edges along the arc
        double across = 0;         ///< mean length of its section edges
        /// False when a hex outside the layer has one of its edges along the arc (a cone
        /// template, a block): splitting it would leave that hex unconforming.
        bool splittable = true;
    };
    std::vector<Layer> layers;
    std::vector<int> hex_layer;  ///< per hex: its layer, or no_index
    std::vector<int> hex_axis;   ///< per hex: 0, 1 or 2 (u, v, w of the corner order), or no_index
    int n_other_hexes = 0;
    int n_other_boundary_quads = 0;
};

ArcLayers find_arc_layers(const TubularStructure& structure);

/// Per layer, the splits that make its cells `aspect` times as long along the arc as across
/// (rounded; at least 1, and 1 for a layer that is not splittable).
std::vector<int> layer_splits(const ArcLayers& layers, double aspect);

/// Hex and boundary-quad counts of the structure after split_along_arcs with `splits`.
struct SplitCounts {
    std::int64_t n_hexes = 0;
    std::int64_t n_boundary_quads = 0;
};
SplitCounts split_counts(const ArcLayers& layers, const std::vector<int>& splits);

/// Every layer split into splits[layer] layers along the arc, the new points (on the edges
/// along the arc, and their point origins) at equal steps; labels copied. The input's points
/// keep their indices.
TubularStructure split_along_arcs(const TubularStructure& structure,
                                  const ArcLayers& layers,
                                  const std::vector<int>& splits);

}  // namespace skelhex
