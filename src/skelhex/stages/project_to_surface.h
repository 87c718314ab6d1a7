// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

class SurfaceIndex;

/// Maps the boundary of the hex mesh onto the input surface (paper Sec. 6; docs/pipeline.md,
/// "Projection"): a ray from the skeleton point each boundary point was built from, through the
/// point, to the first surface hit (closest point when the ray misses or goes much farther than its
/// neighbours' rays), then tangential relaxation on the surface, and bidirectional matching: every
/// surface triangle (or, on a surface much finer than the boundary, every cell of triangles) pulls
/// the corners of its closest boundary quad, the harder the farther it is, so that quads cover thin
/// tips and follow concavities instead of bridging them. Last, the quads the matching folded over
/// small features get more relaxation around them. Interior points do not move.
struct ProjectionOptions {
    double ray_outlier_factor = 2;  ///< reject a hit farther than this times its neighbours' median
    int relax_iterations = 10;  ///< rounds of tangential relaxation
    double relax_step = 0.5;    ///< fraction of the move toward the neighbours' mean per round
    int match_iterations = 10;  ///< rounds of bidirectional matching, each followed by relaxation
    double match_step = 0.5;    ///< fraction of the move toward the matched surface centroid
    double match_samples_per_triangle = 8;  ///< at most about this many surface samples per
                                            ///< boundary triangle in the matching: a finer
                                            ///< surface's triangles are merged by cells of a
                                            ///< grid (0: one sample per surface triangle)
    double far_pull = 1;        ///< a sample weighs its area times 1 + far_pull d / mean(d), d its
                                ///< distance to the boundary: uncovered tips and lobes pull harder
    double fold_angle = 90;     ///< a boundary quad is folded when the two triangles of one of
                                ///< its diagonal splits are more than this apart (degrees)
    int unfold_iterations = 15; ///< after the matching, rounds of relaxation of the points of the
                                ///< folded quads and their neighbours, while any is folded
};

struct ProjectionStats {
    int n_boundary_points = 0;
    int n_ray_hits = 0;          ///< boundary points placed by their ray
    int n_closest_fallbacks = 0; ///< boundary points placed by closest point instead
    int n_folded_quads = 0;      ///< boundary quads folded after the matching
    int n_folded_quads_left = 0; ///< after the relaxation around them
    int n_match_samples = 0;     ///< surface samples of the matching
};

struct ProjectedMesh {
    HexMesh mesh;
    std::vector<bool> is_boundary;  ///< per point
    ProjectionStats stats;
};

/// `point_origin` holds, per point, the skeleton point it comes from (inside the surface);
/// `index` is the spatial index of `surface`.
ProjectedMesh project_to_surface(const HexMesh& mesh,
                                 const std::vector<Vec3>& point_origin,
                                 const TriMesh& surface,
                                 const SurfaceIndex& index,
                                 const ProjectionOptions& options = {});

}  // namespace skelhex
