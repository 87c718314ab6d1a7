// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_formats.h"

#include <string>
#include <string_view>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_check.h"

// Legacy VTK .vtk (ASCII unstructured grid).
namespace skelhex::detail {

namespace {

/// The cells of a VTK file before their types are known.
struct VtkCells {
    std::vector<int> connectivity;
    std::vector<long long> offsets;  ///< n_cells + 1 entries
};

VtkCells read_vtk_classic_cells(Scanner& in, int n_cells, int n_points)
{
    const int size = in.count("CELLS entries", 1);
    if (n_cells > size) {
        in.fail("CELLS has " + std::to_string(n_cells) + " cells in " + std::to_string(size) +
                " numbers");
    }
    VtkCells cells;
    cells.connectivity.reserve(static_cast<std::size_t>(size - n_cells));
    cells.offsets.reserve(static_cast<std::size_t>(n_cells) + 1);
    cells.offsets.push_back(0);
    long long used = 0;
    for (int c = 0; c < n_cells; ++c) {
        const long long k = in.integer("the number of points of a cell");
        // Compared before adding: 1 + k may not fit a long long.
        if (k < 0 || k >= size - used) {
            in.fail("cell " + std::to_string(c) + " has " + std::to_string(k) +
                    " points, more than CELLS size " + std::to_string(size) + " allows");
        }
        used += 1 + k;
        for (long long i = 0; i < k; ++i) {
            const long long id = in.integer("a point id");
            if (id < 0 || id >= n_points) {
                in.fail("cell " + std::to_string(c) + " uses point " + std::to_string(id) +
                        ", but there are " + std::to_string(n_points) + " points");
            }
            cells.connectivity.push_back(static_cast<int>(id));
        }
        cells.offsets.push_back(static_cast<long long>(cells.connectivity.size()));
    }
    if (used != size) {
        in.fail("CELLS size is " + std::to_string(size) + " but its cells use " +
                std::to_string(used) + " numbers");
    }
    return cells;
}

VtkCells read_vtk51_cells(Scanner& in, int n_offsets, int n_points)
{
    const int size = in.count("CONNECTIVITY entries", 1);
    in.expect("OFFSETS");
    in.required_token("the OFFSETS data type");
    VtkCells cells;
    cells.offsets.reserve(static_cast<std::size_t>(n_offsets));
    for (int i = 0; i < n_offsets; ++i) {
        const long long offset = in.integer("an offset");
        const long long previous = cells.offsets.empty() ? 0 : cells.offsets.back();
        if (offset < previous || offset > size || (i == 0 && offset != 0)) {
            in.fail("OFFSETS entry " + std::to_string(i) + " is " + std::to_string(offset) +
                    ": offsets must start at 0, grow and stay within " + std::to_string(size));
        }
        cells.offsets.push_back(offset);
    }
    if (n_offsets > 0 && cells.offsets.back() != size) {
        in.fail("the last offset is " + std::to_string(cells.offsets.back()) +
                ", but CONNECTIVITY has " + std::to_string(size) + " entries");
    }
    if (n_offsets == 0) cells.offsets.push_back(0);
    in.expect("CONNECTIVITY");
    in.required_token("the CONNECTIVITY data type");
    cells.connectivity.reserve(static_cast<std::size_t>(size));
    for (int i = 0; i < size; ++i) {
        const long long id = in.integer("a point id");
        if (id < 0 || id >= n_points) {
            const auto it = std::upper_bound(cells.offsets.begin(), cells.offsets.end(), i);
            const auto c = static_cast<long long>(it - cells.offsets.begin()) - 1;
            in.fail("cell " + std::to_string(c) + " uses point " + std::to_string(id) +
                    ", but there are " + std::to_string(n_points) + " points");
        }
        cells.connectivity.push_back(static_cast<int>(id));
    }
    return cells;
}

/// A field name without blanks or control characters (legacy VTK).
std::string vtk_name(const std::string& name, std::size_t i)
{
    if (name.empty()) return "field" + std::to_string(i);
    std::string out = name;
    for (char& c : out) {
        if (static_cast<unsigned char>(c) <= 32 || c == 127) c = '_';
    }
    return out;
}

}  // namespace

HexMesh read_vtk(const Source& src)
{
    const std::string_view text = src.text;
    std::size_t pos = 0;
    const std::string_view header = next_line(text, pos);
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        src.fail_file("the file is empty");
    }
    if (!iequals(header.substr(0, 14), "# vtk DataFile")) {
        src.fail(0, "not a legacy VTK file (the first line must be '# vtk DataFile Version ...')");
    }
    next_line(text, pos);  // title
    const std::size_t encoding_pos = pos;
    const std::string_view encoding = next_line(text, pos);
    if (iequals(encoding, "BINARY")) {
        src.fail(encoding_pos, "binary legacy VTK files are not supported (write them as ASCII)");
    }
    if (!iequals(encoding, "ASCII")) {
        src.fail(encoding_pos, "expected ASCII or BINARY, found " + shown(encoding));
    }

