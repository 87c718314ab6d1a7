// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/assignment.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/build_junction_block.h"
#include "skelhex/stages/build_tubular_structure.h"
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
};

// Conforming, closed manifold boundary of the expected genus, every hex positive.
Verdict check_structure(const TubularStructure& t, int cycles)
{
    const QualityReport r = evaluate_quality(t.mesh);
    std::ostringstream why;
    if (!r.is_conforming()) why << "not conforming; ";
    if (!r.boundary.is_closed_manifold()) why << "boundary not closed manifold; ";
    if (r.boundary.genus != cycles) why << "genus " << r.boundary.genus << " != " << cycles << "; ";
    if (r.n_components != 1) why << r.n_components << " components; ";
    if (r.n_inverted > 0) why << r.n_inverted << " inverted (min SJ " << r.min_sj << "); ";
    if (t.labels.size() != t.mesh.hexes.size()) why << "labels missing; ";
    if (!r.irregular_interior_valence.empty() && r.irregular_interior_valence.rbegin()->first > 6) {
        why << "interior edge of valence " << r.irregular_interior_valence.rbegin()->first << "; ";
    }
    return {why.str().empty(), why.str()};
}

void expect_valid(const Skeleton& s, const std::string& name)
{
    const TubularStructure coarse = build_tubular_structure(s);
    const Verdict v0 = check_structure(coarse, skeleton_cycles(s));
    EXPECT_TRUE(v0.ok) << name << " coarse: " << v0.why;
    const TubularStructure fine = refine_structure(coarse, 2);
    EXPECT_EQ(fine.mesh.hexes.size(), 64 * coarse.mesh.hexes.size());
    const Verdict v2 = check_structure(fine, skeleton_cycles(s));
    EXPECT_TRUE(v2.ok) << name << " level 2: " << v2.why;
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
    for (int n = 3; n <= 8; ++n) {
        std::vector<Vec3> dirs;
        for (int i = 0; i < n; ++i) {
            const double phi = 2 * std::numbers::pi * i / n;
            dirs.emplace_back(std::cos(phi), std::sin(phi), 0);
        }
        expect_valid(star(dirs), "coplanar " + std::to_string(n));
    }
}

TEST(TubularStructure, arms_in_one_hemisphere_are_valid)
{
    std::mt19937_64 random(2);
    for (int n = 3; n <= 8; ++n) {
        std::vector<Vec3> dirs = random_directions(n, random, 25);
        for (Vec3& d : dirs) d.z() = std::abs(d.z()) + 0.2;
        expect_valid(star(dirs), "hemisphere " + std::to_string(n));
    }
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
    // Two loops through one junction at the origin.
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
    expect_valid(s, "figure eight");
}

TEST(TubularStructure, two_junctions_joined_by_one_edge_are_valid)
{
    Skeleton s{{Vec3::Zero(), Vec3(2.5, 0, 0)}, {1.0, 1.0}, {{0, 1}}};
    for (const Vec3& d : {Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)}) add_arm(s, 0, d, 6, 1.0);
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)}) add_arm(s, 1, d, 6, 1.0);
    expect_valid(s, "two junctions");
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

}  // namespace
}  // namespace skelhex
