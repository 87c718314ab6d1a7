// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

struct TubeSurfaceOptions {
    /// Grid cells across the smallest radius: triangle edges are at most about
    /// 1.7 * smallest radius / cells_per_radius long, so the thinnest branch keeps its shape.
    double cells_per_radius = 3;
    /// Grid spacing; 0: the smallest radius / cells_per_radius. A generator of large trees may
    /// set it to bound the triangle count.
    double grid_spacing = 0;
    /// When positive, edges are then collapsed (to their midpoint, with no fold-over) while
    /// every edge stays shorter than this many local radii, so that tubes thicker than the
    /// thinnest get fewer triangles (0.3: about 21 edges around a section). It costs about
    /// twice the time of the grid sampling: the internal-carotid tree (radii 0.54 to 2.09)
    /// goes from 374 000 triangles to 60 000.
    double max_edge_ratio = 0;
    /// Width of the smooth union where branches meet, relative to the smaller radius there.
    double blend = 0.3;
    /// Most grid points the narrow band may hold; more is an InputError (radii too disparate
    /// for one grid).
    std::int64_t max_grid_points = 40'000'000;
    /// Cut flat at every leaf instead of capped by its sphere: by the plane through the leaf
    /// normal to the branch (leaf_planes), which leaves the surface open there, its boundary
    /// loops in those planes, for meshing with open ends.
    bool open_ends = false;
};

/// The skeleton with every unknown radius (not positive or not finite) replaced by the
/// known radius of the nearest node (fewest edges away; ties: their mean). Throws InputError
/// when no radius is known in some component.
Skeleton with_known_radii(const Skeleton& skeleton);

/// The surface of the tubes of a skeleton: every edge is a cone capped by the spheres of its
/// ends (a sphere at a leaf caps the branch), the arcs between junctions are united exactly and
/// the arcs meeting at a junction smoothly. The zero set of that function is sampled by marching
/// tetrahedra on a regular grid restricted to a band around the tubes, so the result is closed,
/// manifold and oriented outward, triangles counter-clockwise seen from outside. Unknown radii
/// are filled as `with_known_radii` fills them. Throws InputError for a skeleton without nodes
/// or with non-finite points, or one that needs more than `max_grid_points`.
TriMesh tube_surface(const Skeleton& skeleton, const TubeSurfaceOptions& options = {});

}  // namespace skelhex
