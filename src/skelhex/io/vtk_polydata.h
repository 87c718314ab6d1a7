// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/core/types.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"

namespace skelhex {

/// Cells of one kind (lines, polygons, strips): cell c has the point ids
/// connectivity[offsets[c]] .. connectivity[offsets[c + 1] - 1]. offsets starts with 0.
struct VtkCells {
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> offsets{0};

    std::size_t size() const { return offsets.size() - 1; }
};

/// A named point array: n_components values per point, point after point.
struct VtkPointArray {
    int n_components = 1;
    std::vector<double> values;
};

/// The PolyData of a VTK file, every point id checked to be in range and every coordinate
/// finite. Vertices (VTK "Verts") are not kept.
struct VtkPolyData {
    std::vector<Vec3> points;
    VtkCells lines;
    VtkCells polys;
    VtkCells strips;
    std::map<std::string, VtkPointArray> point_arrays;
};

/// Reads VTK XML PolyData (.vtp): inline ascii or base64 binary data, or appended data raw or
/// base64; zlib-compressed or not; UInt32 or UInt64 headers; either byte order; every integer
/// and float type; offsets with or without a leading 0; several pieces. Throws InputError naming
/// `file` and the cause.
VtkPolyData parse_vtk_xml_polydata(std::string_view data, const std::string& file);

/// Reads legacy VTK PolyData (.vtk), ASCII or BINARY, in the classic cell layout and the
/// OFFSETS/CONNECTIVITY layout of version 5.1; point data is not kept. Throws InputError
/// naming `file` and the line or section.
VtkPolyData parse_vtk_legacy_polydata(std::string_view data, const std::string& file);

/// The surface of a .vtp (`xml`) or legacy .vtk file: its polygons and triangle strips, quads
/// split along their shorter diagonal, larger polygons fan-triangulated (with a warning).
/// Throws InputError, also for a file without polygons.
TriMeshRead parse_vtk_surface(std::string_view data, const std::string& file, bool xml);

/// The centerline tree of a VMTK .vtp: its polylines, with the radius of the point array
/// `MaximumInscribedSphereRadius` (0, unknown, without it). Points at the same place (within
/// 1e-6 of the bounding-box diagonal) become one node, which merges the trunk that VMTK repeats
/// in every inlet-to-outlet line; zero-length segments are dropped. Throws InputError, also for
/// a file without lines.
SkeletonRead parse_vtp_centerlines(std::string_view data, const std::string& file);

}  // namespace skelhex
