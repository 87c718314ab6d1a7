// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace skelhex::detail {

[[noreturn]] void assertion_failed(const char* expr, const char* file, int line, const char* func);

}  // namespace skelhex::detail

/// Checks a cheap invariant; stays on in release builds and throws InternalError naming the
/// expression, file:line and function.
#define SKH_ASSERT(expr) \
    ((expr) ? static_cast<void>(0)                                                  \
            : ::skelhex::detail::assertion_failed(#expr, __FILE__, __LINE__, __func__))
