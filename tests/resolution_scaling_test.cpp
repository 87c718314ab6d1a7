// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Resolution scaling in the whole pipeline, on the synthetic cone of
// ../shared/data.
#include <iostream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/pipeline.h"

namespace skelhex {
namespace {

TEST(ResolutionScaling, cone_is_meshed_with_fewer_hexes_and_stays_valid)
{
    const auto surface_path = test::shared_data("synthetic/cone.obj");
    const auto skeleton_path = test::shared_data("synthetic/cone.skel");
    if (!surface_path || !skeleton_path) SKELHEX_SKIP_WITHOUT("../shared/data/synthetic/cone.* not found");
    const TriMesh surface = repair_surface(read_tri_mesh(*surface_path).mesh).mesh;
    const Skeleton skeleton = read_skeleton(*skeleton_path).skeleton;

    PipelineOptions options;
    options.level = 1;  // one cone: a 1 x 1 -> 2 x 2 template at the tip
    const PipelineResult scaled = run_pipeline(surface, skeleton, options);
    options.resolution_scaling = false;
    const PipelineResult plain = run_pipeline(surface, skeleton, options);

    EXPECT_FALSE(scaled.cones.empty());
    EXPECT_EQ(scaled.grading.n_cones_1x1_to_2x2, 1);
    EXPECT_TRUE(plain.cones.empty());
    EXPECT_LT(scaled.mesh().hexes.size(), plain.mesh().hexes.size());
    EXPECT_TRUE(scaled.quality.is_valid());
    EXPECT_GT(scaled.quality.min_sj, 0);
    std::cout << "cone at level 1: " << plain.mesh().hexes.size() << " hexes without resolution scaling, "
              << scaled.mesh().hexes.size() << " with (min SJ " << scaled.quality.min_sj << ")\n";
}

}  // namespace
}  // namespace skelhex
