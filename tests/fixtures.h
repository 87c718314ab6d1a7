// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/tri_mesh.h"

/// Skips the running test for want of something it needs (the shared data, the checker), with
/// `message`; fails it instead when the environment variable CI is set, so that nothing fades
/// quietly there. A statement: `if (!path) SKELHEX_SKIP_WITHOUT("not found: " << *path);`.
#define SKELHEX_SKIP_WITHOUT(message)                                                  \
    do {                                                                                \
        if (std::getenv("CI")) FAIL() << message << " (required when CI is set)";      \
        GTEST_SKIP() << message;                                                        \
    } while (false)

namespace skelhex::test {

/// The example the repository ships (examples/bent_tube.*): its repaired surface and skeleton.
struct Example {
    TriMesh surface;
    Skeleton skeleton;
};
Example bent_tube();

/// A solid of revolution about the z axis: radius(z) for z in [0, length], closed by two
/// half-spheres, as a surface of `n_around` points a ring and rings 0.02 apart; its skeleton is
/// the axis, nodes 0.1 apart with radius(z).
Example revolved(const std::function<double(double)>& radius, double length, int n_around = 64);

/// A limb that ends in a head: radius 1 to z = 2.5, tapering to a neck of radius 0.45 (a cone:
/// the section's area drops by 4.9), the neck to z = 5, then widening to a head whose section is
/// `regrowth` times the neck's, as long as two head radii (but at least 1).
Example head_on_neck(double regrowth);

/// nx * ny * nz unit cubes.
HexMesh hex_grid(int nx, int ny, int nz);

/// A closed ring of n_around * 2 * 2 hexes around the z axis: a solid torus of square section.
HexMesh hex_ring(int n_around);

/// Every point moved by a seeded uniform offset in [-amount, amount]^3.
HexMesh jittered(const HexMesh& mesh, double amount, std::uint64_t seed);

/// `mesh` (points on the unit sphere) with every triangle split into 4, `levels` times, the new
/// points pushed onto the unit sphere. Orientation is kept.
TriMesh subdivided_on_unit_sphere(TriMesh mesh, int levels);

/// A unit sphere from a subdivided octahedron (8 * 4^levels triangles), outward.
TriMesh octahedron_sphere(int levels);

/// Appends an arm of n_nodes nodes to node `from` along dir: the first 1.5 r_from away, node
/// k + 1 radius(k) after node k, radius(k) at node k. Returns the leaf.
int add_graded_arm(Skeleton& s, int from, const Vec3& dir, int n_nodes,
                   const std::function<double(int)>& radius);

/// A fresh empty directory under the system temp dir, named after the running test.
std::filesystem::path temp_dir();

/// Records a test failure when the environment variable CI is set, where a test may not skip
/// for want of `what` (the shared data, the checker); elsewhere the caller skips.
void missing_requirement(const std::string& what);

/// Path of a file of ../shared/data, or nothing when it is absent (a failure when CI is set).
std::optional<std::filesystem::path> shared_data(const std::string& relative);

/// Path of hexcheck when it and python3 with numpy can run here, or nothing (a failure when CI
/// is set).
std::optional<std::filesystem::path> hexcheck();

/// Runs a shell command; returns its exit code and stdout.
struct CommandResult {
    int exit_code = -1;
    std::string output;
};
CommandResult run_command(const std::string& command);

/// Runs the skelhex command line with `arguments` (shell words); returns its exit code (-1 when
/// a signal ended it), stdout and stderr apart.
struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};
CliResult run_cli(const std::string& arguments);

/// The lines of a text, without their newlines.
std::vector<std::string> text_lines(const std::string& text);

/// A path as one shell word, in single quotes.
std::string quoted(const std::filesystem::path& path);

}  // namespace skelhex::test
