// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/detect_cones.h"
#include "skelhex/stages/grade_structure.h"
#include "skelhex/stages/refine_structure.h"

namespace skelhex {
namespace {


Skeleton tapered_star()
{
    Skeleton s{{Vec3::Zero()}, {1.6}, {}};
    test::add_graded_arm(s, 0, Vec3(1, 0, 0), 10, [](int) { return 1.0; });
    test::add_graded_arm(s, 0, Vec3(-1, 0.2, 0), 10, [](int k) { return k < 5 ? 1.0 : 0.35; });
    test::add_graded_arm(s, 0, Vec3(0, 1, 0.3), 14, [](int k) { return 1.6 * std::pow(0.75, k); });
    test::add_graded_arm(s, 0, Vec3(0, -1, -0.3), 14, [](int k) { return 1.6 * std::pow(0.75, k); });
    return s;
}

// Conforming, one component, closed manifold boundary of the given genus, every hex positive,
// hexcheck content.
std::string problems(const HexMesh& mesh, int genus)
{
    const QualityReport r = evaluate_quality(mesh);
    std::ostringstream why;
    if (!r.is_conforming()) why << "not conforming; ";
    if (!r.boundary.is_closed_manifold()) why << "boundary not closed manifold; ";
    if (r.boundary.genus != genus) why << "genus " << r.boundary.genus << "; ";
    if (r.n_components != 1) why << r.n_components << " components; ";
    if (r.n_inverted > 0) why << r.n_inverted << " inverted (min SJ " << r.min_sj << "); ";
    if (test::hexcheck()) {
        const auto path = test::temp_dir() / "graded.mesh";
        write_hex_mesh(path, mesh);
        const auto result =
            test::run_command("/usr/bin/python3 '" + test::hexcheck()->string() + "' '" + path.string() + "' -q 2>&1");
        if (result.exit_code != 0) why << "hexcheck exit " << result.exit_code << ": " << result.output;
    }
    return why.str();
}

TEST(GradeStructure, tapered_star_is_graded_validly_with_fewer_hexes)
{
    const Skeleton s = tapered_star();
    const TubularStructure coarse = build_tubular_structure(s);
    ASSERT_EQ(coarse.level, 0);
    const std::vector<Cone> cones = detect_cones(coarse, s);
    ASSERT_EQ(cones.size(), 5u);  // one on the step arm, two on each tapering arm
    const GradedStructure graded = grade_structure(coarse, cones, 2);
    const TubularStructure uniform = refine_structure(coarse, 2);
    EXPECT_EQ(graded.stats.n_cones_1x1_to_2x2, 2);
    EXPECT_EQ(graded.stats.n_cones_2x2_to_4x4, 3);
    EXPECT_EQ(graded.stats.n_cones_finer + graded.stats.n_cones_dropped, 0);
    EXPECT_EQ(graded.structure.level, 2);
    EXPECT_EQ(graded.structure.labels.size(), graded.structure.mesh.hexes.size());
    EXPECT_EQ(graded.structure.point_origin.size(), graded.structure.mesh.points.size());
    EXPECT_EQ(problems(graded.structure.mesh, 0), "");
    EXPECT_LT(graded.structure.mesh.hexes.size(), uniform.mesh.hexes.size());
    std::cout << "tapered star: " << uniform.mesh.hexes.size() << " hexes uniform, "
              << graded.structure.mesh.hexes.size() << " graded, min SJ "
              << evaluate_quality(graded.structure.mesh).min_sj << "\n";
    // The junction block keeps the full level; the tips end coarser.
    for (size_t h = 0; h < coarse.labels.size(); ++h) {
        if (coarse.labels[h].block != no_index) {
            EXPECT_EQ(graded.coarse_levels[h], 2);
        }
    }
}

TEST(GradeStructure, lower_levels_drop_the_weakest_cones)
{
    const Skeleton s = tapered_star();
    const TubularStructure coarse = build_tubular_structure(s);
    const std::vector<Cone> cones = detect_cones(coarse, s);
    const GradedStructure one = grade_structure(coarse, cones, 1);
    EXPECT_EQ(one.stats.n_cones_1x1_to_2x2, 3);  // one cone per coned arm at level 1
    EXPECT_EQ(one.stats.n_cones_dropped, 2);
    EXPECT_EQ(problems(one.structure.mesh, 0), "");
    const GradedStructure zero = grade_structure(coarse, cones, 0);
    EXPECT_EQ(zero.stats.n_cones_dropped, 5);
    EXPECT_EQ(zero.structure.mesh.hexes.size(), coarse.mesh.hexes.size());
}

TEST(GradeStructure, without_cones_it_is_the_uniform_refinement)
{
    const Skeleton s = tapered_star();
    const TubularStructure coarse = build_tubular_structure(s);
    const GradedStructure graded = grade_structure(coarse, {}, 2);
    const TubularStructure uniform = refine_structure(coarse, 2);
    EXPECT_EQ(graded.structure.mesh.hexes, uniform.mesh.hexes);
    EXPECT_EQ(graded.structure.mesh.points.size(), uniform.mesh.points.size());
}

}  // namespace
}  // namespace skelhex
