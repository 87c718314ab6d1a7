// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/tri_mesh_io.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"

#include "skelhex/core/error.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

/// A fresh directory under the system's temporary directory, removed with its contents.
class TempDir {
public:
    TempDir()
    {
        std::random_device device;
        path_ = fs::temp_directory_path() /
                ("skelhex_tri_mesh_io_" + std::to_string(device()) + std::to_string(device()));
        fs::create_directories(path_);
    }

    ~TempDir()
    {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }

    fs::path operator/(const std::string& name) const { return path_ / name; }

    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

void write_file(const fs::path& path, const std::string& bytes)
{
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TriMesh unit_cube()
{
    TriMesh m;
    for (int k = 0; k < 8; ++k) m.points.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}


std::string cube_obj_text()
{
    std::string text;
    const TriMesh cube = unit_cube();
    for (const Vec3& p : cube.points) {
        text += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                std::to_string(p.z()) + "\n";
    }
    for (const auto& t : cube.triangles) {
        text += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
                std::to_string(t[2] + 1) + "\n";
    }
    return text;
}

template <typename T>
void put(std::string& out, T value, bool big_endian = false)
{
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (big_endian) std::reverse(bytes, bytes + sizeof(T));
    out.append(bytes, sizeof(T));
}

/// The message of the exception that `f` throws as E, or a test failure.
template <typename E, typename F>
std::string error_of(F f)
{
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    ADD_FAILURE() << "no exception of the expected type";
    return "";
}

void expect_same_mesh(const TriMesh& a, const TriMesh& b, double tolerance)
{
    ASSERT_EQ(a.points.size(), b.points.size());
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_LE((a.points[i] - b.points[i]).norm(), tolerance) << "point " << i;
    }
    for (std::size_t t = 0; t < a.triangles.size(); ++t) {
        EXPECT_EQ(a.triangles[t], b.triangles[t]) << "triangle " << t;
    }
}

TEST(TriMeshIo, round_trips_obj_off_and_ply_exactly)
{
    TempDir dir;
    const TriMesh sphere = test::octahedron_sphere(2);
    for (const char* name : {"sphere.obj", "sphere.off", "sphere.ply"}) {
        write_tri_mesh(dir / name, sphere);
        const TriMeshRead read = read_tri_mesh(dir / name);
        SCOPED_TRACE(name);
        expect_same_mesh(read.mesh, sphere, 0.0);
        EXPECT_TRUE(read.warnings.empty());
    }
}

TEST(TriMeshIo, round_trips_binary_stl_to_float_precision)
{
    TempDir dir;
    const TriMesh sphere = test::octahedron_sphere(2);
    write_tri_mesh(dir / "sphere.stl", sphere);
    EXPECT_EQ(fs::file_size(dir / "sphere.stl"), 84 + 50 * sphere.triangles.size());
    const TriMesh read = read_tri_mesh(dir / "sphere.stl").mesh;
    // Corners are welded in order of first appearance, so compare geometry triangle by triangle.
    ASSERT_EQ(read.points.size(), sphere.points.size());
    ASSERT_EQ(read.triangles.size(), sphere.triangles.size());
    for (std::size_t t = 0; t < read.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_LE(
                (read.points[read.triangles[t][k]] - sphere.points[sphere.triangles[t][k]]).norm(),
                1e-7);
        }
    }
}

TEST(TriMeshIo, reads_ascii_stl_and_welds_coincident_corners)
{
    TempDir dir;
    const TriMesh cube = unit_cube();
    std::string text = "solid cube made by hand\n";
    for (const auto& t : cube.triangles) {
        text += "  facet normal 0 0 0\n    outer loop\n";
        for (int c : t) {
            const Vec3& p = cube.points[c];
            text += "      vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                    std::to_string(p.z()) + "\n";
        }
        text += "    endloop\n  endfacet\n";
    }
    text += "endsolid cube\n";
    write_file(dir / "cube.stl", text);
    const TriMesh read = read_tri_mesh(dir / "cube.stl").mesh;
    EXPECT_EQ(read.points.size(), 8u);
    EXPECT_EQ(read.triangles.size(), 12u);
}

