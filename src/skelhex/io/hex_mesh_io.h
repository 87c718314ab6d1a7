// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

/// One integer label per hex (block, arc, level, ...), written as cell data where the format
/// allows it (.vtk, .vtu, .msh); MEDIT .mesh keeps the first field as the element reference.
struct CellField {
    std::string name;
    std::vector<int> values;
};

/// Writes a hex mesh; the format follows the extension: MEDIT .mesh (ASCII, as HexaLab reads
/// it), legacy VTK .vtk (ASCII), VTK XML .vtu (ASCII), Gmsh .msh 4.1 (ASCII). Corners are
/// written in VTK order. The file is written atomically: complete or not at all.
/// Throws IoError (unknown extension, cannot write) or InputError (a field of the wrong size).
void write_hex_mesh(const std::filesystem::path& path,
                    const HexMesh& mesh,
                    const std::vector<CellField>& fields = {});

/// Throws IoError, as write_hex_mesh would, when path has no hex mesh extension or no file can
/// be created there.
void check_hex_mesh_output(const std::filesystem::path& path);

/// Reads the hexahedra of a .mesh, .vtk, .vtu or .msh file (other elements are skipped; VTK
/// voxels become hexes). ASCII only: legacy .vtk in the classic or the 5.1 OFFSETS layout,
/// .vtu with format="ascii" arrays, Gmsh 4.1 or 2.2. Vertices that no hex uses may be NaN.
/// Throws IoError when the file cannot be opened, InputError when it is malformed, binary, has
/// no hex, a hex on a non-finite vertex or an index out of range; the message names the file
/// and the line.
HexMesh read_hex_mesh(const std::filesystem::path& path);

/// Reads a hex mesh held in memory as read_hex_mesh reads the file `name`: the format follows
/// its extension and the messages name it. Throws IoError for an unknown extension, InputError.
HexMesh parse_hex_mesh(std::string_view data, const std::filesystem::path& name);

}  // namespace skelhex
