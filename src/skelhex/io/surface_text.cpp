// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/surface_text.h"

#include <charconv>
#include <climits>
#include <system_error>

#include "skelhex/core/error.h"

namespace skelhex::surface_io {

[[noreturn]] void fail(const std::string& where, const std::string& what)
{
    throw InputError(where + ": " + what);
}

std::string at_line(const std::string& file, int line)
{
    return file + ":" + std::to_string(line);
}

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view next_token(std::string_view& s)
{
    std::size_t i = 0;
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    std::string_view token = s.substr(i, j - i);
    s.remove_prefix(j);
    return token;
}

std::string_view strip_comment(std::string_view line)
{
    std::size_t hash = line.find('#');
    return hash == std::string_view::npos ? line : line.substr(0, hash);
}

bool is_blank(std::string_view s)
{
    return std::all_of(s.begin(), s.end(), is_space);
}

std::string quoted(std::string_view token)
{
    constexpr std::size_t max_shown = 24;
    std::string shown;
    for (char c : token.substr(0, max_shown)) {
        shown += (c >= 32 && c < 127) ? c : '?';
    }
    if (token.size() > max_shown) shown += "...";
    return "'" + shown + "'";
}

bool parse_double(std::string_view token, double& value)
{
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const char* end = token.data() + token.size();
    auto [ptr, ec] = std::from_chars(token.data(), end, value);
    return ec == std::errc() && ptr == end && !token.empty();
}

bool parse_integer(std::string_view token, long long& value)
{
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const char* end = token.data() + token.size();
    auto [ptr, ec] = std::from_chars(token.data(), end, value);
    return ec == std::errc() && ptr == end && !token.empty();
}

std::string number_text(double v)
{
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, end);
}

long long parse_count(const std::string& where, std::string_view token, const char* what)
{
    long long value = 0;
    if (token.empty()) fail(where, std::string("missing ") + what + " count");
    if (!parse_integer(token, value))
        fail(where, std::string("bad ") + what + " count " + quoted(token));
    if (value < 0) fail(where, std::string("negative ") + what + " count " + std::to_string(value));
    if (value > INT_MAX)
        fail(where, std::string("too many ") + what + "s: " + std::to_string(value));
    return value;
}

void append_number(std::string& out, double v)
{
    char buffer[32];
    auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, ptr);
}

void append_number(std::string& out, long long v)
{
    char buffer[24];
    auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, ptr);
}

Vec3 parse_point(std::string_view& rest, const std::string& file, int line)
{
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
        const std::string_view token = next_token(rest);
        if (!parse_double(token, p[k])) {
            fail(at_line(file, line), token.empty() ? "vertex with fewer than 3 coordinates" : "bad coordinate " + quoted(token));
        }
    }
    return p;
}

}  // namespace skelhex::surface_io
