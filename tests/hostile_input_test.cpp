// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// The command line on every file of the hostile corpus (tests/hostile/): a clear one-line error
// that names the file, exit code 2, no crash and no output file left behind.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

const fs::path corpus = fs::path(SKELHEX_SOURCE_DIR) / "tests" / "hostile";
const fs::path good_surface = fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.obj";

std::vector<fs::path> corpus_files(const std::string& kind)
{
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(corpus / kind)) {
        const std::string name = entry.path().filename().string();
        if (name != "EXPECT" && entry.path().extension() != ".py") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

void expect_clean_failure(const std::string& arguments,
                          const fs::path& input,
                          const fs::path& output)
{
    const auto result =
        test::run_command(std::string("'") + SKELHEX_CLI + "' " + arguments + " 2>&1 >/dev/null");
    EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
    EXPECT_NE(result.output.find("error: "), std::string::npos) << result.output;
    EXPECT_NE(result.output.find(input.filename().string()), std::string::npos)
        << "the error should name the file: " << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1)
        << "one line expected: " << result.output;
    EXPECT_FALSE(fs::exists(output)) << "partial output left behind: " << output;
}

TEST(HostileInput, every_bad_surface_gets_a_clear_error)
{
    const auto files = corpus_files("surface");
    ASSERT_GE(files.size(), 10u);
    const fs::path out = test::temp_dir() / "repaired.obj";
    for (const auto& file : files) {
        SCOPED_TRACE(file.string());
        expect_clean_failure("-q check " + test::quoted(file) + " -o " + test::quoted(out), file,
                             out);
    }
}

TEST(HostileInput, every_bad_skeleton_gets_a_clear_error)
{
    const auto files = corpus_files("skeleton");
    ASSERT_GE(files.size(), 10u);
    for (const auto& file : files) {
        SCOPED_TRACE(file.string());
        expect_clean_failure("-q check " + test::quoted(good_surface) + " " + test::quoted(file),
                             file, "");
    }
}

TEST(HostileInput, every_bad_hex_mesh_gets_a_clear_error)
{
    const auto files = corpus_files("hex");
    ASSERT_GE(files.size(), 8u);
    const fs::path out = test::temp_dir() / "report.json";
    for (const auto& file : files) {
        SCOPED_TRACE(file.string());
        expect_clean_failure("-q quality " + test::quoted(file) + " --json " + test::quoted(out),
                             file, out);
    }
}

TEST(HostileInput, an_output_that_cannot_be_written_fails_before_the_work)
{
    const fs::path skeleton = fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.skel";
    const fs::path missing = test::temp_dir() / "no_such_folder";
    const fs::path mesh = test::temp_dir() / "tube.mesh";
    const std::string surface_and_skeleton =
        test::quoted(good_surface) + " " + test::quoted(skeleton);
    struct Case {
        std::string arguments;
        std::string says;
    };
    const std::vector<Case> cases = {
        {"mesh " + surface_and_skeleton + " -o " + test::quoted(missing / "tube.mesh"),
         "no folder"},
        {"mesh " + surface_and_skeleton + " -o " + test::quoted(test::temp_dir() / "tube.xyz"),
         "unknown hex mesh extension"},
        {"mesh " + surface_and_skeleton + " -o " + test::quoted(mesh) + " --stats " +
             test::quoted(missing / "stats.json"),
         "no folder"},
        {"skeleton " + test::quoted(good_surface) + " -o " + test::quoted(missing / "tube.skel"),
         "no folder"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.arguments);
        // Not quiet: had the surface been read first, its line would be in the output.
        const auto result =
            test::run_command(test::quoted(SKELHEX_CLI) + " " + c.arguments + " 2>&1 >/dev/null");
        EXPECT_EQ(result.exit_code, 2) << result.output;
        EXPECT_NE(result.output.find("error: cannot write"), std::string::npos) << result.output;
        EXPECT_NE(result.output.find(c.says), std::string::npos) << result.output;
        EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1)
            << "nothing but the error expected: " << result.output;
    }
    EXPECT_FALSE(fs::exists(mesh));
    EXPECT_FALSE(fs::exists(missing));
}

TEST(HostileInput, a_skeleton_that_does_not_fit_its_surface_fails_cleanly)
{
    // block.skel belongs to another copy of the block (the data README), far smaller than
    // block_vhacd.off: every node lies outside it, node 0 by 12 % of its diagonal.
    const auto surface = test::shared_data("surfaces/block_vhacd.off");
    const auto skeleton = test::shared_data("skeletons/block.skel");
    if (!surface || !skeleton) SKELHEX_SKIP_WITHOUT("shared data not found");
    const fs::path out = test::temp_dir() / "misfit.mesh";
    const auto result = test::run_command(test::quoted(SKELHEX_CLI) + " -q mesh " +
                                          test::quoted(*surface) + " " + test::quoted(*skeleton) +
                                          " -o " + test::quoted(out) + " 2>&1 >/dev/null");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("error: "), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("79.8 times smaller than the surface's bounding box"),
              std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("same units and frame"), std::string::npos) << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(HostileInput, check_says_how_far_outside_a_skeleton_in_another_frame_lies_and_refuses_it)
{
    // SANTA's skeleton belongs to santa_in_skel_frame.obj, not santa.off (the data README).
    const auto surface = test::shared_data("surfaces/santa.off");
    const auto skeleton = test::shared_data("skeletons/santa_edited.skel");
    if (!surface || !skeleton) SKELHEX_SKIP_WITHOUT("shared data not found");
    const auto result = test::run_command(test::quoted(SKELHEX_CLI) + " -q check " +
                                          test::quoted(*surface) + " " + test::quoted(*skeleton));
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("28 nodes outside the surface (up to 27.5 % of its bounding-box "
                                 "diagonal: too far, mesh would refuse this skeleton)"),
              std::string::npos)
        << result.output;
}

}  // namespace
}  // namespace skelhex
