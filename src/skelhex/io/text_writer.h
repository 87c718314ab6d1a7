// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <charconv>
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>

#include "skelhex/core/types.h"
#include "skelhex/io/atomic_file.h"

namespace skelhex::detail {

/// Buffered text output; numbers are formatted with std::to_chars (locale-independent).
class Writer {
public:
    explicit Writer(std::ostream& file) : file_(file) { buffer_.reserve(buffer_size + 256); }

    Writer& operator<<(std::string_view s)
    {
        buffer_ += s;
        if (buffer_.size() >= buffer_size) flush();
        return *this;
    }

    Writer& operator<<(char c)
    {
        buffer_ += c;
        return *this;
    }

    Writer& operator<<(long long value)
    {
        std::array<char, 24> digits{};
        const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), value);
        return *this << std::string_view(digits.data(), result.ptr - digits.data());
    }

    Writer& operator<<(int value) { return *this << static_cast<long long>(value); }

    Writer& operator<<(std::size_t value) { return *this << static_cast<long long>(value); }

    /// 17 significant digits: reading the number back gives the same double.
    Writer& operator<<(double value)
    {
        std::array<char, 40> digits{};
        const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), value,
                                          std::chars_format::general, 17);
        return *this << std::string_view(digits.data(), result.ptr - digits.data());
    }

    void flush()
    {
        // A failed stream ignores the rest; write_file_atomically reports it once closed.
        file_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }

private:
    static constexpr std::size_t buffer_size = 1 << 20;
    std::ostream& file_;
    std::string buffer_;
};

/// Writes through a Writer to a temporary file in the same folder, then renames it over `path`.
template <typename Body>
void write_atomically(const std::filesystem::path& path, Body&& body)
{
    write_file_atomically(path, [&](std::ostream& file) {
        Writer out(file);
        body(out);
        out.flush();
    });
}

inline void write_point(Writer& out, const Vec3& p)
{
    out << p[0] << ' ' << p[1] << ' ' << p[2];
}

}  // namespace skelhex::detail
