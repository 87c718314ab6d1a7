// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/input_file.h"

#include <cerrno>
#include <fstream>
#include <string>
#include <system_error>

#include "skelhex/core/error.h"

namespace skelhex {

namespace fs = std::filesystem;

void check_can_read(const fs::path& path)
{
    auto fail = [&](const std::string& cause) {
        throw IoError(path.string() + ": cannot read: " + cause);
    };
    if (path.empty()) throw IoError("cannot read a file with an empty name");
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) fail("no such file");
    if (ec) fail(ec.message());
    if (fs::is_directory(status)) fail("is a directory");
    if (!fs::is_regular_file(status)) fail("not a regular file");
    errno = 0;
    const std::ifstream in(path, std::ios::binary);
    if (!in) fail(errno != 0 ? std::generic_category().message(errno) : "cannot open");
}

}  // namespace skelhex
