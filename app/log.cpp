// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "log.h"

#include <cstdio>

namespace skelhex::cli {
namespace {

Verbosity current = Verbosity::normal;

void emit(const char* prefix, const std::string& line)
{
    std::fprintf(stderr, "skelhex: %s%s\n", prefix, line.c_str());
}

}  // namespace

void set_verbosity(Verbosity verbosity) { current = verbosity; }

Verbosity verbosity() { return current; }

void log_info(const std::string& line)
{
    if (current != Verbosity::quiet) emit("", line);
}

void log_detail(const std::string& line)
{
    if (current == Verbosity::verbose) emit("", line);
}

void log_warning(const std::string& line)
{
    if (current != Verbosity::quiet) emit("warning: ", line);
}

void log_error(const std::string& line) { emit("error: ", line); }

}  // namespace skelhex::cli
