// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Size control: a hex count or a mean edge length reached through split layers and an integer
// refinement of the fitted mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "fixtures.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/pipeline.h"
#include "skelhex/stages/choose_size.h"
#include "skelhex/stages/prepare_skeleton.h"
#include "skelhex/stages/refine_structure.h"

namespace skelhex {
namespace {

TEST(ChooseSize, volume_of_a_closed_box)
{
    const HexMesh box = test::hex_grid(2, 3, 4);
    EXPECT_NEAR(enclosed_volume(boundary_triangles(box, build_topology(box).boundary)), 24, 1e-9);
    EXPECT_NEAR(hexes_for_edge_length(24, 0.5), 192, 1e-9);
}

TEST(ChooseSize, prime_factors_smallest_first)
{
    EXPECT_EQ(prime_factors(1), std::vector<int>{});
    EXPECT_EQ(prime_factors(4), (std::vector<int>{2, 2}));
    EXPECT_EQ(prime_factors(12), (std::vector<int>{2, 2, 3}));
    EXPECT_EQ(prime_factors(7), std::vector<int>{7});
}

/// The best of choose_size on the two griddings the pipeline tries: level 2, and level 1 with
/// every hex split 3 x 3 x 3 (sections of 4 and of 6 cells).
SizeChoice best_choice(const std::vector<ArcLayers>& candidates, double target)
{
    const SplitCounts plain = split_counts(candidates[0], std::vector<int>(candidates[0].layers.size(), 1));
    const ChooseSizeOptions options{.reference_fitted_hexes = static_cast<double>(plain.n_hexes + plain.n_boundary_quads)};
    SizeChoice best = choose_size(candidates[0], target, options);
    for (size_t i = 1; i < candidates.size(); ++i) {
        SizeChoice choice = choose_size(candidates[i], target, options);
        if (choice.cost < best.cost) best = choice;
    }
    return best;
}

TEST(ChooseSize, every_count_from_the_default_to_200_times_it_is_predicted_within_20_percent)
{
    const test::Example tube = test::bent_tube();
    const SurfaceIndex index(tube.surface);
    const TubularStructure coarse = build_tubular_structure(prepare_skeleton(tube.skeleton, index).skeleton);
    const std::vector<ArcLayers> candidates = {find_arc_layers(refine_structure(coarse, 2)),
                                               find_arc_layers(subdivide_structure(refine_structure(coarse, 1), 3))};
    const SplitCounts plain = split_counts(candidates[0], std::vector<int>(candidates[0].layers.size(), 1));
    const double fitted = static_cast<double>(plain.n_hexes + plain.n_boundary_quads);
    for (double target = fitted; target <= 200 * fitted; target *= 1.13) {
        SCOPED_TRACE(target);
        const SizeChoice choice = best_choice(candidates, target);
        EXPECT_NEAR(static_cast<double>(choice.predicted_hexes) / target, 1, 0.2);
        EXPECT_EQ(choice.predicted_hexes, static_cast<std::int64_t>(choice.refinement) * choice.refinement *
                                              choice.refinement * choice.fitted_hexes);
        EXPECT_GE(choice.aspect, ChooseSizeOptions{}.min_aspect);
    }
    // Eight times the default: the default's fitted mesh refined 2 x 2 x 2, as -l 3.
    const SizeChoice eight = best_choice(candidates, 8 * fitted);
    EXPECT_EQ(eight.refinement, 2);
    EXPECT_EQ(eight.fitted_hexes, static_cast<std::int64_t>(fitted));
    // With sections of 4 cells only, the counts between 4 and 7 times the default are missed.
    EXPECT_GT(std::abs(static_cast<double>(choose_size(candidates[0], 5.5 * fitted).predicted_hexes) / (5.5 * fitted) - 1), 0.2);
}

struct Shape {
    std::string name;
    test::Example example;
};

std::vector<Shape> five_shapes()
{
    return {{"bent tube", test::bent_tube()},
            {"capsule", test::revolved([](double) { return 0.5; }, 4)},
            {"taper", test::revolved([](double z) { return 0.9 - 0.12 * z; }, 5)},
            {"wave", test::revolved([](double z) { return 0.6 + 0.2 * std::sin(2 * z); }, 6)},
            {"head on a neck", test::head_on_neck(1.5)}};
}

TEST(SizeTarget, a_hex_count_is_met_within_20_percent_on_five_shapes)
{
    for (const Shape& shape : five_shapes()) {
        SCOPED_TRACE(shape.name);
        PipelineOptions options;
        options.size.hexes = 3500;
        const PipelineResult r = run_pipeline(repair_surface(shape.example.surface).mesh, shape.example.skeleton, options);
        const double n = static_cast<double>(r.mesh().hexes.size());
        EXPECT_NEAR(n / options.size.hexes, 1, 0.2);
        EXPECT_EQ(static_cast<std::int64_t>(r.mesh().hexes.size()), r.size.predicted_hexes);
        EXPECT_TRUE(r.quality.is_valid());
        std::cout << shape.name << ": " << n << " hexes for 3500 (fitted " << r.size.fitted_hexes
                  << ", refined by " << r.size.refinement << ", aspect " << r.size.aspect << "), min SJ "
                  << r.quality.min_sj << "\n";
    }
}

TEST(SizeTarget, fewer_hexes_than_the_default_come_from_coarser_levels)
{
    const test::Example tube = test::bent_tube();
    const TriMesh surface = repair_surface(tube.surface).mesh;
    const PipelineResult plain = run_pipeline(surface, tube.skeleton);
    for (const double fraction : {1 / 5.0, 1 / 8.0}) {
        SCOPED_TRACE(fraction);
        PipelineOptions options;
        options.size.hexes = fraction * static_cast<double>(plain.mesh().hexes.size());
        const PipelineResult r = run_pipeline(surface, tube.skeleton, options);
        EXPECT_NEAR(static_cast<double>(r.mesh().hexes.size()) / options.size.hexes, 1, 0.2);
        EXPECT_LT(r.size.level, 2);
        EXPECT_TRUE(r.quality.is_valid());
    }
}

// Near the default's count, coarser sections with more layers reach the count too, but follow
// the surface far less closely (BLOCK at 4032 hexes from 2 x 2 sections: min SJ .20, Hausdorff
// 4.7 %): the default's sections are kept.
TEST(SizeTarget, a_count_near_the_defaults_keeps_the_defaults_sections)
{
    const auto surface_path = test::shared_data("surfaces/derived/block_hexboundary.obj");
    const auto skeleton_path = test::shared_data("skeletons/block.skel");
    if (!surface_path || !skeleton_path) SKELHEX_SKIP_WITHOUT("../shared/data/ not found");
    const TriMesh surface = repair_surface(read_tri_mesh(*surface_path).mesh).mesh;
    PipelineOptions options;
    options.size.hexes = 4032;
    const PipelineResult r = run_pipeline(surface, read_skeleton(*skeleton_path).skeleton, options);
    EXPECT_EQ(r.size.level, 2);
    EXPECT_NEAR(static_cast<double>(r.mesh().hexes.size()) / options.size.hexes, 1, 0.2);
    EXPECT_GT(r.quality.min_sj, 0.5);
}

TEST(SizeTarget, a_mean_edge_length_is_met_within_25_percent)
{
    const test::Example tube = test::bent_tube();
    const TriMesh surface = repair_surface(tube.surface).mesh;
    for (const double scale : {1.0, 0.6}) {
        PipelineOptions options;
        options.size.edge_length = scale * 0.015 * SurfaceIndex(surface).bbox_diagonal();
        const PipelineResult r = run_pipeline(surface, tube.skeleton, options);
        SCOPED_TRACE(options.size.edge_length);
        EXPECT_NEAR(r.quality.mean_edge / options.size.edge_length, 1, 0.25);
        EXPECT_TRUE(r.quality.is_valid());
        std::cout << "size " << options.size.edge_length << ": mean edge " << r.quality.mean_edge << ", "
                  << r.mesh().hexes.size() << " hexes, refined by " << r.size.refinement << "\n";
    }
}

TEST(SizeTarget, the_command_line_reports_the_choice_in_its_stats)
{
    const std::filesystem::path dir = test::temp_dir();
    const std::string files = test::quoted(std::filesystem::path(SKELHEX_SOURCE_DIR) / "examples/bent_tube.obj") +
                              " " + test::quoted(std::filesystem::path(SKELHEX_SOURCE_DIR) / "examples/bent_tube.skel");
    const test::CliResult run = test::run_cli("-q mesh " + files + " -o " + test::quoted(dir / "t.mesh") +
                                              " --size 1.5% --stats " + test::quoted(dir / "t.json"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::ifstream in(dir / "t.json");
    std::stringstream json;
    json << in.rdbuf();
    EXPECT_NE(json.str().find("\"target_hexes\""), std::string::npos);
    EXPECT_NE(json.str().find("\"refinement\""), std::string::npos);
    EXPECT_NE(json.str().find("\"layers_split\""), std::string::npos);
}

}  // namespace
}  // namespace skelhex
