// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/assignment.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/build_junction_block.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/prepare_skeleton.h"
#include "skelhex/stages/pillow.h"
#include "skelhex/stages/refine_structure.h"

namespace skelhex {
namespace {

// An arm of nodes from `from` along dir, spaced about one radius, the first clear of the
// junction sphere, as the resampled skeleton of the skeleton stage has them.
void add_arm(Skeleton& s, int from, const Vec3& dir, double length, double radius)
{
    int previous = from;
    for (double t = 1.5 * radius; t <= length + 1e-9; t += radius) {
        s.points.push_back(s.points[from] + t * dir);
        s.radii.push_back(radius);
        const int id = static_cast<int>(s.points.size()) - 1;
        s.edges.push_back({previous, id});
        previous = id;
    }
}

Skeleton star(const std::vector<Vec3>& directions, double radius = 1.0, double length = 6.0)
{
    Skeleton s{{Vec3::Zero()}, {radius}, {}};
    for (const Vec3& d : directions) add_arm(s, 0, d.normalized(), length, radius);
    return s;
}

Skeleton ring(int n, double big_radius, double radius, int first_id = 0)
{
    Skeleton s;
    for (int i = 0; i < n; ++i) {
        const double phi = 2 * std::numbers::pi * i / n;
        s.points.emplace_back(big_radius * std::cos(phi), big_radius * std::sin(phi),
                              0.3 * std::sin(3 * phi));
        s.radii.push_back(radius);
        s.edges.push_back({first_id + i, first_id + (i + 1) % n});
    }
    return s;
}

std::vector<Vec3> random_directions(int n, std::mt19937_64& random, double min_separation_deg)
{
    std::normal_distribution<double> gauss;
    std::vector<Vec3> dirs;
    const double min_cos = std::cos(min_separation_deg * std::numbers::pi / 180);
    while (static_cast<int>(dirs.size()) < n) {
        const Vec3 d = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
        bool ok = true;
        for (const Vec3& e : dirs) ok = ok && d.dot(e) < min_cos;
        if (ok) dirs.push_back(d);
    }
    return dirs;
}

struct Verdict {
    bool ok = false;
    std::string why;
    int max_valence = 4;  ///< of the interior edges
};

// Conforming, closed manifold boundary of the expected genus, every hex positive, no interior
// edge of valence above max_valence.
Verdict check_structure(const TubularStructure& t, int cycles, int max_valence = 6)
{
    const QualityReport r = evaluate_quality(t.mesh);
    std::ostringstream why;
    if (!r.is_conforming()) why << "not conforming; ";
    if (!r.boundary.is_closed_manifold()) why << "boundary not closed manifold; ";
    if (r.boundary.genus != cycles) why << "genus " << r.boundary.genus << " != " << cycles << "; ";
    if (r.n_components != 1) why << r.n_components << " components; ";
    if (r.n_inverted > 0) why << r.n_inverted << " inverted (min SJ " << r.min_sj << "); ";
    if (t.labels.size() != t.mesh.hexes.size()) why << "labels missing; ";
    for (const HexLabel& label : t.labels) {
        if (label.level != t.level) {
            why << "label of level " << label.level << " in a structure of level " << t.level << "; ";
            break;
        }
    }
    const int valence = r.irregular_interior_valence.empty() ? 4 : r.irregular_interior_valence.rbegin()->first;
    if (valence > max_valence) why << "interior edge of valence " << valence << "; ";
    return {why.str().empty(), why.str(), valence};
}

// Checks the structure and its refinement by two levels; returns the largest interior valence.
int expect_valid(const Skeleton& s,
                 const std::string& name,
                 const TubularStructureOptions& options = {},
                 int max_valence = 6)
{
    const TubularStructure coarse = build_tubular_structure(s, options);
    const Verdict v0 = check_structure(coarse, skeleton_cycles(s), max_valence);
    EXPECT_TRUE(v0.ok) << name << " coarse: " << v0.why;
    const TubularStructure fine = refine_structure(coarse, 2);
    EXPECT_EQ(fine.mesh.hexes.size(), 64 * coarse.mesh.hexes.size());
    EXPECT_EQ(fine.level, coarse.level + 2);
    const Verdict v2 = check_structure(fine, skeleton_cycles(s), max_valence);
    EXPECT_TRUE(v2.ok) << name << " level 2: " << v2.why;
    return v0.max_valence;
}

// Two loops through one junction at the origin.
Skeleton figure_eight()
{
    Skeleton s{{Vec3::Zero()}, {1.0}, {}};
    for (int side : {-1, 1}) {
        int previous = 0;
        const int n = 14;
        for (int i = 1; i < n; ++i) {
            const double phi = 2 * std::numbers::pi * i / n;
            s.points.emplace_back(side * 4 * (1 - std::cos(phi)), 4 * std::sin(phi), 0);
            s.radii.push_back(1.0);
            const int id = static_cast<int>(s.points.size()) - 1;
            s.edges.push_back({previous, id});
            previous = id;
        }
        s.edges.push_back({previous, 0});
    }
    return s;
}

Skeleton two_junctions_joined_by_one_edge()
{
    Skeleton s{{Vec3::Zero(), Vec3(2.5, 0, 0)}, {1.0, 1.0}, {{0, 1}}};
    for (const Vec3& d : {Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)}) add_arm(s, 0, d, 6, 1.0);
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)}) add_arm(s, 1, d, 6, 1.0);
    return s;
}

