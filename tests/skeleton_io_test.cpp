// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/skeleton_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/mesh/skeleton.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

/// Node, edge and cycle counts of a file as the data README gives them.
struct Expected {
    const char* file;
    int n_nodes;
    int n_edges;
    int n_cycles;
};

void write_file(const fs::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

/// Reads `text` saved under `name` in a fresh temp dir.
SkeletonRead read_text_as(const std::string& name, const std::string& text)
{
    const fs::path path = test::temp_dir() / name;
    write_file(path, text);
    return read_skeleton(path);
}

std::string read_error(const std::string& name, const std::string& text)
{
    try {
        read_text_as(name, text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no InputError";
}

bool has_edge(const Skeleton& s, int a, int b)
{
    return std::any_of(s.edges.begin(), s.edges.end(), [&](const std::array<int, 2>& e) {
        return (e[0] == a && e[1] == b) || (e[0] == b && e[1] == a);
    });
}

bool any_contains(const std::vector<std::string>& texts, const std::string& part)
{
    return std::any_of(texts.begin(), texts.end(),
                       [&](const std::string& t) { return t.find(part) != std::string::npos; });
}

/// valence -> number of nodes, for valence 1 and >= 3.
std::map<int, int> junctions_and_leaves(const Skeleton& s)
{
    std::map<int, int> histogram;
    for (const int valence : skeleton_valences(s)) {
        if (valence != 2) ++histogram[valence];
    }
    return histogram;
}

void expect_counts(const fs::path& folder, const std::vector<Expected>& table)
{
    for (const Expected& e : table) {
        SCOPED_TRACE(e.file);
        const SkeletonRead read = read_skeleton(folder / e.file);
        EXPECT_EQ(static_cast<int>(read.skeleton.points.size()), e.n_nodes);
        EXPECT_EQ(read.skeleton.radii.size(), read.skeleton.points.size());
        EXPECT_EQ(static_cast<int>(read.skeleton.edges.size()), e.n_edges);
        EXPECT_EQ(skeleton_cycles(read.skeleton), e.n_cycles);
        EXPECT_EQ(skeleton_components(read.skeleton), 1);
    }
}

std::optional<fs::path> shared(const std::string& relative)
{
    return test::shared_data(relative);
}

#define SKIP_WITHOUT_SHARED_DATA(var, relative)           \
    const std::optional<fs::path> var = shared(relative); \
    if (!var) SKELHEX_SKIP_WITHOUT("shared data not found: " << SKELHEX_SHARED_DATA "/" relative)

TEST(SkeletonIo, reads_every_paper_skeleton_with_the_readme_counts)
{
    SKIP_WITHOUT_SHARED_DATA(folder, "skeletons");
    expect_counts(*folder, {{"armadillo.skel", 158, 157, 0},
                            {"big_buddy.skel", 81, 80, 0},
                            {"block.skel", 694, 696, 3},
                            {"cactus.skel", 180, 179, 0},
                            {"dinopet.skel", 336, 335, 0},
                            {"dinosaur.skel", 199, 198, 0},
                            {"santa_edited.skel", 28, 27, 0}});
}

TEST(SkeletonIo, reads_the_readme_junction_valences_of_paper_skeletons)
{
    SKIP_WITHOUT_SHARED_DATA(folder, "skeletons");
    const std::map<std::string, std::map<int, int>> expected = {
        {"armadillo.skel", {{1, 19}, {3, 1}, {4, 5}, {5, 2}}},
        {"big_buddy.skel", {{1, 11}, {3, 1}, {4, 1}, {5, 2}}},
        {"block.skel", {{1, 2}, {3, 1}, {4, 1}, {5, 1}}},
        {"cactus.skel", {{1, 4}, {3, 2}}},
        {"dinopet.skel", {{1, 12}, {3, 2}, {4, 4}}},
        {"dinosaur.skel", {{1, 6}, {4, 2}}},
        {"santa_edited.skel", {{1, 5}, {3, 1}, {4, 1}}},
    };
    for (const auto& [file, histogram] : expected) {
        SCOPED_TRACE(file);
        EXPECT_EQ(junctions_and_leaves(read_skeleton(*folder / file).skeleton), histogram);
    }
}

TEST(SkeletonIo, reads_every_format_sample_with_the_readme_counts)
{
    SKIP_WITHOUT_SHARED_DATA(folder, "skeletons/format_samples");
    expect_counts(*folder, {{"starlab_dragon.cg", 204, 205, 2},
                            {"cgogn_cactus_badheader.skel", 180, 179, 0},
                            {"cgogn_stickwoman.cg", 19, 19, 1},
                            {"cgogn_moebius.cg", 20, 30, 11},
                            {"cgogn_tree0.cgr", 64, 63, 0},
                            {"cgogn_big_tree0.cgr", 414, 413, 0},
                            {"cgogn_inter5.cgr", 6, 5, 0},
                            {"cgogn_inter6.cgr", 7, 6, 0},
                            {"cgogn_truncated_oct.cgr", 13, 12, 0},
                            {"cgogn_tri_tore.cgr", 9, 18, 10}});
}

TEST(SkeletonIo, reads_the_readme_valences_of_format_samples)
{
    SKIP_WITHOUT_SHARED_DATA(folder, "skeletons/format_samples");
    const auto max_valence = [&](const char* file) {
        const std::vector<int> v = skeleton_valences(read_skeleton(*folder / file).skeleton);
        return *std::max_element(v.begin(), v.end());
    };
    EXPECT_EQ(max_valence("cgogn_inter5.cgr"), 5);
    EXPECT_EQ(max_valence("cgogn_inter6.cgr"), 6);
    EXPECT_EQ(max_valence("cgogn_truncated_oct.cgr"), 12);
    EXPECT_EQ(max_valence("cgogn_tree0.cgr"), 4);
    for (const int v : skeleton_valences(read_skeleton(*folder / "cgogn_moebius.cg").skeleton)) {
        EXPECT_EQ(v, 3);
    }
    for (const int v : skeleton_valences(read_skeleton(*folder / "cgogn_tri_tore.cgr").skeleton)) {
        EXPECT_EQ(v, 4);
    }
}

TEST(SkeletonIo, reads_every_synthetic_skeleton_with_the_readme_counts)
{
    SKIP_WITHOUT_SHARED_DATA(folder, "synthetic");
    expect_counts(*folder, {{"star3.skel", 37, 36, 0},
                            {"star4.skel", 49, 48, 0},
                            {"star6.skel", 73, 72, 0},
                            {"torus.skel", 48, 48, 1},
                            {"pretzel2.skel", 71, 72, 2},
                            {"tree3.skel", 71, 70, 0},
                            {"humanoid.skel", 115, 114, 0},
                            {"cone.skel", 31, 30, 0}});
    EXPECT_EQ(junctions_and_leaves(read_skeleton(*folder / "star6.skel").skeleton),
              (std::map<int, int>{{1, 6}, {6, 1}}));
    // The README says junction valences "3, 5", but the file's neck node lists 4 neighbours
    // (head, two arms, torso): "1 0.0 0.0 1.4 0.48 4 12 13 26 72".
    EXPECT_EQ(junctions_and_leaves(read_skeleton(*folder / "humanoid.skel").skeleton),
              (std::map<int, int>{{1, 5}, {3, 1}, {4, 1}}));
}

TEST(SkeletonIo, reads_skel_values_as_written)
{
    SKIP_WITHOUT_SHARED_DATA(file, "skeletons/armadillo.skel");
    const SkeletonRead read = read_skeleton(*file);
    EXPECT_TRUE(read.warnings.empty());
    // "2 0.286925 -0.713512 -0.105736 0.024070 4 30 33 77 135"
    EXPECT_EQ(read.skeleton.points[2], Vec3(0.286925, -0.713512, -0.105736));
    EXPECT_EQ(read.skeleton.radii[2], 0.024070);
    EXPECT_TRUE(has_edge(read.skeleton, 2, 135));
}

TEST(SkeletonIo, renumbers_skel_ids_with_gaps)
{
    SKIP_WITHOUT_SHARED_DATA(file, "skeletons/santa_edited.skel");
    const SkeletonRead read = read_skeleton(*file);
    // Ids 0..28 without 7: id 8 becomes node 7, id 28 node 27.
    ASSERT_EQ(read.skeleton.points.size(), 28u);
    EXPECT_EQ(read.skeleton.points[7], Vec3(-0.039797, -0.003105, 0.033102));
    EXPECT_EQ(read.skeleton.points[27], Vec3(-0.001312, -0.012808, 0.011481));
    EXPECT_TRUE(has_edge(read.skeleton, 7, 26));   // "8 ... 1 27" = ids 8-27
    EXPECT_TRUE(has_edge(read.skeleton, 1, 27));   // "1 ... 3 13 15 28"
    EXPECT_FALSE(has_edge(read.skeleton, 1, 28));  // no id-based index leaks through
    EXPECT_TRUE(any_contains(read.warnings, "renumbered"));
}

TEST(SkeletonIo, renumbers_skel_ids_in_file_order)
{
    const SkeletonRead read = read_text_as("order.skel",
                                           "ID Cx Cy Cz RADIUS #NEIGHBORS NEIGHBORS_LIST\n3\n"
                                           "40 4 0 0 0.4 1 10\n"
                                           "10 1 0 0 0.1 2 40 20\n"
                                           "20 2 0 0 0.2 1 10\n");
    EXPECT_EQ(read.skeleton.points[0], Vec3(4, 0, 0));
    EXPECT_EQ(read.skeleton.radii[2], 0.2);
    EXPECT_EQ(read.skeleton.edges, (std::vector<std::array<int, 2>>{{0, 1}, {1, 2}}));
}

TEST(SkeletonIo, tolerates_a_damaged_skel_header_with_a_warning)
{
    SKIP_WITHOUT_SHARED_DATA(file, "skeletons/format_samples/cgogn_cactus_badheader.skel");
    SKIP_WITHOUT_SHARED_DATA(good, "skeletons/cactus.skel");
    const SkeletonRead read = read_skeleton(*file);
    EXPECT_TRUE(any_contains(read.warnings, "damaged header line ignored"));
    const Skeleton cactus = read_skeleton(*good).skeleton;
    EXPECT_EQ(read.skeleton.points, cactus.points);
    EXPECT_EQ(read.skeleton.edges, cactus.edges);
}

TEST(SkeletonIo, reads_a_skel_without_header_with_a_warning)
{
    const SkeletonRead read = read_text_as("nohead.skel", "2\n0 0 0 0 1 1 1\n1 1 0 0 1 1 0");
    EXPECT_EQ(read.skeleton.edges.size(), 1u);
    EXPECT_TRUE(any_contains(read.warnings, "header line missing"));
}

TEST(SkeletonIo, keeps_an_edge_listed_by_one_end_with_a_warning)
{
    const SkeletonRead read = read_text_as("oneside.skel",
                                           "ID Cx Cy Cz RADIUS #NEIGHBORS NEIGHBORS_LIST\n3\n"
                                           "0 0 0 0 1 1 1\n"
                                           "1 1 0 0 1 2 0 2\n"
                                           "2 2 0 0 1 0\n");
    EXPECT_EQ(read.skeleton.edges.size(), 2u);
    EXPECT_TRUE(has_edge(read.skeleton, 1, 2));
    EXPECT_TRUE(any_contains(read.warnings, "1 edges are listed by one end only"));
    EXPECT_TRUE(any_contains(read.warnings, "node 1 lists node 2, not the reverse"));
}

TEST(SkeletonIo, reports_the_line_and_id_of_an_unknown_neighbour)
{
    const std::string message = read_error("nbr.skel",
                                           "ID Cx Cy Cz RADIUS #NEIGHBORS NEIGHBORS_LIST\n2\n"
                                           "0 0 0 0 1 1 1\n"
                                           "1 1 0 0 1 2 0 12\n");
    EXPECT_NE(message.find("nbr.skel:4: node 1 lists neighbour 12, but there is no node 12"),
              std::string::npos)
        << message;
}

TEST(SkeletonIo, rejects_a_skel_with_fewer_nodes_than_its_count)
{
    const std::string message = read_error("short.skel", "ID\n5\n0 0 0 0 1 1 1\n1 1 0 0 1 1 0\n");
    EXPECT_NE(message.find("short.skel:2: file is truncated: declares 5 nodes, but only 2"),
              std::string::npos)
        << message;
}

TEST(SkeletonIo, warns_about_lines_after_the_declared_nodes)
{
    const SkeletonRead read = read_text_as("long.skel", "ID\n1\n0 0 0 0 1 0\n1 1 0 0 1 0\n");
    EXPECT_EQ(read.skeleton.points.size(), 1u);
    EXPECT_TRUE(any_contains(read.warnings, "long.skel:4: 1 lines after the last"));
}

TEST(SkeletonIo, reads_starlab_cg_as_one_based_and_merges_both_directions)
{
    SKIP_WITHOUT_SHARED_DATA(file, "skeletons/format_samples/starlab_dragon.cg");
    const SkeletonRead read = read_skeleton(*file);
    EXPECT_TRUE(read.warnings.empty());
    // First vertex line is node 0; "e 204 1" joins the last node to the first.
    EXPECT_EQ(read.skeleton.points[0],
              Vec3(-0.186229520135222, -0.246613597032866, 0.00797851639178953));
    EXPECT_TRUE(has_edge(read.skeleton, 203, 0));
    EXPECT_TRUE(std::all_of(read.skeleton.radii.begin(), read.skeleton.radii.end(),
                            [](double r) { return r == 0; }));
}

TEST(SkeletonIo, reads_cgogn_cg_as_zero_based_with_radius_on_some_lines)
{
    SKIP_WITHOUT_SHARED_DATA(file, "skeletons/format_samples/cgogn_stickwoman.cg");
    const SkeletonRead read = read_skeleton(*file);
    EXPECT_TRUE(has_edge(read.skeleton, 0, 1));
    EXPECT_TRUE(has_edge(read.skeleton, 18, 13));
    EXPECT_EQ(read.skeleton.points[5], Vec3(3, -6, -0.05));  // written "-.05"
    for (int v = 0; v < 19; ++v) EXPECT_EQ(read.skeleton.radii[v], v == 1 ? 1.5 : 0.0) << v;
}

TEST(SkeletonIo, tells_cg_numbering_apart_without_index_zero_or_nv)
{
    const std::string nodes = "# D:3 NV:4 NE:4\nv 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n";
    // Each edge in both directions: starlab, 1-based, so "e 1 2" joins nodes 0 and 1.
    const Skeleton starlab = read_text_as("s.cg", nodes + "e 1 2\ne 2 1\ne 2 3\ne 3 2\n").skeleton;
    EXPECT_EQ(starlab.edges, (std::vector<std::array<int, 2>>{{0, 1}, {1, 2}}));
    // Edges written once: CGoGN, 0-based.
    const Skeleton cgogn = read_text_as("c.cg",
                                        "# D:3 NV:4 NE:2\nv 0 0 0\nv 1 0 0\nv 2 0 0\n"
                                        "v 3 0 0\ne 1 2\ne 2 3\n")
                               .skeleton;
    EXPECT_EQ(cgogn.edges, (std::vector<std::array<int, 2>>{{1, 2}, {2, 3}}));
}

TEST(SkeletonIo, reads_cgr_radii)
{
    SKIP_WITHOUT_SHARED_DATA(file, "skeletons/format_samples/cgogn_truncated_oct.cgr");
    const Skeleton s = read_skeleton(*file).skeleton;
    EXPECT_EQ(s.radii[0], 0.05);
    EXPECT_EQ(s.radii[1], 0.01);
}

TEST(SkeletonIo, reports_a_cg_edge_out_of_range_with_its_line)
{
    const std::string message =
        read_error("range.cgr", "# D:3 NV:10 NE:1\n" + std::string(10 * 8, ' ') + "\n");
    EXPECT_NE(message.find("range.cgr:1: file is truncated: header declares NV:10"),
              std::string::npos)
        << message;
    std::string text = "# D:3 NV:10 NE:7\n";
    for (int v = 0; v < 10; ++v) text += "v 0 0 0 1\n";
    for (int e = 0; e < 6; ++e)
        text += "e " + std::to_string(e) + " " + std::to_string(e + 1) + "\n";
    text += "e 3 12\n";
    const std::string range = read_error("tree.cgr", text);
    EXPECT_NE(range.find("tree.cgr:18: edge 3-12 refers to node 12, but there are 10 nodes"),
              std::string::npos)
        << range;
}

TEST(SkeletonIo, keeps_self_loops_for_the_checker)
{
    const Skeleton s = read_text_as("loop.cgr", "v 0 0 0 1\nv 1 0 0 1\ne 0 1\ne 1 1\n").skeleton;
    EXPECT_TRUE(has_edge(s, 1, 1));
    EXPECT_EQ(s.edges.size(), 2u);
}

TEST(SkeletonIo, reads_nan_and_negative_radius_as_data)
{
    const Skeleton s =
        read_text_as("odd.cgr", "v 0 0 nan -1\nv inf 0 0 -0.5\nv 1e300 0 0 +2\ne 0 1\ne 1 2\n")
            .skeleton;
    EXPECT_TRUE(std::isnan(s.points[0].z()));
    EXPECT_TRUE(std::isinf(s.points[1].x()));
    EXPECT_EQ(s.radii, (std::vector<double>{-1, -0.5, 2}));
}

TEST(SkeletonIo, reads_obj_polylines_with_relative_indices)
{
    const SkeletonRead read = read_text_as("poly.obj",
                                           "o skeleton\nv 0 0 0\nv 1 0 0\nv 2 0 0\nl 1 2 3\n"
                                           "vn 0 0 1\nv 1 1 0\nl -1 -3\nl 2/1 1/1\n");
    EXPECT_EQ(read.skeleton.points.size(), 4u);
    EXPECT_EQ(read.skeleton.edges, (std::vector<std::array<int, 2>>{{0, 1}, {1, 2}, {3, 1}}));
}

TEST(SkeletonIo, reads_obj_radius_from_a_fourth_value_or_a_comment)
{
    const Skeleton s =
        read_text_as("r.obj",
                     "# r 0.5\nv 0 0 0\nv 1 0 0 0.25\nv 2 0 0\n# r 2\nv 3 0 0 7\nl 1 2 3 4\n")
            .skeleton;
    EXPECT_EQ(s.radii, (std::vector<double>{0.5, 0.25, 0, 7}));
}

TEST(SkeletonIo, rejects_a_surface_obj_given_as_skeleton)
{
    const std::string message = read_error("bunny.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_NE(message.find("bunny.obj:4: this is a surface mesh"), std::string::npos) << message;
}

TEST(SkeletonIo, rejects_obj_indices_out_of_range)
{
    const std::string text = "v 0 0 0\nv 1 0 0\n";
    EXPECT_NE(read_error("a.obj", text + "l 1 0\n").find("a.obj:3: vertex index 0"),
              std::string::npos);
    EXPECT_NE(read_error("b.obj", text + "l 1 -2147483648\n").find("b.obj:3: relative vertex"),
              std::string::npos);
    EXPECT_NE(read_error("c.obj", text + "l 1 2147483647\n").find("c.obj:3: vertex index"),
              std::string::npos);
}

TEST(SkeletonIo, rejects_empty_and_binary_files)
{
    EXPECT_NE(read_error("e.skel", "").find("e.skel: file is empty"), std::string::npos);
    EXPECT_NE(read_error("w.cg", " \n\t\r\n").find("file is empty"), std::string::npos);
    EXPECT_NE(read_error("b.obj", std::string("v 0 0 0\n\0\x01", 10)).find("not a text file"),
              std::string::npos);
}

TEST(SkeletonIo, rejects_a_huge_count_without_allocating_it)
{
    const std::string message = read_error("huge.skel", "ID\n2147483647\n0 0 0 0 1 0\n");
    EXPECT_NE(message.find("declares 2147483647 nodes, but only 1 node lines follow"),
              std::string::npos)
        << message;
    const std::string overflow = read_error("over.skel", "ID\n99999999999999999999\n");
    EXPECT_NE(overflow.find("over.skel:2: expected the node count"), std::string::npos) << overflow;
}

TEST(SkeletonIo, reports_unknown_extension_listing_supported_ones)
{
    const fs::path path = test::temp_dir() / "skeleton.xyz";
    std::ofstream(path) << "1 2 3\n";
    try {
        read_skeleton(path);
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("supported: .skel, .cg, .cgr, .obj, .swc, .vtp"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(write_skeleton(test::temp_dir() / "s.cg", Skeleton{}), IoError);
}

TEST(SkeletonIo, reports_a_missing_file_as_io_error)
{
    EXPECT_THROW(read_skeleton(test::temp_dir() / "missing.skel"), IoError);
    EXPECT_THROW(read_skeleton(test::temp_dir()), IoError);
}

TEST(SkeletonIo, parses_text_in_memory_as_the_file_of_that_name)
{
    const SkeletonRead read = parse_skeleton("# D:3 NV:3 NE:2\nv 0 0 0 1\nv 1 0 0 1\n"
                                             "v 2 0 0 1\ne 0 1\ne 1 2\n",
                                             "memory.CG");
    EXPECT_EQ(read.skeleton.points.size(), 3u);
    EXPECT_EQ(read.skeleton.edges, (std::vector<std::array<int, 2>>{{0, 1}, {1, 2}}));
    try {
        parse_skeleton("v 0 0 0\nl 1 2\n", "in/memory.obj");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "in/memory.obj:2: vertex index 2, but there are 1 vertices");
    }
    EXPECT_THROW(parse_skeleton("1\n", "memory.xyz"), IoError);
}

TEST(SkeletonIo, reads_extensions_in_any_case)
{
    const Skeleton s = read_text_as("UPPER.CGR", "v 0 0 0 1\nv 1 0 0 1\ne 0 1\n").skeleton;
    EXPECT_EQ(s.edges.size(), 1u);
}

/// A decimal comma, as in a German locale, for the global C++ locale.
struct CommaDecimal : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
};

TEST(SkeletonIo, ignores_the_global_locale)
{
    const std::locale previous = std::locale::global(std::locale(std::locale(), new CommaDecimal));
    const fs::path path = test::temp_dir() / "locale.skel";
    Skeleton s;
    s.points = {Vec3(0.5, 1.25, 0), Vec3(1, 0, 0)};
    s.radii = {0.25, 1};
    s.edges = {{0, 1}};
    write_skeleton(path, s);
    const Skeleton read = read_skeleton(path).skeleton;
    std::locale::global(previous);
    EXPECT_EQ(read.points, s.points);
    EXPECT_EQ(read.radii, s.radii);
}

/// A small skeleton whose doubles need all 17 significant digits.
Skeleton awkward_skeleton()
{
    Skeleton s;
    s.points = {Vec3(0.1, 0.2, 0.30000000000000004), Vec3(1.0 / 3.0, -2.0 / 7.0, 1e-300),
                Vec3(-123456.78901234567, 5e-324, std::nextafter(1.0, 2.0)),
                Vec3(std::numeric_limits<double>::max(), -0.0, 42)};
    s.radii = {0.123456789012345678, std::numeric_limits<double>::min(), 0, -1.5};
    s.edges = {{0, 1}, {1, 2}, {3, 1}};
    return s;
}

std::vector<std::array<int, 2>> sorted_edges(const Skeleton& s)
{
    std::vector<std::array<int, 2>> edges = s.edges;
    for (auto& e : edges) {
        if (e[0] > e[1]) std::swap(e[0], e[1]);
    }
    std::sort(edges.begin(), edges.end());
    return edges;
}

void expect_same_bits(const Skeleton& a, const Skeleton& b)
{
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t v = 0; v < a.points.size(); ++v) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a.points[v][k], b.points[v][k]) << v << " " << k;
            EXPECT_EQ(std::signbit(a.points[v][k]), std::signbit(b.points[v][k]));
        }
    }
    EXPECT_EQ(a.radii, b.radii);
    // Edge order and direction may change (.skel rebuilds edges from neighbour lists).
    EXPECT_EQ(sorted_edges(a), sorted_edges(b));
}