TEST(TriMeshIo, reads_binary_stl_whose_header_starts_with_solid)
{
    TempDir dir;
    std::string bytes = "solid but binary";
    bytes.resize(80, ' ');
    put<std::uint32_t>(bytes, 1);
    for (float v : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(bytes, v);
    put<std::uint16_t>(bytes, 0);
    write_file(dir / "one.stl", bytes);
    const TriMesh read = read_tri_mesh(dir / "one.stl").mesh;
    ASSERT_EQ(read.triangles.size(), 1u);
    EXPECT_EQ(read.points[read.triangles[0][1]], Vec3(1, 0, 0));
}

std::string ply_header(const std::string& format, const std::string& face_list)
{
    return "ply\nformat " + format +
           " 1.0\ncomment made by hand\nelement vertex 8\nproperty float x\nproperty float y\n"
           "property float z\nproperty uchar red\nproperty double confidence\n"
           "element face 12\nproperty list " +
           face_list + "\nproperty int flags\nend_header\n";
}

std::string binary_ply(bool big_endian)
{
    std::string bytes = ply_header(big_endian ? "binary_big_endian" : "binary_little_endian",
                                   "int int vertex_index");
    const TriMesh cube = unit_cube();
    for (const Vec3& p : cube.points) {
        for (int k = 0; k < 3; ++k) put(bytes, static_cast<float>(p[k]), big_endian);
        put<std::uint8_t>(bytes, 200, big_endian);
        put(bytes, 0.5, big_endian);
    }
    for (const auto& t : cube.triangles) {
        put<std::int32_t>(bytes, 3, big_endian);
        for (int c : t) put<std::int32_t>(bytes, c, big_endian);
        put<std::int32_t>(bytes, 7, big_endian);
    }
    return bytes;
}

TEST(TriMeshIo, reads_binary_ply_little_endian)
{
    TempDir dir;
    write_file(dir / "cube.ply", binary_ply(false));
    expect_same_mesh(read_tri_mesh(dir / "cube.ply").mesh, unit_cube(), 0.0);
}

TEST(TriMeshIo, reads_binary_ply_big_endian)
{
    TempDir dir;
    write_file(dir / "cube.ply", binary_ply(true));
    expect_same_mesh(read_tri_mesh(dir / "cube.ply").mesh, unit_cube(), 0.0);
}

TEST(TriMeshIo, reads_ascii_ply_with_extra_properties)
{
    TempDir dir;
    std::string text = ply_header("ascii", "uchar int vertex_indices");
    const TriMesh cube = unit_cube();
    for (const Vec3& p : cube.points) {
        text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) +
                " 255 0.25\n";
    }
    for (const auto& t : cube.triangles) {
        text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
                std::to_string(t[2]) + " 0\n";
    }
    write_file(dir / "cube.ply", text);
    expect_same_mesh(read_tri_mesh(dir / "cube.ply").mesh, cube, 0.0);
}

TEST(TriMeshIo, parses_bytes_in_memory_as_the_file_of_that_name)
{
    TempDir dir;
    const std::string bytes = binary_ply(true);
    write_file(dir / "cube.ply", bytes);
    expect_same_mesh(parse_tri_mesh(bytes, "memory.PLY").mesh,
                     read_tri_mesh(dir / "cube.ply").mesh, 0.0);
    try {
        parse_tri_mesh("v 0 0 0\nf 1 2 3\n", "in/memory.obj");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("in/memory.obj:2: face index 2 out of range", 0), 0u)
            << e.what();
    }
    EXPECT_THROW(parse_tri_mesh("OFF\n", "memory.xyz"), InputError);
}

TEST(TriMeshIo, rejects_an_ascii_ply_list_size_that_is_no_count)
{
    const std::string header = ply_header("ascii", "uchar int vertex_indices");
    std::string vertices;
    for (const Vec3& p : unit_cube().points) {
        vertices += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                    std::to_string(p.z()) + " 255 0.25\n";
    }
    const std::pair<std::string, std::string> cases[] = {
        {"1e300", "1e+300"}, {"nan", "nan"}, {"2.5", "2.5"}, {"4294967296", "4294967296"}};
    for (const auto& [size, shown] : cases) {
        SCOPED_TRACE(size);
        try {
            parse_tri_mesh(header + vertices + size + " 0 1 2 0\n", "list.ply");
            ADD_FAILURE() << "no InputError";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), "list.ply:22: list size " + shown + " is not a count");
        }
    }
}

