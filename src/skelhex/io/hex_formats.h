// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/io/mesh_data.h"
#include "skelhex/io/text_scanner.h"
#include "skelhex/io/text_writer.h"

/// The hex mesh formats, one file each; hex_mesh_io.cpp dispatches on the extension.
namespace skelhex::detail {

/// VTK cell types read and written here.
constexpr int vtk_voxel = 11;
constexpr int vtk_hexahedron = 12;

/// Gmsh element types of the 8-node hexahedron and the 4-node quadrangle.
constexpr int gmsh_hexahedron = 5;
constexpr int gmsh_quadrangle = 3;

/// VTK_VOXEL numbers its corners lexicographically; this picks them in hexahedron order.
constexpr std::array<int, 8> voxel_to_hex = {0, 1, 3, 2, 4, 5, 7, 6};

HexMesh read_medit(const Source& src);
HexMesh read_vtk(const Source& src);
HexMesh read_vtu(const Source& src);
HexMesh read_gmsh(const Source& src);
HexMesh read_abaqus(const Source& src);

void write_medit(Writer& out, const HexMesh& mesh, const MeshData& data);
void write_vtk(Writer& out, const HexMesh& mesh, const MeshData& data);
void write_vtu(Writer& out, const HexMesh& mesh, const MeshData& data);
void write_gmsh(Writer& out, const HexMesh& mesh, const MeshData& data);
void write_abaqus(Writer& out, const HexMesh& mesh, const MeshData& data);

}  // namespace skelhex::detail
