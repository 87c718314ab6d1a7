// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/core/types.h"

namespace skelhex {

/// The part of the skeleton-driven structure a hex of the final mesh belongs to.
/// boundary_layer: one of the graded layers at the wall (--layers), its index the layer, 0 at
/// the wall.
enum class HexPart : int {
    junction_block = 0,
    arc_tube = 1,
    terminal_cap = 2,
    pillow_layer = 3,
    boundary_layer = 4
};

constexpr std::array<std::string_view, 5> hex_part_names = {
    "junction_block", "arc_tube", "terminal_cap", "pillow_layer", "boundary_layer"};

/// Where a hex of the final mesh comes from.
struct HexOrigin {
    HexPart part = HexPart::arc_tube;
    int index =
        no_index;   ///< the junction node of a block, the arc of a tube or cap, the layer of a
                    ///< boundary layer (0 at the wall); none for pillow
    int level = 0;  ///< 2x2x2 splits of the coarse hex it comes from
};

/// A boundary quad of the mesh, wound so that its normal points out of the volume.
struct BoundaryFace {
    std::array<int, 4> corners{};
    int hex = no_index;         ///< the hex it bounds
    int local_face = no_index;  ///< index into hex_faces
    int group = 0;              ///< index into HexMeshFields::group_names
};

/// What the writers can add to a HexMesh: per-hex and per-point data and the boundary quads
/// with their groups. Every vector is empty or has one entry per hex, point or boundary quad.
struct HexMeshFields {
    std::vector<double> scaled_jacobian;  ///< per hex, as Verdict computes it
    std::vector<HexOrigin> origin;        ///< per hex
    std::vector<bool> on_boundary;        ///< per point: a corner of a boundary quad
    std::vector<BoundaryFace> boundary;
    /// Boundary group id -> name; the group names are also the .msh physical names and the
    /// Abaqus set names: "wall", then "cap_0", ... for the flat caps of open ends.
    std::vector<std::string> group_names;
};

}  // namespace skelhex