std::vector<Vec3> coplanar_directions(int n)
{
    std::vector<Vec3> dirs;
    for (int i = 0; i < n; ++i) {
        const double phi = 2 * std::numbers::pi * i / n;
        dirs.emplace_back(std::cos(phi), std::sin(phi), 0);
    }
    return dirs;
}

std::vector<Vec3> hemisphere_directions(int n, std::mt19937_64& random)
{
    std::vector<Vec3> dirs = random_directions(n, random, 25);
    for (Vec3& d : dirs) d.z() = std::abs(d.z()) + 0.2;
    return dirs;
}

TEST(MinCostAssignment, matches_brute_force_on_random_matrices)
{
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> uniform(0, 1);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 1 + trial % 5, m = n + trial % 3;
        std::vector<std::vector<double>> cost(n, std::vector<double>(m));
        for (auto& row : cost)
            for (double& c : row) c = uniform(random);
        const std::vector<int> column = min_cost_assignment(cost);
        double total = 0;
        for (int i = 0; i < n; ++i) total += cost[i][column[i]];
        std::vector<int> perm(m);
        std::iota(perm.begin(), perm.end(), 0);
        double best = 1e9;
        do {
            double t = 0;
            for (int i = 0; i < n; ++i) t += cost[i][perm[i]];
            best = std::min(best, t);
        } while (std::next_permutation(perm.begin(), perm.end()));
        EXPECT_NEAR(total, best, 1e-12);
    }
}

