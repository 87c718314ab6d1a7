// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/hex_origins.h"

#include "skelhex/core/assert.h"

namespace skelhex {

namespace {

HexOrigin origin_of(const HexLabel& label, const std::vector<SkeletonArc>& arcs)
{
    if (label.block != no_index) return {HexPart::junction_block, label.block, label.level};
    SKH_ASSERT(label.arc >= 0 && label.arc < static_cast<int>(arcs.size()));
    const int n_slabs = static_cast<int>(arcs[label.arc].nodes.size()) - 1;
    const bool is_cap = label.slab < 0 || label.slab >= n_slabs;
    return {is_cap ? HexPart::terminal_cap : HexPart::arc_tube, label.arc, label.level};
}

}  // namespace

std::vector<HexOrigin> structure_origins(const TubularStructure& structure)
{
    std::vector<HexOrigin> origin;
    origin.reserve(structure.labels.size());
    for (const HexLabel& label : structure.labels)
        origin.push_back(origin_of(label, structure.arcs));
    return origin;
}

std::vector<HexOrigin> pillowed_origins(const std::vector<HexOrigin>& origin,
                                        const PillowResult& pillowed)
{
    SKH_ASSERT(origin.size() + pillowed.layer_owner.size() == pillowed.mesh.hexes.size());
    std::vector<HexOrigin> out = origin;
    for (const int owner : pillowed.layer_owner) {
        out.push_back({HexPart::pillow_layer, no_index, origin[owner].level});
    }
    return out;
}

std::vector<HexOrigin> refined_origins(const std::vector<HexOrigin>& origin,
                                       const RefinedMesh& refined)
{
    // Every split of refine_fitted puts the children of hex h at f^3 h .. f^3 (h + 1) - 1, so
    // over all splits those of an input hex h are F^3 h .. F^3 (h + 1) - 1, F the factors' product.
    const std::size_t per_hex = static_cast<std::size_t>(refined.stats.factor) * refined.stats.factor * refined.stats.factor;
    SKH_ASSERT(refined.mesh.hexes.size() == origin.size() * per_hex);
    std::vector<HexOrigin> out;
    out.reserve(refined.mesh.hexes.size());
    for (std::size_t h = 0; h < refined.mesh.hexes.size(); ++h) {
        HexOrigin o = origin[h / per_hex];
        o.level += refined.stats.n_levels;
        out.push_back(o);
    }
    return out;
}

std::vector<HexOrigin> layered_origins(const std::vector<HexOrigin>& origin,
                                       const BoundaryLayers& layered)
{
    SKH_ASSERT(origin.size() + layered.layer.size() == layered.mesh.hexes.size());
    std::vector<HexOrigin> out = origin;
    for (size_t i = 0; i < layered.layer.size(); ++i)
        out.push_back({HexPart::boundary_layer, layered.layer[i], origin[layered.layer_owner[i]].level});
    return out;
}

}  // namespace skelhex
