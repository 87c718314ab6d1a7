// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/text_scanner.h"

#include <cerrno>
#include <charconv>
#include <fstream>
#include <system_error>

namespace skelhex::detail {

namespace fs = std::filesystem;

char lower(char c)
{
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

std::string lower(std::string_view s)
{
    std::string out(s);
    for (char& c : out) c = lower(c);
    return out;
}

/// ASCII comparison without case (keywords).
bool iequals(std::string_view a, std::string_view b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (lower(a[i]) != lower(b[i])) return false;
    }
    return true;
}

std::string errno_message(int err)
{
    return std::error_code(err, std::generic_category()).message();
}

/// A token as it may appear in a message: short, printable.
std::string shown(std::string_view token)
{
    constexpr std::size_t max_shown = 24;
    std::string out;
    for (std::size_t i = 0; i < token.size() && i < max_shown; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
    }
    if (token.size() > max_shown) out += "...";
    return "'" + out + "'";
}

bool is_blank(char c)
{
    return c == ' ' || (c >= '\t' && c <= '\r');
}

std::optional<long long> to_integer(std::string_view s)
{
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    long long value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
}

std::optional<double> to_real(std::string_view s)
{
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
}

std::string read_file(const fs::path& path)
{
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw IoError("cannot read " + path.string() + ": a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError("cannot open " + path.string() + ": " + errno_message(errno));
    std::string data;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size > 0) {
        data.resize(static_cast<std::size_t>(size));
        in.read(data.data(), size);
        if (in.gcount() != size) throw IoError("cannot read " + path.string());
    }
    return data;
}

/// The line that starts at `pos`, without its end of line; `pos` moves to the next line.
std::string_view next_line(std::string_view text, std::size_t& pos)
{
    const std::size_t begin = std::min(pos, text.size());
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    pos = std::min(end + 1, text.size());
    std::string_view line = text.substr(begin, end - begin);
    while (!line.empty() && is_blank(line.back())) line.remove_suffix(1);
    while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
    return line;
}

}  // namespace skelhex::detail
