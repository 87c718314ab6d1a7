// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

/// How many branches a surface's size warrants, the bound on what its skeleton extraction may
/// give: the surface's area over that of the smallest side branch the extraction keeps, a tube
/// as long as twice its radius (area 4 pi r^2), with r the surface's local radius:
///
///     W = sum over triangles t of  area(t) / (4 pi r_t^2),
///
/// r_t half the thickness of the shape at t (the distance from t's centre, along its inward
/// normal, to the surface beyond). A tube of radius r and length L counts L / 2r; every arc of
/// a skeleton whose side branches are at least that long covers at least one such count, so a
/// skeleton of more arcs than W has branches the surface does not carry.
struct WarrantedBranches {
    double count = 0;   ///< W
    double area = 0;    ///< of the surface
    int n_samples = 0;  ///< triangles whose thickness was measured
};

/// W of a closed surface, `index` being of its triangles in their order; the thickness measured
/// at every k-th triangle for at most max_samples of them, each standing for k. Deterministic.
WarrantedBranches warranted_branches(const TriMesh& surface,
                                     const SurfaceIndex& index,
                                     int max_samples = 20000);

}  // namespace skelhex
