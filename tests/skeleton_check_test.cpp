// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/skeleton_check.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/mesh/surface_index.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

/// A path 0-1-...-(n-1) along x with radius 1.
Skeleton chain(int n)
{
    Skeleton s;
    for (int v = 0; v < n; ++v) {
        s.points.emplace_back(v, 0, 0);
        s.radii.push_back(1);
        if (v > 0) s.edges.push_back({v - 1, v});
    }
    return s;
}

std::string check_error(const Skeleton& s)
{
    try {
        check_skeleton(s);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no InputError";
}

TEST(SkeletonCheck, accepts_a_valid_chain_unchanged)
{
    const CheckedSkeleton checked = check_skeleton(chain(5));
    EXPECT_EQ(checked.skeleton.points, chain(5).points);
    EXPECT_EQ(checked.skeleton.edges, chain(5).edges);
    EXPECT_EQ(checked.n_missing_radii, 0);
    EXPECT_TRUE(checked.warnings.empty());
}

TEST(SkeletonCheck, rejects_a_skeleton_without_nodes)
{
    EXPECT_EQ(check_error(Skeleton{}), "skeleton has no nodes");
}

TEST(SkeletonCheck, rejects_a_lone_node)
{
    EXPECT_EQ(check_error(chain(1)), "skeleton has a single node and no edge");
}

TEST(SkeletonCheck, names_an_edge_index_out_of_range)
{
    Skeleton s = chain(10);
    s.edges.push_back({3, 12});
    EXPECT_EQ(check_error(s), "skeleton edge 9 refers to node 12, but there are 10 nodes");
    s.edges.back() = {-1, 2};
    EXPECT_EQ(check_error(s), "skeleton edge 9 refers to node -1, but there are 10 nodes");
}

TEST(SkeletonCheck, names_a_node_with_a_non_finite_coordinate)
{
    Skeleton s = chain(4);
    s.points[2].y() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(check_error(s).rfind("skeleton node 2 has a non-finite coordinate (2, nan, 0)", 0),
              0u)
        << check_error(s);
    s.points[2].y() = 0;
    s.points[3].z() = -std::numeric_limits<double>::infinity();
    EXPECT_NE(check_error(s).find("skeleton node 3 has a non-finite"), std::string::npos);
}

TEST(SkeletonCheck, names_the_node_of_a_self_loop)
{
    Skeleton s = chain(20);
    s.edges.insert(s.edges.begin() + 5, {17, 17});
    EXPECT_EQ(check_error(s), "skeleton edge 5 joins node 17 to itself");
}

TEST(SkeletonCheck, names_a_node_of_the_second_piece)
{
    Skeleton s = chain(14);
    s.edges.erase(s.edges.begin() + 11);  // the edge 11-12
    EXPECT_EQ(check_error(s),
              "skeleton is not connected: 2 pieces; node 12 is not reachable "
              "from node 0");
}

TEST(SkeletonCheck, treats_an_isolated_node_as_another_piece)
{
    Skeleton s = chain(4);
    s.points.emplace_back(9, 9, 9);
    s.radii.push_back(1);
    s.points.emplace_back(8, 8, 8);
    s.radii.push_back(1);
    EXPECT_EQ(check_error(s),
              "skeleton is not connected: 3 pieces; node 4 is not reachable from "
              "node 0 (it has no edge)");
}

TEST(SkeletonCheck, drops_duplicate_edges_with_a_warning)
{
    Skeleton s = chain(4);
    s.edges.push_back({1, 0});
    s.edges.push_back({2, 3});
    const CheckedSkeleton checked = check_skeleton(s);
    EXPECT_EQ(checked.skeleton.edges, chain(4).edges);
    ASSERT_EQ(checked.warnings.size(), 1u);
    EXPECT_EQ(checked.warnings[0],
              "2 repeated skeleton edges dropped (first: skeleton edge 3 (1-0))");
}

TEST(SkeletonCheck, counts_missing_radii)
{
    Skeleton s = chain(6);
    s.radii = {1,
               0,
               -2,
               std::numeric_limits<double>::quiet_NaN(),
               std::numeric_limits<double>::infinity(),
               0.5};
    const CheckedSkeleton checked = check_skeleton(s);
    EXPECT_EQ(checked.n_missing_radii, 4);
    EXPECT_EQ(checked.skeleton.radii[2], -2);  // kept: a later stage estimates it

    s.radii.clear();
    EXPECT_EQ(check_skeleton(s).n_missing_radii, 6);
    EXPECT_EQ(check_skeleton(s).skeleton.radii.size(), 6u);
}

TEST(SkeletonCheck, rejects_a_radius_list_of_the_wrong_length)
{
    Skeleton s = chain(10);
    s.radii.pop_back();
    EXPECT_EQ(check_error(s), "skeleton has 10 nodes, but 9 radii");
}

TEST(SkeletonCheck, accepts_every_shared_skeleton)
{
    const fs::path data = SKELHEX_SHARED_DATA;
    if (!fs::exists(data / "skeletons")) SKELHEX_SKIP_WITHOUT("shared data not found: " << data);
    // Files without radii: every node counts as missing.
    const std::map<std::string, int> missing = {
        {"starlab_dragon.cg", 204}, {"cgogn_stickwoman.cg", 18}, {"cgogn_moebius.cg", 20}};
    int n_files = 0;
    for (const fs::path& folder :
         {data / "skeletons", data / "skeletons" / "format_samples", data / "synthetic"}) {
        for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
            const std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || ext == ".obj") continue;  // synthetic .obj: surfaces
            SCOPED_TRACE(entry.path().string());
            const CheckedSkeleton checked = check_skeleton(read_skeleton(entry.path()).skeleton);
            EXPECT_TRUE(checked.warnings.empty());
            const auto it = missing.find(entry.path().filename().string());
            EXPECT_EQ(checked.n_missing_radii, it == missing.end() ? 0 : it->second);
            ++n_files;
        }
    }
    EXPECT_EQ(n_files, 7 + 10 + 8);
}

