// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>

#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/tri_mesh.h"

/// The surface formats, one file each; tri_mesh_io.cpp dispatches on the extension.
namespace skelhex::surface_io {

TriMeshRead read_obj(const std::string& file, std::string_view text);
TriMeshRead read_off(const std::string& file, std::string_view text);
TriMeshRead read_ply(const std::string& file, std::string_view text);
TriMeshRead read_stl(const std::string& file, std::string_view data);

std::string obj_text(const TriMesh& mesh);
std::string off_text(const TriMesh& mesh);
std::string ply_bytes(const TriMesh& mesh);
std::string stl_bytes(const TriMesh& mesh);

}  // namespace skelhex::surface_io
