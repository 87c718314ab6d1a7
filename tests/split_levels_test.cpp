// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <iostream>
#include <numeric>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "skelhex/core/error.h"
#include "skelhex/stages/split_levels.h"

namespace skelhex {
namespace {

bool satisfies(const std::vector<int>& levels,
               const std::vector<LevelConstraint>& constraints,
               const std::vector<int>& lower_bounds)
{
    for (size_t i = 0; i < levels.size(); ++i) {
        if (levels[i] < std::max(0, lower_bounds.empty() ? 0 : lower_bounds[i])) return false;
    }
    for (const LevelConstraint& k : constraints) {
        if (levels[k.to] != levels[k.from] + k.offset) return false;
    }
    return true;
}

// The feasible assignment of least sum among all of [0, bound]^n, after checking that it is
// below every other feasible one; nothing when none is feasible.
std::optional<std::vector<int>> brute_force(int n,
                                            const std::vector<LevelConstraint>& constraints,
                                            const std::vector<int>& lower_bounds,
                                            int bound)
{
    std::vector<std::vector<int>> feasible;
    std::vector<int> levels(n, 0);
    while (true) {
        if (satisfies(levels, constraints, lower_bounds)) feasible.push_back(levels);
        int i = 0;
        while (i < n && levels[i] == bound) levels[i++] = 0;
        if (i == n) break;
        ++levels[i];
    }
    if (feasible.empty()) return std::nullopt;
    std::vector<int> least = feasible.front();
    for (const auto& f : feasible) {
        if (std::accumulate(f.begin(), f.end(), 0) < std::accumulate(least.begin(), least.end(), 0)) least = f;
    }
    for (const auto& f : feasible) {
        for (int i = 0; i < n; ++i) EXPECT_LE(least[i], f[i]) << "no component-wise least solution";
    }
    return least;
}

std::string error_of(int n, const std::vector<LevelConstraint>& constraints)
{
    try {
        solve_split_levels(n, constraints);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(SplitLevels, chain_with_one_cone_splits_the_base_once_more)
{
    // 0 - 1 - 2 =cone=> 3 - 4 (the cone between 2 and 3: 3 is its base).
    const std::vector<LevelConstraint> chain{{0, 1, 0}, {1, 2, 0}, {2, 3, 1}, {3, 4, 0}};
    EXPECT_EQ(solve_split_levels(5, chain), (std::vector<int>{0, 0, 0, 1, 1}));
    // A wish for level 2 at the tip lifts the whole chain.
    EXPECT_EQ(solve_split_levels(5, chain, {0, 2, 0, 0, 0}), (std::vector<int>{2, 2, 2, 3, 3}));
    // Written base to tip, the same chain.
    const std::vector<LevelConstraint> reversed{{4, 3, 0}, {3, 2, -1}, {2, 1, 0}, {1, 0, 0}};
    EXPECT_EQ(solve_split_levels(5, reversed), (std::vector<int>{0, 0, 0, 1, 1}));
}

TEST(SplitLevels, star_with_two_coned_limbs)
{
    // Centre 0; limbs 0-1-2 (two cones towards the tip 2), 0-3-4 (one cone), 0-5 (none).
    const std::vector<LevelConstraint> star{{1, 0, 1}, {2, 1, 1}, {3, 0, 0}, {4, 3, 1}, {0, 5, 0}};
    EXPECT_EQ(solve_split_levels(6, star), (std::vector<int>{2, 1, 0, 2, 1, 2}));
}

TEST(SplitLevels, separate_components_are_each_as_coarse_as_possible)
{
    EXPECT_EQ(solve_split_levels(4, {{0, 1, 1}, {3, 2, 1}}), (std::vector<int>{0, 1, 1, 0}));
    EXPECT_EQ(solve_split_levels(3, {}), (std::vector<int>{0, 0, 0}));
}

TEST(SplitLevels, ring_with_one_cone_is_rejected_naming_the_cycle)
{
    const std::string error = error_of(4, {{0, 1, 0}, {1, 2, 0}, {2, 3, 1}, {3, 0, 0}});
    EXPECT_NE(error.find("inconsistent cycle"), std::string::npos) << error;
    EXPECT_NE(error.find("elements 0 -> 1 -> 2 -> 3 -> 0"), std::string::npos) << error;
    EXPECT_NE(error.find("change level by 1 around"), std::string::npos) << error;
    // An up and a down cone on the same ring cancel out.
    EXPECT_EQ(solve_split_levels(4, {{0, 1, 1}, {1, 2, 0}, {2, 3, -1}, {3, 0, 0}}), (std::vector<int>{0, 1, 1, 0}));
    // A cone from an element onto itself is a loop too.
    EXPECT_NE(error_of(2, {{1, 1, 1}}).find("elements 1 -> 1"), std::string::npos);
}

TEST(SplitLevels, rejects_bad_indices)
{
    EXPECT_THROW(solve_split_levels(2, {{0, 2, 0}}), InputError);
    EXPECT_THROW(solve_split_levels(2, {}, {0}), InputError);
}

TEST(SplitLevels, agrees_with_brute_force_on_random_systems)
{
    std::mt19937_64 random(6);
    int n_consistent = 0, n_inconsistent = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = 1 + static_cast<int>(random() % 5);
        const int m = static_cast<int>(random() % (n + 2));
        std::vector<LevelConstraint> constraints;
        for (int c = 0; c < m; ++c) {
            const int from = static_cast<int>(random() % n), to = static_cast<int>(random() % n);
            constraints.push_back({from, to, static_cast<int>(random() % 3) - 1});
        }
        std::vector<int> lower_bounds;
        if (random() % 2) {
            for (int i = 0; i < n; ++i) lower_bounds.push_back(static_cast<int>(random() % 3) - 1);
        }
        // The least solution exceeds the largest bound by at most n - 1 (a path of cones).
        const std::optional<std::vector<int>> expected = brute_force(n, constraints, lower_bounds, n + 1);
        if (expected) {
            ++n_consistent;
            EXPECT_EQ(solve_split_levels(n, constraints, lower_bounds), *expected) << "trial " << trial;
        } else {
            ++n_inconsistent;
            EXPECT_THROW(solve_split_levels(n, constraints, lower_bounds), InputError) << "trial " << trial;
        }
    }
    std::cout << "split levels vs brute force: " << n_consistent << " consistent, " << n_inconsistent
              << " inconsistent systems\n";
    EXPECT_GT(n_consistent, 100);
    EXPECT_GT(n_inconsistent, 50);
}

}  // namespace
}  // namespace skelhex
