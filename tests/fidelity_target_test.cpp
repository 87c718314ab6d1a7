// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// --max-distance as a target: a mesh farther from the surface is refined until it is near
// enough, within --max-hexes.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "fixtures.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/pipeline.h"

namespace skelhex {
namespace {

double hausdorff(const PipelineResult& r) { return r.quality.distance->hausdorff; }

TEST(FidelityTarget, a_mesh_farther_than_the_target_is_refined_until_it_is_within)
{
    const test::Example tube = test::bent_tube();
    const TriMesh surface = repair_surface(tube.surface).mesh;
    const PipelineResult plain = run_pipeline(surface, tube.skeleton);
    EXPECT_EQ(plain.fidelity.n_attempts, 0);
    EXPECT_TRUE(plain.fidelity.reached);

    PipelineOptions options;
    options.max_distance = 0.7 * hausdorff(plain);
    const PipelineResult near = run_pipeline(surface, tube.skeleton, options);
    EXPECT_GE(near.fidelity.n_attempts, 1);
    EXPECT_TRUE(near.fidelity.reached);
    EXPECT_GT(near.fidelity.factor, 1);
    EXPECT_LE(hausdorff(near), options.max_distance);
    EXPECT_TRUE(near.quality.is_valid());
    EXPECT_EQ(near.mesh().hexes.size(),
              static_cast<size_t>(near.fidelity.factor * near.fidelity.factor * near.fidelity.factor) *
                  plain.mesh().hexes.size());
    std::cout << "Hausdorff " << hausdorff(plain) << " -> " << hausdorff(near) << " (target "
              << options.max_distance << "), refined by " << near.fidelity.factor << "\n";
}

TEST(FidelityTarget, no_refinement_beyond_max_hexes_and_the_mesh_at_the_chosen_size_is_kept)
{
    const test::Example tube = test::bent_tube();
    const TriMesh surface = repair_surface(tube.surface).mesh;
    const PipelineResult plain = run_pipeline(surface, tube.skeleton);
    PipelineOptions options;
    options.max_distance = 1e-6 * hausdorff(plain);
    options.max_hexes = static_cast<std::int64_t>(7 * plain.mesh().hexes.size());
    const PipelineResult r = run_pipeline(surface, tube.skeleton, options);
    EXPECT_FALSE(r.fidelity.reached);
    EXPECT_TRUE(r.fidelity.limited_by_max_hexes);
    EXPECT_EQ(r.fidelity.n_attempts, 0);
    EXPECT_EQ(r.mesh().points, plain.mesh().points);
}

TEST(FidelityTarget, the_command_line_writes_the_nearest_mesh_and_says_why_it_exits_with_4)
{
    const std::filesystem::path dir = test::temp_dir();
    const std::filesystem::path source(SKELHEX_SOURCE_DIR);
    const std::filesystem::path out = dir / "t.mesh";
    const test::CliResult run = test::run_cli(
        "-q mesh " + test::quoted(source / "examples/bent_tube.obj") + " " +
        test::quoted(source / "examples/bent_tube.skel") + " -o " + test::quoted(out) +
        " --max-distance 0.0001% --max-hexes 20000");
    EXPECT_EQ(run.exit_code, 4) << run.err;
    EXPECT_TRUE(std::filesystem::exists(out));
    EXPECT_EQ(test::text_lines(run.err).size(), 1u) << run.err;
    EXPECT_NE(run.err.find("is above --max-distance 0.0001%; no refinement within --max-hexes 20000 reaches it"),
              std::string::npos)
        << run.err;
}

}  // namespace
}  // namespace skelhex
