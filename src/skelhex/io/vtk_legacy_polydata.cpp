// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/vtk_polydata.h"

namespace skelhex {
namespace {

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

std::string upper(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) {
        return static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    });
    return out;
}

std::string excerpt(std::string_view s)
{
    std::string out;
    for (const char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
    return "'" + out + (s.size() > 40 ? "...'" : "'");
}

/// Tokens of a legacy VTK file, and its binary blocks after a line.
class Cursor {
public:
    Cursor(std::string_view data, const std::string& file) : data_(data), file_(&file) {}

    /// From here on, errors name no line: binary data holds newline bytes too.
    void set_binary() { binary_ = true; }

    [[noreturn]] void fail(const std::string& what) const
    {
        if (binary_) throw InputError(*file_ + ": " + what);
        const auto line = 1 + std::count(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(std::min(pos_, data_.size())), '\n');
        throw InputError(*file_ + ":" + std::to_string(line) + ": " + what);
    }

    std::optional<std::string_view> token()
    {
        while (pos_ < data_.size() && is_space(data_[pos_])) ++pos_;
        if (pos_ >= data_.size()) return std::nullopt;
        const std::size_t start = pos_;
        while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
        return data_.substr(start, pos_ - start);
    }

    std::string_view required(const std::string& what)
    {
        const auto t = token();
        if (!t) fail("the file ends where " + what + " should be");
        return *t;
    }

    std::int64_t count(const std::string& what)
    {
        const std::string_view t = required(what);
        std::int64_t n = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
        if (ec != std::errc() || end != t.data() + t.size() || n < 0) fail(what + " " + excerpt(t) + " is not a count");
        if (static_cast<std::uint64_t>(n) > data_.size()) fail(what + " " + std::to_string(n) + " is larger than the file");
        return n;
    }

    std::string_view line()
    {
        const std::size_t end = std::min(data_.find('\n', pos_), data_.size());
        const std::string_view out = data_.substr(pos_, end - pos_);
        pos_ = std::min(end + 1, data_.size());
        return out;
    }

    void skip_to_next_line() { line(); }

    std::string_view bytes(std::uint64_t n)
    {
        if (n > data_.size() - pos_) fail("binary data ends early (" + std::to_string(n) + " bytes expected)");
        const std::string_view out = data_.substr(pos_, static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        return out;
    }

private:
    std::string_view data_;
    const std::string* file_;
    std::size_t pos_ = 0;
    bool binary_ = false;
};

struct ValueType {
    bool real = false;
    bool is_signed = true;
    int size = 4;
};

std::optional<ValueType> value_type(std::string_view name)
{
    const std::string n = upper(name);
    if (n == "FLOAT") return ValueType{true, true, 4};
    if (n == "DOUBLE") return ValueType{true, true, 8};
    if (n == "CHAR") return ValueType{false, true, 1};
    if (n == "UNSIGNED_CHAR") return ValueType{false, false, 1};
    if (n == "SHORT") return ValueType{false, true, 2};
    if (n == "UNSIGNED_SHORT") return ValueType{false, false, 2};
    if (n == "INT" || n == "VTKTYPEINT32") return ValueType{false, true, 4};
    if (n == "UNSIGNED_INT" || n == "VTKTYPEUINT32") return ValueType{false, false, 4};
    if (n == "LONG" || n == "VTKTYPEINT64" || n == "VTKIDTYPE") return ValueType{false, true, 8};
    if (n == "UNSIGNED_LONG" || n == "VTKTYPEUINT64") return ValueType{false, false, 8};
    return std::nullopt;
}

double big_endian_value(std::string_view bytes, const ValueType& type)
{
    std::uint64_t u = 0;
    for (const char c : bytes) u = u << 8 | static_cast<unsigned char>(c);
    if (type.real) return type.size == 4 ? std::bit_cast<float>(static_cast<std::uint32_t>(u)) : std::bit_cast<double>(u);
    if (!type.is_signed) return static_cast<double>(u);
    const int bits = 8 * type.size;
    return static_cast<double>(bits == 64 ? std::bit_cast<std::int64_t>(u)
                                          : static_cast<std::int64_t>(u << (64 - bits)) >> (64 - bits));
}

/// n values of `type`: whitespace-separated text, or big-endian binary after the current line.
std::vector<double> read_values(Cursor& in, bool binary, std::int64_t n, const ValueType& type, const std::string& what)
{
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(std::min<std::int64_t>(n, 1 << 20)));
    if (binary) {
        in.skip_to_next_line();
        const std::string_view bytes = in.bytes(static_cast<std::uint64_t>(n) * type.size);
        for (std::int64_t i = 0; i < n; ++i) values.push_back(big_endian_value(bytes.substr(i * type.size, type.size), type));
        return values;
    }
    for (std::int64_t i = 0; i < n; ++i) {
        const std::string_view t = in.required(what);
        double v = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size()) in.fail(what + ": " + excerpt(t) + " is not a number");
        values.push_back(v);
    }
    return values;
}