TEST(SkeletonIo, round_trips_skel_exactly)
{
    const fs::path path = test::temp_dir() / "round.skel";
    const Skeleton s = awkward_skeleton();
    write_skeleton(path, s);
    const SkeletonRead read = read_skeleton(path);
    EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
    expect_same_bits(read.skeleton, s);
}

TEST(SkeletonIo, round_trips_obj_exactly)
{
    const fs::path path = test::temp_dir() / "round.obj";
    const Skeleton s = awkward_skeleton();
    write_skeleton(path, s);
    const SkeletonRead read = read_skeleton(path);
    EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
    expect_same_bits(read.skeleton, s);
}

TEST(SkeletonIo, round_trips_the_paper_skeletons)
{
    SKIP_WITHOUT_SHARED_DATA(file, "skeletons/block.skel");
    const Skeleton original = read_skeleton(*file).skeleton;
    const fs::path dir = test::temp_dir();
    for (const char* name : {"block.skel", "block.obj"}) {
        write_skeleton(dir / name, original);
        const Skeleton again = read_skeleton(dir / name).skeleton;
        EXPECT_EQ(again.points, original.points) << name;
        EXPECT_EQ(again.radii, original.radii) << name;
        EXPECT_EQ(again.edges.size(), original.edges.size()) << name;
        EXPECT_EQ(skeleton_valences(again), skeleton_valences(original)) << name;
    }
}

TEST(SkeletonIo, writes_atomically_without_leaving_temporary_files)
{
    const fs::path dir = test::temp_dir();
    write_skeleton(dir / "s.skel", awkward_skeleton());
    write_skeleton(dir / "s.skel", awkward_skeleton());  // replaces the existing file
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);

    // The target is a folder: the rename fails and the temporary file goes away.
    fs::create_directory(dir / "taken.skel");
    fs::create_directory(dir / "taken.skel" / "child");
    EXPECT_THROW(write_skeleton(dir / "taken.skel", awkward_skeleton()), IoError);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);

    EXPECT_THROW(write_skeleton(dir / "no" / "such" / "dir.obj", awkward_skeleton()), IoError);
}

TEST(SkeletonIo, refuses_to_write_an_edge_to_a_missing_node)
{
    Skeleton s = awkward_skeleton();
    s.edges.push_back({0, 9});
    EXPECT_THROW(write_skeleton(test::temp_dir() / "bad.skel", s), InputError);
}

}  // namespace
}  // namespace skelhex
