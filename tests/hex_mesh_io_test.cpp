// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_mesh_io.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

/// A 3 x 2 x 2 grid of unit cubes whose interior points move by up to 0.2 in each axis; the
/// boundary stays on the box [0,3] x [0,2] x [0,2], so the total volume stays 12.
HexMesh jittered_grid()
{
    HexMesh mesh = test::hex_grid(3, 2, 2);
    std::mt19937_64 random(20260214);
    std::uniform_real_distribution<double> offset(-0.2, 0.2);
    const Vec3 hi(3, 2, 2);
    for (Vec3& p : mesh.points) {
        const bool is_interior = (p.array() > 0).all() && (p.array() < hi.array()).all();
        if (is_interior) p += Vec3(offset(random), offset(random), offset(random));
        // Coordinates that need all 17 digits to come back exactly.
        p += Vec3(1e-13, -1e-14, 1.0 / 3.0 * 1e-12);
    }
    return mesh;
}

std::vector<CellField> two_fields(const HexMesh& mesh)
{
    CellField block{"block", {}}, level{"level", {}};
    for (int h = 0; h < static_cast<int>(mesh.hexes.size()); ++h) {
        block.values.push_back(h % 3);
        level.values.push_back(-7 * h + 1000000);
    }
    return {block, level};
}

double det(const Vec3& a, const Vec3& b, const Vec3& c)
{
    return a.dot(b.cross(c));
}

/// Signed volume of a hex in VTK order, split into 6 tetrahedra around the diagonal 0-6.
double signed_volume(const HexMesh& mesh, int h)
{
    const auto& hex = mesh.hexes[h];
    const auto p = [&](int lv) { return mesh.points[hex[lv]]; };
    constexpr int tets[6][2] = {{1, 2}, {2, 3}, {3, 7}, {7, 4}, {4, 5}, {5, 1}};
    double volume = 0;
    for (const auto& t : tets) volume += det(p(t[0]) - p(0), p(t[1]) - p(0), p(6) - p(0)) / 6;
    return volume;
}

void expect_same_mesh(const HexMesh& read, const HexMesh& written)
{
    ASSERT_EQ(read.points.size(), written.points.size());
    ASSERT_EQ(read.hexes.size(), written.hexes.size());
    for (std::size_t v = 0; v < read.points.size(); ++v) {
        for (int d = 0; d < 3; ++d) {
            EXPECT_EQ(read.points[v][d], written.points[v][d]) << "point " << v << " axis " << d;
        }
    }
    EXPECT_EQ(read.hexes, written.hexes);
}

void expect_round_trip(const std::string& file_name)
{
    const fs::path path = test::temp_dir() / file_name;
    const HexMesh mesh = jittered_grid();
    write_hex_mesh(path, mesh, two_fields(mesh));
    expect_same_mesh(read_hex_mesh(path), mesh);
    // Only the output is left in the folder: no temporary file.
    int n_files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(path.parent_path())) ++n_files;
    EXPECT_EQ(n_files, 1);
}

void expect_positive_volume(const std::string& file_name)
{
    const fs::path path = test::temp_dir() / file_name;
    write_hex_mesh(path, jittered_grid());
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.hexes.size(), 12u);
    double volume = 0;
    for (int h = 0; h < static_cast<int>(mesh.hexes.size()); ++h) {
        const auto& hex = mesh.hexes[h];
        const auto p = [&](int lv) { return mesh.points[hex[lv]]; };
        EXPECT_GT(det(p(1) - p(0), p(3) - p(0), p(4) - p(0)), 0) << "hex " << h;
        volume += signed_volume(mesh, h);
    }
    EXPECT_NEAR(volume, 12.0, 1e-12);
}

