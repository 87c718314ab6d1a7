// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/core/parallel.h"

#include <algorithm>
#include <memory>
#include <mutex>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace skelhex {
namespace {

int requested_threads = 0;
std::mutex arena_mutex;
// An arena of its own rather than tbb::global_control, so that the setting does not reach
// other users of TBB in the process (CGAL, the caller).
std::unique_ptr<tbb::task_arena> arena;
// Raises TBB's cap of one thread per core when more threads are asked for.
std::unique_ptr<tbb::global_control> oversubscription;

// glibc reads sysfs on every call, and the polish makes thousands of short parallel loops.
int core_count()
{
    static const int n = static_cast<int>(std::max(std::thread::hardware_concurrency(), 1u));
    return n;
}

tbb::task_arena& current_arena(int n_threads)
{
    const std::lock_guard lock(arena_mutex);
    if (arena && arena->max_concurrency() == n_threads) return *arena;
    oversubscription.reset();
    if (n_threads > core_count()) {
        oversubscription = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(n_threads));
    }
    arena = std::make_unique<tbb::task_arena>(n_threads);
    return *arena;
}

}  // namespace

void set_thread_count(int n_threads)
{
    requested_threads = std::max(n_threads, 0);
}

int thread_count()
{
    if (requested_threads > 0) return requested_threads;
    return core_count();
}

void parallel_for(std::size_t n, const std::function<void(std::size_t begin, std::size_t end)>& body)
{
    if (n == 0) return;
    const int n_threads = thread_count();
    if (n_threads == 1 || n == 1) {
        body(0, n);
        return;
    }
    current_arena(n_threads).execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n),
                          [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    });
}

}  // namespace skelhex