TEST(JunctionBlock, six_axis_arms_fit_a_single_cube)
{
    const std::vector<Vec3> dirs{Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                                 -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
    const JunctionBlock block = build_junction_block(Vec3::Zero(), 1.0, dirs);
    EXPECT_EQ(block.hexes.size(), 1u);
    EXPECT_NEAR(block.max_angle_deg, 0, 1e-6);
    EXPECT_GT(block.containment, 0.5);
}

TEST(JunctionBlock, nine_arms_need_a_refined_block_and_stay_contained)
{
    std::mt19937_64 random(9);
    const JunctionBlock block =
        build_junction_block(Vec3::Zero(), 1.0, random_directions(9, random, 25));
    EXPECT_GT(block.hexes.size(), 1u);
    EXPECT_GT(block.containment, 0);
}

TEST(TubularStructure, chain_between_two_leaves_is_a_stack_of_hexes)
{
    Skeleton s{{Vec3::Zero()}, {1.0}, {}};
    add_arm(s, 0, Vec3::UnitX(), 8, 1.0);
    const TubularStructure t = build_tubular_structure(s);
    ASSERT_EQ(t.mesh.hexes.size(), s.edges.size() + 2);  // one terminal cube per leaf
    int before_first = 0, after_last = 0;
    for (const HexLabel& label : t.labels) {
        before_first += label.slab == -1;
        after_last += label.slab == static_cast<int>(s.edges.size());
    }
    EXPECT_EQ(before_first, 1);
    EXPECT_EQ(after_last, 1);
    double reach = 0;
    for (const Vec3& p : t.mesh.points) reach = std::max(reach, p.x());
    EXPECT_GT(reach, s.points.back().x() + 0.5 * s.radii.back());  // the cap lies ahead of the leaf
    EXPECT_LT(reach, s.points.back().x() + s.radii.back());        // but inside its sphere
    expect_valid(s, "chain");
}

TEST(TubularStructure, stars_of_3_to_12_arms_are_valid)
{
    std::mt19937_64 random(1);
    for (int n = 3; n <= 12; ++n)
        expect_valid(star(random_directions(n, random, 30)), "star " + std::to_string(n));
}

TEST(TubularStructure, coplanar_arms_are_valid)
{
    for (int n = 3; n <= 8; ++n) expect_valid(star(coplanar_directions(n)), "coplanar " + std::to_string(n));
}

TEST(TubularStructure, arms_in_one_hemisphere_are_valid)
{
    std::mt19937_64 random(2);
    for (int n = 3; n <= 8; ++n) expect_valid(star(hemisphere_directions(n, random)), "hemisphere " + std::to_string(n));
}

TEST(TubularStructure, arms_20_degrees_apart_are_valid)
{
    const double a = 20 * std::numbers::pi / 180;
    const std::vector<Vec3> dirs{Vec3(1, 0, 0), Vec3(std::cos(a), std::sin(a), 0), Vec3(-1, 0, 0.2),
                                 Vec3(0, -1, 0)};
    expect_valid(star(dirs), "20 degrees");
}

TEST(TubularStructure, ring_without_junction_has_genus_one)
{
    expect_valid(ring(16, 5.0, 1.0), "ring");
}

TEST(TubularStructure, figure_eight_has_genus_two)
{
    expect_valid(figure_eight(), "figure eight");
}

TEST(TubularStructure, two_junctions_joined_by_one_edge_are_valid)
{
    expect_valid(two_junctions_joined_by_one_edge(), "two junctions");
}

TEST(TubularStructure, thousand_random_stars_are_valid)
{
    std::mt19937_64 random(1000);
    int failures = 0;
    std::string first;
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = 3 + trial % 10;
        const Skeleton s = star(random_directions(n, random, 20));
        const Verdict v = check_structure(build_tubular_structure(s), 0);
        if (!v.ok) {
            if (failures == 0)
                first = "trial " + std::to_string(trial) + " (" + std::to_string(n) +
                        " arms): " + v.why;
            ++failures;
        }
    }
    EXPECT_EQ(failures, 0) << "first: " << first;
}

// --- the contact-surface fallback, forced on every junction ---------------------------------

TubularStructureOptions forced_contact_surfaces()
{
    TubularStructureOptions options;
    options.force_contact_surface = true;
    return options;
}

std::vector<std::pair<std::string, Skeleton>> fallback_cases()
{
    std::vector<std::pair<std::string, Skeleton>> cases;
    std::mt19937_64 random(1);
    for (int n = 3; n <= 12; ++n) cases.emplace_back("star " + std::to_string(n), star(random_directions(n, random, 30)));
    for (int n = 3; n <= 8; ++n) cases.emplace_back("coplanar " + std::to_string(n), star(coplanar_directions(n)));
    std::mt19937_64 hemisphere(2);
    for (int n = 3; n <= 8; ++n) cases.emplace_back("hemisphere " + std::to_string(n), star(hemisphere_directions(n, hemisphere)));
    const double a = 20 * std::numbers::pi / 180;
    cases.emplace_back("20 degrees", star({Vec3(1, 0, 0), Vec3(std::cos(a), std::sin(a), 0), Vec3(-1, 0, 0.2), Vec3(0, -1, 0)}));
    cases.emplace_back("ring", ring(16, 5.0, 1.0));
    cases.emplace_back("figure eight", figure_eight());
    cases.emplace_back("two junctions", two_junctions_joined_by_one_edge());
    return cases;
}

