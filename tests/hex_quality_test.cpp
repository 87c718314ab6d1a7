// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/quality/hex_quality.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/quality/quality_report.h"
#include <nlohmann/json.hpp>

namespace skelhex {
namespace {

std::array<Vec3, 8> unit_cube()
{
    return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
            Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
}

TEST(HexQuality, unit_cube_has_scaled_jacobian_one)
{
    const HexJacobian j = scaled_jacobian(unit_cube());
    EXPECT_DOUBLE_EQ(j.scaled, 1.0);
    EXPECT_FALSE(j.is_degenerate);
}

TEST(HexQuality, sheared_hex_has_scaled_jacobian_sine_of_angle)
{
    const double angle = std::numbers::pi / 5;
    std::array<Vec3, 8> p = unit_cube();
    for (int i : {3, 2, 7, 6}) p[i] += Vec3(std::cos(angle), std::sin(angle) - 1, 0);
    EXPECT_NEAR(scaled_jacobian(p).scaled, std::sin(angle), 1e-14);
}

TEST(HexQuality, mirrored_hex_is_inverted)
{
    std::array<Vec3, 8> p = unit_cube();
    for (Vec3& q : p) q.x() = -q.x();
    EXPECT_DOUBLE_EQ(scaled_jacobian(p).scaled, -1.0);
}

TEST(HexQuality, collapsed_hex_is_degenerate_with_zero_jacobian)
{
    std::array<Vec3, 8> p = unit_cube();
    p[1] = p[0];
    const HexJacobian j = scaled_jacobian(p);
    EXPECT_TRUE(j.is_degenerate);
    EXPECT_EQ(j.scaled, 0.0);
}

TEST(HexQuality, an_edge_is_null_below_verdicts_threshold_on_the_bbox_diagonal)
{
    // The threshold is 2.22e-15 times the squared diagonal (3 for the unit cube): an edge of
    // 5e-8 is null, one of 2e-7 is not, though both are far shorter than the others.
    for (const auto& [length, is_null] : {std::pair{5e-8, true}, std::pair{2e-7, false}}) {
        std::array<Vec3, 8> p = unit_cube();
        p[1] = Vec3(length, 0, 0);
        const HexJacobian j = scaled_jacobian(p);
        EXPECT_EQ(j.is_degenerate, is_null) << length;
        EXPECT_EQ(j.scaled == 0.0, is_null) << length;
    }
}

TEST(HexQuality, non_finite_corner_gives_zero)
{
    std::array<Vec3, 8> p = unit_cube();
    p[5].y() = std::nan("");
    EXPECT_EQ(scaled_jacobian(p).scaled, 0.0);
    p[5].y() = INFINITY;
    EXPECT_EQ(scaled_jacobian(p).scaled, 0.0);
}

TEST(HexQuality, split_into_two_frame_sets_gives_the_same_bits)
{
    std::mt19937_64 generator(7);
    std::uniform_real_distribution<double> offset(-0.45, 0.45);
    std::uniform_int_distribution<unsigned> mask(0, all_frames);
    for (int trial = 0; trial < 2000; ++trial) {
        std::array<Vec3, 8> p = unit_cube();
        for (Vec3& q : p) q += Vec3(offset(generator), offset(generator), offset(generator));
        if (trial % 10 == 0) p[trial % 8] = p[(trial + 1) % 8];  // collapsed: degenerate
        const unsigned frames = mask(generator);
        const HexJacobian whole = scaled_jacobian(p);
        const HexJacobian split =
            scaled_jacobian(p, frames, frames_bound(p, all_frames & ~frames));
        ASSERT_EQ(std::bit_cast<std::uint64_t>(split.scaled),
                  std::bit_cast<std::uint64_t>(whole.scaled)) << trial;
        ASSERT_EQ(split.is_degenerate, whole.is_degenerate) << trial;
    }
}

TEST(QualityReport, grid_is_conforming_closed_genus_zero)
{
    const QualityReport r = evaluate_quality(test::hex_grid(3, 4, 5));
    EXPECT_EQ(r.n_hexes, 60);
    EXPECT_DOUBLE_EQ(r.min_sj, 1.0);
    EXPECT_EQ(r.n_inverted, 0);
    EXPECT_EQ(r.sj_histogram[10], 60);
    EXPECT_TRUE(r.is_conforming());
    EXPECT_EQ(r.n_components, 1);
    // Interior faces of an a*b*c grid: (a-1)bc + a(b-1)c + ab(c-1).
    EXPECT_EQ(r.n_interior_faces, 2 * 4 * 5 + 3 * 3 * 5 + 3 * 4 * 4);
    EXPECT_EQ(r.boundary.n_quads, 2 * (3 * 4 + 4 * 5 + 3 * 5));
    EXPECT_TRUE(r.boundary.is_closed_manifold());
    EXPECT_EQ(r.boundary.euler, 2);
    EXPECT_EQ(r.boundary.genus, 0);
    EXPECT_TRUE(r.irregular_interior_valence.empty());
    // Boundary edges on the 12 box edges have valence 1.
    EXPECT_EQ(r.irregular_boundary_valence.at(1), 4 * (3 + 4 + 5));
    EXPECT_TRUE(r.is_valid());
}

TEST(QualityReport, edges_and_edge_ratio_see_what_the_scaled_jacobian_does_not)
{
    // A 2 x 1 x 1 grid stretched to boxes of 1 x 1 x 4: every hex has SJ 1 and edge ratio 4.
    HexMesh mesh = test::hex_grid(2, 1, 1);
    for (Vec3& p : mesh.points) p.z() *= 4;
    QualityReport r = evaluate_quality(mesh);
    EXPECT_DOUBLE_EQ(r.min_sj, 1.0);
    EXPECT_DOUBLE_EQ(r.min_edge, 1.0);
    EXPECT_DOUBLE_EQ(r.max_edge, 4.0);
    EXPECT_DOUBLE_EQ(r.mean_edge, (8 * 1.0 + 4 * 4.0) / 12);
    EXPECT_DOUBLE_EQ(r.max_edge_ratio, 4.0);
    // One edge shortened to a hundredth of the others': the hex stays valid, the ratio shows it.
    mesh = test::hex_grid(1, 1, 1);
    mesh.points[mesh.hexes[0][1]] = mesh.points[mesh.hexes[0][0]] + Vec3(0.01, 0, 0);
    r = evaluate_quality(mesh);
    EXPECT_GT(r.min_sj, 0);
    EXPECT_NEAR(r.min_edge, 0.01, 1e-12);
    EXPECT_GT(r.max_edge_ratio, 99);
}

TEST(QualityReport, ring_has_genus_one)
{
    const QualityReport r = evaluate_quality(test::hex_ring(12));
    EXPECT_EQ(r.n_hexes, 48);
    EXPECT_GT(r.min_sj, 0.9);
    EXPECT_TRUE(r.is_conforming());
    EXPECT_TRUE(r.boundary.is_closed_manifold());
    EXPECT_EQ(r.boundary.euler, 0);
    EXPECT_EQ(r.boundary.genus, 1);
}

TEST(QualityReport, mirrored_neighbour_is_misoriented)
{
    HexMesh mesh = test::hex_grid(2, 1, 1);
    auto& h = mesh.hexes[1];
    h = {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
    const QualityReport r = evaluate_quality(mesh);
    EXPECT_EQ(r.n_misoriented_face_pairs, 1);
    EXPECT_FALSE(r.is_conforming());
    EXPECT_EQ(r.n_inverted, 1);
}

TEST(QualityReport, removed_hex_leaves_a_cavity_that_stays_closed)
{
    HexMesh mesh = test::hex_grid(3, 3, 3);
    mesh.hexes.erase(mesh.hexes.begin() + 13);  // the centre
    const QualityReport r = evaluate_quality(mesh);
    EXPECT_TRUE(r.boundary.is_closed_manifold());
    EXPECT_EQ(r.boundary.n_components, 2);
    EXPECT_EQ(r.boundary.euler, 4);
    EXPECT_EQ(r.boundary.genus, 0);
}

TEST(QualityReport, two_cubes_sharing_an_edge_have_nonmanifold_boundary)
{
    HexMesh mesh = test::hex_grid(2, 2, 1);
    mesh.hexes.erase(mesh.hexes.begin() + 2);  // keep hexes 0 and 3, diagonal neighbours
    mesh.hexes.erase(mesh.hexes.begin() + 1);
    const QualityReport r = evaluate_quality(mesh);
    EXPECT_EQ(r.n_components, 2);
    EXPECT_EQ(r.boundary.n_nonmanifold_edges, 1);
    EXPECT_FALSE(r.boundary.is_closed_manifold());
}

// --- agreement with ../shared/tools/hexcheck -------------------------------------------------

nlohmann::json run_hexcheck(const std::filesystem::path& mesh, const std::string& extra = "")
{
    const auto tool = test::hexcheck();
    const auto result = test::run_command(test::quoted(*tool) + " " + test::quoted(mesh) +
                                          " -q --json - " + extra);
    EXPECT_NE(result.exit_code, 2) << "hexcheck could not read " << mesh;
    return nlohmann::json::parse(result.output);
}

std::vector<double> read_numbers(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::vector<double> values;
    std::string token;
    while (in >> token) values.push_back(std::stod(token));
    return values;
}

TEST(QualityReport, agrees_with_hexcheck_on_random_distorted_hexes)
{
    if (!test::hexcheck()) SKELHEX_SKIP_WITHOUT("hexcheck or python3-numpy not available");
    HexMesh mesh;
    std::mt19937_64 random(7);
    auto uniform = [&] { return static_cast<double>(random() >> 11) * 0x1.0p-53 * 2 - 1; };
    for (int h = 0; h < 3000; ++h) {
        const double amount = 0.05 + 0.6 * (h % 10) / 10.0;
        const Vec3 offset(100.0 * h, 0, 0);
        std::array<int, 8> hex;
        const auto cube = unit_cube();
        for (int i = 0; i < 8; ++i) {
            hex[i] = static_cast<int>(mesh.points.size());
            mesh.points.push_back(offset + cube[i] +
                                  amount * Vec3(uniform(), uniform(), uniform()));
        }
        mesh.hexes.push_back(hex);
    }
    const auto dir = test::temp_dir();
    write_hex_mesh(dir / "random.mesh", mesh);
    const auto tool = test::hexcheck();
    const auto result =
        test::run_command(test::quoted(*tool) + " " + test::quoted(dir / "random.mesh") +
                          " -q --sj-out " + test::quoted(dir / "sj.txt"));
    ASSERT_NE(result.exit_code, 2);
    const HexMesh read = read_hex_mesh(dir / "random.mesh");
    const std::vector<double> ours = scaled_jacobians(read);
    const std::vector<double> theirs = read_numbers(dir / "sj.txt");
    ASSERT_EQ(ours.size(), theirs.size());
    int n_inverted = 0;
    for (size_t h = 0; h < ours.size(); ++h) {
        EXPECT_NEAR(ours[h], theirs[h], 1e-12) << "hex " << h;
        n_inverted += ours[h] <= 0;
    }
    EXPECT_GT(n_inverted, 10) << "the sample should contain inverted hexes";
}

class ReferenceMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceMesh, quality_agrees_with_hexcheck)
{
    const auto path = test::shared_data("reference_hex/" + GetParam());
    if (!path) SKELHEX_SKIP_WITHOUT("shared data not found: reference_hex/" << GetParam());
    if (!test::hexcheck()) SKELHEX_SKIP_WITHOUT("hexcheck or python3-numpy not available");
    const QualityReport ours = evaluate_quality(read_hex_mesh(*path));
    const nlohmann::json theirs = run_hexcheck(*path);
    const auto& sj = theirs["scaled_jacobian"];
    EXPECT_NEAR(ours.min_sj, sj["min"].get<double>(), 1e-9);
    EXPECT_NEAR(ours.mean_sj, sj["mean"].get<double>(), 1e-9);
    EXPECT_EQ(ours.n_inverted, sj["inverted"].get<int>());
    const auto& edges = theirs["mesh"]["edge_length"];
    EXPECT_NEAR(ours.min_edge, edges["min"].get<double>(), 1e-12 * ours.max_edge);
    EXPECT_NEAR(ours.mean_edge, edges["mean"].get<double>(), 1e-9 * ours.mean_edge);
    EXPECT_NEAR(ours.max_edge, edges["max"].get<double>(), 1e-12 * ours.max_edge);
    const auto& histogram = sj["histogram"];
    EXPECT_EQ(ours.sj_histogram[0], histogram["<=0"].get<int>());
    EXPECT_EQ(ours.sj_histogram[10], histogram["0.9-1.0"].get<int>());
    const auto& topology = theirs["topology"];
    EXPECT_EQ(ours.boundary.genus, topology["boundary"]["genus"].get<double>());
    EXPECT_EQ(ours.boundary.euler, topology["boundary"]["euler"].get<int>());
    EXPECT_EQ(ours.boundary.n_quads, topology["boundary"]["quads"].get<int>());
    EXPECT_EQ(ours.n_interior_faces, topology["interior_faces"].get<int>());
    EXPECT_EQ(ours.n_components, topology["components"].get<int>());
    EXPECT_EQ(ours.boundary.is_closed_manifold(),
              topology["boundary"]["open_edges"].get<int>() == 0 &&
                  topology["boundary"]["nonmanifold_edges"].get<int>() == 0 &&
                  topology["boundary"]["nonmanifold_vertices"].get<int>() == 0);
    int n_irregular = 0;
    for (const auto& [valence, count] : ours.irregular_interior_valence) n_irregular += count;
    EXPECT_EQ(n_irregular, topology["irregular_interior_edges"].get<int>());
    for (const auto& [valence, count] : topology["irregular_interior_valence"].items()) {
        EXPECT_EQ(ours.irregular_interior_valence.at(std::stoi(valence)), count.get<int>());
    }
}

INSTANTIATE_TEST_SUITE_P(SharedData,
                         ReferenceMesh,
                         ::testing::Values("lmps16/armadillo.mesh",
                                           "lmps16/big_buddy.mesh",
                                           "lmps16/block.mesh",
                                           "lmps16/cactus.mesh",
                                           "lmps16/clef.mesh",
                                           "lmps16/dinopet.mesh",
                                           "lmps16/dinopet_graded.mesh",
                                           "lmps16/dinosaur.mesh",
                                           "lmps16/dinosaur_graded.mesh",
                                           "lmps16/rockerarm.mesh",
                                           "lmps16/santa.mesh",
                                           "competitors/armadillo_livesu15.mesh",
                                           "competitors/block_livesu15.mesh",
                                           "competitors/rockerarm_fang16.mesh",
                                           "competitors/rockerarm_fu16.mesh",
                                           "competitors/rockerarm_gao16.mesh",
                                           "competitors/rockerarm_huang14.mesh",
                                           "competitors/rockerarm_li12.mesh"),
                         [](const auto& param_info) {
                             const std::string& path = param_info.param;
                             const size_t begin = path.find('/') + 1;
                             return path.substr(begin, path.find('.', begin) - begin);
                         });

}  // namespace
}  // namespace skelhex
