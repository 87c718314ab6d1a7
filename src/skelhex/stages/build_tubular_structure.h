// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {

/// The coarse tubular structure of a (prepared, resampled) skeleton, paper Sec. 3 step 2:
/// one branching block per junction, tubes of quad section along the arcs (one hex per slab
/// between consecutive skeleton nodes), terminal cubes at leaves; rings close on themselves.
/// Conforming by construction: every arc meets one block quad at each junction end.
///
/// A junction whose block cannot contain every arc direction falls back to the centre-coned
/// contact surface (docs/design.md): four hexes per arc coned to the junction centre, which meet
/// tubes of 2 x 2 section. The whole structure is then returned refined once (level 1), and the
/// tubes glued to the fallback junction's cones.
struct TubularStructureOptions {
    double section_scale = 0.8;  ///< tube section corners at this fraction of the node radius
    double block_scale = 0.8;    ///< block boundary on the sphere of this fraction of the radius
    /// Testing and comparison switch: every junction uses the contact surface, none a block.
    bool force_contact_surface = false;
};

/// Where a hex of the structure comes from; kept through gridding for later stages.
struct HexLabel {
    int block = no_index;  ///< junction node whose block (or contact-surface cone) holds the hex
    int arc = no_index;    ///< index into TubularStructure::arcs
    int slab = no_index;   ///< slab along the arc: between arc nodes slab and slab + 1; the
                           ///< terminal cubes are slabs -1 and m (arc of m + 1 nodes)
    int sector = 0;        ///< position inside the coarse hex after gridding (0 before)
    int level = 0;         ///< number of 2x2x2 splits applied
};

struct TubularStructureStats {
    int n_junctions = 0;
    int n_block_hexes = 0;
    int n_tube_hexes = 0;
    int n_refined_blocks = 0;         ///< blocks of more than one hex
    int n_fallback_junctions = 0;     ///< junctions built on the contact surface instead of a block
    int n_uncontained_junctions = 0;  ///< junctions where some arc misses its quad with either construction
    double max_twist_deg = 0;         ///< largest residual twist spread along an arc
};

struct TubularStructure {
    HexMesh mesh;
    std::vector<HexLabel> labels;      ///< one per hex
    std::vector<Vec3> point_origin;    ///< per point: the skeleton point it was built from
    std::vector<SkeletonArc> arcs;
    TubularStructureStats stats;
    int level = 0;  ///< 2x2x2 splits applied, as in every label: 1 when a junction uses the fallback
};

/// A leaf whose terminal cube ends in a plane (an open end) instead of inside its sphere.
struct FlatEnd {
    int leaf = no_index;          ///< skeleton node
    Vec3 centre = Vec3::Zero();   ///< a point of the plane, ahead of the leaf
    Vec3 normal = Vec3::UnitZ();  ///< unit, away from the leaf
};

/// Builds the coarse structure. The skeleton must be connected, with positive radii. The
/// terminal cubes of `flat_ends`' leaves end in their planes (add_terminal_cubes).
TubularStructure build_tubular_structure(const Skeleton& skeleton,
                                         const TubularStructureOptions& options = {},
                                         const std::vector<FlatEnd>& flat_ends = {});

}  // namespace skelhex