// hexcheck's verdict on the mesh (several components allowed): empty when valid.
std::string hexcheck_problems(const HexMesh& mesh)
{
    const auto path = test::temp_dir() / "structures.mesh";
    write_hex_mesh(path, mesh);
    const auto result = test::run_command("/usr/bin/python3 '" + test::hexcheck()->string() + "' '" + path.string() + "' -q 2>&1");
    return result.exit_code == 0 ? "" : "hexcheck exit " + std::to_string(result.exit_code) + ": " + result.output;
}

// Appends `mesh` to `all`, moved along x so that the meshes do not touch.
void append_apart(HexMesh& all, const HexMesh& mesh, double spacing)
{
    double right = -INFINITY;
    for (const Vec3& p : all.points) right = std::max(right, p.x());
    double left = INFINITY;
    for (const Vec3& p : mesh.points) left = std::min(left, p.x());
    const Vec3 offset(all.points.empty() ? 0.0 : right + spacing - left, 0, 0);
    const int first = static_cast<int>(all.points.size());
    for (const Vec3& p : mesh.points) all.points.push_back(p + offset);
    for (auto hex : mesh.hexes) {
        for (int& id : hex) id += first;
        all.hexes.push_back(hex);
    }
}

TEST(TubularStructure, named_cases_pass_hexcheck_coarse_and_at_level_2)
{
    if (!test::hexcheck()) SKELHEX_SKIP_WITHOUT("hexcheck not available");
    HexMesh all;
    for (const auto& [name, s] : fallback_cases()) {
        const TubularStructure coarse = build_tubular_structure(s);
        append_apart(all, coarse.mesh, 10);
        append_apart(all, refine_structure(coarse, 2).mesh, 10);
    }
    EXPECT_EQ(hexcheck_problems(all), "");
}

TEST(TubularStructureFallback, forced_contact_surfaces_are_valid_at_coarse_and_refined_levels)
{
    int max_valence = 0;
    HexMesh all;  // every structure side by side, for one run of hexcheck
    for (const auto& [name, s] : fallback_cases()) {
        const TubularStructure t = build_tubular_structure(s, forced_contact_surfaces());
        const int junctions = t.stats.n_junctions;
        EXPECT_EQ(t.stats.n_fallback_junctions, junctions) << name;
        EXPECT_EQ(t.stats.n_uncontained_junctions, 0) << name;
        EXPECT_EQ(t.level, junctions > 0 ? 1 : 0) << name;
        max_valence = std::max(max_valence, expect_valid(s, name, forced_contact_surfaces(), 64));
        append_apart(all, t.mesh, 10);
    }
    if (test::hexcheck()) {
        EXPECT_EQ(hexcheck_problems(all), "");
    }
    std::cout << "max interior edge valence with forced contact surfaces: " << max_valence << "\n";
}

TEST(TubularStructureFallback, junction_hexes_are_labelled_with_their_junction)
{
    const Skeleton s = two_junctions_joined_by_one_edge();
    const TubularStructure t = build_tubular_structure(s, forced_contact_surfaces());
    // Four cone hexes per arc end at each junction: 4 arc ends each, the joining edge at both.
    std::map<int, int> per_junction;
    for (const HexLabel& label : t.labels) {
        if (label.block != no_index) ++per_junction[label.block];
        EXPECT_NE(label.arc, no_index);
        EXPECT_EQ(label.level, 1);
    }
    EXPECT_EQ(per_junction, (std::map<int, int>{{0, 16}, {1, 16}}));
    EXPECT_EQ(t.stats.n_block_hexes, 32);
    // Every junction hex touches its junction centre.
    for (size_t h = 0; h < t.labels.size(); ++h) {
        if (t.labels[h].block == no_index) continue;
        const Vec3& centre = s.points[t.labels[h].block];
        bool touches = false;
        for (int id : t.mesh.hexes[h]) touches = touches || (t.mesh.points[id] - centre).norm() < 1e-12;
        EXPECT_TRUE(touches) << "hex " << h;
    }
}

