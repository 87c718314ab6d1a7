// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <climits>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "skelhex/core/error.h"

/// What the hex mesh readers share: the text of a file, its tokens, and messages that name
/// the file and the line.
namespace skelhex::detail {

char lower(char c);

std::string lower(std::string_view s);

/// ASCII comparison without case (keywords).
bool iequals(std::string_view a, std::string_view b);

std::string errno_message(int err);

/// A token as it may appear in a message: short, printable.
std::string shown(std::string_view token);

bool is_blank(char c);

std::optional<long long> to_integer(std::string_view s);

std::optional<double> to_real(std::string_view s);

std::string read_file(const std::filesystem::path& path);

/// The line that starts at `pos`, without its end of line; `pos` moves to the next line.
std::string_view next_line(std::string_view text, std::size_t& pos);

/// The text of a file being read, and the name its messages use.
struct Source {
    std::string_view text;
    std::string name;

    int line_of(std::size_t pos) const
    {
        pos = std::min(pos, text.size());
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
    }

    /// Throws an InputError naming the file and the line that holds byte `pos`.
    [[noreturn]] void fail(std::size_t pos, const std::string& message) const
    {
        throw InputError(name + ":" + std::to_string(line_of(pos)) + ": " + message);
    }

    /// Throws an InputError about the file as a whole.
    [[noreturn]] void fail_file(const std::string& message) const
    {
        throw InputError(name + ": " + message);
    }
};

/// Splits a text into blank-separated tokens; optional comments run from `comment` to the end
/// of the line. Numbers are parsed with std::from_chars (locale-independent).
class Scanner {
public:
    explicit Scanner(const Source& src, char comment = '\0', std::size_t pos = 0)
        : src_(src), comment_(comment), pos_(pos), last_(pos)
    {}

    std::size_t pos() const { return pos_; }

    /// Where the last token started (for messages).
    std::size_t last() const { return last_; }

    void seek(std::size_t pos) { pos_ = last_ = pos; }

    std::size_t remaining() const { return src_.text.size() - pos_; }

    /// Skips blanks and comments; true if a token follows.
    bool skip_blanks()
    {
        const std::string_view t = src_.text;
        while (pos_ < t.size()) {
            const char c = t[pos_];
            if (is_blank(c)) {
                ++pos_;
            } else if (comment_ != '\0' && c == comment_) {
                while (pos_ < t.size() && t[pos_] != '\n') ++pos_;
            } else {
                return true;
            }
        }
        return false;
    }

    /// The next token, or an empty view at the end of the text.
    std::string_view token()
    {
        if (!skip_blanks()) {
            last_ = pos_;
            return {};
        }
        const std::string_view t = src_.text;
        last_ = pos_;
        while (pos_ < t.size() && !is_blank(t[pos_])) ++pos_;
        return t.substr(last_, pos_ - last_);
    }

    std::string_view peek()
    {
        const std::size_t pos = pos_, last = last_;
        const std::string_view t = token();
        pos_ = pos;
        last_ = last;
        return t;
    }

    /// The next token, which must exist.
    std::string_view required_token(std::string_view what)
    {
        const std::string_view t = token();
        if (t.empty()) fail("unexpected end of file, expected " + std::string(what));
        return t;
    }

    long long integer(std::string_view what)
    {
        const std::string_view t = required_token(what);
        const std::optional<long long> value = to_integer(t);
        if (!value) fail("expected " + std::string(what) + ", found " + shown(t));
        return *value;
    }

    double real(std::string_view what)
    {
        const std::string_view t = required_token(what);
        const std::optional<double> value = to_real(t);
        if (!value) fail("expected " + std::string(what) + ", found " + shown(t));
        return *value;
    }

    /// Reads a keyword that must come next (compared without case).
    void expect(std::string_view keyword)
    {
        const std::string_view t = required_token(keyword);
        if (!iequals(t, keyword)) {
            fail("expected " + std::string(keyword) + ", found " + shown(t));
        }
    }

    /// Reads an element count; it must be non-negative, fit an int and leave room in the rest
    /// of the file for `per_item` numbers per item (each one character and a blank at least).
    int count(std::string_view what, long long per_item)
    {
        const long long n = integer("the number of " + std::string(what));
        if (n < 0) fail("negative number of " + std::string(what) + ": " + std::to_string(n));
        const long long room = static_cast<long long>(remaining()) + 1;
        if (n > INT_MAX || 2 * n * std::max(per_item, 0LL) > room) {
            fail("the number of " + std::string(what) + ", " + std::to_string(n) +
                 ", is larger than the file can hold");
        }
        return static_cast<int>(n);
    }

    /// Moves past the end of the current line; fails at the end of the text.
    void skip_line()
    {
        const std::size_t eol = src_.text.find('\n', pos_);
        if (eol == std::string_view::npos) {
            pos_ = src_.text.size();
            fail("unexpected end of file");
        }
        pos_ = eol + 1;
    }

    [[noreturn]] void fail(const std::string& message) const { src_.fail(last_, message); }

private:
    const Source& src_;
    char comment_;
    std::size_t pos_;
    std::size_t last_;
};

}  // namespace skelhex::detail