ValueType type_token(Cursor& in, const std::string& what)
{
    const std::string_view t = in.required("the type of " + what);
    const std::optional<ValueType> type = value_type(t);
    if (!type) in.fail(what + " has unknown type " + excerpt(t));
    return *type;
}

std::int64_t integer_of(Cursor& in, const std::string& what, double v)
{
    if (!(v >= -9.0e15 && v <= 9.0e15) || v != std::floor(v)) in.fail(what + " holds " + std::to_string(v) + ", not an integer");
    return static_cast<std::int64_t>(v);
}

/// Cells in the classic layout (n, then per cell its size and ids) or, when the next keyword is
/// OFFSETS, the layout of version 5.1 (offsets with a leading 0, then connectivity).
VtkCells read_cells(Cursor& in, bool binary, const std::string& kind, std::int64_t n_points)
{
    const std::int64_t first = in.count(kind + " count");
    const std::int64_t second = in.count(kind + " size");
    VtkCells cells;
    auto check_id = [&](double v) {
        const std::int64_t id = integer_of(in, kind, v);
        if (id < 0 || id >= n_points) in.fail(kind + ": point id " + std::to_string(id) + " out of range (" + std::to_string(n_points) + " points)");
        return id;
    };
    // Peek: a 5.1 file has OFFSETS next.
    Cursor peek = in;
    const std::optional<std::string_view> next = peek.token();
    if (next && upper(*next) == "OFFSETS") {
        in = peek;
        const std::vector<double> offsets = read_values(in, binary, first, type_token(in, kind + " offsets"), kind + " offsets");
        const std::string_view keyword = in.required("CONNECTIVITY");
        if (upper(keyword) != "CONNECTIVITY") in.fail("expected CONNECTIVITY, found " + excerpt(keyword));
        const std::vector<double> connectivity = read_values(in, binary, second, type_token(in, kind + " connectivity"), kind + " connectivity");
        if (offsets.empty() || offsets.front() != 0) in.fail(kind + ": the offsets do not start with 0");
        for (std::size_t c = 1; c < offsets.size(); ++c) {
            const std::int64_t end = integer_of(in, kind + " offsets", offsets[c]);
            if (end < cells.offsets.back() || end > second) in.fail(kind + ": offset " + std::to_string(end) + " is out of order or past the connectivity");
            cells.offsets.push_back(end);
        }
        for (std::int64_t i = 0; i < cells.offsets.back(); ++i) cells.connectivity.push_back(check_id(connectivity[i]));
        return cells;
    }
    const std::vector<double> values = read_values(in, binary, second, ValueType{false, true, 4}, kind);
    std::size_t i = 0;
    for (std::int64_t c = 0; c < first; ++c) {
        if (i >= values.size()) in.fail(kind + ": " + std::to_string(first) + " cells do not fit in size " + std::to_string(second));
        const std::int64_t k = integer_of(in, kind, values[i++]);
        if (k < 0 || static_cast<std::uint64_t>(k) > values.size() - i) in.fail(kind + ": cell " + std::to_string(c) + " has " + std::to_string(k) + " points, past the size given");
        for (std::int64_t j = 0; j < k; ++j) cells.connectivity.push_back(check_id(values[i++]));
        cells.offsets.push_back(static_cast<std::int64_t>(cells.connectivity.size()));
    }
    if (i != values.size()) in.fail(kind + ": size " + std::to_string(second) + " does not match its " + std::to_string(first) + " cells");
    return cells;
}