std::string text_of(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

fs::path write_text(const std::string& file_name, const std::string& text)
{
    const fs::path path = test::temp_dir() / file_name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

/// The message of the InputError that reading `path` throws (empty if it throws none).
std::string input_error_of(const fs::path& path)
{
    try {
        read_hex_mesh(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// hexcheck, when it and numpy for the Python that its first line names can run here.
std::optional<std::string> hexcheck_command()
{
    const fs::path path = SKELHEX_HEXCHECK;
    std::ifstream in(path);
    std::string first_line;
    if (!in || !std::getline(in, first_line) || first_line.rfind("#!", 0) != 0) {
        return std::nullopt;
    }
    const std::string python = first_line.substr(2);
    if (std::system((python + " -c 'import numpy' >/dev/null 2>&1").c_str()) != 0) {
        return std::nullopt;
    }
    return python + " '" + path.string() + "'";
}

void expect_hexcheck_accepts(const std::string& file_name)
{
    const std::optional<std::string> hexcheck = hexcheck_command();
    if (!hexcheck) SKELHEX_SKIP_WITHOUT("hexcheck or python3-numpy not found: " << SKELHEX_HEXCHECK);
    const fs::path path = test::temp_dir() / file_name;
    const HexMesh mesh = jittered_grid();
    write_hex_mesh(path, mesh, two_fields(mesh));
    const test::CommandResult result =
        test::run_command(*hexcheck + " '" + path.string() + "' --json - -q");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("\"valid\": true"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("\"hexahedra\": 12,"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("\"vertices\": 36,"), std::string::npos) << result.output;
}

struct ReferenceMesh {
    const char* file;
    std::size_t n_vertices;
    std::size_t n_hexes;
};

void expect_reference_counts(const std::string& folder, const std::vector<ReferenceMesh>& meshes)
{
    const fs::path dir = fs::path(SKELHEX_SHARED_DATA) / folder;
    if (!fs::is_directory(dir)) SKELHEX_SKIP_WITHOUT("shared data not found: " << dir.string());
    for (const ReferenceMesh& reference : meshes) {
        SCOPED_TRACE(reference.file);
        const HexMesh mesh = read_hex_mesh(dir / reference.file);
        EXPECT_EQ(mesh.points.size(), reference.n_vertices);
        EXPECT_EQ(mesh.hexes.size(), reference.n_hexes);
    }
    // Every mesh of the folder is in the table.
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        bool is_listed = false;
        for (const ReferenceMesh& reference : meshes) {
            is_listed = is_listed || name == reference.file;
        }
        EXPECT_TRUE(is_listed) << name << " is not in the table of this test";
    }
}

TEST(HexMeshIo, round_trips_medit)
{
    expect_round_trip("grid.mesh");
}

TEST(HexMeshIo, round_trips_legacy_vtk)
{
    expect_round_trip("grid.vtk");
}

TEST(HexMeshIo, round_trips_vtu)
{
    expect_round_trip("grid.vtu");
}

TEST(HexMeshIo, round_trips_gmsh)
{
    expect_round_trip("grid.msh");
}

TEST(HexMeshIo, round_trips_abaqus)
{
    expect_round_trip("grid.inp");
}

TEST(HexMeshIo, abaqus_hexes_keep_positive_volume)
{
    expect_positive_volume("grid.inp");
}

TEST(HexMeshIo, medit_hexes_keep_positive_volume)
{
    expect_positive_volume("grid.mesh");
}

TEST(HexMeshIo, legacy_vtk_hexes_keep_positive_volume)
{
    expect_positive_volume("grid.vtk");
}

TEST(HexMeshIo, vtu_hexes_keep_positive_volume)
{
    expect_positive_volume("grid.vtu");
}

TEST(HexMeshIo, gmsh_hexes_keep_positive_volume)
{
    expect_positive_volume("grid.msh");
}

TEST(HexMeshIo, hexcheck_validates_written_medit)
{
    expect_hexcheck_accepts("grid.mesh");
}

TEST(HexMeshIo, hexcheck_validates_written_legacy_vtk)
{
    expect_hexcheck_accepts("grid.vtk");
}

TEST(HexMeshIo, hexcheck_validates_written_gmsh)
{
    expect_hexcheck_accepts("grid.msh");
}

TEST(HexMeshIo, writes_fields_as_cell_data)
{
    const fs::path dir = test::temp_dir();
    const HexMesh mesh = jittered_grid();
    const std::vector<CellField> fields = two_fields(mesh);
    for (const char* name : {"f.mesh", "f.vtk", "f.vtu", "f.msh"}) {
        write_hex_mesh(dir / name, mesh, fields, {.encoding = MeshEncoding::ascii});
    }

    const std::string vtk = text_of(dir / "f.vtk");
    EXPECT_NE(vtk.find("CELLS 12 108\n"), std::string::npos);
    EXPECT_NE(vtk.find("CELL_DATA 12\nSCALARS block int 1\nLOOKUP_TABLE default\n0\n1\n2\n0\n"),
              std::string::npos);
    EXPECT_NE(vtk.find("SCALARS level int 1\nLOOKUP_TABLE default\n1000000\n999993\n"),
              std::string::npos);
    const std::string vtu = text_of(dir / "f.vtu");
    EXPECT_NE(vtu.find("<DataArray type=\"Int32\" Name=\"block\" format=\"ascii\">"),
              std::string::npos);
    EXPECT_NE(vtu.find("<DataArray type=\"Int32\" Name=\"level\" format=\"ascii\">"),
              std::string::npos);
    const std::string msh = text_of(dir / "f.msh");
    EXPECT_NE(msh.find("$ElementData\n1\n\"block\"\n1\n0\n3\n0\n1\n12\n1 0\n2 1\n3 2\n"),
              std::string::npos);
    EXPECT_NE(msh.find("$ElementData\n1\n\"level\"\n"), std::string::npos);
    // MEDIT keeps the first field as the hex reference.
    const std::string medit = text_of(dir / "f.mesh");
    EXPECT_NE(medit.find("Hexahedra\n12\n1 2 6 5 13 14 18 17 0\n2 3 7 6 14 15 19 18 1\n"),
              std::string::npos);
}

TEST(HexMeshIo, writes_seventeen_significant_digits)
{
    HexMesh mesh = test::hex_grid(1, 1, 1);
    mesh.points[0] = Vec3(0.1, 1.0 / 3.0, -2.5);
    const fs::path path = test::temp_dir() / "digits.vtk";
    write_hex_mesh(path, mesh);
    EXPECT_NE(text_of(path).find("0.10000000000000001 0.33333333333333331 -2.5\n"),
              std::string::npos);
    expect_same_mesh(read_hex_mesh(path), mesh);
}

TEST(HexMeshIo, reads_extensions_without_case)
{
    const fs::path path = test::temp_dir() / "GRID.VTK";
    const HexMesh mesh = jittered_grid();
    write_hex_mesh(path, mesh);
    EXPECT_EQ(text_of(path).rfind("# vtk DataFile", 0), 0u);
    expect_same_mesh(read_hex_mesh(path), mesh);
}

TEST(HexMeshIo, parses_text_in_memory_as_the_file_of_that_name)
{
    const fs::path path = test::temp_dir() / "grid.msh";
    const HexMesh mesh = jittered_grid();
    write_hex_mesh(path, mesh);
    expect_same_mesh(parse_hex_mesh(text_of(path), "memory.MSH"), mesh);
    try {
        parse_hex_mesh("MeshVersionFormatted 1\nDimension 2\n", "in/memory.mesh");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "in/memory.mesh:2: Dimension 2 mesh, expected Dimension 3");
    }
    EXPECT_THROW(parse_hex_mesh("OFF\n", "memory.off"), IoError);
}

TEST(HexMeshIo, rejects_unknown_extension_listing_supported_ones)
{
    const fs::path path = test::temp_dir() / "grid.obj";
    try {
        write_hex_mesh(path, jittered_grid());
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(".mesh, .vtk, .vtu, .msh"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_THROW(read_hex_mesh(write_text("grid.off", "OFF\n")), IoError);
}

TEST(HexMeshIo, an_output_is_checked_without_leaving_a_file)
{
    const fs::path dir = test::temp_dir() / "checked_output";
    fs::remove_all(dir);
    fs::create_directories(dir);
    EXPECT_NO_THROW(check_hex_mesh_output(dir / "checked.mesh"));
    EXPECT_TRUE(fs::is_empty(dir)) << "the check left a file behind";
    EXPECT_THROW(check_hex_mesh_output(dir / "checked.obj"), IoError);
    EXPECT_THROW(check_hex_mesh_output(dir / "no_such_folder" / "checked.mesh"), IoError);
    fs::create_directories(dir / "folder.mesh");
    EXPECT_THROW(check_hex_mesh_output(dir / "folder.mesh"), IoError);
}

TEST(HexMeshIo, rejects_field_of_wrong_size_and_writes_nothing)
{
    const fs::path path = test::temp_dir() / "grid.vtk";
    const HexMesh mesh = jittered_grid();
    try {
        write_hex_mesh(path, mesh, {CellField{"block", {1, 2, 3}}});
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'block' has 3 values, but the mesh has 12 hexes"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::is_empty(path.parent_path()));
}

TEST(HexMeshIo, rejects_hex_with_missing_point_on_write)
{
    HexMesh mesh = jittered_grid();
    mesh.hexes[3][5] = 36;
    const fs::path path = test::temp_dir() / "grid.msh";
    EXPECT_THROW(write_hex_mesh(path, mesh), InputError);
    EXPECT_FALSE(fs::exists(path));
}

TEST(HexMeshIo, reports_unwritable_path_as_io_error_and_leaves_nothing)
{
    const fs::path dir = test::temp_dir();
    EXPECT_THROW(write_hex_mesh(dir / "missing" / "grid.mesh", jittered_grid()), IoError);
    // A directory in the way of the rename: the temporary file must be removed.
    fs::create_directory(dir / "taken.vtu");
    fs::create_directory(dir / "taken.vtu" / "inside");
    EXPECT_THROW(write_hex_mesh(dir / "taken.vtu", jittered_grid()), IoError);
    int n_entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++n_entries;
    EXPECT_EQ(n_entries, 1);
}

TEST(HexMeshIo, replaces_an_existing_file)
{
    const fs::path path = write_text("grid.msh", "old contents");
    const HexMesh mesh = jittered_grid();
    write_hex_mesh(path, mesh);
    expect_same_mesh(read_hex_mesh(path), mesh);
}

TEST(HexMeshIo, reports_missing_file_as_io_error)
{
    EXPECT_THROW(read_hex_mesh(test::temp_dir() / "missing.mesh"), IoError);
    EXPECT_THROW(read_hex_mesh(test::temp_dir()), IoError);
}

TEST(HexMeshIo, skips_medit_sections_comments_and_keyword_case)
{
    const fs::path path = write_text("sections.mesh",
                                     "# a comment\n"
                                     "meshversionformatted 2\n"
                                     "DIMENSION\n3\n"
                                     "vertices 9   # eight corners and an unused NaN point\n"
                                     "0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n"
                                     "0 0 1 1\n1 0 1 1\n1 1 1 1\n0 1 1 1\n"
                                     "nan nan nan 0\n"
                                     "Edges 1\n1 2 0\n"
                                     "Triangles 1\n1 2 3 0\n"
                                     "Quads 1\n1 2 3 4 0\n"
                                     "Corners 2\n1 2\n"
                                     "Tetrahedra 1\n1 2 3 5 0\n"
                                     "MyUnknownSection 2\n1 2 3\n4 5 6\n"
                                     "HEXAHEDRA 2\n1 2 3 4 5 6 7 8 0\n1 2 3 4 5 6 7 8 3\n"
                                     "Quadrilaterals\n1\n5 6 7 8 0\n"
                                     "End\n"
                                     "anything after End is ignored\n");
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.points.size(), 9u);
    ASSERT_EQ(mesh.hexes.size(), 2u);
    EXPECT_TRUE(std::isnan(mesh.points[8][0]));
    EXPECT_EQ(mesh.hexes[1], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(HexMeshIo, names_file_and_line_of_a_bad_vertex_id)
{
    const fs::path path = write_text("cube.mesh",
                                     "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n"
                                     "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
                                     "0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
                                     "Hexahedra\n3\n"
                                     "1 2 3 4 5 6 7 8 0\n1 2 3 4 5 6 7 8 0\n1 2 3 4 5 6 7 99 0\n"
                                     "End\n");
    EXPECT_EQ(input_error_of(path),
              path.string() + ":17: hexahedron 3 uses vertex 99, but there are 8 vertices");
}

TEST(HexMeshIo, rejects_hex_on_non_finite_vertex)
{
    const fs::path path = write_text("nan.mesh",
                                     "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n"
                                     "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
                                     "0 0 1 0\n1 0 1 0\ninf 1 1 0\n0 1 1 0\n"
                                     "Hexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n");
    EXPECT_EQ(input_error_of(path), path.string() +
                                        ":15: hexahedron 1 uses vertex 7, whose coordinates are "
                                        "not finite");
}

TEST(HexMeshIo, reads_hexahedra_before_vertices)
{
    const fs::path path = write_text("late.mesh",
                                     "MeshVersionFormatted 1\nDimension 3\n"
                                     "Hexahedra\n1\n8 7 6 5 4 3 2 1 0\n"
                                     "Vertices\n8\n"
                                     "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
                                     "0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nEnd\n");
    EXPECT_EQ(read_hex_mesh(path).hexes[0], (std::array<int, 8>{7, 6, 5, 4, 3, 2, 1, 0}));
}

constexpr const char* cube_points =
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n0.5 0.5 2\n";

TEST(HexMeshIo, reads_vtk51_offsets_layout_and_skips_other_cells)
{
    const fs::path path = write_text(
        "v51.vtk",
        std::string("# vtk DataFile Version 5.1\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                    "POINTS 9 float\n") +
            cube_points +
            "METADATA\nINFORMATION 0\n\n"
            "CELLS 4 13\nOFFSETS vtktypeint64\n0 8 12 13\n"
            "CONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n4 5 6 8\n8\n\n"
            "CELL_TYPES 3\n12\n10\n1\n"
            "CELL_DATA 3\nSCALARS a int 1\nLOOKUP_TABLE default\n1 2 3\n");
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.points.size(), 9u);
    ASSERT_EQ(mesh.hexes.size(), 1u);
    EXPECT_EQ(mesh.hexes[0], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(HexMeshIo, converts_vtk_voxels_to_hex_order)
{
    const fs::path path =
        write_text("voxel.vtk", std::string("# vtk DataFile Version 3.0\nvoxel\nASCII\n"
                                            "DATASET UNSTRUCTURED_GRID\nPOINTS 9 double\n") +
                                    cube_points +
                                    "CELLS 3 21\n8 0 1 3 2 4 5 7 6\n1 8\n9 0 1 2 3 4 5 6 7 8\n"
                                    "CELL_TYPES 3\n11\n1\n42\n");
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.hexes.size(), 1u);
    EXPECT_EQ(mesh.hexes[0], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_GT(signed_volume(mesh, 0), 0);
}

TEST(HexMeshIo, reads_gmsh_22_with_sparse_tags_and_other_elements)
{
    const fs::path path = write_text("v22.msh",
                                     "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
                                     "$PhysicalNames\n1\n3 1 \"body\"\n$EndPhysicalNames\n"
                                     "$Nodes\n9\n"
                                     "10 0 0 0\n20 1 0 0\n30 1 1 0\n40 0 1 0\n"
                                     "50 0 0 1\n60 1 0 1\n70 1 1 1\n80 0 1 1\n1000000 9 9 9\n"
                                     "$EndNodes\n"
                                     "$Elements\n3\n"
                                     "1 15 2 0 1 10\n"
                                     "2 5 2 1 1 10 20 30 40 50 60 70 80\n"
                                     "3 3 2 0 1 10 20 30 40\n"
                                     "$EndElements\n");
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.points.size(), 9u);
    ASSERT_EQ(mesh.hexes.size(), 1u);
    EXPECT_EQ(mesh.hexes[0], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(mesh.points[1], Vec3(1, 0, 0));
}

TEST(HexMeshIo, reads_gmsh_41_with_several_blocks_and_sparse_tags)
{
    const fs::path path =
        write_text("v41.msh",
                   "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                   "$Entities\n1 0 0 1\n7 0 0 0 0 0\n"
                   "1 0 0 0 1 1 1 0 0\n$EndEntities\n"
                   "$Nodes\n2 8 5 800000\n"
                   "0 7 0 1\n5\n0 0 0\n"
                   "3 1 1 7\n200\n300\n400\n500\n600\n700\n800000\n"
                   "1 0 0 0.1 0.2 0.3\n1 1 0 0 0 0\n0 1 0 0 0 0\n"
                   "0 0 1 0 0 0\n1 0 1 0 0 0\n1 1 1 0 0 0\n0 1 1 0 0 0\n"
                   "$EndNodes\n"
                   "$Elements\n3 3 1 3\n"
                   "0 7 15 1\n1 5\n"
                   "3 1 5 1\n2 5 200 300 400 500 600 700 800000\n"
                   "2 1 3 1\n3 5 200 300 400\n"
                   "$EndElements\n"
                   "$ElementData\n1\n\"x\"\n1\n0\n3\n0\n1\n1\n2 7\n$EndElementData\n");
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.points.size(), 8u);
    ASSERT_EQ(mesh.hexes.size(), 1u);
    EXPECT_EQ(mesh.hexes[0], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_GT(signed_volume(mesh, 0), 0);
}

TEST(HexMeshIo, reads_paraview_style_vtu)
{
    const fs::path path = write_text(
        "paraview.vtu",
        "<?xml version=\"1.0\"?>\n<!-- written by hand in ParaView's ASCII layout -->\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n  <UnstructuredGrid>\n"
        "    <Piece NumberOfPoints=\"9\" NumberOfCells=\"2\">\n"
        "      <PointData>\n        <DataArray type=\"Float32\" Name=\"t\" format=\"ascii\">\n"
        "          1 2 3 4 5 6 7 8 9\n        </DataArray>\n      </PointData>\n"
        "      <CellData>\n      </CellData>\n"
        "      <Points>\n"
        "        <DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" "
        "format=\"ascii\" RangeMin=\"0\" RangeMax=\"2.4\">\n"
        "          0 0 0 1 0 0 1 1 0 0 1 0\n"
        "          0 0 1 1 0 1 1 1 1 0 1 1 0.5 0.5 2\n"
        "          <InformationKey name=\"L2_NORM_RANGE\" location=\"vtkDataArray\" length=\"2\">\n"
        "            <Value index=\"0\">\n              0\n            </Value>\n"
        "            <Value index=\"1\">\n              2.4\n            </Value>\n"
        "          </InformationKey>\n"
        "        </DataArray>\n      </Points>\n      <Cells>\n"
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\" "
        "RangeMin=\"0\" RangeMax=\"8\">\n"
        "          0 1 2 3 4 5 6 7 4 5 6 7 8\n        </DataArray>\n"
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n"
        "          8 13\n        </DataArray>\n"
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n"
        "          12 14\n        </DataArray>\n      </Cells>\n"
        "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.points.size(), 9u);
    ASSERT_EQ(mesh.hexes.size(), 1u);
    EXPECT_EQ(mesh.hexes[0], (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(mesh.points[8], Vec3(0.5, 0.5, 2));
}

TEST(HexMeshIo, joins_the_pieces_of_a_vtu)
{
    const std::string cube_piece =
        "<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\"><Points>"
        "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
        "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1</DataArray></Points><Cells>"
        "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7"
        "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">8</DataArray>"
        "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>"
        "</Cells></Piece>\n";
    const fs::path path = write_text(
        "pieces.vtu", "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>\n" + cube_piece +
                          "<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\"><Points>"
                          "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\"/>"
                          "</Points></Piece>\n" +
                          cube_piece + "</UnstructuredGrid></VTKFile>\n");
    const HexMesh mesh = read_hex_mesh(path);
    ASSERT_EQ(mesh.points.size(), 16u);
    ASSERT_EQ(mesh.hexes.size(), 2u);
    EXPECT_EQ(mesh.hexes[1], (std::array<int, 8>{8, 9, 10, 11, 12, 13, 14, 15}));
}

TEST(HexMeshIo, rejects_big_endian_binary_gmsh)
{
    const fs::path path = write_text(
        "binary.msh", std::string("$MeshFormat\n4.1 1 8\n\0\0\0\x01\n$EndMeshFormat\n", 40));
    EXPECT_NE(input_error_of(path).find("big-endian binary .msh is not supported"),
              std::string::npos)
        << input_error_of(path);
    const fs::path v2 =
        write_text("binary22.msh", "$MeshFormat\n2.2 1 8\n\x01\0\0\0\n$EndMeshFormat\n");
    EXPECT_NE(input_error_of(v2).find("binary .msh files are read in version 4.1 only"),
              std::string::npos)
        << input_error_of(v2);
}

TEST(HexMeshIo, reads_every_lmps16_reference_mesh)
{
    expect_reference_counts("reference_hex/lmps16", {
                                                        {"armadillo.mesh", 5137, 3856},
                                                        {"big_buddy.mesh", 18951, 15232},
                                                        {"block.mesh", 5130, 4032},
                                                        {"cactus.mesh", 5307, 4128},
                                                        {"clef.mesh", 3060, 2286},
                                                        {"dinopet.mesh", 23183, 18080},
                                                        {"dinopet_graded.mesh", 10479, 8073},
                                                        {"dinosaur.mesh", 11539, 8992},
                                                        {"dinosaur_graded.mesh", 2925, 2204},
                                                        {"rockerarm.mesh", 21696, 18432},
                                                        {"santa.mesh", 30947, 26240},
                                                    });
}

TEST(HexMeshIo, reads_every_competitor_mesh)
{
    expect_reference_counts("reference_hex/competitors",
                            {
                                {"rockerarm_li12.mesh", 12751, 10600},
                                {"rockerarm_huang14.mesh", 28397, 24346},
                                {"rockerarm_fang16.mesh", 20680, 17594},
                                {"rockerarm_fu16.mesh", 27141, 23421},
                                {"rockerarm_gao16.mesh", 12766, 11368},
                                {"armadillo_livesu15.mesh", 34726, 29935},
                                {"block_livesu15.mesh", 3180, 2520},
                            });
}

TEST(HexMeshIo, reads_santa_in_well_under_half_a_second)
{
    const fs::path path = fs::path(SKELHEX_SHARED_DATA) / "reference_hex/lmps16/santa.mesh";
    if (!fs::exists(path)) SKELHEX_SKIP_WITHOUT("shared data not found: " << path.string());
    const auto start = std::chrono::steady_clock::now();
    const HexMesh mesh = read_hex_mesh(path);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RecordProperty("santa_read_ms", static_cast<int>(seconds * 1000));
    EXPECT_EQ(mesh.hexes.size(), 26240u);
#ifdef NDEBUG
    EXPECT_LT(seconds, 0.5);
#endif
}

TEST(HexMeshIo, round_trips_unreferenced_nan_points)
{
    HexMesh mesh = test::hex_grid(1, 1, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    mesh.points.emplace_back(nan, nan, nan);
    for (const char* name : {"nan.mesh", "nan.vtk", "nan.vtu", "nan.msh", "nan.inp"}) {
        SCOPED_TRACE(name);
        const fs::path path = test::temp_dir() / name;
        write_hex_mesh(path, mesh);
        const HexMesh read = read_hex_mesh(path);
        ASSERT_EQ(read.points.size(), 9u);
        EXPECT_TRUE(read.points[8].array().isNaN().all());
        EXPECT_EQ(read.hexes, mesh.hexes);
    }
}

/// A scratch folder for tests that write thousands of small files: in memory (/dev/shm) when
/// there is one, since truncating files on a disk mounted with `discard` takes milliseconds.
class ScratchDir {
public:
    ScratchDir()
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        const fs::path shm = "/dev/shm";
        if (fs::is_directory(shm)) {
            path_ = shm / ("skelhex_test_" + std::string(info->name()));
            fs::remove_all(path_);
            fs::create_directories(path_);
        } else {
            path_ = test::temp_dir();
        }
    }

    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    ~ScratchDir()
    {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }

    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

/// The encoding a test file's name asks for: *_ascii.*, *_binary.*, or the format's standard.
MeshEncoding encoding_of(const std::string& name)
{
    if (name.find("_ascii.") != std::string::npos) return MeshEncoding::ascii;
    if (name.find("_binary.") != std::string::npos) return MeshEncoding::binary;
    return MeshEncoding::standard;
}

/// Reads `text` from a file at `path`: it must give a mesh or throw InputError, nothing else.
void expect_mesh_or_input_error(const fs::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    try {
        const HexMesh mesh = read_hex_mesh(path);
        for (const auto& hex : mesh.hexes) {
            for (const int v : hex) {
                ASSERT_TRUE(v >= 0 && v < static_cast<int>(mesh.points.size()));
                ASSERT_TRUE(mesh.points[v].allFinite());
            }
        }
    } catch (const InputError&) {
    } catch (const std::exception& e) {
        ADD_FAILURE() << "unexpected exception: " << e.what();
    }
}

TEST(HexMeshIo, survives_every_truncation_of_every_format)
{
    const ScratchDir scratch;
    const fs::path& dir = scratch.path();
    const HexMesh mesh = test::hex_grid(1, 1, 2);
    const std::vector<CellField> fields = two_fields(mesh);
    for (const char* name :
         {"t.mesh", "t.vtk", "t.vtu", "t_ascii.vtu", "t.msh", "t_binary.msh", "t.inp"}) {
        SCOPED_TRACE(name);
        write_hex_mesh(dir / name, mesh, fields, {.encoding = encoding_of(name)});
        const std::string text = text_of(dir / name);
        for (std::size_t size = 0; size < text.size(); ++size) {
            expect_mesh_or_input_error(dir / name, text.substr(0, size));
        }
    }
}

TEST(HexMeshIo, survives_random_corruption_of_every_format)
{
    const ScratchDir scratch;
    const fs::path& dir = scratch.path();
    const HexMesh mesh = test::hex_grid(1, 1, 2);
    const std::vector<CellField> fields = two_fields(mesh);
    const std::string alphabet = std::string("0123456789-+.eE \n\t<>/\"$#xnaZ") + '\0' + '\xff';
    std::mt19937_64 random(7);
    for (const char* name :
         {"c.mesh", "c.vtk", "c.vtu", "c_ascii.vtu", "c.msh", "c_binary.msh", "c.inp"}) {
        SCOPED_TRACE(name);
        write_hex_mesh(dir / name, mesh, fields, {.encoding = encoding_of(name)});
        const std::string text = text_of(dir / name);
        for (int trial = 0; trial < 400; ++trial) {
            std::string corrupt = text;
            const int n_changes = 1 + static_cast<int>(random() % 3);
            for (int i = 0; i < n_changes; ++i) {
                corrupt[random() % corrupt.size()] = alphabet[random() % alphabet.size()];
            }
            expect_mesh_or_input_error(dir / name, corrupt);
        }
    }
}

TEST(HexMeshIo, rejects_every_hostile_file_with_its_expected_message)
{
    const fs::path dir = fs::path(SKELHEX_SOURCE_DIR) / "tests/hostile/hex";
    std::ifstream expect(dir / "EXPECT");
    ASSERT_TRUE(expect) << "missing " << (dir / "EXPECT").string();
    std::vector<std::string> listed;
    std::string line;
    while (std::getline(expect, line)) {
        if (line.empty() || line[0] == '#') continue;
        const std::size_t tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << "no tab in EXPECT line: " << line;
        const std::string name = line.substr(0, tab);
        const std::string substring = line.substr(tab + 1);
        listed.push_back(name);
        SCOPED_TRACE(name);
        ASSERT_TRUE(fs::exists(dir / name));
        std::string message;
        try {
            read_hex_mesh(dir / name);
            ADD_FAILURE() << "no exception";
        } catch (const InputError& e) {
            message = e.what();
        } catch (const IoError& e) {
            message = e.what();
        }
        EXPECT_NE(message.find(substring), std::string::npos)
            << "message: " << message << "\nexpected to contain: " << substring;
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name == "EXPECT") continue;
        EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end())
            << name << " is not listed in EXPECT";
    }
}

}  // namespace
}  // namespace skelhex
