// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/hex_mesh_fields.h"

namespace skelhex {

/// One integer label per hex (block, arc, level, ...), written as cell data where the format
/// allows it (.vtk, .vtu, .msh); MEDIT .mesh keeps the first field as the element reference.
struct CellField {
    std::string name;
    std::vector<int> values;
};

/// How a writer encodes its file. `standard`: .vtu binary (raw appended arrays, zlib), every
/// other format ASCII. `ascii`: every format ASCII. `binary`: .vtu as standard, .msh 4.1 binary;
/// the text formats (.mesh, .vtk, .inp) refuse it.
enum class MeshEncoding { standard, ascii, binary };

struct HexMeshWriteOptions {
    MeshEncoding encoding = MeshEncoding::standard;
};

/// Writes a hex mesh; the format follows the extension: MEDIT .mesh (as HexaLab reads it),
/// legacy VTK .vtk, VTK XML .vtu, Gmsh .msh 4.1, Abaqus .inp (docs/formats.md). Corners are
/// written in VTK order. The file is written atomically: complete or not at all.
/// Throws IoError (unknown extension, an encoding the format lacks, cannot write) or InputError
/// (a field of the wrong size, an index out of range).
void write_hex_mesh(const std::filesystem::path& path,
                    const HexMesh& mesh,
                    const std::vector<CellField>& fields = {},
                    const HexMeshWriteOptions& options = {});

/// Writes a hex mesh with its fields (cell data: scaled Jacobian, part, part index, level;
/// point data: on the boundary; the boundary quads and their groups where the format holds
/// them: .msh physical groups, .inp sets and surfaces, .mesh quadrilaterals).
void write_hex_mesh(const std::filesystem::path& path,
                    const HexMesh& mesh,
                    const HexMeshFields& fields,
                    const HexMeshWriteOptions& options = {});

/// Throws IoError, as write_hex_mesh would, when path has no hex mesh extension, the format
/// has no such encoding, or no file can be created there.
void check_hex_mesh_output(const std::filesystem::path& path,
                           const HexMeshWriteOptions& options = {});

/// Writes the boundary quads of a mesh with their group ids: Wavefront .obj (a `g NAME` line
/// before each group's faces) or legacy VTK .vtk (an unstructured grid of quads, cell data
/// boundary_group); only the points of the boundary, renumbered in their order in the mesh. Throws
/// IoError.
void write_boundary_quads(const std::filesystem::path& path,
                          const HexMesh& mesh,
                          const HexMeshFields& fields);

/// Throws IoError, as write_boundary_quads would, for an extension it does not write or a
/// path where no file can be created.
void check_boundary_output(const std::filesystem::path& path);

/// Reads the hexahedra of a .mesh, .vtk, .vtu, .msh or .inp file (other elements are skipped;
/// VTK voxels become hexes): legacy .vtk ASCII in the classic or the 5.1 OFFSETS layout; .vtu
/// with ASCII, inline base64 or raw appended arrays, zlib-compressed or not; Gmsh 4.1 ASCII or
/// binary, or 2.2 ASCII; Abaqus C3D8 elements. Vertices that no hex uses may be NaN.
/// Throws IoError when the file cannot be opened, InputError when it is malformed, in a layout
/// not read, has no hex, a hex on a non-finite vertex or an index out of range; the message
/// names the file and the line.
HexMesh read_hex_mesh(const std::filesystem::path& path);

/// Reads a hex mesh held in memory as read_hex_mesh reads the file `name`: the format follows
/// its extension and the messages name it. Throws IoError for an unknown extension, InputError.
HexMesh parse_hex_mesh(std::string_view data, const std::filesystem::path& name);

}  // namespace skelhex
