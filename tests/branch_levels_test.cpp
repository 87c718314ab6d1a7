// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Branch levels: with an edge length asked, each branch gets its own cells per section, the
// changes between branches made by the paper's cone templates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "fixtures.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/mesh/tube_surface.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/branch_levels.h"
#include "skelhex/stages/grade_structure.h"

namespace skelhex {
namespace {

/// A junction of radius 4 with two arms of radius 4 (along x) and two of radius 1 (along y),
/// each of which forks into two more of radius 1: no thin arm is a terminal branch, so no
/// cone is detected on them.
Skeleton thick_and_thin_tree()
{
    Skeleton s{{Vec3::Zero()}, {4.0}, {}};
    auto one = [](int) { return 1.0; };
    test::add_graded_arm(s, 0, Vec3(1, 0, 0), 4, [](int) { return 4.0; });
    test::add_graded_arm(s, 0, Vec3(-1, 0, 0), 4, [](int) { return 4.0; });
    for (const double side : {1.0, -1.0}) {
        const int fork = test::add_graded_arm(s, 0, Vec3(0, side, 0), 9, one);
        test::add_graded_arm(s, fork, Vec3(1, side, 0).normalized(), 5, one);
        test::add_graded_arm(s, fork, Vec3(-1, side, 0).normalized(), 5, one);
    }
    return s;
}

bool is_thin(const SkeletonArc& arc, const Skeleton& s)
{
    return s.radii[arc.nodes[arc.nodes.size() / 2]] < 2;
}

TEST(BranchLevels, thick_and_thin_branches_get_their_own_levels_through_cones)
{
    const Skeleton star = thick_and_thin_tree();
    const TubularStructure coarse = build_tubular_structure(star);
    // Coarse sections: 4.5 across on the thick arms, 1.1 on the thin ones.
    const BranchLevels levels = branch_levels(coarse, 1.1);
    ASSERT_EQ(levels.levels.size(), coarse.mesh.hexes.size());
    EXPECT_EQ(levels.max_level, 2);
    std::map<int, std::set<int>> far_levels;  // per arc, the levels of its outer half
    for (size_t h = 0; h < coarse.labels.size(); ++h) {
        const HexLabel& label = coarse.labels[h];
        if (label.block != no_index) {
            EXPECT_EQ(levels.levels[h], label.block == 0 ? 2 : 1) << "block hex " << h;
        }
        if (label.block != no_index || label.arc == no_index) continue;
        if (2 * label.slab >= static_cast<int>(coarse.arcs[label.arc].nodes.size())) far_levels[label.arc].insert(levels.levels[h]);
    }
    ASSERT_EQ(far_levels.size(), 8u);
    for (const auto& [arc, set] : far_levels)
        EXPECT_EQ(set, std::set<int>{is_thin(coarse.arcs[arc], star) ? 1 : 2}) << "arc " << arc;
    // One cone per arm from the thick junction to a fork, none on the thick arms;
    // grade_structure makes exactly these levels.
    ASSERT_EQ(levels.cones.size(), 2u);
    for (const Cone& c : levels.cones) EXPECT_TRUE(is_thin(coarse.arcs[c.arc], star));
    const GradedStructure graded = grade_structure(coarse, levels.cones, levels.max_level);
    EXPECT_EQ(graded.coarse_levels, levels.levels);
    EXPECT_EQ(graded.stats.n_cones_2x2_to_4x4, 2);
    const QualityReport q = evaluate_quality(graded.structure.mesh);
    EXPECT_TRUE(q.is_conforming());
    EXPECT_TRUE(q.boundary.is_closed_manifold());
    EXPECT_GT(q.min_sj, 0.3);
}

TEST(BranchLevels, a_finer_size_lifts_every_branch_and_the_thin_ones_stay_at_two_cells_when_too_thin)
{
    const TubularStructure coarse = build_tubular_structure(thick_and_thin_tree());
    // Too thin for 2 x 2 cells of 3: the thin arms get 2 x 2, the thick ones too (4.5 / 3).
    const BranchLevels coarse_size = branch_levels(coarse, 3);
    EXPECT_TRUE(std::all_of(coarse_size.levels.begin(), coarse_size.levels.end(), [](int l) { return l == 1; }));
    EXPECT_TRUE(coarse_size.cones.empty());
    // A size that every branch wishes finer than the fitted levels allow: level 2 everywhere.
    const BranchLevels fine = branch_levels(coarse, 0.1);
    EXPECT_TRUE(std::all_of(fine.levels.begin(), fine.levels.end(), [](int l) { return l == 2; }));
}

TEST(BranchLevels, the_refinement_chosen_brings_both_radii_near_the_size)
{
    const TubularStructure coarse = build_tubular_structure(thick_and_thin_tree());
    // Thick sections wish 1.3 x 4.5 / 0.3 = 19.5 cells, thin ones 4.9: refined by 3, the thick
    // arms at level 2 (12 cells), the thin ones at level 1 (6); by 4, 16 and 8 would put the
    // more numerous thin hexes farther off, by 2, 8 and 4 the thick ones.
    const BranchSize size = choose_branch_size(coarse, 0.3);
    EXPECT_EQ(size.refinement, 3);
    EXPECT_EQ(size.levels.max_level, 2);
    EXPECT_EQ(*std::min_element(size.levels.levels.begin(), size.levels.levels.end()), 1);
}

/// Share of the edges of `hexes` of `mesh` between h / 2 and 2 h.
double share_within(const HexMesh& mesh, const std::vector<int>& hexes, double h)
{
    std::set<std::pair<int, int>> edges;
    for (int c : hexes) {
        for (const auto& [a, b] : hex_edges) edges.insert(std::minmax(mesh.hexes[c][a], mesh.hexes[c][b]));
    }
    int within = 0;
    for (const auto& [a, b] : edges) {
        const double length = (mesh.points[a] - mesh.points[b]).norm();
        within += length >= h / 2 && length <= 2 * h;
    }
    return edges.empty() ? 0 : static_cast<double>(within) / static_cast<double>(edges.size());
}

TEST(BranchLevels, a_tree_of_radii_1_and_4_meshed_at_a_size_keeps_it_on_every_branch)
{
    const Skeleton star = thick_and_thin_tree();
    const TriMesh surface = repair_surface(tube_surface(star)).mesh;
    const double h = 0.7;  // the thin arms, about 1.6 across once projected, take 2 x 2 cells of it
    PipelineOptions options;
    options.size.edge_length = h;
    options.size.hexes = hexes_for_edge_length(enclosed_volume(surface), h);
    const PipelineResult r = run_pipeline(surface, star, options);
    ASSERT_TRUE(r.size.branch_levels) << "fell back to the default's fit";
    EXPECT_EQ(r.size.refinement, 2);
    const HexMesh& mesh = r.mesh();
    const QualityReport& q = r.quality;
    EXPECT_EQ(q.n_inverted, 0);
    EXPECT_GT(q.min_sj, 0.3);

    // Per branch, the cells across its sections: the level of its tube hexes.
    std::map<int, std::set<int>> levels;
    std::vector<int> thick, thin;
    for (size_t c = 0; c < mesh.hexes.size(); ++c) {
        const HexOrigin& o = r.fields.origin[c];
        if (o.part != HexPart::arc_tube) continue;
        levels[o.index].insert(o.level);
        (is_thin(r.gridded.arcs[o.index], r.prepared.skeleton) ? thin : thick).push_back(static_cast<int>(c));
    }
    ASSERT_EQ(levels.size(), 8u);
    for (const auto& [arc, set] : levels) {
        SCOPED_TRACE(arc);
        if (is_thin(r.gridded.arcs[arc], r.prepared.skeleton)) {
            EXPECT_EQ(*set.begin(), r.refined.stats.n_levels + 1);  // 2 x 2 fitted, refined
        } else {
            EXPECT_EQ(set, std::set<int>{r.refined.stats.n_levels + 2});  // 4 x 4 fitted, refined
        }
    }
    std::vector<int> every(mesh.hexes.size());
    for (size_t c = 0; c < every.size(); ++c) every[c] = static_cast<int>(c);
    const double all = share_within(mesh, every, h);
    std::cout << "within [h/2, 2h]: " << 100 * all << " % of every edge, " << 100 * share_within(mesh, thick, h)
              << " % on the thick arms' tubes, " << 100 * share_within(mesh, thin, h) << " % on the thin ones'\n";
    // The thick arms hold the size; the thin ones are at the fit's least, 2 x 2 cells refined,
    // and the pillow layer's radial edges are 0.4 of the boundary's: the whole mesh less so.
    EXPECT_GE(share_within(mesh, thick, h), 0.9);
    EXPECT_GE(all, 0.65);

    // The same count with one level for every branch, refined to it: the thin arms' cells are
    // as many across as the thick ones', far finer than the size.
    PipelineOptions by_count;
    by_count.size.hexes = static_cast<double>(mesh.hexes.size());
    const PipelineResult uniform = run_pipeline(surface, star, by_count);
    std::vector<int> uniform_thin, uniform_every;
    for (size_t c = 0; c < uniform.mesh().hexes.size(); ++c) {
        uniform_every.push_back(static_cast<int>(c));
        const HexOrigin& o = uniform.fields.origin[c];
        if (o.part == HexPart::arc_tube && is_thin(uniform.gridded.arcs[o.index], uniform.prepared.skeleton))
            uniform_thin.push_back(static_cast<int>(c));
    }
    std::cout << "with one level: " << 100 * share_within(uniform.mesh(), uniform_every, h) << " % of every edge, "
              << 100 * share_within(uniform.mesh(), uniform_thin, h) << " % on the thin arms' tubes\n";
    EXPECT_LT(share_within(uniform.mesh(), uniform_thin, h), share_within(mesh, thin, h) - 0.2);
    EXPECT_LT(share_within(uniform.mesh(), uniform_every, h), all);

    const auto checker = test::hexcheck();
    if (!checker) SKELHEX_SKIP_WITHOUT("hexcheck not found");
    const auto dir = test::temp_dir();
    write_hex_mesh((dir / "star.mesh").string(), mesh);
    const auto check = test::run_command("/usr/bin/python3 " + test::quoted(*checker) + " " +
                                         test::quoted(dir / "star.mesh") + " -q");
    EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
}  // namespace skelhex
