// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/hex_mesh_fields.h"

namespace skelhex {

/// The fields of a mesh for the writers: the scaled Jacobian of every hex, the given origins
/// (or none), which points are on the boundary, and the boundary quads, all in the group
/// "wall".
HexMeshFields describe_hex_mesh(const HexMesh& mesh, std::vector<HexOrigin> origin = {});

}  // namespace skelhex
