// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

/// A boundary quad of a hex mesh: its corners wound outward, and the hex face it comes from.
struct BoundaryQuad {
    std::array<int, 4> corners;
    int hex = no_index;
    int local_face = no_index;  ///< index into hex_faces
};

/// Face adjacency of a hex mesh, built on demand and thrown away after use.
struct HexTopology {
    /// For every hex and local face: 6 * (neighbour hex) + (its local face), or no_index on the
    /// boundary (and on faces shared by more than two hexes).
    std::vector<std::array<int, 6>> opposite;
    std::vector<BoundaryQuad> boundary;
    int n_interior_faces = 0;
    int n_nonmanifold_faces = 0;       ///< quads in more than two hexes
    int n_misoriented_face_pairs = 0;  ///< two hexes wind a shared quad the same way
    int n_mismatched_face_pairs = 0;   ///< same 4 vertices, but another quad
};

/// Matches the faces of all hexes by their vertex ids.
HexTopology build_topology(const HexMesh& mesh);

/// Topological summary of the boundary quads: closed, manifold, genus.
struct BoundaryTopology {
    int n_quads = 0;
    int n_vertices = 0;
    int n_edges = 0;
    int n_open_edges = 0;            ///< edges in one boundary quad
    int n_nonmanifold_edges = 0;     ///< edges in more than two boundary quads
    int n_misoriented_edges = 0;     ///< edges traversed the same way by both quads
    int n_nonmanifold_vertices = 0;  ///< vertices whose quads form more than one fan
    int n_components = 0;
    int euler = 0;                   ///< V - E + F
    double genus = 0;                ///< sum over components of (2 - chi) / 2

    bool is_closed_manifold() const
    {
        return n_open_edges == 0 && n_nonmanifold_edges == 0 && n_misoriented_edges == 0 &&
               n_nonmanifold_vertices == 0;
    }
};

/// Closedness, manifoldness and genus of the boundary quads.
BoundaryTopology boundary_topology(const std::vector<BoundaryQuad>& boundary);

/// Number of hexes around every edge, split into interior and boundary edges.
struct EdgeValences {
    std::vector<int> interior;  ///< one entry per interior edge
    std::vector<int> boundary;  ///< one entry per boundary edge
};

/// Valence of every edge of the mesh; an edge is on the boundary when a boundary quad has it.
EdgeValences edge_valences(const HexMesh& mesh, const std::vector<BoundaryQuad>& boundary);

/// Connected components of hexes through shared faces.
int hex_components(const HexTopology& topology);

/// The hex corners at every point, in hex order: those of point v are corner[first[v]] to
/// corner[first[v + 1] - 1], each as 8 h + lv (hex h, local vertex lv).
struct PointCorners {
    std::vector<int> first;
    std::vector<int> corner;
};

PointCorners point_corners(const std::vector<std::array<int, 8>>& hexes, size_t n_points);

/// `points` (a flag per point) grown by `rings` rings of hexes: each ring adds the points of
/// every hex that has a point already in.
std::vector<bool> grow_by_rings(const HexMesh& mesh, std::vector<bool> points, int rings);

/// Per point, the mean length of the hex edges at it (1 for a point of no hex).
std::vector<double> mean_edge_lengths(const HexMesh& mesh);

/// Per point, the length of the shortest hex edge at it (1 for a point of no hex).
std::vector<double> shortest_edge_lengths(const HexMesh& mesh);

/// The boundary as triangles: every quad split into 4 around its centre, as hexcheck does.
TriMesh boundary_triangles(const HexMesh& mesh, const std::vector<BoundaryQuad>& boundary);

}  // namespace skelhex
