// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/split_along_arcs.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "fixtures.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/detect_cones.h"
#include "skelhex/stages/grade_structure.h"
#include "skelhex/stages/prepare_skeleton.h"

namespace skelhex {
namespace {

/// The example's structure gridded at level 2, or a limb with a cone gridded with its template.
TubularStructure gridded(const test::Example& shape, bool with_cones)
{
    const TriMesh surface = repair_surface(shape.surface).mesh;
    const SurfaceIndex index(surface);
    const PreparedSkeleton prepared = prepare_skeleton(shape.skeleton, index);
    const TubularStructure coarse = build_tubular_structure(prepared.skeleton);
    const std::vector<Cone> cones = with_cones ? detect_cones(coarse, prepared.skeleton) : std::vector<Cone>{};
    return grade_structure(coarse, cones, 2).structure;
}

void expect_conforming_and_positive(const TubularStructure& s)
{
    const HexTopology topology = build_topology(s.mesh);
    EXPECT_EQ(topology.n_nonmanifold_faces, 0);
    EXPECT_EQ(topology.n_misoriented_face_pairs, 0);
    EXPECT_EQ(topology.n_mismatched_face_pairs, 0);
    EXPECT_EQ(hex_components(topology), 1);
    const std::vector<double> sj = scaled_jacobians(s.mesh);
    EXPECT_GT(*std::min_element(sj.begin(), sj.end()), 0);
    EXPECT_EQ(s.labels.size(), s.mesh.hexes.size());
    EXPECT_EQ(s.point_origin.size(), s.mesh.points.size());
}

TEST(SplitAlongArcs, every_tube_hex_is_in_a_layer_and_the_split_counts_are_exact)
{
    const TubularStructure s = gridded(test::bent_tube(), false);
    const ArcLayers layers = find_arc_layers(s);
    ASSERT_FALSE(layers.layers.empty());
    int n_tube = 0;
    for (size_t h = 0; h < s.labels.size(); ++h) {
        const HexLabel& l = s.labels[h];
        if (l.arc == no_index || l.block != no_index) continue;
        if (l.slab < 0 || l.slab + 1 >= static_cast<int>(s.arcs[l.arc].nodes.size())) continue;  // terminal cubes
        ++n_tube;
        EXPECT_NE(layers.hex_layer[h], no_index) << "arc " << l.arc << ", slab " << l.slab;
    }
    EXPECT_GT(n_tube, 0);
    // Level 2: a layer is one ring of 4 x 4 cells, its along edges longer than its section's.
    for (const ArcLayers::Layer& l : layers.layers) {
        EXPECT_TRUE(l.splittable);
        EXPECT_EQ(l.n_hexes, 16);
        EXPECT_GT(l.along, 0);
        EXPECT_GT(l.across, 0);
    }
    for (const double aspect : {2.0, 1.0, 0.5}) {
        SCOPED_TRACE(aspect);
        const std::vector<int> splits = layer_splits(layers, aspect);
        const TubularStructure split = split_along_arcs(s, layers, splits);
        const SplitCounts counts = split_counts(layers, splits);
        EXPECT_EQ(static_cast<std::int64_t>(split.mesh.hexes.size()), counts.n_hexes);
        EXPECT_EQ(static_cast<std::int64_t>(build_topology(split.mesh).boundary.size()), counts.n_boundary_quads);
        for (size_t v = 0; v < s.mesh.points.size(); ++v) EXPECT_EQ(split.mesh.points[v], s.mesh.points[v]);
        expect_conforming_and_positive(split);
    }
    const std::vector<int> cubic = layer_splits(layers, 1.0);
    const std::vector<int> flat = layer_splits(layers, 0.5);
    EXPECT_GT(std::count_if(cubic.begin(), cubic.end(), [](int m) { return m > 1; }), 0);
    for (size_t i = 0; i < cubic.size(); ++i) EXPECT_GE(flat[i], cubic[i]);
}

TEST(SplitAlongArcs, splitting_makes_the_cells_as_long_as_asked)
{
    const TubularStructure s = gridded(test::bent_tube(), false);
    const ArcLayers layers = find_arc_layers(s);
    const std::vector<int> splits = layer_splits(layers, 1.0);
    const ArcLayers after = find_arc_layers(split_along_arcs(s, layers, splits));
    int n_long = 0;
    for (const ArcLayers::Layer& l : after.layers) {
        EXPECT_LT(l.along / l.across, 1.6);
        EXPECT_GT(l.along / l.across, 0.6);
        if (l.along > 1.5 * l.across) ++n_long;
    }
    int n_long_before = 0;
    for (const ArcLayers::Layer& l : layers.layers) n_long_before += l.along > 1.5 * l.across;
    EXPECT_GT(n_long_before, 0);
    EXPECT_EQ(n_long, 0);
}

TEST(SplitAlongArcs, a_cone_template_stays_conforming)
{
    const TubularStructure s = gridded(test::head_on_neck(1.5), true);
    const ArcLayers layers = find_arc_layers(s);
    const std::vector<int> splits = layer_splits(layers, 0.5);
    const TubularStructure split = split_along_arcs(s, layers, splits);
    EXPECT_GT(split.mesh.hexes.size(), s.mesh.hexes.size());
    EXPECT_EQ(static_cast<std::int64_t>(split.mesh.hexes.size()), split_counts(layers, splits).n_hexes);
    expect_conforming_and_positive(split);
}

}  // namespace
}  // namespace skelhex
