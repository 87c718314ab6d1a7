// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <locale>
#include <string>
#include <system_error>

#include "skelhex/core/error.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

/// A fresh hidden name next to path for its temporary, so that two writers of one path, or a
/// check and a write, never share it.
fs::path temporary_path(const fs::path& path)
{
    static std::atomic<unsigned long long> counter{0};
    const auto ticks = static_cast<unsigned long long>(
        std::chrono::steady_clock::now().time_since_epoch().count());
    const unsigned long long id = ticks * 1000003ULL + counter.fetch_add(1);
    std::string name = ".";
    name += path.filename().string();
    name += '.';
    name += std::to_string(id);
    name += ".tmp";
    return path.parent_path() / name;
}

std::string reason(int err)
{
    return err != 0 ? std::string(": ") + std::strerror(err) : std::string();
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write)
{
    const fs::path temp = temporary_path(path);
    auto discard = [&] {
        std::error_code ignored;
        fs::remove(temp, ignored);
    };
    try {
        errno = 0;
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError("cannot write " + path.string() + reason(errno));
        out.imbue(std::locale::classic());
        write(out);
        out.close();
        if (!out) throw IoError("cannot write " + path.string() + ": write failed (disk full?)");
    } catch (...) {
        discard();
        throw;
    }
    std::error_code error;
    fs::rename(temp, path, error);
    if (error) {
        discard();
        throw IoError("cannot write " + path.string() + ": " + error.message());
    }
}

void write_text_file(const fs::path& path, const std::string& text)
{
    write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void check_can_write(const fs::path& path)
{
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
        throw IoError("cannot write " + path.string() + ": no folder " + folder.string());
    }
    if (fs::is_directory(path, error)) {
        throw IoError("cannot write " + path.string() + ": it is a folder");
    }
    // A temporary like the write's own, created and removed at once.
    const fs::path temp = temporary_path(path);
    errno = 0;
    if (!std::ofstream(temp, std::ios::binary | std::ios::trunc)) {
        throw IoError("cannot write " + path.string() + reason(errno));
    }
    fs::remove(temp, error);
}

}  // namespace skelhex
