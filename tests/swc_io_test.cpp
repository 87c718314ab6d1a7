// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/swc_io.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {
namespace {

std::string swc_error(const std::string& text)
{
    try {
        parse_skeleton(text, "bad.swc");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no InputError";
}

TEST(SwcIo, reads_tabs_spaces_comments_and_blank_lines_with_zero_or_one_based_ids)
{
    const std::string one_based = "# a Y\n\n1 1 0 0 0 2 -1\n2\t3\t0\t0\t5\t1.5\t1\n 3 3 3 0 8 1 2 # tip\n4 3 -3 0 8 1 2\n";
    const SkeletonRead a = parse_skeleton(one_based, "y.swc");
    ASSERT_EQ(a.skeleton.points.size(), 4u);
    EXPECT_EQ(a.skeleton.edges.size(), 3u);
    EXPECT_EQ(a.skeleton.points[2], Vec3(3, 0, 8));
    EXPECT_DOUBLE_EQ(a.skeleton.radii[1], 1.5);
    EXPECT_TRUE(a.warnings.empty());

    const std::string zero_based = "0 1 0 0 0 2 -1\n1 3 0 0 5 1.5 0\n2 3 3 0 8 1 1\n3 3 -3 0 8 1 1\n";
    const SkeletonRead b = parse_skeleton(zero_based, "y.SWC");
    EXPECT_EQ(b.skeleton.points, a.skeleton.points);
    EXPECT_EQ(b.skeleton.edges, a.skeleton.edges);
}

TEST(SwcIo, takes_samples_in_any_order_and_merges_a_sample_at_its_parents_place)
{
    const std::string text = "7 3 0 0 4 0 5\n5 1 0 0 0 1 -1\n9 3 0 0 0 0.5 5\n11 3 0 0 8 1 7\n";
    const SkeletonRead read = parse_skeleton(text, "chain.swc");
    const Skeleton& s = read.skeleton;
    ASSERT_EQ(s.points.size(), 3u);  // sample 9 lies on its parent 5
    EXPECT_EQ(s.edges.size(), 2u);
    EXPECT_EQ(skeleton_components(s), 1);
    EXPECT_DOUBLE_EQ(s.radii[0], 0.0);  // sample 7: radius 0 stays unknown
    ASSERT_EQ(read.warnings.size(), 1u);
    EXPECT_EQ(read.warnings[0], "1 samples at the same place as their parent merged into it (zero-length segments dropped)");
}

TEST(SwcIo, rejects_malformed_lines_naming_file_and_line)
{
    EXPECT_EQ(swc_error("1 1 0 0 0 1 -1\n2 1 0 0\n"), "bad.swc:2: expected 7 columns 'id type x y z radius parent', found 4");
    EXPECT_EQ(swc_error("1 1 0 0 0 1 -1\n2 1 0 0 1 1 3\n"), "bad.swc:2: parent id 3 of sample 2 is not a sample of the file");
    EXPECT_EQ(swc_error("1 1 0 0 0 1 -1\n1 1 0 0 1 1 1\n"), "bad.swc:2: sample id 1 repeats line 1");
    EXPECT_EQ(swc_error("1 1 0 0 nan 1 -1\n"), "bad.swc:1: coordinate 'nan' is not a finite number");
    EXPECT_EQ(swc_error("1 1 0 0 0 -2 -1\n"), "bad.swc:1: radius '-2' is not a finite number >= 0");
    EXPECT_EQ(swc_error("# only a comment\n"), "bad.swc: no samples (an SWC line is 'id type x y z radius parent')");
    EXPECT_EQ(swc_error("1 1 0 0 0 1 1\n"), "bad.swc:1: sample 1 is its own parent");
}

TEST(SwcIo, reads_the_shared_centerline_trees)
{
    const auto ica = test::shared_data("vessels/example_centerline_ICA.swc");
    const auto straight = test::shared_data("vessels/straight_tube.swc");
    const auto simple = test::shared_data("vessels/simple.swc");
    if (!ica || !straight || !simple) SKELHEX_SKIP_WITHOUT("../shared/data/vessels not found");

    const Skeleton a = read_skeleton(*ica).skeleton;
    EXPECT_EQ(a.points.size(), 96u);
    EXPECT_EQ(a.edges.size(), 95u);
    const std::vector<int> valence = skeleton_valences(a);
    EXPECT_EQ(std::count(valence.begin(), valence.end(), 1), 4);  // the root and 3 terminals
    EXPECT_EQ(std::count(valence.begin(), valence.end(), 3), 2);

    const Skeleton t = read_skeleton(*straight).skeleton;
    EXPECT_EQ(t.points.size(), 10u);
    EXPECT_EQ(t.edges.size(), 9u);
    EXPECT_EQ(t.points[9], Vec3(20, 0, 0));

    const SkeletonRead s = read_skeleton(*simple);
    EXPECT_EQ(s.skeleton.points.size(), 7u);  // 9 samples, 2 at the root's place
    EXPECT_EQ(s.skeleton.edges.size(), 6u);
    EXPECT_EQ(skeleton_components(s.skeleton), 1);
    EXPECT_EQ(std::count(s.skeleton.radii.begin(), s.skeleton.radii.end(), 0.0), 4);  // the tips
}

}  // namespace
}  // namespace skelhex
