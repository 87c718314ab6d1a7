// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

/// What is wrong with a triangle surface, as counted before any repair.
struct SurfaceDefects {
    int n_boundary_edges = 0;        ///< edges with one triangle: holes
    int n_holes = 0;                 ///< boundary loops
    int n_nonmanifold_edges = 0;     ///< edges with more than two triangles
    int n_nonmanifold_vertices = 0;  ///< vertices whose triangles form several fans (joined
                                     ///< through any shared edge, manifold or not)
    int n_components = 0;            ///< connected components (through shared edges)
    int n_degenerate_triangles = 0;  ///< zero area or repeated corner
    int n_misoriented_edges = 0;     ///< interior edges whose two triangles disagree in winding
    int n_unreferenced_points = 0;
    bool is_inward = false;  ///< the enclosed signed volume is negative
};

/// Counts the defects of a surface. Never throws.
SurfaceDefects inspect_surface(const TriMesh& mesh);

/// Limits on what repair_surface mends; beyond them the surface is rejected.
struct SurfaceRepairOptions {
    int max_hole_edges = 100;        ///< largest hole (in boundary edges) that is filled
    int max_holes = 10;              ///< most holes that are filled
    int max_nonmanifold_edges = 20;  ///< most non-manifold edges that are split apart
    /// Told the points of a hole's boundary loop, in order: true fills that hole with a planar
    /// patch (triangulated and refined, not faired), as the flat cap of an open end; unset or
    /// false, with a faired patch that follows the curvature around it. Holes filled flat do
    /// not count toward max_holes and max_hole_edges.
    std::function<bool(const std::vector<Vec3>& loop)> fill_flat;
};

/// A hole of the input that the repair filled.
struct FilledHole {
    std::vector<int> loop;   ///< its boundary, points of the repaired mesh in order
    std::vector<int> patch;  ///< the triangles of the repaired mesh that fill it
    bool flat = false;       ///< filled by a planar patch (SurfaceRepairOptions::fill_flat)
};

/// A closed, manifold, consistently and outward oriented surface of one component, and the
/// list of repairs that made it so (empty when the input was already clean).
struct RepairedSurface {
    TriMesh mesh;
    SurfaceDefects defects;            ///< as found in the input
    std::vector<std::string> repairs;  ///< one line per repair, for the log
    std::vector<FilledHole> holes;     ///< in the order CGAL finds their boundary cycles
};

/// Mends small defects with CGAL's polygon mesh processing (drops degenerate triangles and
/// unreferenced points, splits non-manifold vertices and edges, makes the orientation
/// consistent, fills small holes, turns an inward surface outward). Throws InputError, naming
/// the element and the problem, when the surface cannot be repaired sensibly: several
/// components, large or many holes, many non-manifold edges, no triangle at all.
RepairedSurface repair_surface(const TriMesh& mesh, const SurfaceRepairOptions& options = {});

}  // namespace skelhex
