// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

#include "skelhex/mesh/tri_mesh.h"
#include "skelhex/stages/split_along_arcs.h"

namespace skelhex {

/// The volume enclosed by a closed, outward surface.
double enclosed_volume(const TriMesh& surface);

/// The hex count that fills `volume` with cubes of edge `edge_length`.
double hexes_for_edge_length(double volume, double edge_length);

struct ChooseSizeOptions {
    bool pillow = true;       ///< the fitted mesh gets one pillow hex per boundary quad
    int max_refinement = 16;  ///< the largest factor of the fitted mesh's refinement
    double min_aspect = 0.3;  ///< cells at most this much shorter along the arc than across ...
    double max_aspect = 2.5;  ///< ... and at most this much longer
    /// Counts within this ratio of the target are all acceptable; among them the choice weighs
    /// the cells' shape and the fitted mesh's size, beyond it the count alone.
    double count_tolerance = 1.15;
    /// Cost of cells away from cubes, per unit of the mean |ln aspect| over the layers' hexes.
    double shape_weight = 0.1;
    /// Cost of fitting a finer mesh than `reference_fitted_hexes` (the default level's), per
    /// unit of ln of the ratio: projecting finer grids folds more quads over small features
    /// (CACTUS fitted at 6 x 6 cells a section: min SJ .21), refining the fitted mesh does not.
    double fit_weight = 0.2;
    /// ... and of fitting a coarser one: its sections follow the surface less closely
    /// (2 x 2 cells a section), so it serves only counts below the default's.
    double coarse_fit_weight = 1.0;
    double reference_fitted_hexes = 0;  ///< 0: these layers unsplit
};

/// How a target hex count is reached from a gridded structure: its layers along the arcs
/// split so that the cells have the chosen aspect, the fitted mesh then refined by an integer
/// factor in every direction. Counts are exact: the pillow adds one hex per boundary quad.
struct SizeChoice {
    double target_hexes = 0;
    /// How the structure was gridded, set by the caller: at `level`, every hex then split
    /// section_factor per direction (level 2 and 1, or level 1 and 3: sections of 4 or 6 cells).
    int level = 2;
    int section_factor = 1;
    int refinement = 1;                ///< factor of the fitted mesh's refinement, per direction
    double aspect = 1;                 ///< cell length along the arc over across, as targeted
                                       ///< (layers unsplit: their geometric mean)
    std::vector<int> layer_splits;     ///< per layer of the ArcLayers
    std::int64_t fitted_hexes = 0;     ///< of the fitted mesh, pillow included
    std::int64_t predicted_hexes = 0;  ///< of the final mesh
    int n_layers = 0;
    int n_layers_split = 0;
    int max_layer_splits = 1;
    double cost = 0;  ///< the lower the better (ChooseSizeOptions)
    /// Set by the pipeline: the mesh fitted at the chosen gridding was worse than the default's
    /// (min SJ below 0.9 of it, more inverted hexes, or over 10 % farther from the surface), so
    /// the default's fitted mesh was refined instead, by the factor nearest the count.
    bool fell_back = false;
    /// Set by the pipeline: each branch gridded at its own level (choose_branch_size), from
    /// min_branch_level to `level`, and no layer split.
    bool branch_levels = false;
    int min_branch_level = 0;
};

SizeChoice choose_size(const ArcLayers& layers,
                       double target_hexes,
                       const ChooseSizeOptions& options = {});

/// `factor` as its prime factors, smallest first (refinement steps: 4 -> 2, 2).
std::vector<int> prime_factors(int factor);

}  // namespace skelhex
