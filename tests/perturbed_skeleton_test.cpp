// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// mesh on randomly perturbed skeletons of small models: every run ends with exit code 0, 2, 3
// or 4 and a message of one line, never by a signal, and leaves the mesh only when it says so.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

double extent(const Skeleton& s)
{
    Vec3 lo = s.points[0], hi = s.points[0];
    for (const Vec3& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    return (hi - lo).norm();
}

std::vector<int> some_nodes(const Skeleton& s, double fraction, std::mt19937& rng)
{
    std::vector<int> nodes(s.points.size());
    for (std::size_t v = 0; v < nodes.size(); ++v) nodes[v] = static_cast<int>(v);
    std::shuffle(nodes.begin(), nodes.end(), rng);
    nodes.resize(std::max<std::size_t>(1, static_cast<std::size_t>(fraction * nodes.size())));
    return nodes;
}

Vec3 random_direction(std::mt19937& rng)
{
    std::normal_distribution<double> normal;
    const Vec3 d(normal(rng), normal(rng), normal(rng));
    return d.norm() > 0 ? Vec3(d.normalized()) : Vec3::UnitX();
}

/// A quarter of the nodes moved by 1.5 times their radius and up to 6 % of the skeleton's extent
/// in a random direction: out of the surface, some farther than mesh moves back.
Skeleton moved_out(Skeleton s, std::mt19937& rng)
{
    std::uniform_real_distribution<double> far(0, 0.06 * extent(s));
    for (const int v : some_nodes(s, 0.25, rng))
        s.points[v] += (1.5 * s.radii[v] + far(rng)) * random_direction(rng);
    return s;
}

/// Half the radii scaled by one factor between 0.01 and 100.
Skeleton radii_scaled(Skeleton s, std::mt19937& rng)
{
    std::uniform_real_distribution<double> exponent(-2, 2);
    const double factor = std::pow(10.0, exponent(rng));
    for (const int v : some_nodes(s, 0.5, rng)) s.radii[v] *= factor;
    return s;
}

/// Every radius scaled by 0.01 or by 100.
Skeleton all_radii_scaled(Skeleton s, std::mt19937& rng)
{
    const double factor = std::bernoulli_distribution(0.5)(rng) ? 0.01 : 100;
    for (double& r : s.radii) r *= factor;
    return s;
}

/// A third of the radii zero, a third negative.
Skeleton zero_and_negative_radii(Skeleton s, std::mt19937& rng)
{
    const std::vector<int> nodes = some_nodes(s, 2.0 / 3, rng);
    for (std::size_t k = 0; k < nodes.size(); ++k) s.radii[nodes[k]] = k % 2 ? -s.radii[nodes[k]] : 0;
    return s;
}

/// A node copied in place onto a quarter of the edges, between its two ends.
Skeleton duplicated_nodes(Skeleton s, std::mt19937& rng)
{
    std::vector<int> edges(s.edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) edges[e] = static_cast<int>(e);
    std::shuffle(edges.begin(), edges.end(), rng);
    edges.resize(std::max<std::size_t>(1, edges.size() / 4));
    for (const int e : edges) {
        const auto [a, b] = s.edges[e];
        const int copy = static_cast<int>(s.points.size());
        s.points.push_back(s.points[a]);
        s.radii.push_back(s.radii[a]);
        s.edges[e] = {a, copy};
        s.edges.push_back({copy, b});
    }
    return s;
}

/// A fifth of the inner arc nodes put back beyond a neighbour, so that the arc folds on itself.
Skeleton folded_arcs(Skeleton s, std::mt19937& rng)
{
    const std::vector<std::vector<int>> around = skeleton_adjacency(s);
    std::uniform_real_distribution<double> beyond(1, 2.5);
    for (const int v : some_nodes(s, 0.2, rng)) {
        if (around[v].size() != 2) continue;
        const Vec3 a = s.points[around[v][0]], b = s.points[around[v][1]];
        s.points[v] = a + beyond(rng) * (a - b);
    }
    return s;
}

struct Perturbation {
    const char* name;
    std::function<Skeleton(Skeleton, std::mt19937&)> apply;
};

const std::vector<Perturbation> perturbations = {
    {"moved out", moved_out},
    {"radii scaled", radii_scaled},
    {"all radii scaled", all_radii_scaled},
    {"zero and negative radii", zero_and_negative_radii},
    {"duplicated nodes", duplicated_nodes},
    {"folded arcs", folded_arcs},
};

struct Model {
    fs::path surface;
    fs::path skeleton;
};

std::vector<Model> small_models()
{
    std::vector<Model> models = {{fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.obj",
                                  fs::path(SKELHEX_SOURCE_DIR) / "examples" / "bent_tube.skel"}};
    const auto star_surface = test::shared_data("synthetic/star3.obj");
    const auto star_skeleton = test::shared_data("synthetic/star3.skel");
    if (star_surface && star_skeleton) models.push_back({*star_surface, *star_skeleton});
    return models;
}

std::vector<fs::path> files_in(const fs::path& dir)
{
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) files.push_back(entry.path().filename());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(PerturbedSkeleton, mesh_ends_with_an_exit_code_and_leaves_output_only_when_it_says_so)
{
    const fs::path dir = test::temp_dir();
    const fs::path out = dir / "out.mesh";
    int n_runs = 0;
    std::vector<int> n_by_code(5, 0);
    for (const Model& model : small_models()) {
        const Skeleton skeleton = read_skeleton(model.skeleton).skeleton;
        for (std::size_t k = 0; k < perturbations.size(); ++k) {
            std::mt19937 rng(static_cast<std::uint32_t>(1000 * n_runs + 17));
            const Skeleton perturbed = perturbations[k].apply(skeleton, rng);
            const fs::path file = dir / "perturbed.skel";
            write_skeleton(file, perturbed);
            // Every other run estimates the radii instead, as --recompute-radii does.
            const bool recompute = n_runs % 2 == 1;
            const std::string arguments = "-q mesh " + test::quoted(model.surface) + " " +
                                          test::quoted(file) + " -o " + test::quoted(out) +
                                          (recompute ? " --recompute-radii" : "");
            SCOPED_TRACE(model.skeleton.filename().string() + ", " + perturbations[k].name +
                         (recompute ? ", radii recomputed" : ""));
            const test::CliResult run = test::run_cli(arguments);
            ++n_runs;
            const int code = run.exit_code;
            ASSERT_TRUE(code == 0 || code == 2 || code == 3 || code == 4)
                << "exit code " << code << " (-1: a signal)\n" << run.err;
            ++n_by_code[code];
            const auto lines = test::text_lines(run.err);
            if (code == 0) {
                EXPECT_TRUE(lines.empty()) << run.err;
            } else {
                ASSERT_EQ(lines.size(), 1u) << run.err;
                EXPECT_EQ(lines[0].rfind("skelhex: error: ", 0), 0u) << lines[0];
            }
            const bool written = code == 0 || code == 4;
            EXPECT_EQ(fs::exists(out), written);
            fs::remove(out);
            EXPECT_EQ(files_in(dir), std::vector<fs::path>{"perturbed.skel"})
                << "temporary files left behind";
        }
    }
    // The perturbations are strong enough to be refused sometimes, and mild enough to be meshed
    // sometimes: the test sees both paths.
    EXPECT_GT(n_by_code[2], 0);
    EXPECT_GT(n_by_code[0] + n_by_code[4], 0);
}

}  // namespace
}  // namespace skelhex
