// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/skeleton_radius.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/add_boundary_layers.h"
#include "skelhex/stages/hex_origins.h"
#include "skelhex/stages/measure_boundary_layers.h"
#include "skelhex/stages/mend_under_layers.h"
#include "skelhex/stages/pillow.h"

namespace skelhex {
namespace {

double min_sj(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return *std::min_element(sj.begin(), sj.end());
}

void expect_conforming(const HexMesh& mesh)
{
    const HexTopology t = build_topology(mesh);
    EXPECT_EQ(t.n_nonmanifold_faces, 0);
    EXPECT_EQ(t.n_misoriented_face_pairs, 0);
    EXPECT_EQ(t.n_mismatched_face_pairs, 0);
    EXPECT_TRUE(boundary_topology(t.boundary).is_closed_manifold());
}

TEST(BoundaryLayers, layers_depth_sums_the_geometric_series)
{
    EXPECT_DOUBLE_EQ(layers_depth(0.1, 1.2, 0), 0);
    EXPECT_NEAR(layers_depth(0.1, 1.2, 3), 0.1 + 0.12 + 0.144, 1e-12);
    EXPECT_NEAR(layers_depth(0.1, 1.0, 4), 0.4, 1e-12);
}

TEST(BoundaryLayers, a_box_gets_its_layers_exactly_as_asked_at_its_edges_and_corners_too)
{
    const HexMesh box = test::hex_grid(4, 3, 2);
    const int n_quads = static_cast<int>(build_topology(box).boundary.size());
    const BoundaryLayerOptions options{.count = 3, .first_thickness = 0.05, .relative_to_radius = false, .growth = 1.5};
    const BoundaryLayers layered = add_boundary_layers(box, {}, options);

    ASSERT_EQ(layered.mesh.hexes.size(), box.hexes.size() + 3 * static_cast<size_t>(n_quads));
    EXPECT_EQ(layered.layer.size(), 3 * static_cast<size_t>(n_quads));
    // Each layer-0 hex has its outer face on the wall quad of the face it covers.
    for (size_t i = 0; i < static_cast<size_t>(n_quads); ++i) {
        const auto& h = layered.mesh.hexes[box.hexes.size() + i];
        const auto& face = hex_faces[static_cast<size_t>(layered.owner_face[i])];
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(layered.mesh.points[h[4 + c]], box.points[box.hexes[layered.layer_owner[i]][face[c]]]);
    }
    EXPECT_EQ(layered.stats.n_inverted, 0);
    EXPECT_GT(min_sj(layered.mesh), 0.3);
    expect_conforming(layered.mesh);
    // The wall stays: its points are the input's boundary points, where they were.
    std::vector<Vec3> wall, input;
    for (size_t v = 0; v < layered.mesh.points.size(); ++v)
        if (layered.on_wall[v]) wall.push_back(layered.mesh.points[v]);
    for (const BoundaryQuad& q : build_topology(layered.mesh).boundary)
        for (int v : q.corners) EXPECT_TRUE(layered.on_wall[v]);
    for (const BoundaryQuad& q : build_topology(box).boundary)
        for (int v : q.corners) input.push_back(box.points[v]);
    auto order = [](const Vec3& a, const Vec3& b) { return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end()); };
    std::sort(wall.begin(), wall.end(), order);
    std::sort(input.begin(), input.end(), order);
    input.erase(std::unique(input.begin(), input.end()), input.end());
    EXPECT_EQ(wall, input);

    // Along every face's normal, under the edges and corners of the box as well, each layer is
    // as thick as asked.
    const std::vector<LayerThickness> measured =
        measure_boundary_layers(layered.mesh, box.hexes.size(), layered.layer, layered.asked);
    ASSERT_EQ(measured.size(), 3u);
    for (const LayerThickness& t : measured) {
        EXPECT_EQ(t.n_hexes, n_quads);
        EXPECT_NEAR(t.asked_median, 0.05 * std::pow(1.5, t.layer), 1e-12);
        EXPECT_NEAR(t.ratio_min, 1, 1e-9) << "layer " << t.layer;
        EXPECT_NEAR(t.ratio_max, 1, 1e-9) << "layer " << t.layer;
    }
    EXPECT_TRUE(layers_within(measured, 0.1));
    EXPECT_NEAR(layered.stats.max_stretch, std::sqrt(3.0), 1e-9);  // a corner of the box

