// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>

namespace skelhex {

/// Throws IoError "PATH: cannot read: CAUSE" unless path names a regular file that can be
/// opened for reading: missing, a directory, a path through a file, not a regular file (a
/// pipe would block), or no permission. Every reader calls it first, so that these causes read
/// alike whatever the format.
void check_can_read(const std::filesystem::path& path);

}  // namespace skelhex
