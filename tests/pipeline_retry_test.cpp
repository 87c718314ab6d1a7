// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pipeline's retries, on the example of the README: from the projection, and from an
// extracted skeleton with its paths smoothed.
#include <algorithm>
#include <iostream>
#include <optional>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_distance.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {
namespace {

int n_inverted(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return static_cast<int>(std::count_if(sj.begin(), sj.end(), [](double q) { return q <= 0; }));
}

/// The largest distance between the mesh's boundary and the surface over the vertices of both,
/// relative to the surface's diagonal.
double vertex_distance(const HexMesh& mesh, const TriMesh& surface)
{
    const TriMesh boundary = boundary_triangles(mesh, build_topology(mesh).boundary);
    const SurfaceDistance d = surface_distance(boundary, surface, {.n_samples = 0});
    return d.hausdorff / d.diagonal;
}

const StageReport* stage_named(const PipelineResult& r, const std::string& name)
{
    const auto it = std::find_if(r.stages.begin(), r.stages.end(),
                                 [&](const StageReport& s) { return s.name == name; });
    return it == r.stages.end() ? nullptr : &*it;
}

int n_stages_named(const PipelineResult& r, const std::string& name)
{
    return static_cast<int>(std::count_if(r.stages.begin(), r.stages.end(),
                                          [&](const StageReport& s) { return s.name == name; }));
}

TEST(PipelineRetry, a_valid_mesh_is_not_made_again)
{
    const test::Example example = test::bent_tube();
    const PipelineResult r = run_pipeline(example.surface, example.skeleton);
    EXPECT_TRUE(r.quality.is_valid());
    EXPECT_EQ(r.n_retries, 0);
    EXPECT_EQ(n_stages_named(r, "retry"), 0);
}

// With the untangling and the optimisation turned off, the projection's inverted hexes stay.
// With one unfolding iteration the first attempt leaves quads folded; a retry unfolds longer,
// leaves fewer hexes inverted and is kept; the retries stop once no quad is left folded.
TEST(PipelineRetry, a_mesh_left_inverted_is_made_again_and_the_best_is_kept)
{
    const test::Example example = test::bent_tube();
    PipelineOptions options;
    options.projection.match_step = 3;  // overshoots: folds the boundary
    options.projection.relax_iterations = 0;
    options.projection.unfold_iterations = 1;  // leaves quads folded: the retries unfold more
    options.untangle.max_outer_iterations = 0;
    options.untangle.smooth_iterations = 0;
    options.untangle.polish_all_sweeps = 0;
    options.untangle.polish_mean_sweeps = 0;
    options.untangle.polish_iterations = 0;
    options.untangle.release_rounds = 0;
    options.untangle.final_projection = false;
    options.raise_worst.rounds = 0;
    const PipelineResult r = run_pipeline(example.surface, example.skeleton, options);

    PipelineOptions no_retry = options;
    no_retry.max_retries = 0;
    const PipelineResult first = run_pipeline(example.surface, example.skeleton, no_retry);
    const int n_first = n_inverted(first.mesh());
    ASSERT_GT(n_first, 0) << "the test needs a first attempt that leaves inverted hexes";
    EXPECT_EQ(first.n_retries, 0);

    ASSERT_GT(first.projected.stats.n_folded_quads_left, 0);
    EXPECT_GE(r.n_retries, 1);
    EXPECT_EQ(n_stages_named(r, "retry"), r.n_retries);
    EXPECT_TRUE(r.n_retries == options.max_retries || r.projected.stats.n_folded_quads_left == 0);
    EXPECT_LT(n_inverted(r.mesh()), n_first);
    const auto retry = std::find_if(r.stages.begin(), r.stages.end(),
                                    [](const StageReport& s) { return s.name == "retry"; });
    ASSERT_NE(retry, r.stages.end());
    EXPECT_NE(retry->summary.find(", kept"), std::string::npos) << retry->summary;
    EXPECT_EQ(r.quality.n_inverted, n_inverted(r.mesh()));
    std::cout << "inverted hexes: " << n_first << " in the first attempt, " << n_inverted(r.mesh())
              << " kept after " << r.n_retries << " retries\n";
}

TEST(PipelineSkeletonRetry, a_mesh_near_the_surface_is_not_made_again)
{
    const test::Example example = test::bent_tube();
    const PipelineResult r = run_pipeline(example.surface, std::nullopt);
    ASSERT_TRUE(r.skeleton_was_extracted);
    EXPECT_TRUE(r.quality.is_valid());
    EXPECT_LE(vertex_distance(r.mesh(), example.surface),
              PipelineOptions().extraction_retry_distance);
    EXPECT_EQ(n_stages_named(r, "skeleton retry"), 0);
    EXPECT_EQ(r.skeleton_smoothing_rounds, 0);
}

// A threshold of almost nothing makes every mesh from an extracted skeleton miss the surface:
// the mesh is made again from smoothed paths, and whichever of the two attempts, each also run
// on its own, has fewer inverted hexes, then lies nearer the surface, is kept.
TEST(PipelineSkeletonRetry, a_mesh_off_the_surface_is_made_again_and_the_better_is_kept)
{
    const test::Example example = test::bent_tube();
    PipelineOptions options;
    options.extraction_retry_distance = 1e-9;
    const PipelineResult r = run_pipeline(example.surface, std::nullopt, options);

    PipelineOptions alone = options;
    alone.extraction_retry_distance = 0;
    const PipelineResult first = run_pipeline(example.surface, std::nullopt, alone);
    alone.extraction.path_smoothing_rounds = options.extraction_retry_smoothing;
    const PipelineResult smoothed = run_pipeline(example.surface, std::nullopt, alone);
    ASSERT_NE(first.input_skeleton.points, smoothed.input_skeleton.points)
        << "the smoothing must move the extracted skeleton";

    const StageReport* retry = stage_named(r, "skeleton retry");
    ASSERT_NE(retry, nullptr);
    EXPECT_EQ(n_stages_named(r, "skeleton retry"), 1);
    const int inverted_first = first.quality.n_inverted,
              inverted_smoothed = smoothed.quality.n_inverted;
    const bool smoothed_is_better =
        inverted_smoothed < inverted_first ||
        (inverted_smoothed == inverted_first && vertex_distance(smoothed.mesh(), example.surface) <
                                                    vertex_distance(first.mesh(), example.surface));
    const PipelineResult& kept = smoothed_is_better ? smoothed : first;
    EXPECT_EQ(r.mesh().points, kept.mesh().points);
    EXPECT_EQ(r.mesh().hexes, kept.mesh().hexes);
    EXPECT_EQ(r.input_skeleton.points, kept.input_skeleton.points);
    EXPECT_EQ(r.skeleton_smoothing_rounds,
              smoothed_is_better ? options.extraction_retry_smoothing : 0);
    EXPECT_NE(retry->summary.find(smoothed_is_better ? ", kept" : ", not kept"), std::string::npos)
        << retry->summary;
    EXPECT_EQ(r.quality.n_inverted, kept.quality.n_inverted);
    EXPECT_EQ(r.quality.min_sj, kept.quality.min_sj);
    // The stages of the first attempt stay listed, then the retry, then the final report.
    ASSERT_GE(r.stages.size(), 2u);
    EXPECT_EQ(r.stages[r.stages.size() - 2].name, "skeleton retry");
    EXPECT_EQ(r.stages.back().name, "quality");
    EXPECT_NE(stage_named(r, "skeleton extraction"), nullptr);
    std::cout << retry->summary << "\n";
}

}  // namespace
}  // namespace skelhex
