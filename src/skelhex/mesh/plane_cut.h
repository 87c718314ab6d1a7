// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

/// A plane that cuts off what lies beyond it (on its normal's side) within `reach` of `point`.
struct CutPlane {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ();  ///< unit
    double reach = 0;
};

/// The surface with the part beyond each plane (near its point) removed: triangles across a
/// plane are split where their edges cross it, so that the new boundary loops lie exactly in
/// the planes. The result is open there; points no triangle uses are dropped.
TriMesh cut_at_planes(const TriMesh& mesh, const std::vector<CutPlane>& planes);

/// One plane per leaf of a skeleton: through the leaf, its normal along the branch (from the
/// first node at least a radius back, or the nearest junction), reaching twice the radius.
std::vector<CutPlane> leaf_planes(const Skeleton& skeleton);

}  // namespace skelhex
