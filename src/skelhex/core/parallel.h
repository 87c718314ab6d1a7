// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <functional>

namespace skelhex {

/// Number of threads of skelhex's parallel loops; 0 (the default) means the hardware
/// concurrency. No result of skelhex depends on it. Call it between runs, not during one.
void set_thread_count(int n_threads);

/// The number of threads the parallel loops use now (at least 1).
int thread_count();

/// Calls body(begin, end) on disjoint ranges that cover [0, n), on up to thread_count()
/// threads (TBB). The ranges and their order vary, so body must write only to the outputs of
/// its own indices; sums over indices go to a per-index buffer reduced afterwards in index order.
void parallel_for(std::size_t n, const std::function<void(std::size_t begin, std::size_t end)>& body);

}  // namespace skelhex
