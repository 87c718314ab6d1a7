// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// The exit codes of the README on every path: a table of command lines, each with its code and
// the start of its one-line message, and what each leaves on disk.

#include <unistd.h>

#include <algorithm>
#include <array>
#include <utility>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

const fs::path example_surface = fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.obj";
const fs::path example_skeleton = fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.skel";

struct Case {
    std::string arguments;
    int exit_code;
    std::string message;  ///< what stderr's single line starts with (empty: no line)
    std::string output = "";  ///< a file the run must leave (0 and 4) or not (1, 2, 3)
};

void expect_case(const Case& c)
{
    SCOPED_TRACE(c.arguments);
    const test::CliResult run = test::run_cli("-q " + c.arguments);
    EXPECT_EQ(run.exit_code, c.exit_code) << run.err;
    const auto lines = test::text_lines(run.err);
    if (c.message.empty()) {
        EXPECT_TRUE(lines.empty()) << run.err;
    } else {
        ASSERT_EQ(lines.size(), 1u) << "one line expected:\n" << run.err;
        EXPECT_EQ(lines[0].rfind(c.message, 0), 0u) << lines[0];
        EXPECT_LT(lines[0].size(), 600u) << lines[0];
    }
    if (!c.output.empty()) {
        const bool written = c.exit_code == 0 || c.exit_code == 4;
        EXPECT_EQ(fs::exists(c.output), written) << c.output;
        fs::remove(c.output);
    }
}

