// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// VTK PolyData read as surfaces (.vtp, legacy .vtk) and as VMTK centerlines (.vtp), on
// hand-written files of every encoding and on the samples of ../shared/data/vessels.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {
namespace {

// A unit square split into a triangle and a quad: 5 points, polys (0 1 4) and (1 2 3 4).
const std::vector<double> square_points{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.2, 0.5, 0};
const std::vector<std::int64_t> square_connectivity{0, 1, 4, 1, 2, 3, 4};
const std::vector<std::int64_t> square_offsets{3, 7};

struct Layout {
    bool uint64_header = false;
    bool float64 = false;
    bool int64 = false;
    bool zlib = false;
    bool big_endian = false;
};

template <class T>
void append_value(std::string& out, T value, bool big_endian)
{
    std::array<char, sizeof(T)> bytes;
    std::memcpy(bytes.data(), &value, sizeof(T));
    if (big_endian) std::reverse(bytes.begin(), bytes.end());
    out.append(bytes.data(), bytes.size());
}

void append_header(std::string& out, std::uint64_t v, const Layout& layout)
{
    if (layout.uint64_header) {
        append_value(out, v, layout.big_endian);
    } else {
        append_value(out, static_cast<std::uint32_t>(v), layout.big_endian);
    }
}

std::string base64(const std::string& bytes)
{
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t bits = 0;
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        for (std::size_t k = 0; k < 3; ++k) bits = bits << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? alphabet[bits >> (18 - 6 * k) & 63] : '=';
    }
    return out;
}

