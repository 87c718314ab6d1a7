// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// A skeleton of another scale than its surface (metres against millimetres) is refused before
// any meshing, by the library and by both commands, and the given skeletons of the shared
// models are not.

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/skeleton_scale.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/pipeline.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

const fs::path example_surface = fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.obj";
const fs::path example_skeleton = fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.skel";

TriMesh scaled(TriMesh mesh, double factor)
{
    for (Vec3& p : mesh.points) p *= factor;
    return mesh;
}

TEST(SkeletonScale, a_skeleton_and_its_surface_agree)
{
    const test::Example example = test::bent_tube();
    const SkeletonScale scale = measure_skeleton_scale(example.skeleton, SurfaceIndex(example.surface));
    EXPECT_NEAR(scale.extent_factor, 1, 0.05);
    ASSERT_TRUE(scale.radius_factor);
    EXPECT_NEAR(*scale.radius_factor, 1, 0.1);
    EXPECT_EQ(scale.n_radii_compared, static_cast<int>(example.skeleton.points.size()));
    EXPECT_FALSE(scale_mismatch(scale));
}

TEST(SkeletonScale, a_skeleton_in_metres_inside_a_surface_in_millimetres_is_refused)
{
    // The example lies off the origin: its skeleton ends up outside the scaled surface, and
    // only the extent tells (a shape around the origin: the command line test below).
    const test::Example example = test::bent_tube();
    const SurfaceIndex index(scaled(example.surface, 1000));
    const SkeletonScale scale = measure_skeleton_scale(example.skeleton, index);
    EXPECT_GT(scale.extent_factor, 500);
    const auto message = scale_mismatch(scale);
    ASSERT_TRUE(message);
    EXPECT_NE(message->find("times smaller"), std::string::npos) << *message;
    EXPECT_NE(message->find("a skeleton in m and a surface in mm?"), std::string::npos) << *message;
    EXPECT_EQ(message->find('\n'), std::string::npos);
    // The extent alone refuses it, with the file's radii ignored too.
    EXPECT_TRUE(scale_mismatch(scale, false));
}

TEST(SkeletonScale, a_skeleton_in_millimetres_around_a_surface_in_metres_is_refused)
{
    const test::Example example = test::bent_tube();
    const auto message =
        scale_mismatch(measure_skeleton_scale(example.skeleton, SurfaceIndex(scaled(example.surface, 0.001))));
    ASSERT_TRUE(message);
    EXPECT_NE(message->find("times larger"), std::string::npos) << *message;
    EXPECT_NE(message->find("a skeleton in mm and a surface in m?"), std::string::npos) << *message;
}

TEST(SkeletonScale, radii_of_another_scale_are_refused_unless_they_are_to_be_estimated)
{
    test::Example example = test::bent_tube();
    for (double& r : example.skeleton.radii) r *= 10;
    const SkeletonScale scale = measure_skeleton_scale(example.skeleton, SurfaceIndex(example.surface));
    ASSERT_TRUE(scale.radius_factor);
    EXPECT_NEAR(*scale.radius_factor, 0.1, 0.02);
    const auto message = scale_mismatch(scale);
    ASSERT_TRUE(message);
    EXPECT_NE(message->find("radii are 10.0 times larger"), std::string::npos) << *message;
    EXPECT_NE(message->find("--recompute-radii"), std::string::npos) << *message;
    EXPECT_NEAR(scale.extent_factor, 1, 0.05) << "spheres are capped by the room around them";
    EXPECT_FALSE(scale_mismatch(scale, false)) << "the extent alone stays within the factor";
}

TEST(SkeletonScale, a_skeleton_without_radii_is_measured_with_its_depths)
{
    test::Example example = test::bent_tube();
    example.skeleton.radii.assign(example.skeleton.points.size(), 0.0);
    const SkeletonScale scale = measure_skeleton_scale(example.skeleton, SurfaceIndex(example.surface));
    EXPECT_NEAR(scale.extent_factor, 1, 0.05);
    EXPECT_FALSE(scale.radius_factor);
    EXPECT_FALSE(scale_mismatch(scale));
}

TEST(SkeletonScale, the_pipeline_refuses_before_meshing)
{
    const test::Example example = test::bent_tube();
    const TriMesh surface = scaled(example.surface, 1000);
    EXPECT_THROW(run_pipeline(surface, example.skeleton), InputError);
    PipelineOptions recompute;
    recompute.skeleton.recompute_radii = true;
    EXPECT_THROW(run_pipeline(surface, example.skeleton, recompute), InputError);
}

