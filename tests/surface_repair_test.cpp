// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/surface_repair.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"

#include "skelhex/core/error.h"
#include "skelhex/io/tri_mesh_io.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

TriMesh unit_cube(const Vec3& offset = Vec3::Zero())
{
    TriMesh m;
    for (int k = 0; k < 8; ++k)
        m.points.push_back(offset + Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}


bool is_clean(const SurfaceDefects& d)
{
    return d.n_boundary_edges == 0 && d.n_holes == 0 && d.n_nonmanifold_edges == 0 &&
           d.n_nonmanifold_vertices == 0 && d.n_components == 1 && d.n_degenerate_triangles == 0 &&
           d.n_misoriented_edges == 0 && d.n_unreferenced_points == 0 && !d.is_inward;
}

std::string all_repairs(const RepairedSurface& r)
{
    std::string text;
    for (const std::string& line : r.repairs) text += line + "\n";
    return text;
}

template <typename F>
std::string input_error_of(F f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

TEST(SurfaceRepair, inspect_finds_nothing_wrong_with_a_cube)
{
    EXPECT_TRUE(is_clean(inspect_surface(unit_cube())));
    EXPECT_TRUE(is_clean(inspect_surface(test::octahedron_sphere(3))));
}

TEST(SurfaceRepair, inspect_counts_the_hole_of_a_cube_without_its_top)
{
    TriMesh open = unit_cube();
    open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
    const SurfaceDefects d = inspect_surface(open);
    EXPECT_EQ(d.n_boundary_edges, 4);
    EXPECT_EQ(d.n_holes, 1);
    EXPECT_EQ(d.n_components, 1);
    EXPECT_EQ(d.n_nonmanifold_edges, 0);
}

TEST(SurfaceRepair, inspect_counts_a_fin_as_a_non_manifold_edge)
{
    TriMesh fin = unit_cube();
    fin.points.emplace_back(0.5, -1, 0);
    fin.triangles.push_back({0, 1, 8});
    const SurfaceDefects d = inspect_surface(fin);
    EXPECT_EQ(d.n_nonmanifold_edges, 1);
    EXPECT_EQ(d.n_boundary_edges, 2);
    EXPECT_EQ(d.n_nonmanifold_vertices, 0);
    EXPECT_EQ(d.n_components, 1);
}

TEST(SurfaceRepair, inspect_counts_two_cubes_touching_at_a_corner)
{
    TriMesh two = unit_cube();
    const TriMesh other = unit_cube(Vec3(1, 1, 1));
    for (int k = 1; k < 8; ++k) two.points.push_back(other.points[k]);
    for (auto t : other.triangles) {
        for (int& c : t) c = c == 0 ? 7 : c + 7;
        two.triangles.push_back(t);
    }
    const SurfaceDefects d = inspect_surface(two);
    EXPECT_EQ(d.n_nonmanifold_vertices, 1);
    EXPECT_EQ(d.n_components, 2);
    EXPECT_EQ(d.n_boundary_edges, 0);
}

TEST(SurfaceRepair, inspect_counts_misoriented_edges_and_inward_orientation)
{
    TriMesh m = unit_cube();
    std::swap(m.triangles[0][1], m.triangles[0][2]);
    SurfaceDefects d = inspect_surface(m);
    EXPECT_EQ(d.n_misoriented_edges, 3);
    EXPECT_FALSE(d.is_inward);
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
    d = inspect_surface(m);
    EXPECT_EQ(d.n_misoriented_edges, 3);
    EXPECT_TRUE(d.is_inward);
    std::swap(m.triangles[0][1], m.triangles[0][2]);
    d = inspect_surface(m);
    EXPECT_EQ(d.n_misoriented_edges, 0);
    EXPECT_TRUE(d.is_inward);
}

TEST(SurfaceRepair, inspect_counts_degenerate_triangles_and_unreferenced_points)
{
    TriMesh m = unit_cube();
    m.points.emplace_back(5, 5, 5);
    m.points.emplace_back(0.5, 0, 0);
    m.triangles.push_back({0, 0, 1});
    m.triangles.push_back({0, 1, 9});
    const SurfaceDefects d = inspect_surface(m);
    EXPECT_EQ(d.n_degenerate_triangles, 2);
    EXPECT_EQ(d.n_unreferenced_points, 1);
}

TEST(SurfaceRepair, returns_a_clean_surface_unchanged_with_no_repairs)
{
    const TriMesh ball = test::octahedron_sphere(3);
    const RepairedSurface r = repair_surface(ball);
    EXPECT_TRUE(r.repairs.empty()) << all_repairs(r);
    EXPECT_EQ(r.mesh.points, ball.points);
    EXPECT_EQ(r.mesh.triangles, ball.triangles);
    EXPECT_TRUE(is_clean(r.defects));
}

TEST(SurfaceRepair, turns_an_inward_surface_outward)
{
    TriMesh inward = test::octahedron_sphere(2);
    for (auto& t : inward.triangles) std::swap(t[1], t[2]);
    const RepairedSurface r = repair_surface(inward);
    EXPECT_TRUE(r.defects.is_inward);
    ASSERT_EQ(r.repairs.size(), 1u);
    EXPECT_EQ(r.repairs[0], "surface was oriented inward; reversed");
    EXPECT_TRUE(is_clean(inspect_surface(r.mesh)));
}

TEST(SurfaceRepair, fills_the_missing_face_of_a_cube)
{
    TriMesh open = unit_cube();
    open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
    const RepairedSurface r = repair_surface(open);
    EXPECT_TRUE(is_clean(inspect_surface(r.mesh)));
    EXPECT_TRUE(contains(all_repairs(r), "1 hole filled (boundary edges: 4)")) << all_repairs(r);
}

TEST(SurfaceRepair, makes_the_orientation_consistent)
{
    TriMesh m = test::octahedron_sphere(3);
    for (int t : {3, 100, 200}) std::swap(m.triangles[t][1], m.triangles[t][2]);
    const RepairedSurface r = repair_surface(m);
    EXPECT_EQ(r.defects.n_misoriented_edges, 9);
    EXPECT_TRUE(is_clean(inspect_surface(r.mesh)));
    EXPECT_EQ(r.mesh.triangles.size(), m.triangles.size());
    EXPECT_TRUE(contains(all_repairs(r), "3 triangles reversed")) << all_repairs(r);
}

TEST(SurfaceRepair, removes_degenerate_triangles_and_unreferenced_points)
{
    TriMesh m = unit_cube();
    m.points.emplace_back(5, 5, 5);
    m.triangles.push_back({0, 0, 1});
    const RepairedSurface r = repair_surface(m);
    EXPECT_EQ(r.mesh.points.size(), 8u);
    EXPECT_EQ(r.mesh.triangles.size(), 12u);
    EXPECT_TRUE(contains(all_repairs(r), "1 degenerate triangle removed")) << all_repairs(r);
    EXPECT_TRUE(contains(all_repairs(r), "1 unreferenced point removed")) << all_repairs(r);
}

TEST(SurfaceRepair, rejects_several_components_naming_their_sizes)
{
    TriMesh two = unit_cube();
    const TriMesh big = test::octahedron_sphere(2);
    for (const Vec3& p : big.points) two.points.push_back(p * 0.1 + Vec3(5, 0, 0));
    for (auto t : big.triangles) two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
    const std::string message = input_error_of([&] { repair_surface(two); });
    EXPECT_TRUE(contains(message, "2 connected components")) << message;
    EXPECT_TRUE(contains(message, "128 and 12 triangles")) << message;
}

TEST(SurfaceRepair, rejects_a_hole_beyond_the_limit)
{
    TriMesh m = test::octahedron_sphere(3);
    // Drop the triangles above z = 0.5: a hole with a long rim.
    std::erase_if(m.triangles, [&](const std::array<int, 3>& t) {
        return m.points[t[0]].z() + m.points[t[1]].z() + m.points[t[2]].z() > 1.5;
    });
    const int rim = inspect_surface(m).n_boundary_edges;
    ASSERT_GT(rim, 8);
    EXPECT_TRUE(is_clean(inspect_surface(repair_surface(m).mesh)));
    SurfaceRepairOptions options;
    options.max_hole_edges = 8;
    const std::string message = input_error_of([&] { repair_surface(m, options); });
    EXPECT_TRUE(contains(message, "surface is not closed: 1 holes, largest has " +
                                      std::to_string(rim) + " boundary edges"))
        << message;
}

TEST(SurfaceRepair, rejects_more_holes_than_the_limit)
{
    TriMesh m = test::octahedron_sphere(3);
    std::vector<std::array<int, 3>> kept;
    std::vector<char> touched(m.points.size(), 0);
    int n_removed = 0;
    for (const auto& t : m.triangles) {
        const bool isolated = !touched[t[0]] && !touched[t[1]] && !touched[t[2]];
        if (isolated && n_removed < 11) {
            ++n_removed;
            for (int c : t) touched[c] = 1;
        } else {
            kept.push_back(t);
        }
    }
    m.triangles = kept;
    ASSERT_EQ(inspect_surface(m).n_holes, 11);
    const std::string message = input_error_of([&] { repair_surface(m); });
    EXPECT_TRUE(contains(message, "11 holes, largest has 3 boundary edges")) << message;
}

TEST(SurfaceRepair, rejects_many_non_manifold_edges_but_splits_a_few)
{
    TriMesh m = test::octahedron_sphere(3);
    const int n = static_cast<int>(m.triangles.size());
    for (int i = 0; i < 25; ++i) {
        const auto& t = m.triangles[i * (n / 25)];
        m.points.push_back(1.5 * (m.points[t[0]] + m.points[t[1]]) / 2);
        m.triangles.push_back({t[0], t[1], static_cast<int>(m.points.size()) - 1});
    }
    ASSERT_EQ(inspect_surface(m).n_nonmanifold_edges, 25);
    const std::string message = input_error_of([&] { repair_surface(m); });
    EXPECT_TRUE(contains(message, "25 non-manifold edges")) << message;
    SurfaceRepairOptions options;
    options.max_nonmanifold_edges = 30;
    const RepairedSurface r = repair_surface(m, options);
    EXPECT_TRUE(is_clean(inspect_surface(r.mesh))) << all_repairs(r);
    EXPECT_EQ(r.mesh.triangles.size(), static_cast<std::size_t>(n));
}

TEST(SurfaceRepair, rejects_surfaces_without_triangles_or_with_bad_indices)
{
    EXPECT_THROW(repair_surface(TriMesh{}), InputError);
    TriMesh m = unit_cube();
    m.triangles[4][2] = 42;
    EXPECT_TRUE(contains(input_error_of([&] { repair_surface(m); }), "triangle 4"));
    TriMesh flat;
    flat.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    flat.triangles = {{0, 1, 2}};
    EXPECT_TRUE(contains(input_error_of([&] { repair_surface(flat); }), "degenerate"));
}

const std::string shared_surfaces = SKELHEX_SHARED_DATA "/surfaces";

TEST(SurfaceRepair, mends_the_dinosaur)
{
    const std::string path = shared_surfaces + "/dinosaur.obj";
    if (!fs::exists(path)) SKELHEX_SKIP_WITHOUT("shared data not found: " << path);
    const RepairedSurface r = repair_surface(read_tri_mesh(path).mesh);
    EXPECT_EQ(r.defects.n_boundary_edges, 78);
    EXPECT_EQ(r.defects.n_nonmanifold_edges, 2);
    EXPECT_EQ(r.defects.n_nonmanifold_vertices, 1);
    EXPECT_GT(r.defects.n_misoriented_edges, 0);
    const std::string repairs = all_repairs(r);
    EXPECT_TRUE(contains(repairs, "2 non-manifold edges and 1 non-manifold vertex split apart"))
        << repairs;
    EXPECT_TRUE(contains(repairs, "holes filled")) << repairs;
    EXPECT_TRUE(is_clean(inspect_surface(r.mesh))) << repairs;
    EXPECT_NEAR(static_cast<double>(r.mesh.triangles.size()), 47904.0, 200.0);
}

TEST(SurfaceRepair, mends_the_non_manifold_edges_of_the_dinosaur_vhacd)
{
    const std::string path = shared_surfaces + "/dinosaur_vhacd.off";
    if (!fs::exists(path)) SKELHEX_SKIP_WITHOUT("shared data not found: " << path);
    const TriMesh input = read_tri_mesh(path).mesh;
    const RepairedSurface r = repair_surface(input);
    EXPECT_EQ(r.defects.n_nonmanifold_edges, 2);
    EXPECT_TRUE(contains(all_repairs(r), "2 non-manifold edges")) << all_repairs(r);
    EXPECT_TRUE(is_clean(inspect_surface(r.mesh)));
    EXPECT_EQ(r.mesh.triangles.size(), input.triangles.size());
}

TEST(SurfaceRepair, leaves_the_clean_shared_surfaces_unchanged)
{
    if (!fs::exists(shared_surfaces)) SKELHEX_SKIP_WITHOUT("shared data not found: " << shared_surfaces);
    std::vector<fs::path> paths;
    for (const char* dir : {"/surfaces", "/surfaces/derived", "/synthetic"}) {
        for (const auto& entry : fs::directory_iterator(SKELHEX_SHARED_DATA + std::string(dir))) {
            const std::string name = entry.path().filename().string();
            const std::string ext = entry.path().extension().string();
            if ((ext == ".obj" || ext == ".off") && name.rfind("dinosaur", 0) != 0 &&
                name != "star6.obj") {
                paths.push_back(entry.path());
            }
        }
    }
    EXPECT_GE(paths.size(), 15u);
    for (const fs::path& path : paths) {
        SCOPED_TRACE(path.string());
        const TriMesh input = read_tri_mesh(path).mesh;
        const RepairedSurface r = repair_surface(input);
        EXPECT_TRUE(r.repairs.empty()) << all_repairs(r);
        EXPECT_EQ(r.mesh.points.size(), input.points.size());
        EXPECT_EQ(r.mesh.triangles, input.triangles);
    }
}

TEST(SurfaceRepair, merges_a_point_given_twice_and_drops_the_triangles_it_flattens)
{
    // Corner 0 of the cube also appears as point 8, in one of its triangles, and two triangles
    // flattened between 0 and 8 close the fan: every edge has two triangles, consistently.
    const TriMesh cube = unit_cube();
    TriMesh m = cube;
    m.points.push_back(cube.points[0]);
    ASSERT_EQ(m.triangles[4], (std::array<int, 3>{0, 1, 4}));
    m.triangles[4] = {8, 1, 4};
    m.triangles.push_back({1, 8, 0});
    m.triangles.push_back({0, 8, 4});
    const SurfaceDefects d = inspect_surface(m);
    EXPECT_EQ(d.n_degenerate_triangles, 2);
    EXPECT_EQ(d.n_boundary_edges + d.n_nonmanifold_edges + d.n_misoriented_edges, 0);

    const RepairedSurface r = repair_surface(m);
    EXPECT_EQ(r.mesh.points, cube.points);
    EXPECT_EQ(r.mesh.triangles, cube.triangles);
    EXPECT_TRUE(contains(all_repairs(r), "1 duplicate point merged")) << all_repairs(r);
    EXPECT_TRUE(contains(all_repairs(r), "2 degenerate triangles removed")) << all_repairs(r);
    EXPECT_EQ(r.defects.n_degenerate_triangles, 2);

    // The same inward: merged, then turned outward.
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
    const RepairedSurface inward = repair_surface(m);
    EXPECT_TRUE(is_clean(inspect_surface(inward.mesh)));
    EXPECT_EQ(inward.mesh.triangles.size(), cube.triangles.size());
    EXPECT_TRUE(contains(all_repairs(inward), "surface was oriented inward; reversed"))
        << all_repairs(inward);
}

TEST(SurfaceRepair, removes_the_zero_area_triangles_of_star6)
{
    // star6.obj has three points at one place and four triangles squeezed between them.
    const std::string path = SKELHEX_SHARED_DATA "/synthetic/star6.obj";
    if (!fs::exists(path)) SKELHEX_SKIP_WITHOUT("shared data not found: " << path);
    const TriMesh input = read_tri_mesh(path).mesh;
    const RepairedSurface r = repair_surface(input);
    EXPECT_EQ(r.defects.n_degenerate_triangles, 4);
    EXPECT_TRUE(contains(all_repairs(r), "4 degenerate triangles removed")) << all_repairs(r);
    EXPECT_EQ(r.mesh.triangles.size(), input.triangles.size() - 4);
    EXPECT_TRUE(is_clean(inspect_surface(r.mesh)));
}

TEST(SurfaceRepair, rejects_every_file_of_the_hostile_corpus_with_a_clear_message)
{
    const fs::path corpus = SKELHEX_SOURCE_DIR "/tests/hostile/surface";
    std::map<std::string, std::string> expected;
    std::ifstream expect_file(corpus / "EXPECT");
    ASSERT_TRUE(expect_file) << "missing " << (corpus / "EXPECT");
    for (std::string line; std::getline(expect_file, line);) {
        const std::size_t tab = line.find('\t');
        if (tab != std::string::npos) expected[line.substr(0, tab)] = line.substr(tab + 1);
    }
    int n_files = 0;
    for (const auto& entry : fs::directory_iterator(corpus)) {
        const std::string name = entry.path().filename().string();
        if (name == "EXPECT" || entry.path().extension() == ".py") continue;
        ++n_files;
        SCOPED_TRACE(name);
        std::string message;
        try {
            repair_surface(read_tri_mesh(entry.path()).mesh);
            ADD_FAILURE() << name << " was accepted";
            continue;
        } catch (const InputError& e) {
            message = e.what();
        } catch (const IoError& e) {
            message = e.what();
        }
        const auto it = expected.find(name);
        const std::string part = it != expected.end() ? it->second : name;
        EXPECT_TRUE(contains(message, part)) << "message: " << message << "\nexpected: " << part;
    }
    EXPECT_EQ(n_files, static_cast<int>(expected.size()));
}

}  // namespace
}  // namespace skelhex
