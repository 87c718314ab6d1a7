// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdio>
#include <cstdlib>

namespace skelhex::fuzz {

/// Aborts, which libFuzzer reports as a crash, when what a reader promises does not hold.
inline void require(bool holds, const char* promise)
{
    if (holds) return;
    std::fprintf(stderr, "reader broke its promise: %s\n", promise);
    std::abort();
}

}  // namespace skelhex::fuzz
