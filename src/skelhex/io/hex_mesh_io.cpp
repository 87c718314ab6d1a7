// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_mesh_io.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/hex_formats.h"
#include "skelhex/io/input_file.h"
#include "skelhex/io/mesh_data.h"

namespace skelhex {

namespace {

namespace fs = std::filesystem;
using namespace detail;

enum class Format { medit, vtk, vtu, gmsh, abaqus };

constexpr std::string_view supported_extensions = ".mesh, .vtk, .vtu, .msh, .inp";

std::optional<Format> format_of(const fs::path& path)
{
    const std::string ext = lower(path.extension().string());
    if (ext == ".mesh") return Format::medit;
    if (ext == ".vtk") return Format::vtk;
    if (ext == ".vtu") return Format::vtu;
    if (ext == ".msh") return Format::gmsh;
    if (ext == ".inp") return Format::abaqus;
    return std::nullopt;
}

Format output_format(const fs::path& path)
{
    const std::optional<Format> format = format_of(path);
    if (!format) {
        throw IoError("cannot write " + path.string() + ": unknown hex mesh extension '" +
                      path.extension().string() +
                      "' (supported: " + std::string(supported_extensions) + ")");
    }
    return *format;
}

/// The format of a hex mesh file; throws IoError for an extension that is not read.
Format input_format(const fs::path& path)
{
    const std::optional<Format> format = format_of(path);
    if (!format) {
        throw IoError("cannot read " + path.string() + ": unknown hex mesh extension '" +
                      path.extension().string() +
                      "' (supported: " + std::string(supported_extensions) + ")");
    }
    return *format;
}

/// Whether the file is written in the format's binary layout; throws IoError for an encoding
/// that the format does not have.
bool is_binary(const fs::path& path, Format format, MeshEncoding encoding)
{
    const bool has_binary = format == Format::vtu || format == Format::gmsh;
    if (encoding == MeshEncoding::binary && !has_binary) {
        throw IoError("cannot write " + path.string() + ": " + path.extension().string() +
                      " is a text format (binary output: .vtu, .msh)");
    }
    if (encoding == MeshEncoding::standard) return format == Format::vtu;
    return encoding == MeshEncoding::binary;
}

void check_indices(const fs::path& path, const HexMesh& mesh)
{
    const auto n_points = static_cast<int>(mesh.points.size());
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
        for (const int v : mesh.hexes[h]) {
            if (v < 0 || v >= n_points) {
                throw InputError("cannot write " + path.string() + ": hex " + std::to_string(h) +
                                 " uses point " + std::to_string(v) + ", but the mesh has " +
                                 std::to_string(n_points) + " points");
            }
        }
    }
}

void check_sizes(const fs::path& path,
                 const std::vector<DataArray>& arrays,
                 std::size_t n,
                 std::string_view what)
{
    for (const DataArray& array : arrays) {
        if (array.size() != n) {
            throw InputError("cannot write " + path.string() + ": field '" + array.name + "' has " +
                             std::to_string(array.size()) + " values, but the mesh has " +
                             std::to_string(n) + " " + std::string(what));
        }
    }
}

void write_data(const fs::path& path,
                const HexMesh& mesh,
                MeshData data,
                const HexMeshWriteOptions& options)
{
    const Format format = output_format(path);
    data.binary = is_binary(path, format, options.encoding);
    check_sizes(path, data.cells, mesh.hexes.size(), "hexes");
    check_sizes(path, data.points, mesh.points.size(), "points");
    check_indices(path, mesh);
    const auto n_points = static_cast<int>(mesh.points.size());
    for (const BoundaryFace& face : data.boundary) {
        for (const int v : face.corners) {
            if (v < 0 || v >= n_points || face.group < 0 ||
                face.group >= static_cast<int>(data.group_names.size())) {
                throw InputError("cannot write " + path.string() +
                                 ": a boundary quad out of range");
            }
        }
    }
    if (!data.origin.empty() && data.origin.size() != mesh.hexes.size()) {
        throw InputError("cannot write " + path.string() +
                         ": the hex origins do not match the hexes");
    }
    write_atomically(path, [&](Writer& out) {
        switch (format) {
            case Format::medit:
                write_medit(out, mesh, data);
                break;
            case Format::vtk:
                write_vtk(out, mesh, data);
                break;
            case Format::vtu:
                write_vtu(out, mesh, data);
                break;
            case Format::gmsh:
                write_gmsh(out, mesh, data);
                break;
            case Format::abaqus:
                write_abaqus(out, mesh, data);
                break;
        }
    });
}

}  // namespace

void check_hex_mesh_output(const std::filesystem::path& path, const HexMeshWriteOptions& options)
{
    is_binary(path, output_format(path), options.encoding);
    check_can_write(path);
}

void write_hex_mesh(const std::filesystem::path& path,
                    const HexMesh& mesh,
                    const std::vector<CellField>& fields,
                    const HexMeshWriteOptions& options)
{
    write_data(path, mesh, mesh_data(fields), options);
}

void write_hex_mesh(const std::filesystem::path& path,
                    const HexMesh& mesh,
                    const HexMeshFields& fields,
                    const HexMeshWriteOptions& options)
{
    write_data(path, mesh, mesh_data(fields), options);
}

HexMesh parse_hex_mesh(std::string_view data, const std::filesystem::path& name)
{
    const Format format = input_format(name);
    const Source src{data, name.string()};
    switch (format) {
        case Format::medit:
            return read_medit(src);
        case Format::vtk:
            return read_vtk(src);
        case Format::vtu:
            return read_vtu(src);
        case Format::gmsh:
            return read_gmsh(src);
        case Format::abaqus:
            return read_abaqus(src);
    }
    return {};
}

HexMesh read_hex_mesh(const std::filesystem::path& path)
{
    check_can_read(path);
    input_format(path);
    return parse_hex_mesh(read_file(path), path);
}

}  // namespace skelhex

