// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <functional>

namespace skelhex {

/// How far a long loop has come: `done` steps of `total`, or of an unknown number when `total`
/// is 0. A stage takes one in its options and calls it from the thread that called the stage,
/// often (a listener throttles); an empty one listens to nothing, and nothing a stage computes
/// depends on it.
using Progress = std::function<void(std::int64_t done, std::int64_t total)>;

inline void report_progress(const Progress& progress, std::int64_t done, std::int64_t total = 0)
{
    if (progress) progress(done, total);
}

}  // namespace skelhex