TEST(TriMeshIo, reads_obj_index_forms_and_negative_indices)
{
    TempDir dir;
    const std::string text =
        "mtllib cube.mtl\no thing\ng part\ns 1\nusemtl red\n"
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvt 0.5 0.5\n"
        "f 1 3 2\nf 1/1 2/1 4/1\nf 1//1 4//1 3//1\nf -3/1/1 -2/1/1 -1/1/1 # relative\n";
    write_file(dir / "tet.obj", text);
    const TriMeshRead read = read_tri_mesh(dir / "tet.obj");
    ASSERT_EQ(read.mesh.triangles.size(), 4u);
    EXPECT_EQ(read.mesh.points.size(), 4u);
    EXPECT_EQ(read.mesh.triangles[3], (std::array<int, 3>{1, 2, 3}));
    EXPECT_TRUE(read.warnings.empty());
}

TEST(TriMeshIo, fan_triangulates_polygons_with_a_warning)
{
    TempDir dir;
    write_file(dir / "quads.obj",
               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3 4\nf 1 2 5\n");
    const TriMeshRead read = read_tri_mesh(dir / "quads.obj");
    ASSERT_EQ(read.mesh.triangles.size(), 3u);
    EXPECT_EQ(read.mesh.triangles[0], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(read.mesh.triangles[1], (std::array<int, 3>{0, 2, 3}));
    ASSERT_EQ(read.warnings.size(), 1u);
    EXPECT_NE(read.warnings[0].find("1 polygons"), std::string::npos) << read.warnings[0];
}

TEST(TriMeshIo, reads_off_with_comments_and_header_variants)
{
    TempDir dir;
    const std::string body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    const std::vector<std::string> variants = {
        "OFF\n4 4 6\n" + body,
        "# comment first\nOFF # trailing\n\n# between\n4 4 0\n" + body,
        "OFF 4 4 0\n" + body,
        "4 4 0\n" + body,
        "COFF\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n0 1 0 1 1 1 1\n0 0 1 0 0 0 0\n"
        "3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
    };
    for (std::size_t i = 0; i < variants.size(); ++i) {
        write_file(dir / "tet.off", variants[i]);
        const TriMesh read = read_tri_mesh(dir / "tet.off").mesh;
        EXPECT_EQ(read.points.size(), 4u) << "variant " << i;
        EXPECT_EQ(read.triangles.size(), 4u) << "variant " << i;
    }
}

TEST(TriMeshIo, matches_extensions_case_insensitively)
{
    TempDir dir;
    write_tri_mesh(dir / "cube.OBJ", unit_cube());
    write_tri_mesh(dir / "cube.Ply", unit_cube());
    EXPECT_EQ(read_tri_mesh(dir / "cube.OBJ").mesh.triangles.size(), 12u);
    EXPECT_EQ(read_tri_mesh(dir / "cube.Ply").mesh.triangles.size(), 12u);
}

TEST(TriMeshIo, names_file_and_line_of_an_out_of_range_index)
{
    TempDir dir;
    write_file(dir / "cube.obj", cube_obj_text() + "f 1 2 9\n");
    const std::string message = error_of<InputError>([&] { read_tri_mesh(dir / "cube.obj"); });
    EXPECT_NE(message.find("cube.obj:21: face index 9 out of range (8 vertices)"),
              std::string::npos)
        << message;
}

TEST(TriMeshIo, rejects_zero_and_dangling_relative_indices)
{
    TempDir dir;
    write_file(dir / "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "zero.obj"); }).find("zero.obj:4"),
              std::string::npos);
    write_file(dir / "relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
    EXPECT_NE(
        error_of<InputError>([&] { read_tri_mesh(dir / "relative.obj"); }).find("relative.obj:4"),
        std::string::npos);
}

TEST(TriMeshIo, rejects_non_finite_coordinates)
{
    TempDir dir;
    write_file(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    write_file(dir / "inf.off", "OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n");
    for (const char* name : {"nan.obj", "inf.off"}) {
        const std::string message = error_of<InputError>([&] { read_tri_mesh(dir / name); });
        EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
        EXPECT_NE(message.find(name), std::string::npos) << message;
    }
}

TEST(TriMeshIo, rejects_empty_files_and_files_without_triangles)
{
    TempDir dir;
    write_file(dir / "empty.stl", "");
    write_file(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
    write_file(dir / "none.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "empty.stl"); }).find("empty"),
              std::string::npos);
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "points.obj"); }).find("no triangles"),
              std::string::npos);
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "none.off"); }).find("no triangles"),
              std::string::npos);
}