/// The bytes of an array as VTK writes them: [header][data], or with zlib a header of block
/// sizes and the compressed blocks (here one block). With base64 the header and the data are
/// encoded separately, as VTK does when compressing.
std::string binary_block(const std::string& data, const Layout& layout, bool as_base64)
{
    std::string header;
    std::string body = data;
    if (layout.zlib) {
        uLongf size = compressBound(static_cast<uLong>(data.size()));
        std::string compressed(size, '\0');
        compress(reinterpret_cast<Bytef*>(compressed.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
                 static_cast<uLong>(data.size()));
        compressed.resize(size);
        append_header(header, 1, layout);
        append_header(header, data.size(), layout);
        append_header(header, data.size(), layout);
        append_header(header, compressed.size(), layout);
        body = compressed;
    } else {
        append_header(header, data.size(), layout);
    }
    return as_base64 ? base64(header) + base64(body) : header + body;
}

std::string real_bytes(const std::vector<double>& values, const Layout& layout)
{
    std::string out;
    for (const double v : values) {
        if (layout.float64) {
            append_value(out, v, layout.big_endian);
        } else {
            append_value(out, static_cast<float>(v), layout.big_endian);
        }
    }
    return out;
}

std::string int_bytes(const std::vector<std::int64_t>& values, const Layout& layout)
{
    std::string out;
    for (const std::int64_t v : values) {
        if (layout.int64) {
            append_value(out, v, layout.big_endian);
        } else {
            append_value(out, static_cast<std::int32_t>(v), layout.big_endian);
        }
    }
    return out;
}

std::string root_tag(const Layout& layout)
{
    return std::string("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"") +
           (layout.big_endian ? "BigEndian" : "LittleEndian") + "\" header_type=\"" +
           (layout.uint64_header ? "UInt64" : "UInt32") + "\"" +
           (layout.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n";
}

std::string piece_open() { return "<PolyData>\n<Piece NumberOfPoints=\"5\" NumberOfPolys=\"2\">\n"; }

/// The square with inline data: ascii, or base64 binary.
std::string inline_vtp(const Layout& layout, bool binary)
{
    const std::string real_type = layout.float64 ? "Float64" : "Float32";
    const std::string int_type = layout.int64 ? "Int64" : "Int32";
    const std::string format = binary ? "binary" : "ascii";
    const auto content = [&](const std::string& bytes, const std::string& text) {
        return binary ? binary_block(bytes, layout, true) : text;
    };
    std::string points_text, conn_text, off_text;
    for (const double v : square_points) points_text += std::to_string(v) + " ";
    for (const auto v : square_connectivity) conn_text += std::to_string(v) + " ";
    for (const auto v : square_offsets) off_text += std::to_string(v) + " ";
    return "<?xml version=\"1.0\"?>\n" + root_tag(layout) + piece_open() +
           "<Points><DataArray type=\"" + real_type + "\" NumberOfComponents=\"3\" format=\"" + format + "\">" +
           content(real_bytes(square_points, layout), points_text) + "</DataArray></Points>\n" +
           "<Polys><DataArray type=\"" + int_type + "\" Name=\"connectivity\" format=\"" + format + "\">" +
           content(int_bytes(square_connectivity, layout), conn_text) + "</DataArray>\n" +
           "<DataArray type=\"" + int_type + "\" Name=\"offsets\" format=\"" + format + "\">" +
           content(int_bytes(square_offsets, layout), off_text) + "</DataArray></Polys>\n" +
           "</Piece>\n</PolyData>\n</VTKFile>\n";
}

/// The square with appended data, raw or base64.
std::string appended_vtp(const Layout& layout, bool as_base64)
{
    const std::string real_type = layout.float64 ? "Float64" : "Float32";
    const std::string int_type = layout.int64 ? "Int64" : "Int32";
    const std::vector<std::string> blocks{binary_block(real_bytes(square_points, layout), layout, as_base64),
                                          binary_block(int_bytes(square_connectivity, layout), layout, as_base64),
                                          binary_block(int_bytes(square_offsets, layout), layout, as_base64)};
    std::vector<std::size_t> offsets{0};
    for (const std::string& b : blocks) offsets.push_back(offsets.back() + b.size());
    return root_tag(layout) + piece_open() + "<Points><DataArray type=\"" + real_type +
           "\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points>\n" +
           "<Polys><DataArray type=\"" + int_type + "\" Name=\"connectivity\" format=\"appended\" offset=\"" +
           std::to_string(offsets[1]) + "\"/>\n<DataArray type=\"" + int_type +
           "\" Name=\"offsets\" format=\"appended\" offset=\"" + std::to_string(offsets[2]) + "\"/></Polys>\n" +
           "</Piece>\n</PolyData>\n<AppendedData encoding=\"" + (as_base64 ? "base64" : "raw") + "\">\n_" + blocks[0] +
           blocks[1] + blocks[2] + "\n</AppendedData>\n</VTKFile>\n";
}

void expect_square(const TriMeshRead& read)
{
    ASSERT_EQ(read.mesh.points.size(), 5u);
    EXPECT_NEAR(read.mesh.points[4].x(), 0.2, 1e-7);
    EXPECT_NEAR(read.mesh.points[4].y(), 0.5, 1e-7);
    ASSERT_EQ(read.mesh.triangles.size(), 3u);
    EXPECT_EQ(read.mesh.triangles[0], (std::array<int, 3>{0, 1, 4}));
    ASSERT_EQ(read.warnings.size(), 1u);
    EXPECT_EQ(read.warnings[0], "1 quads split into triangles");
    // The quad (1 2 3 4) is split along its shorter diagonal, 2-4, keeping its orientation.
    EXPECT_EQ(read.mesh.triangles[1], (std::array<int, 3>{1, 2, 4}));
    EXPECT_EQ(read.mesh.triangles[2], (std::array<int, 3>{2, 3, 4}));
}

std::string surface_error(const std::string& data, const std::string& name = "bad.vtp")
{
    try {
        parse_tri_mesh(data, name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no InputError";
}

TEST(VtkPolyDataIo, reads_ascii_with_end_offsets_and_with_a_leading_zero)
{
    expect_square(parse_tri_mesh(inline_vtp({}, false), "square.vtp"));
    std::string leading_zero = inline_vtp({}, false);
    const std::size_t at = leading_zero.find("Name=\"offsets\" format=\"ascii\">") + 30;
    leading_zero.insert(at, "0 ");
    expect_square(parse_tri_mesh(leading_zero, "square.vtp"));
}

TEST(VtkPolyDataIo, reads_inline_binary_of_every_header_and_type)
{
    for (const bool zlib : {false, true}) {
        for (const bool wide : {false, true}) {
            SCOPED_TRACE("zlib " + std::to_string(zlib) + " wide " + std::to_string(wide));
            expect_square(parse_tri_mesh(inline_vtp({wide, wide, wide, zlib, false}, true), "square.vtp"));
        }
    }
}

TEST(VtkPolyDataIo, reads_appended_raw_and_base64_compressed_or_not_in_both_byte_orders)
{
    for (const bool as_base64 : {false, true}) {
        for (const bool zlib : {false, true}) {
            for (const bool big : {false, true}) {
                SCOPED_TRACE("base64 " + std::to_string(as_base64) + " zlib " + std::to_string(zlib) + " big " +
                             std::to_string(big));
                expect_square(parse_tri_mesh(appended_vtp({!zlib, zlib, !big, zlib, big}, as_base64), "square.vtp"));
            }
        }
    }
}

TEST(VtkPolyDataIo, rejects_broken_files_with_one_line_naming_the_file)
{
    std::string out_of_range = inline_vtp({}, false);
    out_of_range.replace(out_of_range.find("1 2 3 4"), 7, "1 2 3 9");
    EXPECT_EQ(surface_error(out_of_range), "bad.vtp: Polys: point id 9 out of range (5 points)");

    const std::string appended = appended_vtp({}, false);
    EXPECT_EQ(surface_error(appended.substr(0, appended.size() - 30)),
              "bad.vtp: appended data ends before the array does");

    std::string bad_type = inline_vtp({}, false);
    bad_type.replace(bad_type.find("Float32"), 7, "Float16");
    EXPECT_EQ(surface_error(bad_type), "bad.vtp: data array '(unnamed)' has unsupported type 'Float16'");

    std::string corrupt = appended_vtp({false, false, false, true, false}, false);
    corrupt[corrupt.find("\n_") + 2 + 16 + 2] ^= 0x55;  // inside the first compressed block
    EXPECT_EQ(surface_error(corrupt), "bad.vtp: corrupt zlib-compressed data array");

    std::string offsets = inline_vtp({}, false);
    offsets.replace(offsets.find("NumberOfPolys=\"2\""), 17, "NumberOfPolys=\"3\"");
    EXPECT_EQ(surface_error(offsets), "bad.vtp: Polys: 2 offsets for 3 cells");

    EXPECT_EQ(surface_error("<VTKFile type=\"UnstructuredGrid\">"),
              "bad.vtp: not VTK PolyData (VTKFile type 'UnstructuredGrid')");
    EXPECT_EQ(surface_error("solid x"), "bad.vtp: not a VTK XML file (no <VTKFile>)");
    EXPECT_EQ(surface_error("x", "bad.vtk"), "bad.vtk:1: not a legacy VTK file (the first line must be '# vtk DataFile Version ...')");
}

const std::string legacy_header = "# vtk DataFile Version 3.0\nsquare\n";

TEST(VtkPolyDataIo, reads_legacy_ascii_in_both_cell_layouts)
{
    const std::string classic = legacy_header +
                                "ASCII\nDATASET POLYDATA\nPOINTS 5 float\n0 0 0 1 0 0 1 1 0 0 1 0 0.2 0.5 0\n"
                                "POLYGONS 2 9\n3 0 1 4\n4 1 2 3 4\nPOINT_DATA 5\nSCALARS s float 1\n";
    expect_square(parse_tri_mesh(classic, "square.vtk"));
    const std::string v51 = "# vtk DataFile Version 5.1\nsquare\nASCII\nDATASET POLYDATA\nPOINTS 5 double\n"
                            "0 0 0 1 0 0 1 1 0 0 1 0 0.2 0.5 0\nMETADATA\nINFORMATION 0\n\n"
                            "POLYGONS 3 7\nOFFSETS vtktypeint64\n0 3 7\nCONNECTIVITY vtktypeint64\n0 1 4 1 2 3 4\n";
    expect_square(parse_tri_mesh(v51, "square.VTK"));
    EXPECT_EQ(surface_error(legacy_header + "ASCII\nDATASET POLYDATA\nPOINTS 5 float\n0 0 0 1 0 0 1 1 0 0 1 0 0.2 0.5 0\n"
                                            "POLYGONS 2 9\n3 0 1 4\n4 1 2 3 7\n",
                            "bad.vtk"),
              "bad.vtk:9: POLYGONS: point id 7 out of range (5 points)");
    EXPECT_EQ(surface_error(legacy_header + "ASCII\nDATASET UNSTRUCTURED_GRID\n", "bad.vtk"),
              "bad.vtk:4: not VTK PolyData (expected 'DATASET POLYDATA', found 'DATASET UNSTRUCTURED_GRID')");
}

TEST(VtkPolyDataIo, reads_legacy_binary_big_endian)
{
    const Layout big{false, false, false, false, true};
    std::string cells;
    for (const std::int32_t v : {3, 0, 1, 4, 4, 1, 2, 3, 4}) append_value(cells, v, true);
    const std::string data = legacy_header + "BINARY\nDATASET POLYDATA\nPOINTS 5 float\n" + real_bytes(square_points, big) +
                             "\nPOLYGONS 2 9\n" + cells + "\n";
    expect_square(parse_tri_mesh(data, "square.vtk"));
    EXPECT_EQ(surface_error(data.substr(0, data.size() - 10), "bad.vtk"), "bad.vtk: binary data ends early (36 bytes expected)");
}

/// Two VMTK-like polylines from an inlet, sharing their first 3 points (repeated with other
/// ids, in reverse id order), the second ending in a repeated point.
std::string centerline_vtp()
{
    return "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
           "<Piece NumberOfPoints=\"10\" NumberOfLines=\"2\">\n"
           "<PointData><DataArray type=\"Float64\" Name=\"MaximumInscribedSphereRadius\" format=\"ascii\">"
           "1 1 1 0.5 0.5 1 1 1 0.8 0.8</DataArray></PointData>\n"
           "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
           "3 1 0  2 0 0  1 0 0  0 0 0  0 0 0  1 0 0  2 0 0  3 -1 0  4 -2 0  4 -2 0</DataArray></Points>\n"
           "<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">3 2 1 0 4 5 6 7 8 9</DataArray>\n"
           "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4 10</DataArray></Lines>\n"
           "</Piece>\n</PolyData>\n</VTKFile>\n";
}

TEST(VtkPolyDataIo, merges_the_repeated_trunks_of_centerlines_into_one_tree)
{
    const SkeletonRead read = parse_skeleton(centerline_vtp(), "lines.vtp");
    const Skeleton& s = read.skeleton;
    // Nodes: (0,0,0) (1,0,0) (2,0,0) (3,1,0) then (3,-1,0) (4,-2,0).
    ASSERT_EQ(s.points.size(), 6u);
    EXPECT_EQ(s.edges.size(), 5u);
    EXPECT_EQ(skeleton_cycles(s), 0);
    EXPECT_EQ(skeleton_components(s), 1);
    const std::vector<int> valence = skeleton_valences(s);
    EXPECT_EQ(std::count(valence.begin(), valence.end(), 3), 1);
    EXPECT_DOUBLE_EQ(s.radii[0], 0.5);  // the inlet, (0,0,0), with the first line's radius
    EXPECT_EQ(s.points[0], Vec3(0, 0, 0));
    ASSERT_EQ(read.warnings.size(), 2u);
    EXPECT_EQ(read.warnings[0], "2 polylines merged into one tree: 4 repeated points joined");
    EXPECT_EQ(read.warnings[1], "1 zero-length segments dropped");
}

TEST(VtkPolyDataIo, a_centerline_file_without_lines_or_radii_says_so)
{
    std::string no_radius = centerline_vtp();
    no_radius.replace(no_radius.find("MaximumInscribedSphereRadius"), 28, "Abscissas");
    const SkeletonRead read = parse_skeleton(no_radius, "lines.vtp");
    EXPECT_EQ(read.warnings.front(), "no point array MaximumInscribedSphereRadius: radii unknown");
    EXPECT_EQ(read.skeleton.radii[0], 0.0);
    try {
        parse_skeleton(inline_vtp({}, false), "surface.vtp");
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "surface.vtp: no lines (only polygons: a surface, not a centerline)");
    }
}

TEST(VtkPolyDataIo, reads_the_vmtk_surface_and_its_centerlines)
{
    const auto surface = test::shared_data("vessels/Case_test_71.vtp");
    const auto lines = test::shared_data("vessels/Case_test_71_centerlines.vtp");
    if (!surface || !lines) SKELHEX_SKIP_WITHOUT("../shared/data/vessels not found");
    const TriMeshRead mesh = read_tri_mesh(*surface);
    EXPECT_EQ(mesh.mesh.points.size(), 3862u);
    EXPECT_EQ(mesh.mesh.triangles.size(), 7329u + 2 * 78u);
    EXPECT_EQ(mesh.warnings.front(), "78 quads split into triangles");

    const SkeletonRead tree = read_skeleton(*lines);
    const Skeleton& s = tree.skeleton;
    // 201 + 265 points, the first 156 shared, the last of the second line repeated.
    EXPECT_EQ(s.points.size(), 201u + 265u - 156u - 1u);
    EXPECT_EQ(s.edges.size(), s.points.size() - 1);
    EXPECT_EQ(skeleton_components(s), 1);
    EXPECT_EQ(skeleton_arcs(s).size(), 3u);  // trunk and two outlets
    const auto [lo, hi] = std::minmax_element(s.radii.begin(), s.radii.end());
    EXPECT_NEAR(*lo, 0.848, 1e-3);
    EXPECT_NEAR(*hi, 1.729, 1e-3);
    EXPECT_LT((s.points[0] - Vec3(37.631, 28.825, 29.999)).norm(), 1e-2);
}

}  // namespace
}  // namespace skelhex
