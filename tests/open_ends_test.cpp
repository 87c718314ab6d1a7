// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "fixtures.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/open_ends.h"
#include "skelhex/mesh/plane_cut.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/mesh/tube_surface.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/cap_groups.h"
#include "skelhex/stages/fit_open_ends.h"

namespace skelhex {
namespace {

constexpr double length = 6;

/// A cylinder of radius 1 along z from 0 to `length`, open at both ends as CFD surfaces come,
/// and its axis as skeleton, the leaves at the loops' centres (as VMTK centerlines end).
test::Example open_cylinder(int n_around = 48)
{
    test::Example shape;
    const int n_rings = 61;
    for (int i = 0; i < n_rings; ++i) {
        for (int j = 0; j < n_around; ++j) {
            const double theta = 2 * std::numbers::pi * j / n_around;
            shape.surface.points.emplace_back(std::cos(theta), std::sin(theta), length * i / (n_rings - 1));
        }
    }
    auto id = [n_around](int i, int j) { return i * n_around + j % n_around; };
    for (int i = 0; i + 1 < n_rings; ++i) {
        for (int j = 0; j < n_around; ++j) {
            shape.surface.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
            shape.surface.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
        }
    }
    const int n_nodes = 25;
    for (int i = 0; i < n_nodes; ++i) {
        shape.skeleton.points.emplace_back(0, 0, length * i / (n_nodes - 1));
        shape.skeleton.radii.push_back(1);
        if (i > 0) shape.skeleton.edges.push_back({i - 1, i});
    }
    return shape;
}

RepairedSurface repaired_with_open_ends(const TriMesh& surface, const Skeleton& skeleton)
{
    SurfaceRepairOptions options;
    options.fill_flat = [&skeleton](const std::vector<Vec3>& loop) { return leaf_ended_by(loop, skeleton) != no_index; };
    return repair_surface(surface, options);
}

/// A Y of three tubes (radius 1 trunk, 0.7 branches), meshed from its tubes cut open.
Skeleton y_skeleton()
{
    Skeleton s;
    s.points = {Vec3(0, 0, 0), Vec3(0, 0, 2), Vec3(0, 0, 4), Vec3(0, 0, 6), Vec3(1.5, 0, 7.5), Vec3(3, 0, 9),
                Vec3(-1.5, 0, 7.5), Vec3(-3, 0, 9)};
    s.radii = {1, 1, 1, 1, 0.7, 0.7, 0.7, 0.7};
    s.edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {3, 6}, {6, 7}};
    return s;
}

TEST(OpenEnds, the_holes_that_end_a_branch_are_filled_flat_and_found_in_leaf_order)
{
    const test::Example cylinder = open_cylinder();
    const RepairedSurface surface = repaired_with_open_ends(cylinder.surface, cylinder.skeleton);
    ASSERT_EQ(surface.holes.size(), 2u);
    const std::vector<OpenEnd> ends = find_open_ends(surface, cylinder.skeleton);
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_EQ(ends[0].leaf, 0);
    EXPECT_EQ(ends[1].leaf, 24);
    EXPECT_NEAR(ends[0].normal.z(), -1, 1e-9);  // out of the volume
    EXPECT_NEAR(ends[1].normal.z(), 1, 1e-9);
    EXPECT_NEAR(ends[1].centre.z(), length, 1e-9);
    EXPECT_NEAR(ends[0].radius, 1, 1e-9);
    // The patches stay in the planes; a faired one bulges (the domes of the earlier repair).
    double flat_reach = 0, dome_reach = 0;
    for (const Vec3& p : surface.mesh.points) flat_reach = std::max(flat_reach, p.z() - length);
    for (const Vec3& p : repair_surface(cylinder.surface).mesh.points) dome_reach = std::max(dome_reach, p.z() - length);
    EXPECT_LT(flat_reach, 1e-9);
    EXPECT_GT(dome_reach, 0.2);
}

TEST(OpenEnds, an_open_cylinder_ends_in_two_flat_caps_named_cap_0_and_cap_1)
{
    const test::Example cylinder = open_cylinder();
    const RepairedSurface surface = repaired_with_open_ends(cylinder.surface, cylinder.skeleton);
    PipelineOptions options;
    options.open_ends = find_open_ends(surface, cylinder.skeleton);
    const PipelineResult r = run_pipeline(surface.mesh, cylinder.skeleton, options);
    const HexMesh& mesh = r.mesh();
    EXPECT_GT(r.quality.min_sj, 0.6);  // the O-grid cap: .69
    ASSERT_EQ(r.fields.group_names, (std::vector<std::string>{"wall", "cap_0", "cap_1"}));
    ASSERT_EQ(r.caps.size(), 2u);
    std::vector<int> n_faces(3, 0);
    for (const BoundaryFace& f : r.fields.boundary) {
        ++n_faces[f.group];
        if (f.group == 0) continue;
        const double plane = f.group == 1 ? 0 : length;
        for (int c : f.corners) EXPECT_NEAR(mesh.points[c].z(), plane, 0.01);  // 1 % of the radius
    }
    EXPECT_GT(n_faces[0], 0);
    EXPECT_EQ(n_faces[1], r.caps[0].n_quads);
    EXPECT_EQ(n_faces[2], r.caps[1].n_quads);
    // No dome: nothing of the mesh beyond the ends, and the caps reach the wall.
    double low = 0, high = 0;
    for (const Vec3& p : mesh.points) low = std::min(low, p.z()), high = std::max(high, p.z());
    EXPECT_GT(low, -0.01);
    EXPECT_LT(high, length + 0.01);
    EXPECT_NEAR(r.caps[0].normal.z(), -1, 1e-6);
    EXPECT_NEAR(r.caps[1].normal.z(), 1, 1e-6);
    EXPECT_NEAR(r.caps[1].centre.z(), length, 1e-6);
    EXPECT_NEAR(r.caps[1].centre.head<2>().norm(), 0, 0.02);
    EXPECT_NEAR(r.caps[0].area, std::numbers::pi, 0.05 * std::numbers::pi);
    EXPECT_LT(r.caps[0].max_plane_distance, 0.01);
}

TEST(OpenEnds, the_caps_of_a_refined_mesh_stay_in_their_planes)
{
    const test::Example cylinder = open_cylinder();
    const RepairedSurface surface = repaired_with_open_ends(cylinder.surface, cylinder.skeleton);
    PipelineOptions options;
    options.open_ends = find_open_ends(surface, cylinder.skeleton);
    options.level = 3;
    const PipelineResult r = run_pipeline(surface.mesh, cylinder.skeleton, options);
    ASSERT_EQ(r.caps.size(), 2u);
    EXPECT_EQ(r.caps[0].n_quads, 128);  // 4 x 4 and the ring of 16 at level 2, each split in 4
    EXPECT_EQ(r.caps[0].n_quads, r.caps[1].n_quads);
    EXPECT_LT(r.caps[0].max_plane_distance, 1e-9);
    EXPECT_LT(r.caps[1].max_plane_distance, 1e-9);
    EXPECT_GT(r.quality.min_sj, 0.6);  // the O-grid cap: .69
}

TEST(OpenEnds, a_small_hole_away_from_the_leaves_is_filled_faired_and_is_no_cap)
{
    test::Example cylinder = open_cylinder();
    auto& t = cylinder.surface.triangles;
    t.erase(t.begin() + 30 * 96, t.begin() + 30 * 96 + 4);  // two quads of the wall, half-way
    const RepairedSurface surface = repaired_with_open_ends(cylinder.surface, cylinder.skeleton);
    ASSERT_EQ(surface.holes.size(), 3u);
    EXPECT_EQ(std::count_if(surface.holes.begin(), surface.holes.end(), [](const FilledHole& h) { return h.flat; }), 2);
    EXPECT_EQ(find_open_ends(surface, cylinder.skeleton).size(), 2u);
}

TEST(OpenEnds, a_closed_surface_has_no_open_ends_and_only_a_wall)
{
    const test::Example closed = test::revolved([](double) { return 1.0; }, 4);
    const RepairedSurface surface = repaired_with_open_ends(closed.surface, closed.skeleton);
    EXPECT_TRUE(surface.holes.empty());
    EXPECT_TRUE(find_open_ends(surface, closed.skeleton).empty());
    HexMeshFields fields;
    fields.group_names = {"wall"};
    fields.boundary.push_back({});
    const CapGroups groups = assign_cap_groups(test::hex_grid(1, 1, 1), fields, {});
    EXPECT_EQ(groups.fields.group_names, std::vector<std::string>{"wall"});
    EXPECT_TRUE(groups.caps.empty());
}

TEST(OpenEnds, a_loop_far_from_a_leaf_or_of_another_size_ends_no_branch)
{
    const test::Example cylinder = open_cylinder();
    std::vector<Vec3> loop;
    for (int j = 0; j < 24; ++j) {
        const double theta = 2 * std::numbers::pi * j / 24;
        loop.emplace_back(std::cos(theta), std::sin(theta), length);
    }
    EXPECT_EQ(leaf_ended_by(loop, cylinder.skeleton), 24);
    for (Vec3& p : loop) p.z() = 3;  // the middle of the tube: no leaf there
    EXPECT_EQ(leaf_ended_by(loop, cylinder.skeleton), no_index);
    for (Vec3& p : loop) p = Vec3(0.1 * p.x(), 0.1 * p.y(), length);  // a tenth of the radius
    EXPECT_EQ(leaf_ended_by(loop, cylinder.skeleton), no_index);
}

TEST(PlaneCut, cuts_a_sphere_open_with_its_boundary_loop_in_the_plane)
{
    const TriMesh sphere = test::octahedron_sphere(4);
    const TriMesh cut = cut_at_planes(sphere, {{.point = Vec3(0, 0, 0.5), .normal = Vec3::UnitZ(), .reach = 2}});
    double highest = -1;
    for (const Vec3& p : cut.points) highest = std::max(highest, p.z());
    EXPECT_NEAR(highest, 0.5, 1e-12);
    const SurfaceDefects d = inspect_surface(cut);
    EXPECT_EQ(d.n_holes, 1);
    EXPECT_EQ(d.n_nonmanifold_edges, 0);
    EXPECT_EQ(d.n_components, 1);
    // Beyond its reach a plane cuts nothing.
    EXPECT_EQ(cut_at_planes(sphere, {{.point = Vec3(0, 0, 5), .normal = Vec3::UnitZ(), .reach = 1}}).triangles.size(),
              sphere.triangles.size());
}

TEST(PlaneCut, an_open_ended_tube_surface_of_a_y_has_three_flat_loops_at_its_leaves)
{
    const Skeleton y = y_skeleton();
    const TriMesh tubes = tube_surface(y, {.open_ends = true});
    const RepairedSurface surface = repaired_with_open_ends(tubes, y);
    const std::vector<OpenEnd> ends = find_open_ends(surface, y);
    ASSERT_EQ(ends.size(), 3u);
    const std::vector<int> leaves{0, 5, 7};
    for (std::size_t i = 0; i < ends.size(); ++i) {
        EXPECT_EQ(ends[i].leaf, leaves[i]);
        EXPECT_LT(ends[i].flatness, 1e-9);
        EXPECT_LT((ends[i].centre - y.points[leaves[i]]).norm(), 0.02 * y.radii[leaves[i]]);
        EXPECT_NEAR(ends[i].radius, y.radii[leaves[i]], 0.1 * y.radii[leaves[i]]);
    }
    EXPECT_NEAR(ends[0].normal.z(), -1, 1e-9);
    EXPECT_GT(ends[1].normal.dot(Vec3(1, 0, 1).normalized()), 0.999);
}

TEST(OpenEnds, a_y_cut_open_at_its_three_leaves_is_meshed_with_three_flat_caps)
{
    const Skeleton y = y_skeleton();
    const RepairedSurface surface = repaired_with_open_ends(tube_surface(y, {.open_ends = true}), y);
    PipelineOptions options;
    options.open_ends = find_open_ends(surface, y);
    const PipelineResult r = run_pipeline(surface.mesh, y, options);
    EXPECT_EQ(r.quality.n_inverted, 0);
    EXPECT_GT(r.quality.min_sj, 0.3);
    ASSERT_EQ(r.fields.group_names, (std::vector<std::string>{"wall", "cap_0", "cap_1", "cap_2"}));
    ASSERT_EQ(r.caps.size(), 3u);
    const std::vector<int> leaves{0, 5, 7};
    for (std::size_t i = 0; i < r.caps.size(); ++i) {
        const double radius = y.radii[leaves[i]];
        EXPECT_LT(r.caps[i].max_plane_distance, 0.01);
        EXPECT_LT((r.caps[i].centre - y.points[leaves[i]]).norm(), 0.1 * radius);
        EXPECT_GT(r.caps[i].normal.dot(options.open_ends[i].normal), 0.9999);
    }
}

TEST(FitOpenEnds, sets_each_leaf_back_a_radius_behind_its_cap_on_the_caps_axis)
{
    const test::Example cylinder = open_cylinder();
    OpenEnd top = fit_loop_plane({Vec3(1, 0, length), Vec3(0, 1, length), Vec3(-1, 0, length), Vec3(0, -1, length)},
                                 Vec3::UnitZ());
    const FittedOpenEnds fitted = fit_open_ends(cylinder.skeleton, {top});
    ASSERT_EQ(fitted.flat_ends.size(), 1u);
    const FlatEnd& end = fitted.flat_ends[0];
    EXPECT_NEAR((fitted.skeleton.points[end.leaf] - Vec3(0, 0, length - 1)).norm(), 0, 1e-12);
    EXPECT_NEAR(end.normal.z(), 1, 1e-12);
    // Nodes less than 1.5 radii behind the plane went: z = 4.75 .. 6, six of them.
    EXPECT_EQ(fitted.stats.n_nodes_removed, 6);
    for (int v = 0; v < static_cast<int>(fitted.skeleton.points.size()); ++v) {
        if (v == end.leaf) continue;
        EXPECT_LT(fitted.skeleton.points[v].z(), length - 1.5 + 1e-9);
    }
    EXPECT_EQ(skeleton_components(fitted.skeleton), 1);
}

TEST(FitOpenEnds, a_leaf_on_its_cap_is_moved_a_quarter_radius_behind_it_before_the_preparation)
{
    const test::Example cylinder = open_cylinder();
    OpenEnd top = fit_loop_plane({Vec3(1, 0, length), Vec3(0, 1, length), Vec3(-1, 0, length), Vec3(0, -1, length)},
                                 Vec3::UnitZ());
    top.leaf = 24;
    const Skeleton inset = inset_open_end_leaves(cylinder.skeleton, {top});
    EXPECT_NEAR((inset.points[24] - Vec3(0, 0, length - 0.25)).norm(), 0, 1e-12);
    EXPECT_EQ(inset.points[0], cylinder.skeleton.points[0]);
    top.leaf = 12;  // not a leaf: left alone
    EXPECT_EQ(inset_open_end_leaves(cylinder.skeleton, {top}).points, cylinder.skeleton.points);
}

TEST(OpenEnds, the_command_line_names_the_caps_in_its_summary_stats_and_boundary_groups)
{
    const test::Example cylinder = open_cylinder();
    const std::filesystem::path dir = test::temp_dir();
    write_tri_mesh(dir / "open_cylinder.obj", cylinder.surface);
    write_skeleton(dir / "open_cylinder.skel", cylinder.skeleton);
    const test::CliResult r = test::run_cli("mesh " + test::quoted(dir / "open_cylinder.obj") + " " +
                                            test::quoted(dir / "open_cylinder.skel") + " -o " + test::quoted(dir / "m.msh") +
                                            " --stats " + test::quoted(dir / "s.json") + " --boundary-out " +
                                            test::quoted(dir / "b.obj"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\ncap_0: 32 quads"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\ncap_1: 32 quads"), std::string::npos) << r.out;
    auto text = [](const std::filesystem::path& path) {
        std::ostringstream s;
        s << std::ifstream(path).rdbuf();
        return s.str();
    };
    const std::string stats = text(dir / "s.json");
    EXPECT_NE(stats.find("\"name\": \"cap_1\""), std::string::npos);
    EXPECT_NE(stats.find("\"met_by_a_leaf\": 2"), std::string::npos);
    const std::string boundary = text(dir / "b.obj");
    EXPECT_NE(boundary.find("g wall\n"), std::string::npos);
    EXPECT_NE(boundary.find("g cap_0\n"), std::string::npos);
    EXPECT_NE(boundary.find("g cap_1\n"), std::string::npos);
    EXPECT_NE(text(dir / "m.msh").find("\"cap_1\""), std::string::npos);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace skelhex
