// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <string>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/io/text_scanner.h"
#include "skelhex/io/text_writer.h"

// The boundary quads of a hex mesh, with their groups: --boundary-out.
namespace skelhex {

namespace {

namespace fs = std::filesystem;
using namespace detail;

enum class SkinFormat { obj, vtk };

SkinFormat skin_format(const fs::path& path)
{
    const std::string ext = lower(path.extension().string());
    if (ext == ".obj") return SkinFormat::obj;
    if (ext == ".vtk") return SkinFormat::vtk;
    throw IoError("cannot write " + path.string() + ": unknown boundary extension '" +
                  path.extension().string() + "' (supported: .obj, .vtk)");
}

/// The points of the boundary in their order in the mesh, and every mesh point's new index.
struct SkinPoints {
    std::vector<int> points;
    std::vector<int> index;
};

SkinPoints skin_points(const HexMesh& mesh, const std::vector<BoundaryFace>& boundary)
{
    SkinPoints skin;
    skin.index.assign(mesh.points.size(), no_index);
    for (const BoundaryFace& face : boundary) {
        for (const int v : face.corners) skin.index[v] = 0;
    }
    for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v) {
        if (skin.index[v] == no_index) continue;
        skin.index[v] = static_cast<int>(skin.points.size());
        skin.points.push_back(v);
    }
    return skin;
}

/// A group name on a `g` line: no blanks.
std::string obj_name(const std::string& name, std::size_t g)
{
    if (name.empty()) return "group" + std::to_string(g);
    std::string out = name;
    for (char& c : out) {
        if (static_cast<unsigned char>(c) <= 32 || c == 127) c = '_';
    }
    return out;
}

void write_obj(Writer& out,
               const HexMesh& mesh,
               const HexMeshFields& fields,
               const SkinPoints& skin)
{
    out << "# skelhex boundary quads, grouped by boundary group\n";
    for (const int v : skin.points) {
        out << "v ";
        write_point(out, mesh.points[v]);
        out << '\n';
    }
    for (std::size_t g = 0; g < fields.group_names.size(); ++g) {
        out << "g " << obj_name(fields.group_names[g], g) << '\n';
        for (const BoundaryFace& face : fields.boundary) {
            if (face.group != static_cast<int>(g)) continue;
            out << 'f';
            for (const int v : face.corners) out << ' ' << skin.index[v] + 1;
            out << '\n';
        }
    }
}

void write_vtk(Writer& out,
               const HexMesh& mesh,
               const HexMeshFields& fields,
               const SkinPoints& skin)
{
    const auto n = static_cast<long long>(fields.boundary.size());
    out << "# vtk DataFile Version 3.0\nskelhex boundary quads\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    out << "POINTS " << skin.points.size() << " double\n";
    for (const int v : skin.points) {
        write_point(out, mesh.points[v]);
        out << '\n';
    }
    out << "CELLS " << n << ' ' << 5 * n << '\n';
    for (const BoundaryFace& face : fields.boundary) {
        out << '4';
        for (const int v : face.corners) out << ' ' << skin.index[v];
        out << '\n';
    }
    out << "CELL_TYPES " << n << '\n';
    for (long long q = 0; q < n; ++q) out << "9\n";  // VTK_QUAD
    out << "CELL_DATA " << n << "\nSCALARS boundary_group int 1\nLOOKUP_TABLE default\n";
    for (const BoundaryFace& face : fields.boundary) out << face.group << '\n';
}

}  // namespace

void check_boundary_output(const std::filesystem::path& path)
{
    skin_format(path);
    check_can_write(path);
}

void write_boundary_quads(const std::filesystem::path& path,
                          const HexMesh& mesh,
                          const HexMeshFields& fields)
{
    const SkinFormat format = skin_format(path);
    for (const BoundaryFace& face : fields.boundary) {
        for (const int v : face.corners) {
            if (v < 0 || v >= static_cast<int>(mesh.points.size()) || face.group < 0 ||
                face.group >= static_cast<int>(fields.group_names.size())) {
                throw InputError("cannot write " + path.string() +
                                 ": a boundary quad out of range");
            }
        }
    }
    const SkinPoints skin = skin_points(mesh, fields.boundary);
    write_atomically(path, [&](Writer& out) {
        if (format == SkinFormat::obj) {
            write_obj(out, mesh, fields, skin);
        } else {
            write_vtk(out, mesh, fields, skin);
        }
    });
}

}  // namespace skelhex