TEST(CliContract, every_path_ends_with_the_readmes_exit_code_and_a_one_line_message)
{
    const fs::path dir = test::temp_dir();
    const std::string surface = test::quoted(example_surface);
    const std::string skeleton = test::quoted(example_skeleton);
    const std::string out = (dir / "out.mesh").string();
    const std::string o = " -o " + test::quoted(out);
    const fs::path missing = dir / "missing.obj";
    const fs::path folder = dir / "folder.obj";
    fs::create_directories(folder);
    const fs::path through_file = example_surface / "inner.obj";  // a path through a file
    const fs::path dangling = dir / "dangling.skel";
    fs::create_symlink(dir / "nowhere.skel", dangling);
    const std::string error = "skelhex: error: ";
    auto cannot_read = [&](const fs::path& p) { return error + p.string() + ": cannot read: "; };

    std::vector<Case> cases = {
        // Usage: exit 1, CLI11's message on one line.
        {"", 1, error},
        {"mesh", 1, error},
        {"mesh" + o, 1, error + "SURFACE (or --from-skeleton SKELETON) is required"},
        {"mesh --from-skeleton " + skeleton + " " + surface + o, 1, error + "--from-skeleton: takes the place of SURFACE"},
        {"mesh " + surface + o + " --surface-out " + test::quoted(dir / "s.obj"), 1, error + "--surface-out: needs --from-skeleton"},
        {"mesh " + surface + o + " --open-ends", 1, error + "--open-ends: needs --from-skeleton"},
        {"mesh " + surface, 1, error + "--output is required"},
        {"quality --no-such-flag " + surface, 1, error},
        {"mesh " + surface + o + " --samples 0", 1, error + "--samples: Value 0 not in range 1 to"},
        {"mesh " + surface + o + " --threads -1", 1, error + "--threads: Value -1 not in range"},
        {"mesh " + surface + o + " --level 9", 1, error + "--level: Value 9 not in range"},
        {"mesh " + surface + o + " --min-sj 2", 1, error + "--min-sj: Value 2 not in range"},
        {"mesh " + surface + o + " --max-distance 5cm", 1, error + "--max-distance: '5cm' is not a distance"},
        {"mesh " + surface + o + " --max-distance -1", 1, error + "--max-distance: '-1' is not a distance"},
        {"mesh " + surface + o + " --max-hexes 0", 1, error + "--max-hexes: Value 0 not in range"},
        {"mesh " + surface + o + " --hexes 0", 1, error + "--hexes: Value 0 not in range"},
        {"mesh " + surface + o + " --hexes 5000 -l 3", 1, error + "--level excludes --hexes"},
        {"mesh " + surface + o + " --size 0", 1, error + "--size: '0' is not a size"},
        {"mesh " + surface + o + " --size 1cm", 1, error + "--size: '1cm' is not a size"},
        {"mesh " + surface + o + " --size 1% --hexes 5000", 1, error + "--hexes excludes --size"},
        {"mesh " + surface + o + " --layers -1", 1, error + "--layers: Value -1 not in range"},
        {"mesh " + surface + o + " --first-layer 2%", 1, error + "--first-layer requires --layers"},
        {"mesh " + surface + o + " --layers 3 --first-layer 0", 1, error + "--first-layer: '0' is not a thickness"},
        {"mesh " + surface + o + " --layers 3 --first-layer 2mm", 1, error + "--first-layer: '2mm' is not a thickness"},
        {"mesh " + surface + o + " --layers 3 --layer-growth 9", 1, error + "--layer-growth: Value 9 not in range"},
        {"mesh " + surface + o + " --layers 10 --first-layer 10% --layer-growth 1.5", 1,
         error + "--layers: the 10 boundary layers would be 11.3 times the local radius deep"},
        {"mesh " + surface + " " + skeleton + o + " --layers 4 --first-layer 1", 2,
         error + example_skeleton.string() + ": the 4 boundary layers would be 5.37 deep, as deep as the skeleton's largest radius", out},
        {"quality " + surface + " --samples 0", 1, error + "--samples: Value 0 not in range 1 to"},
        // Inputs that cannot be read: exit 2, naming the file.
        {"mesh " + test::quoted(missing) + o, 2, cannot_read(missing) + "no such file", out},
        {"mesh " + test::quoted(folder) + o, 2, cannot_read(folder) + "is a directory", out},
        {"mesh " + test::quoted(through_file) + o, 2, cannot_read(through_file), out},
        {"mesh " + surface + " " + test::quoted(missing) + o, 2, cannot_read(missing), out},
        {"mesh " + surface + " " + test::quoted(dangling) + o, 2, cannot_read(dangling) + "no such file", out},
        {"mesh " + surface + " " + test::quoted(folder) + o, 2, cannot_read(folder) + "is a directory", out},
        {"skeleton " + test::quoted(folder) + " -o " + test::quoted(dir / "s.skel"), 2, cannot_read(folder)},
        {"quality " + test::quoted(missing), 2, cannot_read(missing) + "no such file"},
        {"quality " + test::quoted(folder), 2, cannot_read(folder) + "is a directory"},
        {"check " + test::quoted(missing), 2, cannot_read(missing) + "no such file"},
        {"check " + surface + " " + test::quoted(folder), 2, cannot_read(folder) + "is a directory"},
        {"check " + surface + " " + test::quoted(dangling), 2, cannot_read(dangling)},
        // Outputs that cannot be written, found before the work.
        {"mesh " + surface + " -o " + test::quoted(dir / "out.xyz"), 2, error + "cannot write"},
        {"mesh " + surface + " -o " + test::quoted(dir / "no" / "out.mesh"), 2, error + "cannot write"},
        {"mesh " + surface + o + " --binary", 2, error + "cannot write " + out + ": .mesh is a text format", out},
        {"mesh " + surface + o + " --boundary-out " + test::quoted(dir / "skin.stl"), 2,
         error + "cannot write " + (dir / "skin.stl").string() + ": unknown boundary extension", out},
        {"mesh " + surface + o + " --ascii --binary", 1, error + "--ascii excludes --binary"},
        {"quality " + surface + " -o " + test::quoted(dir / "q.inp") + " --binary", 2,
         error + "cannot write " + (dir / "q.inp").string() + ": .inp is a text format"},
        // The resource guard stops after gridding.
        {"mesh --from-skeleton " + skeleton + o + " --surface-out " + test::quoted(dir / "s.xyz"), 2,
         error + (dir / "s.xyz").string() + ": cannot write surface format '.xyz'", out},
        {"mesh --from-skeleton " + test::quoted(dir / "missing.swc") + o, 2, cannot_read(dir / "missing.swc"), out},
        {"mesh --from-skeleton " + skeleton + o + " --surface-out " + test::quoted(dir / "tubes.obj") + " --max-hexes 10", 2,
         error + example_skeleton.string() + ": the mesh would have ", (dir / "tubes.obj").string()},
        {"mesh " + surface + " " + skeleton + o + " --max-hexes 10", 2,
         error + example_surface.string() + ": the mesh would have ", out},
        {"mesh " + surface + " " + skeleton + o + " --hexes 100000 --max-hexes 50000", 2,
         error + example_surface.string() + ": the mesh would have ", out},
        // Success, and the gates that write the mesh but exit 4.
        {"mesh " + surface + " " + skeleton + o, 0, "", out},
        {"mesh " + surface + " " + skeleton + o + " --max-distance 0.0001% --max-hexes 20000", 4,
         error + out + " was written, but its Hausdorff distance to the surface", out},
        {"check " + surface + " " + skeleton, 0, ""},
        {"--version", 0, ""},
    };
    if (geteuid() != 0) {
        const fs::path unreadable = dir / "unreadable.obj";
        std::ofstream(unreadable) << "v 0 0 0\n";
        fs::permissions(unreadable, fs::perms::none);
        cases.push_back({"check " + test::quoted(unreadable), 2, cannot_read(unreadable)});
    }
    for (const Case& c : cases) expect_case(c);
}

