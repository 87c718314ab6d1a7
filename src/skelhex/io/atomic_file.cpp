// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <locale>
#include <string>

#include "skelhex/core/error.h"

namespace skelhex {

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write)
{
    std::filesystem::path temp = path;
    temp += ".partial";
    auto discard = [&] {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
    };
    try {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError(path.string() + ": cannot open for writing");
        out.imbue(std::locale::classic());
        write(out);
        out.close();
        if (!out) throw IoError(path.string() + ": write failed (disk full?)");
    } catch (...) {
        discard();
        throw;
    }
    std::error_code error;
    std::filesystem::rename(temp, path, error);
    if (error) {
        discard();
        throw IoError(path.string() + ": cannot write (" + error.message() + ")");
    }
}

void write_text_file(const std::filesystem::path& path, const std::string& text)
{
    write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void check_can_write(const std::filesystem::path& path)
{
    const std::filesystem::path folder =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error)) {
        throw IoError("cannot write " + path.string() + ": no folder " + folder.string());
    }
    if (std::filesystem::is_directory(path, error)) {
        throw IoError("cannot write " + path.string() + ": it is a folder");
    }
    // The temporary that the write itself would create, created and removed at once.
    std::filesystem::path temp = path;
    temp += ".partial";
    errno = 0;
    if (!std::ofstream(temp, std::ios::binary | std::ios::trunc)) {
        const int err = errno;
        throw IoError("cannot write " + path.string() +
                      (err ? std::string(": ") + std::strerror(err) : std::string()));
    }
    std::filesystem::remove(temp, error);
}

}  // namespace skelhex
