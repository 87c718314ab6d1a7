// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_mesh_io.h"

#include <optional>
#include <string>

#include "skelhex/core/error.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/hex_formats.h"
#include "skelhex/io/input_file.h"

namespace skelhex {

namespace {

namespace fs = std::filesystem;
using namespace detail;

enum class Format { medit, vtk, vtu, gmsh };

constexpr std::string_view supported_extensions = ".mesh, .vtk, .vtu, .msh";

std::optional<Format> format_of(const fs::path& path)
{
    const std::string ext = lower(path.extension().string());
    if (ext == ".mesh") return Format::medit;
    if (ext == ".vtk") return Format::vtk;
    if (ext == ".vtu") return Format::vtu;
    if (ext == ".msh") return Format::gmsh;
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

}  // namespace

void check_hex_mesh_output(const std::filesystem::path& path)
{
    output_format(path);
    check_can_write(path);
}

void write_hex_mesh(const std::filesystem::path& path,
                    const HexMesh& mesh,
                    const std::vector<CellField>& fields)
{
    const Format format = output_format(path);
    for (const CellField& field : fields) {
        if (field.values.size() != mesh.hexes.size()) {
            throw InputError("cannot write " + path.string() + ": cell field '" + field.name +
                             "' has " + std::to_string(field.values.size()) +
                             " values, but the mesh has " + std::to_string(mesh.hexes.size()) +
                             " hexes");
        }
    }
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
    write_atomically(path, [&](Writer& out) {
        switch (format) {
            case Format::medit:
                write_medit(out, mesh, fields);
                break;
            case Format::vtk:
                write_vtk(out, mesh, fields);
                break;
            case Format::vtu:
                write_vtu(out, mesh, fields);
                break;
            case Format::gmsh:
                write_gmsh(out, mesh, fields);
                break;
        }
    });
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