TEST(TubularStructureFallback, forced_contact_surfaces_on_random_stars_are_valid)
{
    std::mt19937_64 random(1000);
    int failures = 0, max_valence = 0;
    std::string first;
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 3 + trial % 10;
        const Skeleton s = star(random_directions(n, random, 20));
        const Verdict v = check_structure(build_tubular_structure(s, forced_contact_surfaces()), 0, 64);
        max_valence = std::max(max_valence, v.max_valence);
        if (!v.ok) {
            if (failures == 0) first = "trial " + std::to_string(trial) + " (" + std::to_string(n) + " arms): " + v.why;
            ++failures;
        }
    }
    std::cout << "forced contact surfaces on 300 random stars: " << failures << " failures, max interior valence "
              << max_valence << "\n";
    EXPECT_EQ(failures, 0) << "first: " << first;
}

// Dense junctions (13 to 25 arms 12 degrees apart) where some blocks cannot contain every arm.
std::vector<std::vector<Vec3>> dense_junctions()
{
    std::mt19937_64 random(77);
    std::vector<std::vector<Vec3>> junctions;
    for (int trial = 0; trial < 120; ++trial) junctions.push_back(random_directions(13 + trial % 13, random, 12));
    return junctions;
}

TEST(TubularStructureFallback, junctions_the_block_cannot_embed_use_the_contact_surface)
{
    int n_fallbacks = 0;
    for (const std::vector<Vec3>& dirs : dense_junctions()) {
        const Skeleton s = star(dirs);
        const TubularStructure t = build_tubular_structure(s);
        EXPECT_EQ(t.stats.n_uncontained_junctions, 0);
        if (t.stats.n_fallback_junctions == 0) continue;
        ++n_fallbacks;
        EXPECT_EQ(t.level, 1);
        const Verdict v = check_structure(t, 0, 64);
        EXPECT_TRUE(v.ok) << dirs.size() << " arms: " << v.why;
    }
    EXPECT_GT(n_fallbacks, 0) << "no dense junction needed the fallback";
    std::cout << n_fallbacks << " of " << dense_junctions().size() << " dense junctions on the contact surface\n";
}

// The first dense junction that needs the fallback, with one arm replaced by an arc (a direct
// edge, or three edges) to a junction of three arms that keeps its block.
std::optional<Skeleton> contact_junction_next_to_a_block(bool direct_edge)
{
    for (std::vector<Vec3> dirs : dense_junctions()) {
        if (build_tubular_structure(star(dirs)).stats.n_fallback_junctions == 0) continue;
        const Vec3 towards = dirs.back();
        dirs.pop_back();
        Skeleton s = direct_edge ? Skeleton{{Vec3::Zero(), 2.5 * towards}, {1.0, 1.0}, {{0, 1}}}
                                 : Skeleton{{Vec3::Zero(), 4.0 * towards, 1.5 * towards, 2.75 * towards},
                                            {1.0, 1.0, 1.0, 1.0},
                                            {{0, 2}, {2, 3}, {3, 1}}};
        for (const Vec3& d : dirs) add_arm(s, 0, d, 6, 1.0);
        const Vec3 side = towards.cross(Vec3::UnitZ()).normalized();
        for (const Vec3& d : {Vec3(towards), Vec3(towards + side), Vec3(towards - side)}) add_arm(s, 1, d.normalized(), 6, 1.0);
        if (build_tubular_structure(s).stats.n_fallback_junctions == 1) return s;  // else the reduced junction fits a block
    }
    return std::nullopt;
}

TEST(TubularStructureFallback, a_contact_junction_and_a_block_in_one_structure_are_valid)
{
    for (bool direct_edge : {true, false}) {
        const std::optional<Skeleton> s = contact_junction_next_to_a_block(direct_edge);
        ASSERT_TRUE(s) << "no dense junction needed the fallback";
        const std::string name = direct_edge ? "joined by one edge" : "joined by three edges";
        const TubularStructure t = build_tubular_structure(*s);
        EXPECT_EQ(t.stats.n_junctions, 2) << name;
        expect_valid(*s, name, {}, 64);
        if (test::hexcheck()) {
            EXPECT_EQ(hexcheck_problems(t.mesh), "") << name;
        }
    }
}

