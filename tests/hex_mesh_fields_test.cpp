// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// The fields of a final mesh, the binary and Abaqus layouts, and the boundary output.
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/describe_hex_mesh.h"
#include "skelhex/stages/hex_origins.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

int count_of(const std::string& text, const std::string& what)
{
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

/// A 3 x 2 x 2 grid, its interior points moved, with fields: the first hex a junction block,
/// the last a terminal cap, the others tubes of arc h % 2.
struct FieldGrid {
    HexMesh mesh;
    HexMeshFields fields;
};

FieldGrid field_grid()
{
    FieldGrid g{test::jittered(test::hex_grid(3, 2, 2), 0.0, 1), {}};
    for (Vec3& p : g.mesh.points) p += Vec3(1e-13, 1.0 / 3.0 * 1e-12, 0);
    std::vector<HexOrigin> origin(g.mesh.hexes.size());
    for (int h = 0; h < static_cast<int>(origin.size()); ++h)
        origin[h] = {HexPart::arc_tube, h % 2, 2};
    origin.front() = {HexPart::junction_block, 7, 2};
    origin.back() = {HexPart::terminal_cap, 1, 3};
    g.fields = describe_hex_mesh(g.mesh, origin);
    return g;
}

void expect_same_mesh(const HexMesh& read, const HexMesh& written)
{
    ASSERT_EQ(read.points.size(), written.points.size());
    for (std::size_t v = 0; v < read.points.size(); ++v) {
        EXPECT_EQ(read.points[v], written.points[v]) << "point " << v;
    }
    EXPECT_EQ(read.hexes, written.hexes);
}

TEST(HexMeshFields, describe_finds_the_boundary_and_the_quality)
{
    const FieldGrid g = field_grid();
    ASSERT_EQ(g.fields.scaled_jacobian.size(), 12u);
    for (const double sj : g.fields.scaled_jacobian) EXPECT_NEAR(sj, 1.0, 1e-9);
    EXPECT_EQ(g.fields.boundary.size(), 2u * (3 * 2 + 3 * 2 + 2 * 2));
    // 4 x 3 x 3 points, of which the 2 x 1 x 1 inside are not on the boundary.
    EXPECT_EQ(std::count(g.fields.on_boundary.begin(), g.fields.on_boundary.end(), true), 34);
    EXPECT_EQ(g.fields.group_names, std::vector<std::string>{"wall"});
    for (const BoundaryFace& face : g.fields.boundary) {
        EXPECT_EQ(face.group, 0);
        for (const int v : face.corners) EXPECT_TRUE(g.fields.on_boundary[v]);
    }
}

TEST(HexMeshFields, legacy_vtk_carries_cell_and_point_data)
{
    const FieldGrid g = field_grid();
    const fs::path path = test::temp_dir() / "f.vtk";
    write_hex_mesh(path, g.mesh, g.fields);
    const std::string vtk = text_of(path);
    EXPECT_NE(vtk.find("CELL_DATA 12\nSCALARS scaled_jacobian double 1\n"), std::string::npos);
    EXPECT_NE(vtk.find("SCALARS part int 1\nLOOKUP_TABLE default\n0\n1\n1\n"), std::string::npos);
    EXPECT_NE(vtk.find("SCALARS part_index int 1\nLOOKUP_TABLE default\n7\n1\n0\n"),
              std::string::npos);
    EXPECT_NE(vtk.find("SCALARS level int 1\nLOOKUP_TABLE default\n2\n"), std::string::npos);
    EXPECT_NE(vtk.find("POINT_DATA 36\nSCALARS on_boundary int 1\n"), std::string::npos);
    expect_same_mesh(read_hex_mesh(path), g.mesh);
}

TEST(HexMeshFields, gmsh_has_a_volume_and_a_wall_group)
{
    const FieldGrid g = field_grid();
    const fs::path path = test::temp_dir() / "f.msh";
    write_hex_mesh(path, g.mesh, g.fields);
    const std::string msh = text_of(path);
    EXPECT_NE(msh.find("$PhysicalNames\n2\n3 1 \"volume\"\n2 1 \"wall\"\n$EndPhysicalNames\n"),
              std::string::npos);
    EXPECT_NE(msh.find("$Entities\n0 0 1 1\n"), std::string::npos);
    // 12 hexes, then the 32 quads of the wall (element type 3) on surface entity 1.
    EXPECT_NE(msh.find("$Elements\n2 44 1 44\n3 1 5 12\n"), std::string::npos);
    EXPECT_NE(msh.find("\n2 1 3 32\n13 "), std::string::npos);
    // Every element has a value: a quad has its hex's.
    EXPECT_NE(msh.find("\"part_index\"\n1\n0\n3\n0\n1\n44\n1 7\n"), std::string::npos);
    EXPECT_NE(msh.find("$NodeData\n1\n\"on_boundary\"\n"), std::string::npos);
    expect_same_mesh(read_hex_mesh(path), g.mesh);
}

TEST(HexMeshFields, binary_gmsh_reads_back_exactly)
{
    const FieldGrid g = field_grid();
    const fs::path path = test::temp_dir() / "b.msh";
    write_hex_mesh(path, g.mesh, g.fields, {.encoding = MeshEncoding::binary});
    const std::string msh = text_of(path);
    EXPECT_EQ(msh.rfind("$MeshFormat\n4.1 1 8\n\x01", 0), 0u);
    EXPECT_NE(msh.find("$PhysicalNames\n2\n"), std::string::npos);
    expect_same_mesh(read_hex_mesh(path), g.mesh);
    // The plain mesh, without fields, too.
    write_hex_mesh(path, g.mesh, std::vector<CellField>{}, {.encoding = MeshEncoding::binary});
    expect_same_mesh(read_hex_mesh(path), g.mesh);
}

TEST(HexMeshFields, vtu_is_binary_by_default_and_ascii_on_request)
{
    const FieldGrid g = field_grid();
    const fs::path dir = test::temp_dir();
    write_hex_mesh(dir / "b.vtu", g.mesh, g.fields);
    write_hex_mesh(dir / "a.vtu", g.mesh, g.fields, {.encoding = MeshEncoding::ascii});
    const std::string binary = text_of(dir / "b.vtu"), ascii = text_of(dir / "a.vtu");
    EXPECT_NE(binary.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(binary.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_EQ(count_of(binary, "format=\"appended\""), 4 + 4 + 1);  // points, cells, fields
    EXPECT_EQ(binary.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(ascii.find("AppendedData"), std::string::npos);
    EXPECT_NE(ascii.find("<CellData Scalars=\"scaled_jacobian\">"), std::string::npos);
    EXPECT_NE(ascii.find("<DataArray type=\"Float64\" Name=\"scaled_jacobian\" format=\"ascii\">"),
              std::string::npos);
    EXPECT_NE(ascii.find("<PointData Scalars=\"on_boundary\">"), std::string::npos);
    expect_same_mesh(read_hex_mesh(dir / "b.vtu"), g.mesh);
    expect_same_mesh(read_hex_mesh(dir / "a.vtu"), g.mesh);
}

TEST(HexMeshFields, reads_inline_base64_vtu)
{
    // A unit cube as meshio and VTK write binary arrays inline: base64 of a UInt32 size, then
    // base64 of the values (made by Python's struct and base64).
    const std::string vtu =
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">"
        "<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\"><Points>"
        "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">"
        "wAAAAA=="
        "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA8D8AAAAAAAAAAAAAAAAAAAAAAAAAAAAA8D8AAAAAAADwPwAA"
        "AAAAAAAAAAAAAAAAAAAAAAAAAADwPwAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAPA/"
        "AAAAAAAA8D8AAAAAAAAAAAAA"
        "AAAAAPA/AAAAAAAA8D8AAAAAAADwPwAAAAAAAPA/AAAAAAAAAAAAAAAAAADwPwAAAAAAAPA/</DataArray></"
        "Points>"
        "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">"
        "IAAAAA==AAAAAAEAAAACAAAAAwAAAAQAAAAFAAAABgAAAAcAAAA=</DataArray>"
        "<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">BAAAAA==CAAAAA==</DataArray>"
        "<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">AQAAAA==DA==</DataArray>"
        "</Cells></Piece></UnstructuredGrid></VTKFile>";
    const HexMesh mesh = parse_hex_mesh(vtu, "inline.vtu");
    ASSERT_EQ(mesh.hexes.size(), 1u);
    EXPECT_EQ(mesh.hexes[0], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(mesh.points[6], Vec3(1, 1, 1));
    std::string cut = vtu;
    cut.replace(cut.find("CAAAAA=="), 8, "CAAA");
    EXPECT_THROW(parse_hex_mesh(cut, "cut.vtu"), InputError);
}

TEST(HexMeshFields, abaqus_has_parts_sets_and_surfaces)
{
    const FieldGrid g = field_grid();
    const fs::path path = test::temp_dir() / "f.inp";
    write_hex_mesh(path, g.mesh, g.fields);
    const std::string inp = text_of(path);
    EXPECT_NE(inp.find("*ELEMENT, TYPE=C3D8, ELSET=hexes\n1, 1, 2, 6, 5, 13, 14, 18, 17\n"),
              std::string::npos);
    EXPECT_NE(inp.find("*ELSET, ELSET=junction_block\n1\n"), std::string::npos);
    EXPECT_NE(inp.find("*ELSET, ELSET=terminal_cap\n12\n"), std::string::npos);
    EXPECT_NE(inp.find("*ELSET, ELSET=arc_tube\n2, 3, 4, 5, 6, 7, 8, 9, 10, 11\n"),
              std::string::npos);
    EXPECT_NE(inp.find("*ELSET, ELSET=arc_tube_0\n3, 5, 7, 9, 11\n"), std::string::npos);
    EXPECT_NE(inp.find("*ELSET, ELSET=junction_block_7\n1\n"), std::string::npos);
    EXPECT_NE(inp.find("*NSET, NSET=wall\n"), std::string::npos);
    EXPECT_NE(inp.find("*SURFACE, NAME=wall, TYPE=ELEMENT\n1, S1\n"), std::string::npos);
    EXPECT_EQ(count_of(inp, ", S"), 32);
    expect_same_mesh(read_hex_mesh(path), g.mesh);
}

TEST(HexMeshFields, abaqus_reader_takes_ids_in_any_order_and_continued_lines)
{
    const std::string inp =
        "** a comment\n*Heading\n*Node\n 10, 0, 0, 0\n11, 1, 0, 0\n12, 1, 1, 0\n13, 0, 1, 0\n"
        "20, 0, 0, 1\n21, 1, 0, 1\n22, 1, 1, 1\n23, 0, 1, 1\n"
        "*Element, type=C3D4\n1, 10, 11, 12, 20\n*Element, type=C3D8R, elset=e\n"
        "5, 10, 11, 12, 13,\n 20, 21, 22, 23\n*Nset, nset=n\n10, 11\n";
    const HexMesh mesh = parse_hex_mesh(inp, "memory.inp");
    ASSERT_EQ(mesh.hexes.size(), 1u);
    EXPECT_EQ(mesh.points.size(), 8u);
    EXPECT_EQ(mesh.hexes[0], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
    try {
        parse_hex_mesh("*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D8\n1, 1, 1, 1, 1, 1, 1, 1, 9\n",
                       "bad.inp");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "bad.inp:4: element 1 uses node 9, which is not in *NODE");
    }
}

TEST(HexMeshFields, medit_keeps_the_boundary_quads_and_references)
{
    const FieldGrid g = field_grid();
    const fs::path path = test::temp_dir() / "f.mesh";
    write_hex_mesh(path, g.mesh, g.fields);
    const std::string medit = text_of(path);
    EXPECT_NE(medit.find("\nQuadrilaterals\n32\n"), std::string::npos);
    // Hex references are the parts, vertex references whether on the boundary.
    EXPECT_NE(medit.find("Hexahedra\n12\n1 2 6 5 13 14 18 17 0\n2 3 7 6 14 15 19 18 1\n"),
              std::string::npos);
    const std::size_t vertices = medit.find("Vertices\n36\n");
    ASSERT_NE(vertices, std::string::npos);
    const std::size_t first_end = medit.find('\n', vertices + 12);
    EXPECT_EQ(medit.substr(first_end - 2, 3), " 1\n");  // the first point is a corner
    expect_same_mesh(read_hex_mesh(path), g.mesh);
}

TEST(HexMeshFields, text_formats_refuse_binary)
{
    const fs::path dir = test::temp_dir();
    for (const char* name : {"x.mesh", "x.vtk", "x.inp"}) {
        EXPECT_THROW(check_hex_mesh_output(dir / name, {.encoding = MeshEncoding::binary}), IoError)
            << name;
        EXPECT_NO_THROW(check_hex_mesh_output(dir / name, {.encoding = MeshEncoding::ascii}))
            << name;
    }
    EXPECT_NO_THROW(check_hex_mesh_output(dir / "x.msh", {.encoding = MeshEncoding::binary}));
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(HexMeshFields, boundary_output_groups_the_quads)
{
    const FieldGrid g = field_grid();
    const fs::path dir = test::temp_dir();
    write_boundary_quads(dir / "skin.obj", g.mesh, g.fields);
    write_boundary_quads(dir / "skin.vtk", g.mesh, g.fields);
    const std::string obj = text_of(dir / "skin.obj"), vtk = text_of(dir / "skin.vtk");
    EXPECT_EQ(count_of(obj, "\nv "), 34);
    EXPECT_EQ(count_of(obj, "\nf "), 32);
    EXPECT_NE(obj.find("\ng wall\nf "), std::string::npos);
    EXPECT_NE(vtk.find("POINTS 34 double\n"), std::string::npos);
    EXPECT_NE(vtk.find("CELLS 32 160\n"), std::string::npos);
    EXPECT_NE(vtk.find("CELL_DATA 32\nSCALARS boundary_group int 1\nLOOKUP_TABLE default\n0\n"),
              std::string::npos);
    EXPECT_THROW(check_boundary_output(dir / "skin.stl"), IoError);
}

TEST(HexOrigins, parts_follow_the_labels_through_pillow_and_refinement)
{
    TubularStructure s;
    s.mesh = test::hex_grid(4, 1, 1);
    s.arcs = {SkeletonArc{{0, 1, 2}}};
    s.labels = {HexLabel{.block = 5}, HexLabel{.arc = 0, .slab = -1, .level = 1},
                HexLabel{.arc = 0, .slab = 1, .level = 1},
                HexLabel{.arc = 0, .slab = 2, .level = 1}};
    const std::vector<HexOrigin> origin = structure_origins(s);
    ASSERT_EQ(origin.size(), 4u);
    EXPECT_EQ(origin[0].part, HexPart::junction_block);
    EXPECT_EQ(origin[0].index, 5);
    EXPECT_EQ(origin[1].part, HexPart::terminal_cap);
    EXPECT_EQ(origin[2].part, HexPart::arc_tube);
    EXPECT_EQ(origin[2].index, 0);
    EXPECT_EQ(origin[3].part, HexPart::terminal_cap);  // slab m of an arc of m + 1 nodes

    PillowResult pillowed{s.mesh, {2, 3}, {}};
    pillowed.mesh.hexes.push_back(s.mesh.hexes[0]);
    pillowed.mesh.hexes.push_back(s.mesh.hexes[0]);
    const std::vector<HexOrigin> padded = pillowed_origins(origin, pillowed);
    ASSERT_EQ(padded.size(), 6u);
    EXPECT_EQ(padded[4].part, HexPart::pillow_layer);
    EXPECT_EQ(padded[4].index, no_index);
    EXPECT_EQ(padded[3].part, HexPart::terminal_cap);

    RefinedMesh refined;
    refined.stats.n_levels = 1;
    refined.stats.factor = 2;
    refined.mesh.hexes.resize(8 * padded.size());
    const std::vector<HexOrigin> children = refined_origins(padded, refined);
    ASSERT_EQ(children.size(), 48u);
    for (std::size_t h = 0; h < children.size(); ++h) {
        EXPECT_EQ(children[h].part, padded[h / 8].part) << h;
        EXPECT_EQ(children[h].level, padded[h / 8].level + 1) << h;
    }

    // A split by 3 and then by 2: the children of hex h are the 216 hexes from 216 h.
    refined.stats = {.n_levels = 2, .factor = 6};
    refined.mesh.hexes.resize(216 * padded.size());
    const std::vector<HexOrigin> grandchildren = refined_origins(padded, refined);
    for (std::size_t h = 0; h < grandchildren.size(); ++h) {
        EXPECT_EQ(grandchildren[h].part, padded[h / 216].part) << h;
        EXPECT_EQ(grandchildren[h].level, padded[h / 216].level + 2) << h;
    }
}

std::array<int, 4> part_counts(const HexMeshFields& fields)
{
    std::array<int, 4> counts{};
    for (const HexOrigin& o : fields.origin) ++counts[static_cast<int>(o.part)];
    return counts;
}

// The example has one arc, closed by a cap at each end: tubes, caps and the pillow layer.
TEST(HexMeshFields, the_pipeline_returns_the_fields_of_its_final_mesh)
{
    const test::Example example = test::bent_tube();
    const PipelineResult r = run_pipeline(example.surface, example.skeleton);
    const HexMesh& mesh = r.mesh();
    ASSERT_EQ(r.fields.origin.size(), mesh.hexes.size());
    ASSERT_EQ(r.fields.scaled_jacobian.size(), mesh.hexes.size());
    ASSERT_EQ(r.fields.on_boundary.size(), mesh.points.size());
    EXPECT_EQ(static_cast<int>(r.fields.boundary.size()), r.quality.boundary.n_quads);
    const double min_sj =
        *std::min_element(r.fields.scaled_jacobian.begin(), r.fields.scaled_jacobian.end());
    EXPECT_DOUBLE_EQ(min_sj, r.quality.min_sj);
    const std::array<int, 4> counts = part_counts(r.fields);
    EXPECT_EQ(counts[static_cast<int>(HexPart::junction_block)], 0);
    EXPECT_GT(counts[static_cast<int>(HexPart::arc_tube)], 0);
    EXPECT_GT(counts[static_cast<int>(HexPart::terminal_cap)], 0);
    EXPECT_EQ(counts[static_cast<int>(HexPart::pillow_layer)],
              static_cast<int>(r.pillowed.layer_owner.size()));
    for (const HexOrigin& o : r.fields.origin) {
        EXPECT_EQ(o.level, 2);
        if (o.part != HexPart::pillow_layer) {
            EXPECT_EQ(o.index, 0);
        }
    }

    // One level finer, by refinement of the fitted mesh: every hex has 8 children of its part.
    PipelineOptions finer;
    finer.level = 3;
    const PipelineResult f = run_pipeline(example.surface, example.skeleton, finer);
    ASSERT_EQ(f.fields.origin.size(), f.mesh().hexes.size());
    const std::array<int, 4> fine_counts = part_counts(f.fields);
    for (int part = 0; part < 4; ++part) EXPECT_EQ(fine_counts[part], 8 * counts[part]) << part;
    for (const HexOrigin& o : f.fields.origin) EXPECT_EQ(o.level, 3);
}

}  // namespace
}  // namespace skelhex
