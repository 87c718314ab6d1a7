// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/core/types.h"
#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/skeleton.h"

namespace skelhex {

/// The skeleton's radius near each point: at the closest point of the skeleton's edges, the
/// radii of the edge's two nodes interpolated linearly (the node's own radius for a skeleton
/// without edges, the nearest node's). Every radius of `skeleton` should be positive.
std::vector<double> skeleton_radius_at(const Skeleton& skeleton, const std::vector<Vec3>& points);

/// The same at the boundary points of a hex mesh, per point (0 off the boundary).
std::vector<double> skeleton_radius_at_boundary(const HexMesh& mesh, const Skeleton& skeleton);

}  // namespace skelhex
