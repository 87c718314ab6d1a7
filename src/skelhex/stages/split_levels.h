// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

namespace skelhex {

/// One equation of the split propagation system (paper Sec. 5.2): level[to] = level[from] +
/// offset. Regular neighbours have offset 0; the tip and the base of a cone have offset 1
/// (from the tip to the base).
struct LevelConstraint {
    int from = 0;
    int to = 0;
    int offset = 0;
};

/// The least levels (number of 2 x 2 x 2 splits) of n_variables elements that satisfy every
/// constraint and level[i] >= lower_bounds[i] (0 when lower_bounds is empty). All constraints are
/// differences, so every connected set of elements has one free constant and the component-wise
/// least solution exists; it is found exactly by a weighted union-find (docs/design.md, "Split
/// levels"), in O(m alpha(n)), and minimises any level sum. Throws InputError naming the cycle when
/// the offsets around a cycle of constraints do not sum to zero (a cone on a loop), or when an
/// index is out of range.
std::vector<int> solve_split_levels(int n_variables,
                                    const std::vector<LevelConstraint>& constraints,
                                    const std::vector<int>& lower_bounds = {});

}  // namespace skelhex
