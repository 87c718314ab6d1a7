// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

namespace skelhex::cli {

/// How much goes to stderr: -q keeps errors only, -v adds details.
enum class Verbosity { quiet, normal, verbose };

void set_verbosity(Verbosity verbosity);
Verbosity verbosity();

void log_info(const std::string& line);     ///< progress and summaries (not with -q)
void log_detail(const std::string& line);   ///< only with -v
void log_warning(const std::string& line);  ///< not with -q
void log_error(const std::string& line);    ///< always

}  // namespace skelhex::cli