TEST(CliContract, the_summary_says_valid_only_within_the_distance)
{
    const fs::path dir = test::temp_dir();
    const fs::path out = dir / "out.mesh";
    const std::string files = test::quoted(example_surface) + " " + test::quoted(example_skeleton);
    const test::CliResult near = test::run_cli("-q mesh " + files + " -o " + test::quoted(out));
    ASSERT_EQ(near.exit_code, 0) << near.err;
    ASSERT_FALSE(test::text_lines(near.out).empty());
    EXPECT_EQ(test::text_lines(near.out).back(), "valid");
    const test::CliResult far =
        test::run_cli("-q mesh " + files + " -o " + test::quoted(out) + " --max-distance 0.00001 --max-hexes 20000");
    ASSERT_EQ(far.exit_code, 4) << far.err;
    EXPECT_EQ(test::text_lines(far.out).back().rfind("INVALID: too far from the surface", 0), 0u)
        << far.out;
    EXPECT_NE(far.err.find("above --max-distance 0.00001"), std::string::npos) << far.err;
}

/// A unit cube, n x n quads a face, each split in two triangles, outward.
std::string cube_obj(int n)
{
    std::string text;
    std::map<std::array<int, 3>, int> index;  // grid point -> OBJ index
    auto point = [&](const std::array<int, 3>& g) {
        const auto [it, is_new] = index.emplace(g, static_cast<int>(index.size()) + 1);
        if (is_new) {
            text += "v " + std::to_string(static_cast<double>(g[0]) / n) + " " +
                    std::to_string(static_cast<double>(g[1]) / n) + " " +
                    std::to_string(static_cast<double>(g[2]) / n) + "\n";
        }
        return it->second;
    };
    std::string faces;
    for (int axis = 0; axis < 3; ++axis) {
        for (const int side : {0, n}) {
            for (int i = 0; i < n; ++i) {
                for (int j = 0; j < n; ++j) {
                    const std::array<std::array<int, 2>, 4> uv = {{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
                    std::array<int, 4> quad{};
                    for (int k = 0; k < 4; ++k) {
                        std::array<int, 3> g{};
                        g[axis] = side;
                        g[(axis + 1) % 3] = uv[k][0];
                        g[(axis + 2) % 3] = uv[k][1];
                        quad[k] = point(g);
                    }
                    if (side == 0) std::swap(quad[1], quad[3]);
                    faces += "f " + std::to_string(quad[0]) + " " + std::to_string(quad[1]) + " " +
                             std::to_string(quad[2]) + "\nf " + std::to_string(quad[0]) + " " +
                             std::to_string(quad[2]) + " " + std::to_string(quad[3]) + "\n";
                }
            }
        }
    }
    return text + faces;
}

// A tubular method on a cube: the mesh is valid but far from the corners, which the distance
// gate tells (exit code 4, the mesh written) instead of a silent "valid".
TEST(CliContract, a_cube_is_meshed_but_fails_the_distance_gate)
{
    const fs::path dir = test::temp_dir();
    const fs::path surface = dir / "cube.obj";
    std::ofstream(surface) << cube_obj(8);
    const fs::path out = dir / "cube.mesh";
    const test::CliResult run =
        test::run_cli("-q mesh " + test::quoted(surface) + " -o " + test::quoted(out));
    EXPECT_EQ(run.exit_code, 4) << run.err;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_NE(run.err.find("is above --max-distance 5%"), std::string::npos) << run.err;
    ASSERT_FALSE(test::text_lines(run.out).empty());
    EXPECT_NE(test::text_lines(run.out).back(), "valid");
}

TEST(CliContract, the_min_sj_gate_counts_the_hexes_at_or_below_it_and_passes_below_the_minimum)
{
    const fs::path dir = test::temp_dir();
    const fs::path out = dir / "out.mesh";
    const test::CliResult run =
        test::run_cli("-q mesh " + test::quoted(example_surface) + " " +
                      test::quoted(example_skeleton) + " -o " + test::quoted(out) + " --min-sj 0.8");
    ASSERT_EQ(run.exit_code, 4) << run.err;
    const std::vector<double> sj = scaled_jacobians(read_hex_mesh(out));
    const auto n_at_or_below = std::count_if(sj.begin(), sj.end(), [](double q) { return q <= 0.8; });
    ASSERT_GT(n_at_or_below, 0);
    const std::string expected = out.string() + " was written, but " + std::to_string(n_at_or_below) +
                                 " hexes have scaled Jacobian <= 0.800";
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;

    // Below the mesh's minimum the gate passes.
    const double min_sj = *std::min_element(sj.begin(), sj.end());
    ASSERT_GT(min_sj, 0.5);
    fs::remove(out);
    const test::CliResult below =
        test::run_cli("-q mesh " + test::quoted(example_surface) + " " +
                      test::quoted(example_skeleton) + " -o " + test::quoted(out) + " --min-sj 0.5");
    EXPECT_EQ(below.exit_code, 0) << below.err;
    EXPECT_TRUE(fs::exists(out));
}

}  // namespace
}  // namespace skelhex