void skip_field(Cursor& in, bool binary)
{
    in.required("the field's name");
    const std::int64_t n_arrays = in.count("the field's number of arrays");
    for (std::int64_t a = 0; a < n_arrays; ++a) {
        const std::string name(in.required("a field array's name"));
        const std::int64_t n_components = in.count("the components of " + name);
        const std::int64_t n_tuples = in.count("the tuples of " + name);
        const ValueType type = type_token(in, name);
        read_values(in, binary, n_components * n_tuples, type, name);
    }
}

}  // namespace

VtkPolyData parse_vtk_legacy_polydata(std::string_view data, const std::string& file)
{
    Cursor in(data, file);
    if (in.line().substr(0, 22) != "# vtk DataFile Version") in.fail("not a legacy VTK file (the first line must be '# vtk DataFile Version ...')");
    in.line();  // title
    const std::string encoding = upper(in.required("ASCII or BINARY"));
    if (encoding != "ASCII" && encoding != "BINARY") in.fail("expected ASCII or BINARY, found " + excerpt(encoding));
    const bool binary = encoding == "BINARY";
    if (binary) in.set_binary();
    const std::string_view dataset = in.required("DATASET");
    const std::string_view kind = in.required("the dataset type");
    if (upper(dataset) != "DATASET" || upper(kind) != "POLYDATA") {
        in.fail("not VTK PolyData (expected 'DATASET POLYDATA', found " + excerpt(std::string(dataset) + " " + std::string(kind)) + ")");
    }
    VtkPolyData out;
    bool have_points = false;
    while (const std::optional<std::string_view> keyword = in.token()) {
        const std::string key = upper(*keyword);
        if (key == "POINTS") {
            const std::int64_t n = in.count("the number of points");
            const std::vector<double> xyz = read_values(in, binary, 3 * n, type_token(in, "POINTS"), "POINTS");
            for (std::size_t i = 0; i < xyz.size(); i += 3) {
                const Vec3 p(xyz[i], xyz[i + 1], xyz[i + 2]);
                if (!p.allFinite()) in.fail("point " + std::to_string(i / 3) + " is not finite");
                out.points.push_back(p);
            }
            have_points = true;
        } else if (key == "POLYGONS" || key == "LINES" || key == "TRIANGLE_STRIPS" || key == "VERTICES") {
            if (!have_points) in.fail(key + " before POINTS");
            const VtkCells cells = read_cells(in, binary, key, static_cast<std::int64_t>(out.points.size()));
            if (key == "POLYGONS") out.polys = cells;
            if (key == "LINES") out.lines = cells;
            if (key == "TRIANGLE_STRIPS") out.strips = cells;
        } else if (key == "FIELD") {
            skip_field(in, binary);
        } else if (key == "METADATA") {
            in.skip_to_next_line();
            while (true) {
                const std::string_view line = in.line();
                if (line.find_first_not_of(" \t\r") == std::string_view::npos) break;
            }
        } else if (key == "POINT_DATA" || key == "CELL_DATA") {
            break;
        } else {
            in.fail("unknown PolyData section " + excerpt(*keyword));
        }
    }
    if (!have_points || out.points.empty()) in.fail("no points");
    return out;
}

}  // namespace skelhex
