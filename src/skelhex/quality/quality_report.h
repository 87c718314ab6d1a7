// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <map>
#include <optional>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_distance.h"

namespace skelhex {

/// Everything skelhex reports about a hex mesh: element quality, conformity, boundary.
struct QualityReport {
    int n_points = 0;
    int n_hexes = 0;

    double min_sj = 0;   ///< scaled Jacobian, as Verdict (see hex_quality.h)
    double mean_sj = 0;
    double max_sj = 0;
    int n_inverted = 0;    ///< hexes with SJ <= 0
    int n_degenerate = 0;  ///< hexes with a null edge or axis (counted in n_inverted too)
    /// Hexes per SJ bin: [0] is SJ <= 0, [i] for i = 1..10 is [0.1 (i-1), 0.1 i) (the last closed).
    std::array<int, 11> sj_histogram{};
    int worst_hex = no_index;  ///< a hex of minimum SJ

    /// Over the 12 edges of every hex, as hexcheck: lengths the scaled Jacobian does not see.
    double min_edge = 0;
    double mean_edge = 0;
    double max_edge = 0;
    /// The largest over the hexes of Verdict's edge ratio, longest over shortest edge (infinite
    /// for a hex with a null edge).
    double max_edge_ratio = 0;

    int n_components = 0;            ///< hex components through shared faces
    int n_interior_faces = 0;
    int n_nonmanifold_faces = 0;     ///< quads in more than two hexes
    int n_misoriented_face_pairs = 0;
    int n_mismatched_face_pairs = 0;
    BoundaryTopology boundary;
    /// Interior edges whose valence is not 4: valence -> count.
    std::map<int, int> irregular_interior_valence;
    /// Boundary edges whose valence is not 2: valence -> count.
    std::map<int, int> irregular_boundary_valence;

    std::optional<SurfaceDistance> distance;  ///< to a reference surface, when one was given

    /// Every interior face shared by exactly two hexes with opposite windings.
    bool is_conforming() const
    {
        return n_nonmanifold_faces == 0 && n_misoriented_face_pairs == 0 &&
               n_mismatched_face_pairs == 0;
    }

    /// Conforming, closed manifold boundary, no inverted hex.
    bool is_valid() const { return is_conforming() && boundary.is_closed_manifold() && n_inverted == 0; }
};

/// Measures a hex mesh; without a surface the distance is left empty.
QualityReport evaluate_quality(const HexMesh& mesh);

/// Measures a hex mesh and its two-sided distance to a reference surface.
QualityReport evaluate_quality(const HexMesh& mesh,
                               const TriMesh& surface,
                               const SurfaceDistanceOptions& options = {});

/// The same with the surface's index already built (SurfaceIndex(surface)).
QualityReport evaluate_quality(const HexMesh& mesh,
                               const TriMesh& surface,
                               const SurfaceIndex& surface_index,
                               const SurfaceDistanceOptions& options = {});

}  // namespace skelhex