TEST(TubularStructure, every_shared_skeleton_gives_a_valid_structure_of_blocks)
{
    const std::vector<std::pair<std::string, std::string>> models = {
        {"skeletons/armadillo.skel", "surfaces/armadillo.obj"},
        {"skeletons/big_buddy.skel", "surfaces/big_buddy.obj"},
        {"skeletons/block.skel", "surfaces/derived/block_hexboundary.obj"},
        {"skeletons/cactus.skel", "surfaces/cactus.obj"},
        {"skeletons/dinopet.skel", "surfaces/dinopet.obj"},
        {"skeletons/dinosaur.skel", "surfaces/dinosaur.obj"},
        {"skeletons/santa_edited.skel", "surfaces/derived/santa_in_skel_frame.obj"},
        {"synthetic/cone.skel", "synthetic/cone.obj"},
        {"synthetic/humanoid.skel", "synthetic/humanoid.obj"},
        {"synthetic/pretzel2.skel", "synthetic/pretzel2.obj"},
        {"synthetic/star3.skel", "synthetic/star3.obj"},
        {"synthetic/star4.skel", "synthetic/star4.obj"},
        {"synthetic/star6.skel", "synthetic/star6.obj"},
        {"synthetic/torus.skel", "synthetic/torus.obj"},
        {"synthetic/tree3.skel", "synthetic/tree3.obj"},
    };
    int n_models = 0, n_junctions = 0;
    // valence -> edges, over the real models
    std::map<int, long> interior_valences, boundary_valences, pillowed_valences;
    HexMesh all;                            // every gridded structure side by side, for hexcheck
    for (const auto& [skeleton_file, surface_file] : models) {
        const auto skeleton_path = test::shared_data(skeleton_file);
        const auto surface_path = test::shared_data(surface_file);
        if (!skeleton_path || !surface_path) continue;
        const SurfaceIndex index(read_tri_mesh(*surface_path).mesh);
        const Skeleton s = prepare_skeleton(read_skeleton(*skeleton_path).skeleton, index).skeleton;
        const TubularStructure coarse = build_tubular_structure(s);
        EXPECT_EQ(coarse.stats.n_fallback_junctions, 0) << skeleton_file;
        EXPECT_EQ(coarse.stats.n_uncontained_junctions, 0) << skeleton_file;
        EXPECT_EQ(coarse.level, 0) << skeleton_file;
        const Verdict v0 = check_structure(coarse, skeleton_cycles(s));
        EXPECT_TRUE(v0.ok) << skeleton_file << " coarse: " << v0.why;
        const TubularStructure fine = refine_structure(coarse, 2);
        const Verdict v2 = check_structure(fine, skeleton_cycles(s));
        EXPECT_TRUE(v2.ok) << skeleton_file << " level 2: " << v2.why;
        if (skeleton_file.starts_with("skeletons/")) {
            const EdgeValences valences = edge_valences(fine.mesh, build_topology(fine.mesh).boundary);
            for (int valence : valences.interior) ++interior_valences[valence];
            for (int valence : valences.boundary) ++boundary_valences[valence];
            // The padding layer makes every boundary edge interior (paper Sec. 6).
            const HexMesh padded = pillow(fine.mesh).mesh;
            const EdgeValences after = edge_valences(padded, build_topology(padded).boundary);
            for (int valence : after.interior) ++pillowed_valences[valence];
        }
        append_apart(all, fine.mesh, 1);
        ++n_models;
        n_junctions += coarse.stats.n_junctions;
    }
    if (n_models == 0) SKELHEX_SKIP_WITHOUT("shared data not found");
    EXPECT_EQ(n_models, static_cast<int>(models.size())) << "some shared models were not found";
    if (test::hexcheck()) {
        EXPECT_EQ(hexcheck_problems(all), "");
    }
    EXPECT_LE(interior_valences.rbegin()->first, 6);
    EXPECT_LE(pillowed_valences.rbegin()->first, 6);
    std::cout << n_models << " shared skeletons, " << n_junctions << " junctions, all blocks.\n"
              << "edge valences of the 7 real structures at level 2 (valence: edges):\n";
    auto print = [](const char* what, const std::map<int, long>& histogram) {
        std::cout << "  " << what << ":";
        for (const auto& [valence, count] : histogram) std::cout << " " << valence << ": " << count;
        std::cout << "\n";
    };
    print("interior", interior_valences);
    print("boundary", boundary_valences);
    print("interior after pillowing", pillowed_valences);
}

}  // namespace
}  // namespace skelhex
