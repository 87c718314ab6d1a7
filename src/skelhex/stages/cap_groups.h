// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/hex_mesh_fields.h"
#include "skelhex/mesh/open_ends.h"

namespace skelhex {

/// A flat cap of the final mesh, as measured on its boundary quads.
struct CapStats {
    std::string name;            ///< its boundary group, "cap_0", ...
    int end = no_index;          ///< index into the open ends
    int leaf = no_index;         ///< the skeleton node whose branch it ends (OpenEnd::leaf)
    int n_quads = 0;
    Vec3 centre = Vec3::Zero();  ///< area-weighted centroid of its quads
    Vec3 normal = Vec3::UnitZ(); ///< unit, outward: of the sum of its quads' vector areas
    double area = 0;
    /// Largest distance of a cap point to the end's best-fit plane, in radii of its loop.
    double max_plane_distance = 0;
};

struct CapGroups {
    HexMeshFields fields;  ///< group 0 "wall", then one group per cap
    std::vector<CapStats> caps;
};

/// The boundary quads of each open end's cap (cap_quads) in a group of their own, numbered in
/// the order of the ends (that of their leaves), skipping ends without quads; the others stay
/// "wall".
CapGroups assign_cap_groups(const HexMesh& mesh, HexMeshFields fields, const std::vector<OpenEnd>& ends);

}  // namespace skelhex
