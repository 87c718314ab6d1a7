// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/open_ends.h"

namespace skelhex {

/// Per boundary quad, the open end whose cap it is, or no_index: a quad is on a cap when its
/// four corners lie in the end's plane, within `tolerance` times its radius plus twice the
/// loop's own distance from it (OpenEnd::flatness: where a refinement put new cap points on the
/// surface's patch), and within two radii of its centre. The cap points of a mesh stay in their planes from the structure on
/// (flatten_caps puts them there exactly and the later stages hold them), so this tells the
/// caps of the structure, of the fitted mesh and of its refinements alike.
std::vector<int> cap_quads(const HexMesh& mesh,
                           const std::vector<std::array<int, 4>>& boundary,
                           const std::vector<OpenEnd>& ends,
                           double tolerance = 1e-6);

/// The cap quads of a structure whose terminal prisms end in the caps' planes: the prisms' far
/// faces (cap_quads) and the ring of side quads around each, which share an edge with it. The
/// cap is then an O-grid: its rim is the ring's outer edge, so that no cap quad has two edges on
/// the rim (a far face alone would have, at its four corners, an angle of 157.5 degrees in the
/// plane at level 2); the ring's hexes, folded into the plane, are freed by the pillow layer
/// as the corner hexes of every tube section are.
std::vector<int> structure_cap_quads(const HexMesh& structure,
                                     const std::vector<std::array<int, 4>>& boundary,
                                     const std::vector<OpenEnd>& ends);

/// Per point, the open end whose cap quads it is a corner of, or no_index.
std::vector<int> cap_points(std::size_t n_points,
                            const std::vector<std::array<int, 4>>& boundary,
                            const std::vector<int>& quad_cap);

/// The points of `point_cap` (cap_points) moved along their end's normal into its plane.
HexMesh onto_cap_planes(HexMesh mesh, const std::vector<int>& point_cap, const std::vector<OpenEnd>& ends);

struct FlattenCapsOptions {
    int smoothing_iterations = 500;  ///< of the cap's inner points, in its plane
};

struct FlattenedCaps {
    HexMesh mesh;
    std::vector<int> point_cap;  ///< per point, as cap_points
    struct Stats {
        int n_caps = 0;         ///< ends with cap quads
        int n_rim_points = 0;   ///< on the loops
        int n_cap_points = 0;   ///< rim points included
        double max_move = 0;    ///< of a cap point, in radii of its end
    } stats;
};

/// The cap points of a projected mesh put exactly into their ends' planes: the rim (the edges
/// of a cap that only one cap quad has) onto the loop, evenly by angle around the centre in the
/// points' cyclic order, the others where a Laplacian of the cap's quads in the plane puts
/// them, the rim held. `quad_cap` is cap_quads of the structure the mesh was projected from;
/// the boundary's quads are those of `mesh`. The other points are not moved.
FlattenedCaps flatten_caps(const HexMesh& mesh,
                           const std::vector<std::array<int, 4>>& boundary,
                           const std::vector<int>& quad_cap,
                           const std::vector<OpenEnd>& ends,
                           const FlattenCapsOptions& options = {});

}  // namespace skelhex