TEST(TriMeshIo, rejects_faces_with_fewer_than_three_vertices)
{
    TempDir dir;
    write_file(dir / "two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
    const std::string message = error_of<InputError>([&] { read_tri_mesh(dir / "two.off"); });
    EXPECT_NE(message.find("two.off:6: face with 2 vertices"), std::string::npos) << message;
}

TEST(TriMeshIo, rejects_truncated_binary_files)
{
    TempDir dir;
    std::string ply = binary_ply(false);
    write_file(dir / "cut.ply", ply.substr(0, ply.size() - 30));
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "cut.ply"); }).find("truncated"),
              std::string::npos);
    write_tri_mesh(dir / "whole.stl", unit_cube());
    std::ifstream in(dir / "whole.stl", std::ios::binary);
    std::string stl((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write_file(dir / "cut.stl", stl.substr(0, stl.size() - 10));
    const std::string message = error_of<InputError>([&] { read_tri_mesh(dir / "cut.stl"); });
    EXPECT_NE(message.find("cut.stl"), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(TriMeshIo, rejects_huge_declared_counts_without_allocating_them)
{
    TempDir dir;
    write_file(dir / "huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    std::string ply =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    ply += std::string(64, '\0');
    write_file(dir / "huge.ply", ply);
    write_file(dir / "negative.off", "OFF\n3 -1 0\n0 0 0\n1 0 0\n0 1 0\n");
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "huge.off"); }).find("declares"),
              std::string::npos);
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "huge.ply"); }).find("declares"),
              std::string::npos);
    EXPECT_NE(error_of<InputError>([&] { read_tri_mesh(dir / "negative.off"); }).find("negative"),
              std::string::npos);
}

TEST(TriMeshIo, rejects_binary_garbage_with_a_message_naming_the_file)
{
    TempDir dir;
    std::mt19937_64 generator(7);
    std::string garbage;
    for (int i = 0; i < 4000; ++i) garbage += static_cast<char>(generator() & 0xff);
    for (const char* name : {"g.obj", "g.off", "g.ply", "g.stl"}) {
        const std::string magic = std::string(name) == "g.ply" ? "ply\n" : "";
        write_file(dir / name, magic + garbage);
        try {
            read_tri_mesh(dir / name);
            ADD_FAILURE() << name << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    }
}

TEST(TriMeshIo, reports_missing_files_and_unknown_formats)
{
    TempDir dir;
    EXPECT_THROW(read_tri_mesh(dir / "missing.obj"), IoError);
    write_file(dir / "cube.xyz", "1 2 3\n");
    EXPECT_THROW(read_tri_mesh(dir / "cube.xyz"), InputError);
    EXPECT_THROW(write_tri_mesh(dir / "cube.xyz", unit_cube()), IoError);
}

TEST(TriMeshIo, writes_atomically_and_leaves_no_temporary_file)
{
    TempDir dir;
    write_file(dir / "cube.off", "old contents");
    write_tri_mesh(dir / "cube.off", unit_cube());
    EXPECT_EQ(read_tri_mesh(dir / "cube.off").mesh.triangles.size(), 12u);
    int n_files = 0;
    for (const auto& entry : fs::directory_iterator(dir.path())) {
        EXPECT_EQ(entry.path().filename(), "cube.off");
        ++n_files;
    }
    EXPECT_EQ(n_files, 1);
    EXPECT_THROW(write_tri_mesh(dir / "no_such_dir" / "cube.obj", unit_cube()), IoError);
    EXPECT_FALSE(fs::exists(dir / "no_such_dir"));
}

TEST(TriMeshIo, refuses_to_write_indices_out_of_range)
{
    TempDir dir;
    TriMesh broken = unit_cube();
    broken.triangles[3][1] = 8;
    EXPECT_THROW(write_tri_mesh(dir / "broken.obj", broken), InputError);
    EXPECT_FALSE(fs::exists(dir / "broken.obj"));
}

TEST(TriMeshIo, reads_the_shared_surfaces)
{
    const std::string path = SKELHEX_SHARED_DATA "/surfaces/dinosaur.obj";
    if (!fs::exists(path)) SKELHEX_SKIP_WITHOUT("shared data not found: " << path);
    const TriMeshRead dinosaur = read_tri_mesh(path);
    EXPECT_EQ(dinosaur.mesh.points.size(), 23984u);
    EXPECT_EQ(dinosaur.mesh.triangles.size(), 47904u);
    const TriMeshRead santa = read_tri_mesh(SKELHEX_SHARED_DATA "/surfaces/santa.off");
    EXPECT_EQ(santa.mesh.points.size(), 10241u);
    EXPECT_EQ(santa.mesh.triangles.size(), 20478u);
}

}  // namespace
}  // namespace skelhex
