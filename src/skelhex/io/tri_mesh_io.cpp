// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/tri_mesh_io.h"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "skelhex/core/error.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/input_file.h"
#include "skelhex/io/surface_formats.h"
#include "skelhex/io/surface_text.h"
#include "skelhex/io/vtk_polydata.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

using namespace surface_io;

std::string lower_extension(const fs::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) {
        return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    });
    return ext;
}

std::string read_whole_file(const fs::path& path)
{
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw IoError("cannot read " + path.string() + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw IoError("cannot open " + path.string() + ": " +
                      std::generic_category().message(errno));
    }
    std::string data;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) data.append(buffer, in.gcount());
    if (in.bad()) throw IoError("cannot read " + path.string());
    return data;
}

/// The lower-case extension of a surface file; throws InputError for one that is not read.
std::string surface_extension(const std::filesystem::path& path)
{
    const std::string ext = lower_extension(path);
    if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".vtp" && ext != ".vtk") {
        throw InputError(path.string() + ": unsupported surface format '" + ext +
                         "' (use .obj, .off, .ply, .stl, .vtp or .vtk)");
    }
    return ext;
}

}  // namespace

TriMeshRead parse_tri_mesh(std::string_view data, const std::filesystem::path& name)
{
    const std::string file = name.string();
    const std::string ext = surface_extension(name);
    if (data.empty()) fail(file, "empty file");
    if (ext == ".obj") return read_obj(file, data);
    if (ext == ".off") return read_off(file, data);
    if (ext == ".ply") return read_ply(file, data);
    if (ext == ".vtp" || ext == ".vtk") return parse_vtk_surface(data, file, ext == ".vtp");
    return read_stl(file, data);
}

TriMeshRead read_tri_mesh(const std::filesystem::path& path)
{
    check_can_read(path);
    surface_extension(path);
    return parse_tri_mesh(read_whole_file(path), path);
}

void write_tri_mesh(const std::filesystem::path& path, const TriMesh& mesh)
{
    const std::string file = path.string();
    const int n = static_cast<int>(mesh.points.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int c : mesh.triangles[t]) {
            if (c < 0 || c >= n) {
                throw InputError("cannot write " + file + ": triangle " + std::to_string(t) +
                                 " has vertex index " + std::to_string(c) + " out of range (" +
                                 std::to_string(n) + " vertices)");
            }
        }
    }
    const std::string ext = lower_extension(path);
    if (ext == ".obj") {
        write_text_file(path, obj_text(mesh));
    } else if (ext == ".off") {
        write_text_file(path, off_text(mesh));
    } else if (ext == ".ply") {
        write_text_file(path, ply_bytes(mesh));
    } else if (ext == ".stl") {
        write_text_file(path, stl_bytes(mesh));
    } else {
        throw IoError("cannot write " + file + ": unsupported surface format '" + ext +
                      "' (use .obj, .off, .ply or .stl)");
    }
}

}  // namespace skelhex
