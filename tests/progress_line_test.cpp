// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress_line.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace skelhex::cli {
namespace {

/// A progress line on a clock the test sets, its writes collected.
struct Fixture {
    double now = 0;
    std::vector<std::string> written;
    ProgressLine line;

    explicit Fixture(bool enabled)
        : line({.enabled = enabled}, [this] { return now; },
               [this](const std::string& text) { written.push_back(text); })
    {}
};

TEST(ProgressLine, shows_nothing_in_the_first_two_seconds_of_a_stage)
{
    Fixture f(true);
    f.now = 1.9;
    f.line.update("untangling", 10, 0);
    f.line.stage_done();
    EXPECT_TRUE(f.written.empty());
}

TEST(ProgressLine, shows_a_long_stage_on_one_line_overwritten_in_place)
{
    Fixture f(true);
    f.now = 2.5;
    f.line.update("refinement", 1, 4);
    ASSERT_EQ(f.written.size(), 1u);
    EXPECT_EQ(f.written[0], "\r\x1b[Kskelhex: refinement: 25 % (2 s)");
    EXPECT_EQ(f.written[0].find('\n'), std::string::npos);
    f.now = 2.6;
    f.line.update("refinement", 2, 4);  // within the redraw interval: not drawn
    EXPECT_EQ(f.written.size(), 1u);
    f.now = 3.1;
    f.line.update("refinement", 3, 4);
    ASSERT_EQ(f.written.size(), 2u);
    EXPECT_EQ(f.written[1], "\r\x1b[Kskelhex: refinement: 75 % (3 s)");
    f.line.stage_done();
    ASSERT_EQ(f.written.size(), 3u);
    EXPECT_EQ(f.written[2], "\r\x1b[K");
}

TEST(ProgressLine, each_stage_has_its_own_delay)
{
    Fixture f(true);
    f.now = 5;
    f.line.stage_done();  // a stage ended at 5 s without showing: nothing to erase
    EXPECT_TRUE(f.written.empty());
    f.now = 6;
    f.line.update("optimisation", 7, 0);
    EXPECT_TRUE(f.written.empty());
    f.now = 7.5;
    f.line.update("optimisation", 700, 0);
    ASSERT_EQ(f.written.size(), 1u);
    EXPECT_EQ(f.written[0], "\r\x1b[Kskelhex: optimisation: step 700 (2 s)");
}

TEST(ProgressLine, writes_nothing_when_disabled)
{
    Fixture f(false);
    for (int k = 0; k < 100; ++k) {
        f.now = k;
        f.line.update("untangling", k, 100);
    }
    f.line.stage_done();
    EXPECT_TRUE(f.written.empty());
}

TEST(ProgressLine, text_clamps_the_percentage)
{
    EXPECT_EQ(progress_text("quality", 150, 100, 4.7), "skelhex: quality: 100 % (4 s)");
    EXPECT_EQ(progress_text("quality", 0, 100, 0), "skelhex: quality: 0 % (0 s)");
}

}  // namespace
}  // namespace skelhex::cli
