// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/core/assert.h"

#include <string>

#include "skelhex/core/error.h"

namespace skelhex::detail {

void assertion_failed(const char* expr, const char* file, int line, const char* func)
{
    std::string name = file;
    name = name.substr(name.find_last_of('/') + 1);
    throw InternalError("internal check failed: " + std::string(expr) + " at " + name + ":" +
                        std::to_string(line) + " in " + func);
}

}  // namespace skelhex::detail
