// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Resolution scaling in the whole pipeline: on the synthetic cone of ../shared/data, and on
// generated limbs that end in a head.
#include <iostream>
#include <limits>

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

double hausdorff_percent(const PipelineResult& r)
{
    return 100 * r.quality.distance->hausdorff / r.quality.distance->diagonal;
}

// max_regrowth bounds how much a limb may widen beyond a cone (a head on a neck): the coarse
// sections after the cone would have to span the head. On generated heads, every cone up to the
// bound is kept and its mesh meets the targets (Hausdorff distance 3 %, mean SJ .85); a head
// beyond it gets no cone, and forcing one shows what the bound saves.
TEST(ResolutionScaling, a_cone_before_a_head_is_kept_up_to_the_regrowth_bound)
{
    const ConeDetectionOptions defaults;
    for (const double regrowth : {1.5, 0.9 * defaults.max_regrowth}) {
        SCOPED_TRACE(regrowth);
        const test::Example shape = test::head_on_neck(regrowth);
        const PipelineResult r = run_pipeline(repair_surface(shape.surface).mesh, shape.skeleton);
        EXPECT_EQ(r.cones.size(), 1u);
        EXPECT_TRUE(r.quality.is_valid());
        EXPECT_GE(r.quality.mean_sj, 0.85);
        EXPECT_LE(hausdorff_percent(r), 3.0);
        std::cout << "head " << regrowth << " x the neck: cone kept, Hausdorff " << hausdorff_percent(r) << " %\n";
    }
    const test::Example shape = test::head_on_neck(6);
    const TriMesh surface = repair_surface(shape.surface).mesh;
    const PipelineResult bounded = run_pipeline(surface, shape.skeleton);
    PipelineOptions unbounded;
    unbounded.cones.max_regrowth = std::numeric_limits<double>::infinity();
    const PipelineResult forced = run_pipeline(surface, shape.skeleton, unbounded);
    EXPECT_TRUE(bounded.cones.empty());
    EXPECT_TRUE(bounded.quality.is_valid());
    EXPECT_LE(hausdorff_percent(bounded), 3.0);
    ASSERT_EQ(forced.cones.size(), 1u);
    EXPECT_GT(hausdorff_percent(forced), 1.4 * hausdorff_percent(bounded));
    std::cout << "head 6 x the neck: Hausdorff " << hausdorff_percent(bounded) << " % without the cone, "
              << hausdorff_percent(forced) << " % with it\n";
}

}  // namespace
}  // namespace skelhex