    Scanner in(src, '\0', pos);
    in.expect("DATASET");
    const std::string_view dataset = in.required_token("the dataset type");
    if (!iequals(dataset, "UNSTRUCTURED_GRID")) {
        in.fail("DATASET " + std::string(dataset) +
                " is not supported, expected UNSTRUCTURED_GRID");
    }

    HexMesh mesh;
    std::optional<VtkCells> cells;
    std::vector<std::size_t> hex_pos;
    Naming naming("cell", "point", "points");
    bool has_points = false;
    bool has_types = false;
    while (!has_types) {
        const std::string_view t = in.token();
        if (t.empty()) break;
        if (iequals(t, "POINTS")) {
            if (has_points) in.fail("a second POINTS section");
            has_points = true;
            const int n = in.count("points", 3);
            in.required_token("the POINTS data type");
            mesh.points.resize(n);
            for (int v = 0; v < n; ++v) {
                for (int d = 0; d < 3; ++d) mesh.points[v][d] = in.real("a point coordinate");
            }
        } else if (iequals(t, "CELLS")) {
            if (!has_points) in.fail("CELLS before POINTS");
            if (cells) in.fail("a second CELLS section");
            const int n = in.count("cells", 1);
            const auto n_points = static_cast<int>(mesh.points.size());
            if (iequals(in.peek(), "OFFSETS")) {
                in.fail("expected the CELLS size after the number of cells");
            }
            const std::size_t after_n = in.pos();
            in.integer("the CELLS size");
            const bool is_vtk51 = iequals(in.peek(), "OFFSETS");
            in.seek(after_n);
            cells = is_vtk51 ? read_vtk51_cells(in, n, n_points)
                             : read_vtk_classic_cells(in, n, n_points);
        } else if (iequals(t, "CELL_TYPES")) {
            if (!cells) in.fail("CELL_TYPES before CELLS");
            has_types = true;
            const int n_cells = static_cast<int>(cells->offsets.size()) - 1;
            const int n = in.count("cell types", 1);
            if (n != n_cells) {
                in.fail("CELL_TYPES has " + std::to_string(n) + " entries, but CELLS has " +
                        std::to_string(n_cells) + " cells");
            }
            for (int c = 0; c < n; ++c) {
                const long long type = in.integer("a cell type");
                if (type != vtk_hexahedron && type != vtk_voxel) continue;
                const long long begin = cells->offsets[c];
                const long long size = cells->offsets[c + 1] - begin;
                if (size != 8) {
                    in.fail("cell " + std::to_string(c) + " has type " + std::to_string(type) +
                            " but " + std::to_string(size) + " points instead of 8");
                }
                std::array<int, 8> hex{};
                for (int lv = 0; lv < 8; ++lv) {
                    const int l = type == vtk_voxel ? voxel_to_hex[lv] : lv;
                    hex[lv] = cells->connectivity[begin + l];
                }
                mesh.hexes.push_back(hex);
                hex_pos.push_back(in.last());
                naming.hex_labels.push_back(c);
            }
        }
        // Anything else (METADATA, FIELD, ...) is skipped token by token.
    }
    if (!has_points) src.fail_file("no POINTS section");
    if (!cells) src.fail_file("no CELLS section");
    if (!has_types) src.fail_file("no CELL_TYPES section");
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

namespace {

void write_arrays(Writer& out,
                  std::string_view section,
                  std::size_t n,
                  const std::vector<DataArray>& arrays)
{
    if (arrays.empty()) return;
    out << section << ' ' << n << '\n';
    for (std::size_t f = 0; f < arrays.size(); ++f) {
        const DataArray& array = arrays[f];
        out << "SCALARS " << vtk_name(array.name, f) << (array.is_real ? " double" : " int")
            << " 1\nLOOKUP_TABLE default\n";
        if (array.is_real) {
            for (const double value : array.reals) out << value << '\n';
        } else {
            for (const int value : array.integers) out << value << '\n';
        }
    }
}

}  // namespace

void write_vtk(Writer& out, const HexMesh& mesh, const MeshData& data)
{
    const auto n_hexes = static_cast<long long>(mesh.hexes.size());
    out << "# vtk DataFile Version 3.0\nskelhex hex mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    out << "POINTS " << mesh.points.size() << " double\n";
    for (const Vec3& p : mesh.points) {
        write_point(out, p);
        out << '\n';
    }
    out << "CELLS " << n_hexes << ' ' << 9 * n_hexes << '\n';
    for (const auto& hex : mesh.hexes) {
        out << '8';
        for (const int v : hex) out << ' ' << v;
        out << '\n';
    }
    out << "CELL_TYPES " << n_hexes << '\n';
    for (long long h = 0; h < n_hexes; ++h) out << "12\n";
    write_arrays(out, "CELL_DATA", mesh.hexes.size(), data.cells);
    write_arrays(out, "POINT_DATA", mesh.points.size(), data.points);
}

}  // namespace skelhex::detail
