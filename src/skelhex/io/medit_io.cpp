// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_formats.h"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_check.h"

// MEDIT .mesh (ASCII), as HexaLab reads it.
namespace skelhex::detail {

namespace {

/// A section keyword starts with a letter; nan and inf are numbers.
bool is_medit_keyword(std::string_view t)
{
    if (t.empty()) return false;
    const char c = t[0];
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))) return false;
    const std::string l = lower(t);
    return l != "nan" && l != "inf" && l != "infinity" && l.rfind("nan(", 0) != 0;
}

/// Numbers per entry of the MEDIT sections skipped here; -1 means Dimension + 1, -2 Dimension.
int medit_entry_size(const std::string& keyword)
{
    static const std::unordered_map<std::string, int> sizes = {
        {"vertices", -1},
        {"edges", 3},
        {"triangles", 4},
        {"quadrilaterals", 5},
        {"quads", 5},
        {"tetrahedra", 5},
        {"prisms", 7},
        {"pyramids", 6},
        {"hexahedra", 9},
        {"hexaedra", 9},
        {"corners", 1},
        {"ridges", 1},
        {"requiredvertices", 1},
        {"requirededges", 1},
        {"requiredtriangles", 1},
        {"requiredquadrilaterals", 1},
        {"requiredtetrahedra", 1},
        {"requiredhexahedra", 1},
        {"normals", -2},
        {"tangents", -2},
        {"normalatvertices", 2},
        {"tangentatvertices", 2},
        {"normalattrianglevertices", 3},
        {"normalatquadrilateralvertices", 3},
        {"tangentatedges", 3},
        {"edgesp2", 4},
        {"trianglesp2", 7},
        {"quadrilateralsq2", 10},
        {"tetrahedrap2", 11},
        {"hexahedraq2", 28},
    };
    const auto it = sizes.find(keyword);
    return it == sizes.end() ? 0 : it->second;
}

/// Guesses the entry size of an unknown section from the numbers up to the next keyword.
int infer_medit_entry_size(const Source& src, Scanner in, int n, std::string_view keyword)
{
    const std::size_t start = in.last();
    long long numbers = 0;
    while (true) {
        const std::string_view t = in.token();
        if (t.empty() || is_medit_keyword(t)) break;
        ++numbers;
    }
    if (n == 0 || numbers % n != 0 || numbers / n > 1000) {
        src.fail(start, "cannot skip the unknown section " + std::string(keyword));
    }
    return static_cast<int>(numbers / n);
}

}  // namespace

HexMesh read_medit(const Source& src)
{
    if (src.text.substr(0, 4096).find('\0') != std::string_view::npos) {
        src.fail_file("binary data; binary .meshb files are not supported");
    }
    Scanner in(src, '#');
    if (!in.skip_blanks()) src.fail_file("the file is empty");

    HexMesh mesh;
    std::vector<std::size_t> hex_pos;
    bool has_vertices = false;
    constexpr int dim = 3;  // Dimension must be 3
    while (true) {
        const std::string_view raw = in.token();
        if (raw.empty()) break;
        const std::string keyword = lower(raw);
        if (keyword == "end") break;
        if (keyword == "meshversionformatted") {
            in.integer("a format version");
            continue;
        }
        if (keyword == "dimension") {
            const long long d = in.integer("the dimension");
            if (d != 3) in.fail("Dimension " + std::to_string(d) + " mesh, expected Dimension 3");
            continue;
        }
        if (raw[0] == '"') {  // a quoted string, e.g. after Geometry
            std::string_view t = raw;
            while (t.size() < 2 || t.back() != '"') {
                t = in.required_token("the end of a quoted string");
            }
            continue;
        }
        if (!is_medit_keyword(raw)) in.fail("expected a section keyword, found " + shown(raw));
        const std::string_view next = in.peek();
        if (next.empty() || !to_integer(next)) continue;  // a keyword without a count

        if (keyword == "vertices") {
            if (has_vertices) in.fail("a second Vertices section");
            has_vertices = true;
            const int n = in.count("vertices", dim + 1);
            mesh.points.resize(n);
            for (int v = 0; v < n; ++v) {
                for (int d = 0; d < 3; ++d) mesh.points[v][d] = in.real("a vertex coordinate");
                in.real("a vertex reference");
            }
        } else if (keyword == "hexahedra" || keyword == "hexaedra") {
            const int n = in.count("hexahedra", 9);
            const auto n_points = static_cast<long long>(mesh.points.size());
            mesh.hexes.reserve(mesh.hexes.size() + n);
            hex_pos.reserve(hex_pos.size() + n);
            for (int h = 0; h < n; ++h) {
                std::array<int, 8> hex{};
                in.skip_blanks();
                hex_pos.push_back(in.pos());
                for (int lv = 0; lv < 8; ++lv) {
                    const long long id = in.integer("a vertex id");
                    if (id < 1 || id > INT_MAX || (has_vertices && id > n_points)) {
                        in.fail("hexahedron " + std::to_string(mesh.hexes.size() + 1) +
                                " uses vertex " + std::to_string(id) + ", but there are " +
                                std::to_string(n_points) + " vertices");
                    }
                    hex[lv] = static_cast<int>(id - 1);
                }
                in.real("a hexahedron reference");
                mesh.hexes.push_back(hex);
            }
        } else {
            const long long section_start = static_cast<long long>(in.pos());
            int size = medit_entry_size(keyword);
            if (size == -1) size = dim + 1;
            if (size == -2) size = dim;
            const int n = in.count(keyword, std::max(size, 1));
            if (size == 0) size = infer_medit_entry_size(src, in, n, raw);
            const std::string what = "a number in " + std::string(raw);
            for (long long i = 0; i < static_cast<long long>(n) * size; ++i) {
                const std::string_view t = in.required_token(what);
                if (is_medit_keyword(t)) {
                    in.fail("expected a number in section " + std::string(raw) +
                            " (started at line " + std::to_string(src.line_of(section_start)) +
                            "), found " + shown(t));
                }
            }
        }
    }
    if (!has_vertices) src.fail_file("no Vertices section");
    Naming naming("hexahedron", "vertex", "vertices");
    naming.vertex_base = 1;
    naming.hex_labels.resize(mesh.hexes.size());
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
        naming.hex_labels[h] = static_cast<long long>(h) + 1;
    }
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

void write_medit(Writer& out, const HexMesh& mesh, const MeshData& data)
{
    const DataArray* vertex_ref = MeshData::first_integers(data.points);
    const DataArray* hex_ref = MeshData::first_integers(data.cells);
    out << "MeshVersionFormatted 1\nDimension 3\n\nVertices\n" << mesh.points.size() << '\n';
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        write_point(out, mesh.points[v]);
        out << ' ' << (vertex_ref ? vertex_ref->integers[v] : 0) << '\n';
    }
    if (!data.boundary.empty()) {
        out << "\nQuadrilaterals\n" << data.boundary.size() << '\n';
        for (const BoundaryFace& face : data.boundary) {
            for (const int v : face.corners) out << v + 1 << ' ';
            out << face.group + 1 << '\n';
        }
    }
    out << "\nHexahedra\n" << mesh.hexes.size() << '\n';
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
        for (const int v : mesh.hexes[h]) out << v + 1 << ' ';
        out << (hex_ref ? hex_ref->integers[h] : 0) << '\n';
    }
    out << "\nEnd\n";
}

}  // namespace skelhex::detail
