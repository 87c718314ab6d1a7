// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace skelhex {

/// Writes a file through a temporary sibling that is renamed into place, so that the file
/// appears complete or not at all. `write` fills the stream (classic locale, binary mode);
/// if it throws, or the stream fails, the temporary is removed and IoError is thrown.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

/// Writes text to a file atomically. Throws IoError.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// Throws IoError unless a file can be created at path: a command checks its outputs before
/// the work, rather than fail to write them after it.
void check_can_write(const std::filesystem::path& path);

}  // namespace skelhex