/// EXPECT lines: file name, a tab, a part of the message the file must raise.
std::map<std::string, std::string> hostile_expectations(const fs::path& folder)
{
    std::map<std::string, std::string> expected;
    std::ifstream in(folder / "EXPECT");
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t tab = line.find('\t');
        if (line.empty() || tab == std::string::npos) continue;
        expected[line.substr(0, tab)] = line.substr(tab + 1);
    }
    return expected;
}

TEST(SkeletonCheck, every_hostile_file_fails_with_its_expected_message)
{
    const fs::path folder = SKELHEX_SOURCE_DIR "/tests/hostile/skeleton";
    const std::map<std::string, std::string> expected = hostile_expectations(folder);
    ASSERT_GE(expected.size(), 11u);
    std::set<std::string> seen;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name == "EXPECT") continue;
        SCOPED_TRACE(name);
        seen.insert(name);
        const auto it = expected.find(name);
        ASSERT_NE(it, expected.end()) << "no EXPECT line for " << name;
        std::string message = "no error";
        try {
            check_skeleton(read_skeleton(entry.path()).skeleton);
        } catch (const InputError& e) {
            message = e.what();
        } catch (const IoError& e) {
            message = e.what();
        }
        EXPECT_NE(message.find(it->second), std::string::npos) << message;
    }
    for (const auto& [name, part] : expected) EXPECT_TRUE(seen.count(name)) << "missing " << name;
}

TEST(SkeletonCheck, finds_the_nodes_outside_a_cube)
{
    // The cube [0,1]^3, outward-facing triangles.
    TriMesh cube;
    for (int lv = 0; lv < 8; ++lv) cube.points.emplace_back(lv & 1, (lv >> 1) & 1, (lv >> 2) & 1);
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        cube.triangles.push_back({q[0], q[1], q[2]});
        cube.triangles.push_back({q[0], q[2], q[3]});
    }
    const SurfaceIndex surface(cube);
    Skeleton s;
    s.points = {Vec3(0.5, 0.5, 0.5), Vec3(1.5, 0.5, 0.5), Vec3(0.2, 0.9, 0.1),
                Vec3(0.5, -0.1, 0.5)};
    s.radii = {0.1, 0.1, 0.1, 0.1};
    EXPECT_EQ(nodes_outside(s, surface), (std::vector<int>{1, 3}));
}

}  // namespace
}  // namespace skelhex
