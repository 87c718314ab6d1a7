// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <string>
#include <string_view>

#include "skelhex/core/types.h"

/// The line reader, tokenizer and number formatting shared by the surface formats.
namespace skelhex::surface_io {

[[noreturn]] void fail(const std::string& where, const std::string& what);

std::string at_line(const std::string& file, int line);

bool is_space(char c);

/// Hands out the lines of a text one by one, counting them from 1.
class LineReader {
public:
    explicit LineReader(std::string_view text) : text_(text) {}

    bool next(std::string_view& line)
    {
        if (pos_ >= text_.size()) return false;
        std::size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        line = text_.substr(pos_, end - pos_);
        pos_ = end + 1;
        ++line_number_;
        return true;
    }

    int line_number() const { return line_number_; }

    std::size_t remaining_bytes() const { return pos_ >= text_.size() ? 0 : text_.size() - pos_; }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    int line_number_ = 0;
};

/// Splits off the next whitespace-separated token of `s`; empty when there is none.
std::string_view next_token(std::string_view& s);

std::string_view strip_comment(std::string_view line);

bool is_blank(std::string_view s);

std::string quoted(std::string_view token);

bool parse_double(std::string_view token, double& value);

bool parse_integer(std::string_view token, long long& value);

/// Shortest text that reads back as v, e.g. "1e+300" rather than std::to_string's 300 digits.
std::string number_text(double v);

long long parse_count(const std::string& where, std::string_view token, const char* what);

/// The next three tokens of `rest` as a point; fails at line `line` of `file` on a missing or
/// bad coordinate.
Vec3 parse_point(std::string_view& rest, const std::string& file, int line);

void append_number(std::string& out, double v);

void append_number(std::string& out, long long v);

template <typename T>
void append_little_endian(std::string& out, T value)
{
    std::array<char, sizeof(T)> bytes;
    std::memcpy(bytes.data(), &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
    out.append(bytes.data(), bytes.size());
}

}  // namespace skelhex::surface_io
