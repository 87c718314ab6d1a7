// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pipeline's retry from the projection, on the example of the README.
#include <algorithm>
#include <iostream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {
namespace {

int n_inverted(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return static_cast<int>(std::count_if(sj.begin(), sj.end(), [](double q) { return q <= 0; }));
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

}  // namespace
}  // namespace skelhex
