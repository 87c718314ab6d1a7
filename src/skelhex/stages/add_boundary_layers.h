// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

/// Graded boundary layers (docs/pipeline.md, Boundary layers): `count` layers of hexes over the
/// whole boundary, layer 0 at the wall `first_thickness` thick, each next one inward `growth`
/// times the one outside it. The wall stays where it is; the input's boundary points move
/// inward by the layers' total depth, so that the input's boundary hexes give up that depth.
struct BoundaryLayerOptions {
    int count = 0;                ///< layers; 0 leaves the mesh as it is
    double first_thickness = 0.02;  ///< of layer 0: absolute, or times the local radius
    bool relative_to_radius = true;  ///< first_thickness is a fraction of the local radius
    double growth = 1.2;          ///< thickness of layer k + 1 over that of layer k
    /// A wall point moves inward along its offset direction, which is as long as it must be for
    /// every quad at the point to move by the same depth along its own normal (the mean of their
    /// unit normals over its squared length): at a right-angled crease, 1.41 times the depth.
    /// Capped at this many times the depth at sharper creases.
    double max_offset_stretch = 2;
};

/// The depth below the wall of the inner face of layer k - 1 (the total of layers 0 .. k - 1),
/// for a first layer `first` thick growing by `growth`.
double layers_depth(double first, double growth, int k);

/// The first layer's thickness where the local radius is `radius`.
double first_layer_at(const BoundaryLayerOptions& options, double radius);

/// Why layers of `options` cannot be made under a wall whose local radius is at most
/// `largest_radius`: they would be as deep as the radius or deeper (for a thickness relative to
/// the radius, whatever the radius). Nothing when they can.
std::optional<std::string> layers_too_deep(const BoundaryLayerOptions& options, double largest_radius);

struct BoundaryLayers {
    /// The input's points first (same indices; its boundary points moved inward), then per
    /// layer depth 0 (the wall) .. count - 1 a copy of each boundary point; the input's hexes
    /// first (same indices), then layer 0's hexes, layer 1's, ... one per boundary quad each.
    /// A layer hex has its outer face (the wall side) as corners 4..7.
    HexMesh mesh;
    std::vector<int> layer;         ///< per layer hex: its layer, 0 at the wall
    std::vector<int> layer_owner;   ///< per layer hex: the input hex whose boundary face it covers
    std::vector<int> owner_face;    ///< per layer hex: that face, an index into hex_faces
    std::vector<double> asked;      ///< per layer hex: the thickness asked (mean over its corners)
    std::vector<bool> on_wall;      ///< per point of `mesh`: on its boundary
    std::vector<bool> in_layers;    ///< per point of `mesh`: a corner of a layer hex
    BoundaryLayerOptions options;   ///< as asked
    struct Stats {
        int n_wall_points = 0;
        double max_stretch = 1;   ///< the largest offset length over the depth (creases)
        int n_inverted = 0;       ///< hexes with a scaled Jacobian <= 0 after the layers
        double min_sj = 1;        ///< of every hex after the layers
    } stats;
};

/// `local_radius` per point of `mesh` (only its boundary points are read; may be empty when
/// the thickness is absolute): the pipeline takes it from the skeleton (skeleton_radius_at).
BoundaryLayers add_boundary_layers(const HexMesh& mesh,
                                   const std::vector<double>& local_radius,
                                   const BoundaryLayerOptions& options);

}  // namespace skelhex
