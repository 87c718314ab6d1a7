// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/swc_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "skelhex/core/error.h"

namespace skelhex {
namespace {

struct Sample {
    std::int64_t id = 0;
    Vec3 point;
    double radius = 0;
    std::int64_t parent = -1;
    int line = 0;
};

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::vector<std::string_view> tokens_of(std::string_view line)
{
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (true) {
        while (i < line.size() && is_space(line[i])) ++i;
        if (i >= line.size()) return tokens;
        std::size_t j = i;
        while (j < line.size() && !is_space(line[j])) ++j;
        tokens.push_back(line.substr(i, j - i));
        i = j;
    }
}

std::string excerpt(std::string_view s)
{
    std::string out;
    for (const char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
    return "'" + out + (s.size() > 40 ? "...'" : "'");
}

template <class T>
bool parse_number(std::string_view token, T& value)
{
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && end == token.data() + token.size();
}

Sample parse_sample(const std::string& where, const std::vector<std::string_view>& t)
{
    const auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
    if (t.size() < 7) fail("expected 7 columns 'id type x y z radius parent', found " + std::to_string(t.size()));
    Sample s;
    if (!parse_number(t[0], s.id) || s.id < 0) fail("sample id " + excerpt(t[0]) + " is not a non-negative integer");
    double type = 0;
    if (!parse_number(t[1], type)) fail("structure type " + excerpt(t[1]) + " is not a number");
    for (int k = 0; k < 3; ++k) {
        if (!parse_number(t[2 + k], s.point[k]) || !std::isfinite(s.point[k])) fail("coordinate " + excerpt(t[2 + k]) + " is not a finite number");
    }
    if (!parse_number(t[5], s.radius) || !std::isfinite(s.radius) || s.radius < 0) {
        fail("radius " + excerpt(t[5]) + " is not a finite number >= 0");
    }
    double parent = 0;
    if (!parse_number(t[6], parent) || parent != std::floor(parent) || std::abs(parent) > 9e15) {
        fail("parent id " + excerpt(t[6]) + " is not an integer");
    }
    s.parent = parent < 0 ? -1 : static_cast<std::int64_t>(parent);
    return s;
}

std::vector<Sample> read_samples(std::string_view text, const std::string& file, bool& extra_columns)
{
    std::vector<Sample> samples;
    int line_number = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++line_number;
        line = line.substr(0, std::min(line.find('#'), line.size()));
        const std::vector<std::string_view> tokens = tokens_of(line);
        if (tokens.empty()) continue;
        const std::string where = file + ":" + std::to_string(line_number);
        if (line.find('\0') != std::string_view::npos) throw InputError(where + ": binary data, not an SWC text file");
        samples.push_back(parse_sample(where, tokens));
        samples.back().line = line_number;
        extra_columns = extra_columns || tokens.size() > 7;
    }
    if (samples.empty()) throw InputError(file + ": no samples (an SWC line is 'id type x y z radius parent')");
    return samples;
}

}  // namespace

SkeletonRead parse_swc(std::string_view text, const std::string& file)
{
    bool extra_columns = false;
    const std::vector<Sample> samples = read_samples(text, file, extra_columns);
    std::unordered_map<std::int64_t, int> index_of;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto [it, fresh] = index_of.emplace(samples[i].id, static_cast<int>(i));
        if (!fresh) {
            throw InputError(file + ":" + std::to_string(samples[i].line) + ": sample id " + std::to_string(samples[i].id) +
                             " repeats line " + std::to_string(samples[it->second].line));
        }
    }
    // node[i]: the skeleton node of sample i; a sample at its parent's place shares the parent's.
    const int n = static_cast<int>(samples.size());
    std::vector<int> parent(n, -1);
    for (int i = 0; i < n; ++i) {
        if (samples[i].parent < 0) continue;
        const auto it = index_of.find(samples[i].parent);
        if (it == index_of.end()) {
            throw InputError(file + ":" + std::to_string(samples[i].line) + ": parent id " + std::to_string(samples[i].parent) +
                             " of sample " + std::to_string(samples[i].id) + " is not a sample of the file");
        }
        if (it->second == i) throw InputError(file + ":" + std::to_string(samples[i].line) + ": sample " + std::to_string(samples[i].id) + " is its own parent");
        parent[i] = it->second;
    }
    std::vector<int> representative(n);
    for (int i = 0; i < n; ++i) representative[i] = i;
    int n_merged = 0;
    for (int i = 0; i < n; ++i) {
        if (parent[i] >= 0 && samples[i].point == samples[parent[i]].point) {
            representative[i] = parent[i];
            ++n_merged;
        }
    }
    const auto root_of = [&](int i) {
        for (int steps = 0; representative[i] != i; ++steps) {
            if (steps > n) throw InputError(file + ": the parent ids form a cycle through sample " + std::to_string(samples[i].id));
            i = representative[i];
        }
        return i;
    };
    SkeletonRead read;
    std::vector<int> node(n, -1);
    for (int i = 0; i < n; ++i) {
        const int r = root_of(i);
        if (node[r] < 0) {
            node[r] = static_cast<int>(read.skeleton.points.size());
            read.skeleton.points.push_back(samples[r].point);
            read.skeleton.radii.push_back(samples[r].radius);
        }
        node[i] = node[r];
        read.skeleton.radii[node[i]] = std::max(read.skeleton.radii[node[i]], samples[i].radius);
    }
    for (int i = 0; i < n; ++i) {
        if (parent[i] >= 0 && node[i] != node[parent[i]]) read.skeleton.edges.push_back({node[parent[i]], node[i]});
    }
    if (n_merged > 0) {
        read.warnings.push_back(std::to_string(n_merged) + " samples at the same place as their parent merged into it (zero-length segments dropped)");
    }
    if (extra_columns) read.warnings.push_back("columns after the seventh ignored");
    return read;
}

}  // namespace skelhex
