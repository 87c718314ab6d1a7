// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <gtest/gtest.h>

#include "fixtures.h"

#include "skelhex/mesh/skeleton_arcs.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/detect_cones.h"
#include "skelhex/stages/refine_structure.h"

namespace skelhex {
namespace {


double constant(int) { return 1.0; }
double step_down(int k) { return k < 5 ? 1.0 : 0.35; }          // area ratio about 8 at one step
double long_taper(int k) { return 1.6 * std::pow(0.75, k); }     // area ratio 5.6 over 3 nodes

// The arc of the structure that ends at the given leaf.
int arc_of_leaf(const TubularStructure& t, int leaf)
{
    for (size_t a = 0; a < t.arcs.size(); ++a) {
        if (t.arcs[a].nodes.front() == leaf || t.arcs[a].nodes.back() == leaf) return static_cast<int>(a);
    }
    return no_index;
}

// Whether the cone's base faces the junction end of its arc.
bool base_faces_junction(const TubularStructure& t, const Cone& cone, int junction)
{
    const bool junction_at_end = t.arcs[cone.arc].nodes.back() == junction;
    return cone.base_at_end == junction_at_end;
}

struct TaperedStar {
    Skeleton skeleton{{Vec3::Zero()}, {1.6}, {}};
    int straight = 0, step = 0, taper = 0;  ///< leaves
};

TaperedStar tapered_star()
{
    TaperedStar star;
    star.straight = test::add_graded_arm(star.skeleton, 0, Vec3(1, 0, 0), 10, constant);
    star.step = test::add_graded_arm(star.skeleton, 0, Vec3(-1, 0.2, 0), 10, step_down);
    star.taper = test::add_graded_arm(star.skeleton, 0, Vec3(0, 1, 0.3), 14, long_taper);
    return star;
}

std::map<int, std::vector<Cone>> cones_by_arc(const std::vector<Cone>& cones)
{
    std::map<int, std::vector<Cone>> by_arc;
    for (const Cone& c : cones) by_arc[c.arc].push_back(c);
    return by_arc;
}

TEST(DetectCones, section_areas_follow_the_radii_and_survive_gridding)
{
    const TaperedStar star = tapered_star();
    const TubularStructure coarse = build_tubular_structure(star.skeleton);
    const TubularStructure fine = refine_structure(coarse, 2);
    const auto coarse_areas = section_areas(coarse), fine_areas = section_areas(fine);
    ASSERT_EQ(coarse_areas.size(), fine_areas.size());
    const int arc = arc_of_leaf(coarse, star.straight);
    for (size_t a = 0; a < coarse_areas.size(); ++a) {
        ASSERT_EQ(coarse_areas[a].size(), coarse.arcs[a].nodes.size());
        for (size_t k = 0; k < coarse_areas[a].size(); ++k) {
            EXPECT_GT(coarse_areas[a][k], 0) << a << " " << k;
            EXPECT_NEAR(coarse_areas[a][k], fine_areas[a][k], 1e-9 * coarse_areas[a][k]) << a << " " << k;
        }
    }
    // Away from its ends, a section of the straight arm is the square of half-diagonal 0.8 r.
    const auto& straight = coarse_areas[arc];
    EXPECT_NEAR(straight[straight.size() / 2], 2 * 0.8 * 0.8, 0.05);
}

TEST(DetectCones, tapered_star_gets_cones_on_its_tapering_limbs_only)
{
    const TaperedStar star = tapered_star();
    const TubularStructure t = build_tubular_structure(star.skeleton);
    const std::vector<Cone> cones = detect_cones(t, star.skeleton);
    auto by_arc = cones_by_arc(cones);

    EXPECT_EQ(by_arc.count(arc_of_leaf(t, star.straight)), 0u);

    const auto& step = by_arc[arc_of_leaf(t, star.step)];
    ASSERT_EQ(step.size(), 1u);
    EXPECT_EQ(step[0].kind, ConeKind::two_to_four);
    EXPECT_GT(step[0].ratio, 4);
    EXPECT_TRUE(base_faces_junction(t, step[0], 0));

    const auto& taper = by_arc[arc_of_leaf(t, star.taper)];
    ASSERT_EQ(taper.size(), 2u);
    EXPECT_GE(std::abs(taper[0].slab - taper[1].slab), 3);
    for (const Cone& c : taper) EXPECT_TRUE(base_faces_junction(t, c, 0));
    // The cone nearer the leaf is the 1 x 1 -> 2 x 2 one.
    const bool leaf_at_end = t.arcs[taper[0].arc].nodes.back() == star.taper;
    const Cone& near_leaf = leaf_at_end ? taper[1] : taper[0];
    const Cone& near_body = leaf_at_end ? taper[0] : taper[1];
    EXPECT_EQ(near_leaf.kind, ConeKind::one_to_two);
    EXPECT_EQ(near_body.kind, ConeKind::two_to_four);

    // The kept cones are the best ranked: no candidate far enough from them has a higher ratio.
    ConeDetectionOptions all;
    all.max_cones_per_branch = 1000;
    all.min_separation = 0;
    double best_other = 0;
    for (const Cone& c : detect_cones(t, star.skeleton, all)) {
        if (c.arc != taper[0].arc) continue;
        if (std::abs(c.slab - taper[0].slab) >= 3 && std::abs(c.slab - taper[1].slab) >= 3) {
            best_other = std::max(best_other, c.ratio);
        }
    }
    EXPECT_LE(best_other, std::min(taper[0].ratio, taper[1].ratio));

    // The same cones on a gridded structure.
    const std::vector<Cone> fine = detect_cones(refine_structure(t, 1), star.skeleton);
    ASSERT_EQ(fine.size(), cones.size());
    for (size_t i = 0; i < cones.size(); ++i) {
        EXPECT_EQ(fine[i].arc, cones[i].arc);
        EXPECT_EQ(fine[i].slab, cones[i].slab);
        EXPECT_EQ(fine[i].kind, cones[i].kind);
    }
}

TEST(DetectCones, options_limit_the_cones)
{
    const TaperedStar star = tapered_star();
    const TubularStructure t = build_tubular_structure(star.skeleton);
    ConeDetectionOptions one;
    one.max_cones_per_branch = 1;
    for (const auto& [arc, cones] : cones_by_arc(detect_cones(t, star.skeleton, one))) {
        EXPECT_EQ(cones.size(), 1u) << arc;
        EXPECT_EQ(cones[0].kind, ConeKind::two_to_four);
    }
    ConeDetectionOptions strict;
    strict.min_ratio = 100;
    EXPECT_TRUE(detect_cones(t, star.skeleton, strict).empty());
}

TEST(DetectCones, inner_branches_get_no_cones)
{
    // Two junctions joined by a strongly tapering arc, each with two straight leaf arms.
    Skeleton s{{Vec3::Zero()}, {1.6}, {}};
    const int far = test::add_graded_arm(s, 0, Vec3(1, 0, 0), 12, long_taper);
    s.radii[far] = 0.6;
    test::add_graded_arm(s, 0, Vec3(-1, 1, 0), 6, [](int) { return 1.6; });
    test::add_graded_arm(s, 0, Vec3(-1, -1, 0), 6, [](int) { return 1.6; });
    test::add_graded_arm(s, far, Vec3(1, 1, 0), 6, [](int) { return 0.5; });
    test::add_graded_arm(s, far, Vec3(1, -1, 0), 6, [](int) { return 0.5; });
    const TubularStructure t = build_tubular_structure(s);
    ConeDetectionOptions lenient;
    lenient.min_ratio = 1.5;
    // The inner arc tapers enough that it would have cones if it were terminal.
    const auto areas = section_areas(t);
    double inner_ratio = 0;
    for (size_t a = 0; a < t.arcs.size(); ++a) {
        const auto& nodes = t.arcs[a].nodes;
        if (std::min(nodes.front(), nodes.back()) != 0 || std::max(nodes.front(), nodes.back()) != far) continue;
        for (size_t k = 0; k + 3 < areas[a].size(); ++k) {
            inner_ratio = std::max(inner_ratio, std::max(areas[a][k] / areas[a][k + 3], areas[a][k + 3] / areas[a][k]));
        }
    }
    EXPECT_GT(inner_ratio, lenient.min_ratio);
    for (const Cone& c : detect_cones(t, s, lenient)) {
        const auto& nodes = t.arcs[c.arc].nodes;
        EXPECT_TRUE(nodes.front() != 0 || nodes.back() != far) << "cone on the inner arc";
        EXPECT_TRUE(nodes.front() != far || nodes.back() != 0) << "cone on the inner arc";
    }
}

TEST(DetectCones, a_limb_that_widens_again_keeps_its_fine_sections)
{
    // A neck (area ratio about 8 at one step) that ends in a head of twice its radius, and the
    // same neck ending as it is.
    auto neck_then_head = [](int k) { return k < 5 ? 1.0 : k < 10 ? 0.35 : 0.7; };
    Skeleton s{{Vec3::Zero()}, {1.6}, {}};
    const int head = test::add_graded_arm(s, 0, Vec3(1, 0, 0), 14, neck_then_head);
    const int plain = test::add_graded_arm(s, 0, Vec3(-1, 0.2, 0), 14, step_down);
    test::add_graded_arm(s, 0, Vec3(0, -1, 0.3), 10, constant);
    const TubularStructure t = build_tubular_structure(s);
    const auto by_arc = cones_by_arc(detect_cones(t, s));
    EXPECT_EQ(by_arc.count(arc_of_leaf(t, head)), 0u);
    ASSERT_EQ(by_arc.count(arc_of_leaf(t, plain)), 1u);

    // Both arms taper alike: with regrowth allowed the head's arm has its cone too.
    ConeDetectionOptions any_regrowth;
    any_regrowth.max_regrowth = INFINITY;
    const auto lenient = cones_by_arc(detect_cones(t, s, any_regrowth));
    ASSERT_EQ(lenient.count(arc_of_leaf(t, head)), 1u);
    EXPECT_EQ(lenient.at(arc_of_leaf(t, head)).front().slab,
              by_arc.at(arc_of_leaf(t, plain)).front().slab);
}

}  // namespace
}  // namespace skelhex
