// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/quality/describe_hex_mesh.h"

#include <utility>

#include "skelhex/core/assert.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {

HexMeshFields describe_hex_mesh(const HexMesh& mesh, std::vector<HexOrigin> origin)
{
    SKH_ASSERT(origin.empty() || origin.size() == mesh.hexes.size());
    HexMeshFields fields;
    fields.scaled_jacobian = scaled_jacobians(mesh);
    fields.origin = std::move(origin);
    fields.on_boundary.assign(mesh.points.size(), false);
    fields.group_names = {"wall"};
    for (const BoundaryQuad& quad : build_topology(mesh).boundary) {
        fields.boundary.push_back({quad.corners, quad.hex, quad.local_face, 0});
        for (const int v : quad.corners) fields.on_boundary[v] = true;
    }
    return fields;
}

}  // namespace skelhex
