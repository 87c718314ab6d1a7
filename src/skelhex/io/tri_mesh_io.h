// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

/// A surface as read from a file, with what the reader noticed but could handle.
struct TriMeshRead {
    TriMesh mesh;
    std::vector<std::string> warnings;  ///< e.g. "3 quads split into triangles"
};

/// Reads a triangle surface; the format follows the extension (in any case): .obj, .off, .ply
/// (ASCII or binary), .stl (ASCII or binary; corners at exactly the same place are welded).
/// Polygons are fan-triangulated (with a warning).
/// Throws IoError when the file cannot be opened, InputError when it is empty, truncated,
/// malformed, has non-finite coordinates or indices out of range; the message names the file
/// and the line or element.
TriMeshRead read_tri_mesh(const std::filesystem::path& path);

/// Reads a surface held in memory as read_tri_mesh reads the file `name`: the format follows
/// its extension and the messages name it. Throws InputError.
TriMeshRead parse_tri_mesh(std::string_view data, const std::filesystem::path& name);

/// Writes a triangle surface (.obj, .off, .ply binary with double coordinates, .stl binary)
/// atomically: the file appears complete or not at all. Throws IoError, or InputError when a
/// triangle index is out of range.
void write_tri_mesh(const std::filesystem::path& path, const TriMesh& mesh);

}  // namespace skelhex