// Every given skeleton of the shared models (tests/CMakeLists.txt's MODEL_CASES) and of the
// synthetic shapes is within the factor, with some margin.
TEST(SkeletonScale, no_given_skeleton_of_the_shared_models_is_refused)
{
    const std::vector<std::pair<std::string, std::string>> pairs = {
        {"surfaces/armadillo.obj", "skeletons/armadillo.skel"},
        {"surfaces/big_buddy.obj", "skeletons/big_buddy.skel"},
        {"surfaces/derived/block_hexboundary.obj", "skeletons/block.skel"},
        {"surfaces/cactus.obj", "skeletons/cactus.skel"},
        {"surfaces/dinopet.obj", "skeletons/dinopet.skel"},
        {"surfaces/dinosaur.obj", "skeletons/dinosaur.skel"},
        {"surfaces/derived/santa_in_skel_frame.obj", "skeletons/santa_edited.skel"},
        {"synthetic/cone.obj", "synthetic/cone.skel"},
        {"synthetic/humanoid.obj", "synthetic/humanoid.skel"},
        {"synthetic/pretzel2.obj", "synthetic/pretzel2.skel"},
        {"synthetic/star3.obj", "synthetic/star3.skel"},
        {"synthetic/star4.obj", "synthetic/star4.skel"},
        {"synthetic/star6.obj", "synthetic/star6.skel"},
        {"synthetic/torus.obj", "synthetic/torus.skel"},
        {"synthetic/tree3.obj", "synthetic/tree3.skel"}};
    int n_measured = 0;
    for (const auto& [surface_path, skeleton_path] : pairs) {
        const auto surface_file = test::shared_data(surface_path);
        const auto skeleton_file = test::shared_data(skeleton_path);
        if (!surface_file || !skeleton_file) continue;
        SCOPED_TRACE(skeleton_path);
        const TriMesh surface = repair_surface(read_tri_mesh(*surface_file).mesh).mesh;
        const Skeleton skeleton = read_skeleton(*skeleton_file).skeleton;
        const SkeletonScale scale = measure_skeleton_scale(skeleton, SurfaceIndex(surface));
        EXPECT_FALSE(scale_mismatch(scale));
        EXPECT_LT(std::abs(std::log(scale.extent_factor)), std::log(1.5));
        ASSERT_TRUE(scale.radius_factor);
        EXPECT_LT(std::abs(std::log(*scale.radius_factor)), std::log(2.0));
        ++n_measured;
    }
    if (n_measured == 0) GTEST_SKIP() << "shared data not found";
}

// The command line on a surface in millimetres and its skeleton in metres, as files: mesh and
// check both refuse with exit code 2 and one line naming the factor and the units, and mesh
// writes nothing. STAR3 lies around the origin, so that its skeleton in metres
// lies inside the surface in millimetres, tiny (the example lies off the origin: outside).
TEST(SkeletonScale, the_commands_refuse_a_surface_in_millimetres_with_its_skeleton_in_metres)
{
    std::vector<std::pair<fs::path, fs::path>> models = {{example_surface, example_skeleton}};
    const auto star_surface = test::shared_data("synthetic/star3.obj");
    const auto star_skeleton = test::shared_data("synthetic/star3.skel");
    if (star_surface && star_skeleton) models.emplace_back(*star_surface, *star_skeleton);
    const fs::path dir = test::temp_dir();
    for (const auto& [surface_in_m, skeleton] : models) {
        const fs::path surface = dir / "surface_mm.obj";
        write_tri_mesh(surface, scaled(read_tri_mesh(surface_in_m).mesh, 1000));
        const fs::path out = dir / "out.mesh";
        const std::string files = test::quoted(surface) + " " + test::quoted(skeleton);
        for (const std::string& arguments :
             {"-q mesh " + files + " -o " + test::quoted(out),
              "-q mesh " + files + " -o " + test::quoted(out) + " --recompute-radii",
              "-q check " + files}) {
            SCOPED_TRACE(arguments);
            const test::CliResult run = test::run_cli(arguments);
            EXPECT_EQ(run.exit_code, 2) << run.err;
            const auto lines = test::text_lines(run.err);
            ASSERT_EQ(lines.size(), 1u) << run.err;
            EXPECT_EQ(lines[0].rfind("skelhex: error: " + skeleton.string() + ": ", 0), 0u)
                << lines[0];
            EXPECT_NE(lines[0].find(" times smaller than the surface's bounding box"),
                      std::string::npos)
                << lines[0];
            EXPECT_NE(lines[0].find("a skeleton in m and a surface in mm?"), std::string::npos)
                << lines[0];
            EXPECT_FALSE(fs::exists(out));
        }
    }
}

}  // namespace
}  // namespace skelhex
