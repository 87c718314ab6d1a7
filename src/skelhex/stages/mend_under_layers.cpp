// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/mend_under_layers.h"

#include <algorithm>

#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {

MendedLayers mend_under_layers(const BoundaryLayers& layered, const MendUnderLayersOptions& options)
{
    const HexMesh& mesh = layered.mesh;
    const std::vector<double> sj = scaled_jacobians(mesh);
    const size_t first_layer_hex = mesh.hexes.size() - layered.layer.size();
    std::vector<bool> near_inverted_layer(mesh.points.size(), false);
    for (size_t h = first_layer_hex; h < mesh.hexes.size(); ++h) {
        if (sj[h] > 0) continue;
        for (int v : mesh.hexes[h]) near_inverted_layer[v] = true;
    }
    near_inverted_layer = grow_by_rings(mesh, std::move(near_inverted_layer), options.free_rings);
    MendedLayers result;
    std::vector<bool> locked = layered.in_layers;
    for (size_t v = 0; v < locked.size(); ++v) {
        if (!locked[v] || layered.on_wall[v] || !near_inverted_layer[v]) continue;
        locked[v] = false;
        ++result.stats.n_layer_points_freed;
    }
    const SurfaceAttraction nothing_on_surface;
    const UntangleResult untangled = untangle(mesh, locked, mean_edge_lengths(mesh), nothing_on_surface, options.untangle);
    RaiseWorstResult optimised = raise_worst(untangled.mesh, locked, nothing_on_surface, options.raise_worst);
    result.mesh = std::move(optimised.mesh);
    result.stats.n_inverted_before = untangled.stats.n_inverted_before;
    result.stats.n_inverted_after = untangled.stats.n_inverted_after;
    result.stats.min_sj_after = optimised.stats.min_sj_after;
    return result;
}

}  // namespace skelhex