    const std::vector<HexOrigin> origin =
        layered_origins(std::vector<HexOrigin>(box.hexes.size()), layered);
    EXPECT_EQ(origin[box.hexes.size()].part, HexPart::boundary_layer);
    EXPECT_EQ(origin[box.hexes.size()].index, 0);
    EXPECT_EQ(origin.back().index, 2);
}

TEST(BoundaryLayers, layers_too_deep_for_the_hexes_under_the_wall_invert_them_and_say_so)
{
    const HexMesh box = test::hex_grid(2, 2, 2);
    const BoundaryLayers layered =
        add_boundary_layers(box, {}, {.count = 2, .first_thickness = 0.6, .relative_to_radius = false, .growth = 1});
    EXPECT_GT(layered.stats.n_inverted, 0);
    EXPECT_LE(layered.stats.min_sj, 0);
}

TEST(BoundaryLayers, mending_moves_the_points_under_layers_too_deep_and_keeps_the_layers)
{
    // A pillowed box: wall quads of width 1 over a pillow layer 0.4 thick, and layers that end
    // 0.6 deep.
    const HexMesh box = pillow(test::hex_grid(4, 4, 4)).mesh;
    const BoundaryLayers layered =
        add_boundary_layers(box, {}, {.count = 2, .first_thickness = 0.3, .relative_to_radius = false, .growth = 1});
    ASSERT_GT(layered.stats.n_inverted, 0);
    const MendedLayers mended = mend_under_layers(layered);
    EXPECT_EQ(mended.stats.n_inverted_before, layered.stats.n_inverted);
    EXPECT_EQ(mended.stats.n_inverted_after, 0);
    EXPECT_EQ(mended.stats.n_layer_points_freed, 0);  // no layer hex was inverted
    EXPECT_GT(min_sj(mended.mesh), 0);
    EXPECT_EQ(mended.mesh.hexes, layered.mesh.hexes);
    for (size_t v = 0; v < layered.mesh.points.size(); ++v) {
        if (!layered.in_layers[v]) continue;
        EXPECT_EQ(mended.mesh.points[v], layered.mesh.points[v]) << "point " << v;
    }
    const std::vector<LayerThickness> measured =
        measure_boundary_layers(mended.mesh, box.hexes.size(), layered.layer, layered.asked);
    EXPECT_TRUE(layers_within(measured, 1e-9));
}

TEST(BoundaryLayers, layer_hexes_folded_at_the_edges_of_a_box_are_mended_too)
{
    // Layers 1.2 deep on unit cubes: at the box's edges and corners the offsets cross.
    const HexMesh box = test::hex_grid(8, 8, 8);
    const BoundaryLayers layered =
        add_boundary_layers(box, {}, {.count = 2, .first_thickness = 0.6, .relative_to_radius = false, .growth = 1});
    ASSERT_GT(layered.stats.n_inverted, 0);
    const MendedLayers mended = mend_under_layers(layered);
    EXPECT_EQ(mended.stats.n_inverted_after, 0);
    EXPECT_GT(mended.stats.n_layer_points_freed, 0);
    EXPECT_GT(min_sj(mended.mesh), 0);
    for (size_t v = 0; v < layered.mesh.points.size(); ++v) {
        if (!layered.on_wall[v]) continue;
        EXPECT_EQ(mended.mesh.points[v], layered.mesh.points[v]) << "point " << v;
    }
}

TEST(BoundaryLayers, zero_layers_leave_the_mesh_as_it_is)
{
    const HexMesh box = test::hex_grid(2, 2, 2);
    const BoundaryLayers layered = add_boundary_layers(box, {}, {.count = 0, .relative_to_radius = false});
    EXPECT_EQ(layered.mesh.points, box.points);
    EXPECT_EQ(layered.mesh.hexes, box.hexes);
    EXPECT_TRUE(layered.layer.empty());
}

TEST(SkeletonRadius, interpolates_the_radius_at_the_closest_point_of_the_skeleton)
{
    Skeleton s;
    s.points = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)};
    s.radii = {1, 3, 5};
    s.edges = {{0, 1}, {1, 2}};
    const std::vector<double> r =
        skeleton_radius_at(s, {Vec3(5, 2, 0), Vec3(-4, 0, 0), Vec3(12, 7.5, 1), Vec3(2.5, -1, 3)});
    EXPECT_NEAR(r[0], 2, 1e-12);
    EXPECT_NEAR(r[1], 1, 1e-12);
    EXPECT_NEAR(r[2], 4.5, 1e-12);
    EXPECT_NEAR(r[3], 1.5, 1e-12);
}

TEST(BoundaryLayers, the_pipeline_grades_the_layers_of_a_tube_relative_to_its_radius)
{
    const test::Example example = test::bent_tube();
    const PipelineResult plain = run_pipeline(example.surface, example.skeleton);
    PipelineOptions options;
    options.layers = {.count = 4, .first_thickness = 0.03, .relative_to_radius = true, .growth = 1.3};
    const PipelineResult r = run_pipeline(example.surface, example.skeleton, options);

    const size_t n_quads = build_topology(plain.mesh()).boundary.size();
    EXPECT_EQ(r.mesh().hexes.size(), r.optimized.mesh.hexes.size() + 4 * n_quads);
    EXPECT_EQ(r.quality.n_inverted, 0);
    EXPECT_GT(r.quality.min_sj, 0.3);
    EXPECT_TRUE(r.quality.is_valid());
    ASSERT_EQ(r.layer_thickness.size(), 4u);
    EXPECT_TRUE(layers_within(r.layer_thickness, 0.1));
    // The asked thickness follows the skeleton's radius at the wall.
    const std::vector<double> radius = skeleton_radius_at(r.prepared.skeleton, r.prepared.skeleton.points);
    const double r_min = *std::min_element(radius.begin(), radius.end());
    const double r_max = *std::max_element(radius.begin(), radius.end());
    for (const LayerThickness& t : r.layer_thickness) {
        const double scale = 0.03 * std::pow(1.3, t.layer);
        EXPECT_GE(t.asked_median, 0.99 * scale * r_min);
        EXPECT_LE(t.asked_median, 1.01 * scale * r_max);
        EXPECT_NEAR(t.ratio_median, 1, 0.1) << "layer " << t.layer;
    }
    ASSERT_EQ(r.fields.origin.size(), r.mesh().hexes.size());
    EXPECT_EQ(r.fields.origin.back().part, HexPart::boundary_layer);
    EXPECT_EQ(r.fields.origin.back().index, 3);
    // Without layers the mesh is the one of before.
    EXPECT_TRUE(plain.layered.layer.empty());
    EXPECT_EQ(&plain.mesh(), &plain.optimized.mesh);
}

}  // namespace
}  // namespace skelhex
