// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/tri_mesh_io.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "skelhex/core/error.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/input_file.h"
#include "skelhex/io/vtk_polydata.h"

namespace skelhex {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& where, const std::string& what)
{
    throw InputError(where + ": " + what);
}

std::string at_line(const std::string& file, int line)
{
    return file + ":" + std::to_string(line);
}

std::string lower_extension(const fs::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) {
        return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    });
    return ext;
}

std::string read_whole_file(const fs::path& path)
{
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw IoError("cannot read " + path.string() + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw IoError("cannot open " + path.string() + ": " +
                      std::generic_category().message(errno));
    }
    std::string data;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) data.append(buffer, in.gcount());
    if (in.bad()) throw IoError("cannot read " + path.string());
    return data;
}

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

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

/// Shortest text that reads back as v, e.g. "1e+300" rather than std::to_string's 300 digits.
std::string number_text(double v)
{
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, end);
}

/// Collects points and polygons, fan-triangulates, and checks indices once all is read.
class MeshBuilder {
public:
    /// Origins are line numbers for text formats; for binary ones they are record numbers of
    /// the elements named `point_record` and `polygon_record`.
    MeshBuilder(std::string file,
                bool origin_is_line,
                std::string point_record,
                std::string polygon_record,
                int index_base)
        : file_(std::move(file)),
          origin_is_line_(origin_is_line),
          point_record_(std::move(point_record)),
          polygon_record_(std::move(polygon_record)),
          index_base_(index_base)
    {}

    std::string where(int origin, const std::string& record) const
    {
        if (origin_is_line_) return at_line(file_, origin);
        return file_ + ": " + record + " " + std::to_string(origin);
    }

    void add_point(const Vec3& p, int origin)
    {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
            fail(where(origin, point_record_), "non-finite vertex coordinate");
        }
        mesh_.points.push_back(p);
    }

    int n_points() const { return static_cast<int>(mesh_.points.size()); }

    /// Takes a polygon of (0-based, unchecked) indices.
    void add_polygon(const std::vector<long long>& corners, int origin)
    {
        if (corners.size() < 3) {
            fail(where(origin, polygon_record_),
                 "face with " + std::to_string(corners.size()) + " vertices (at least 3 needed)");
        }
        for (long long c : corners) {
            if (c < 0 || c > INT_MAX) fail(where(origin, polygon_record_), out_of_range_message(c));
        }
        if (corners.size() > 3) ++n_split_polygons_;
        for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
            mesh_.triangles.push_back({static_cast<int>(corners[0]), static_cast<int>(corners[i]),
                                       static_cast<int>(corners[i + 1])});
            triangle_origin_.push_back(origin);
        }
    }

    TriMeshRead finish()
    {
        const int n = n_points();
        for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
            for (int c : mesh_.triangles[t]) {
                if (c >= n)
                    fail(where(triangle_origin_[t], polygon_record_), out_of_range_message(c));
            }
        }
        if (mesh_.triangles.empty()) fail(file_, "no triangles");
        TriMeshRead result;
        result.mesh = std::move(mesh_);
        if (n_split_polygons_ > 0) {
            result.warnings.push_back(file_ + ": " + std::to_string(n_split_polygons_) +
                                      " polygons with more than 3 vertices split into triangles");
        }
        return result;
    }

private:
    std::string out_of_range_message(long long c) const
    {
        return "face index " + std::to_string(c + index_base_) + " out of range (" +
               std::to_string(n_points()) + " vertices)";
    }

    std::string file_;
    bool origin_is_line_;
    std::string point_record_;
    std::string polygon_record_;
    int index_base_;
    TriMesh mesh_;
    std::vector<int> triangle_origin_;
    int n_split_polygons_ = 0;
};

// ---------------------------------------------------------------------------------------- OBJ

TriMeshRead read_obj(const std::string& file, std::string_view text)
{
    MeshBuilder builder(file, true, "", "", 1);
    LineReader lines(text);
    std::string_view line;
    std::vector<long long> corners;
    while (lines.next(line)) {
        const int number = lines.line_number();
        std::string_view rest = strip_comment(line);
        std::string_view keyword = next_token(rest);
        if (keyword == "v") {
            Vec3 p;
            for (int k = 0; k < 3; ++k) {
                std::string_view token = next_token(rest);
                if (!parse_double(token, p[k])) {
                    fail(at_line(file, number), token.empty()
                                                    ? "vertex with fewer than 3 coordinates"
                                                    : "bad coordinate " + quoted(token));
                }
            }
            builder.add_point(p, number);
        } else if (keyword == "f") {
            corners.clear();
            for (std::string_view token = next_token(rest); !token.empty();
                 token = next_token(rest)) {
                std::string_view index_text = token.substr(0, token.find('/'));
                long long index = 0;
                if (!parse_integer(index_text, index)) {
                    fail(at_line(file, number), "bad face index " + quoted(token));
                }
                if (index == 0) fail(at_line(file, number), "face index 0 (OBJ counts from 1)");
                if (index < 0) {
                    // Relative to the vertices read so far: -1 is the last one.
                    index += builder.n_points();
                    if (index < 0) {
                        fail(at_line(file, number),
                             "relative face index " + quoted(token) + " before the first vertex");
                    }
                } else {
                    index -= 1;
                }
                corners.push_back(index);
            }
            builder.add_polygon(corners, number);
        }
        // vn, vt, vp, l, p, g, o, s, usemtl, mtllib and unknown statements carry nothing we need.
    }
    return builder.finish();
}

// ---------------------------------------------------------------------------------------- OFF

/// Returns the next line that holds more than comments and blanks, without its comment.
bool next_content_line(LineReader& lines, std::string_view& content)
{
    std::string_view line;
    while (lines.next(line)) {
        content = strip_comment(line);
        if (!is_blank(content)) return true;
    }
    return false;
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

TriMeshRead read_off(const std::string& file, std::string_view text)
{
    LineReader lines(text);
    std::string_view content;
    if (!next_content_line(lines, content)) fail(file, "no OFF header or counts");
    std::string_view rest = content;
    std::string_view first = next_token(rest);
    if (first.size() >= 3 && first.substr(first.size() - 3) == "OFF") {
        std::string_view prefix = first.substr(0, first.size() - 3);
        if (prefix.find_first_not_of("STCN") != std::string_view::npos) {
            fail(at_line(file, lines.line_number()), "unsupported OFF variant " + quoted(first));
        }
        std::string_view peek = rest;
        if (next_token(peek) == "BINARY")
            fail(at_line(file, lines.line_number()), "binary OFF is not supported");
        if (is_blank(rest) && !next_content_line(lines, rest)) fail(file, "missing OFF counts");
    } else {
        rest = content;  // the header keyword is optional
    }
    const std::string where = at_line(file, lines.line_number());
    const long long n_vertices = parse_count(where, next_token(rest), "vertex");
    const long long n_faces = parse_count(where, next_token(rest), "face");
    // No vertex line is shorter than "0 0 0\n" and no face line shorter than "0\n"; the last
    // line may lack its newline.
    const long long needed = 6 * n_vertices + 2 * n_faces - 1;
    if (needed > static_cast<long long>(lines.remaining_bytes())) {
        fail(where, "declares " + std::to_string(n_vertices) + " vertices and " +
                        std::to_string(n_faces) + " faces, more than the " +
                        std::to_string(lines.remaining_bytes()) + " bytes left can hold");
    }

    MeshBuilder builder(file, true, "", "", 0);
    for (long long i = 0; i < n_vertices; ++i) {
        if (!next_content_line(lines, content)) {
            fail(file, "ends after " + std::to_string(i) + " of " + std::to_string(n_vertices) +
                           " vertices");
        }
        const int number = lines.line_number();
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            std::string_view token = next_token(content);
            if (!parse_double(token, p[k])) {
                fail(at_line(file, number), token.empty() ? "vertex with fewer than 3 coordinates"
                                                          : "bad coordinate " + quoted(token));
            }
        }
        builder.add_point(p, number);
    }
    std::vector<long long> corners;
    for (long long i = 0; i < n_faces; ++i) {
        if (!next_content_line(lines, content)) {
            fail(file,
                 "ends after " + std::to_string(i) + " of " + std::to_string(n_faces) + " faces");
        }
        const int number = lines.line_number();
        long long n = 0;
        std::string_view token = next_token(content);
        if (!parse_integer(token, n)) fail(at_line(file, number), "bad face size " + quoted(token));
        if (n < 0) fail(at_line(file, number), "negative face size " + std::to_string(n));
        corners.clear();
        for (long long k = 0; k < n; ++k) {
            token = next_token(content);
            long long index = 0;
            if (token.empty()) {
                fail(at_line(file, number), "face declares " + std::to_string(n) +
                                                " vertices but lists " + std::to_string(k));
            }
            if (!parse_integer(token, index)) {
                fail(at_line(file, number), "bad face index " + quoted(token));
            }
            corners.push_back(index);
        }
        builder.add_polygon(corners, number);
    }
    return builder.finish();
}

// ---------------------------------------------------------------------------------------- PLY

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool parse_ply_type(std::string_view name, PlyType& type)
{
    static const std::pair<std::string_view, PlyType> names[] = {
        {"char", PlyType::int8},       {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
        {"uint8", PlyType::uint8},     {"short", PlyType::int16},     {"int16", PlyType::int16},
        {"ushort", PlyType::uint16},   {"uint16", PlyType::uint16},   {"int", PlyType::int32},
        {"int32", PlyType::int32},     {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
        {"float", PlyType::float32},   {"float32", PlyType::float32}, {"double", PlyType::float64},
        {"float64", PlyType::float64},
    };
    for (const auto& [n, t] : names) {
        if (n == name) {
            type = t;
            return true;
        }
    }
    return false;
}

int ply_type_size(PlyType type)
{
    switch (type) {
        case PlyType::int8:
        case PlyType::uint8:
            return 1;
        case PlyType::int16:
        case PlyType::uint16:
            return 2;
        case PlyType::int32:
        case PlyType::uint32:
        case PlyType::float32:
            return 4;
        case PlyType::float64:
            return 8;
    }
    return 0;
}

bool ply_type_is_integer(PlyType type)
{
    return type != PlyType::float32 && type != PlyType::float64;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::float32;
    bool is_list = false;
    PlyType count_type = PlyType::uint8;
};

struct PlyElement {
    std::string name;
    long long count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

struct PlyHeader {
    PlyFormat format = PlyFormat::ascii;
    std::vector<PlyElement> elements;
    std::size_t data_offset = 0;  ///< first byte after end_header's line
    int data_line = 0;            ///< line number of the first data line (ASCII)
};

PlyHeader read_ply_header(const std::string& file, std::string_view text)
{
    PlyHeader header;
    LineReader lines(text);
    std::string_view line;
    if (!lines.next(line) || next_token(line) != "ply") fail(file, "missing 'ply' magic line");
    bool has_format = false;
    bool ended = false;
    while (!ended && lines.next(line)) {
        const std::string where = at_line(file, lines.line_number());
        std::string_view rest = line;
        std::string_view keyword = next_token(rest);
        if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
        if (keyword == "format") {
            std::string_view name = next_token(rest);
            if (name == "ascii") {
                header.format = PlyFormat::ascii;
            } else if (name == "binary_little_endian") {
                header.format = PlyFormat::binary_little_endian;
            } else if (name == "binary_big_endian") {
                header.format = PlyFormat::binary_big_endian;
            } else {
                fail(where, "unknown PLY format " + quoted(name));
            }
            has_format = true;
        } else if (keyword == "element") {
            PlyElement element;
            element.name = std::string(next_token(rest));
            std::string_view count = next_token(rest);
            if (element.name.empty()) fail(where, "element without a name");
            element.count = parse_count(where, count, "element");
            header.elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (header.elements.empty()) fail(where, "property before any element");
            PlyProperty property;
            std::string_view type = next_token(rest);
            if (type == "list") {
                property.is_list = true;
                std::string_view count_type = next_token(rest);
                if (!parse_ply_type(count_type, property.count_type) ||
                    !ply_type_is_integer(property.count_type)) {
                    fail(where, "bad list count type " + quoted(count_type));
                }
                type = next_token(rest);
            }
            if (!parse_ply_type(type, property.type))
                fail(where, "unknown property type " + quoted(type));
            property.name = std::string(next_token(rest));
            if (property.name.empty()) fail(where, "property without a name");
            header.elements.back().properties.push_back(std::move(property));
        } else if (keyword == "end_header") {
            ended = true;
        } else {
            fail(where, "unexpected header line starting with " + quoted(keyword));
        }
    }
    if (!ended) fail(file, "PLY header has no end_header");
    if (!has_format) fail(file, "PLY header has no format line");
    header.data_offset = text.size() - lines.remaining_bytes();
    header.data_line = lines.line_number() + 1;
    return header;
}

/// Reads the values of one PLY record property after property, as doubles.
class PlyValueSource {
public:
    virtual ~PlyValueSource() = default;
    virtual double value(PlyType type) = 0;
    /// Where the current record is, for messages.
    virtual std::string where() const = 0;
    /// The line (ASCII) or the record number (binary) of the current record.
    virtual int origin() const = 0;
    virtual void start_record(const std::string& element, long long index) = 0;
};

class PlyAsciiSource final : public PlyValueSource {
public:
    PlyAsciiSource(std::string file, std::string_view data, int first_line)
        : file_(std::move(file)), lines_(data), first_line_(first_line)
    {}

    void start_record(const std::string& element, long long index) override
    {
        std::string_view line;
        do {
            if (!lines_.next(line)) {
                fail(file_, "ends before " + element + " " + std::to_string(index) +
                                " (fewer records than declared)");
            }
        } while (is_blank(line));
        rest_ = line;
    }

    double value(PlyType) override
    {
        std::string_view token = next_token(rest_);
        double v = 0;
        if (token.empty()) fail(where(), "record has fewer values than its properties");
        if (!parse_double(token, v)) fail(where(), "bad number " + quoted(token));
        return v;
    }

    std::string where() const override { return at_line(file_, origin()); }

    int origin() const override { return first_line_ + lines_.line_number() - 1; }

private:
    std::string file_;
    LineReader lines_;
    int first_line_;
    std::string_view rest_;
};

class PlyBinarySource final : public PlyValueSource {
public:
    PlyBinarySource(std::string file, std::string_view data, bool big_endian)
        : file_(std::move(file)), data_(data), big_endian_(big_endian)
    {}

    void start_record(const std::string& element, long long index) override
    {
        element_ = element;
        index_ = index;
    }

    double value(PlyType type) override
    {
        switch (type) {
            case PlyType::int8:
                return read<std::int8_t>();
            case PlyType::uint8:
                return read<std::uint8_t>();
            case PlyType::int16:
                return read<std::int16_t>();
            case PlyType::uint16:
                return read<std::uint16_t>();
            case PlyType::int32:
                return read<std::int32_t>();
            case PlyType::uint32:
                return read<std::uint32_t>();
            case PlyType::float32:
                return read<float>();
            case PlyType::float64:
                return read<double>();
        }
        return 0;
    }

    std::string where() const override
    {
        return file_ + ": " + element_ + " " + std::to_string(index_);
    }

    int origin() const override { return static_cast<int>(index_); }

private:
    template <typename T>
    T read()
    {
        if (data_.size() - pos_ < sizeof(T)) {
            fail(where(), "file is truncated (binary data ends inside this record)");
        }
        std::array<unsigned char, sizeof(T)> bytes;
        std::memcpy(bytes.data(), data_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        if (big_endian_ != (std::endian::native == std::endian::big)) {
            std::reverse(bytes.begin(), bytes.end());
        }
        T v;
        std::memcpy(&v, bytes.data(), sizeof(T));
        return v;
    }

    std::string file_;
    std::string_view data_;
    bool big_endian_;
    std::size_t pos_ = 0;
    std::string element_;
    long long index_ = 0;
};

TriMeshRead read_ply(const std::string& file, std::string_view text)
{
    const PlyHeader header = read_ply_header(file, text);
    const std::string_view data = text.substr(header.data_offset);
    const bool binary = header.format != PlyFormat::ascii;

    // Every record takes at least this many bytes; declared counts beyond the file are rejected
    // before anything is allocated.
    unsigned long long needed = 0;
    for (const PlyElement& element : header.elements) {
        unsigned long long record = 0;
        for (const PlyProperty& p : element.properties) {
            record += binary ? ply_type_size(p.is_list ? p.count_type : p.type) : 2;
        }
        needed += static_cast<unsigned long long>(element.count) * std::max(record, 1ull);
    }
    if (needed > data.size() + (binary ? 0 : 1)) {
        fail(file, "header declares more data than the file holds (" + std::to_string(needed) +
                       " bytes needed, " + std::to_string(data.size()) + " present): truncated?");
    }

    const PlyElement* vertex = nullptr;
    const PlyElement* face = nullptr;
    for (const PlyElement& element : header.elements) {
        if (element.name == "vertex" && vertex == nullptr) vertex = &element;
        if (element.name == "face" && face == nullptr) face = &element;
    }
    if (vertex == nullptr) fail(file, "no vertex element");
    if (face == nullptr) fail(file, "no face element (no triangles)");
    std::array<int, 3> xyz = {-1, -1, -1};
    for (int i = 0; i < static_cast<int>(vertex->properties.size()); ++i) {
        const PlyProperty& p = vertex->properties[i];
        for (int k = 0; k < 3; ++k) {
            if (p.name == std::string(1, static_cast<char>('x' + k)) && !p.is_list) xyz[k] = i;
        }
    }
    if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) fail(file, "vertex element lacks x, y or z");
    int indices = -1;
    for (int i = 0; i < static_cast<int>(face->properties.size()); ++i) {
        const PlyProperty& p = face->properties[i];
        if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index") && indices < 0) {
            indices = i;
        }
    }
    if (indices < 0) fail(file, "face element has no vertex_indices list");

    std::unique_ptr<PlyValueSource> source;
    if (binary) {
        source = std::make_unique<PlyBinarySource>(file, data,
                                                   header.format == PlyFormat::binary_big_endian);
    } else {
        source = std::make_unique<PlyAsciiSource>(file, data, header.data_line);
    }

    MeshBuilder builder(file, !binary, "vertex", "face", 0);
    std::vector<long long> corners;
    for (const PlyElement& element : header.elements) {
        const bool is_vertex = &element == vertex;
        const bool is_face = &element == face;
        for (long long r = 0; r < element.count; ++r) {
            source->start_record(element.name, r);
            Vec3 p = Vec3::Zero();
            for (int i = 0; i < static_cast<int>(element.properties.size()); ++i) {
                const PlyProperty& property = element.properties[i];
                if (!property.is_list) {
                    const double v = source->value(property.type);
                    for (int k = 0; k < 3; ++k) {
                        if (is_vertex && xyz[k] == i) p[k] = v;
                    }
                    continue;
                }
                const double n = source->value(property.count_type);
                if (n < 0) fail(source->where(), "negative list size " + number_text(n));
                // ASCII holds any number here; one that is no count would overflow the loop.
                if (!std::isfinite(n) || n != std::floor(n) || n > INT_MAX) {
                    fail(source->where(), "list size " + number_text(n) + " is not a count");
                }
                const bool keep = is_face && i == indices;
                if (keep) corners.clear();
                for (long long k = 0; k < static_cast<long long>(n); ++k) {
                    const double v = source->value(property.type);
                    if (keep) {
                        if (v != std::floor(v) || !std::isfinite(v)) {
                            fail(source->where(), "non-integer vertex index");
                        }
                        corners.push_back(static_cast<long long>(std::clamp(v, -1.0, 1e15)));
                    }
                }
            }
            if (is_vertex) builder.add_point(p, source->origin());
            if (is_face) builder.add_polygon(corners, source->origin());
        }
    }
    return builder.finish();
}

// ---------------------------------------------------------------------------------------- STL

/// Merges corners with exactly the same coordinates, as STL repeats them per triangle.
class CornerWelder {
public:
    explicit CornerWelder(MeshBuilder& builder) : builder_(builder) {}

    long long add(const Vec3& p, int origin)
    {
        // +0.0 turns -0 into +0 so that both weld.
        const std::array<double, 3> key = {p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
        auto [it, inserted] = index_.try_emplace(key, builder_.n_points());
        if (inserted) builder_.add_point(p, origin);
        return it->second;
    }

private:
    struct Hash {
        std::size_t operator()(const std::array<double, 3>& k) const
        {
            std::uint64_t h = 0x9e3779b97f4a7c15ull;
            for (double d : k) {
                h ^= std::bit_cast<std::uint64_t>(d) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            }
            return static_cast<std::size_t>(h);
        }
    };

    MeshBuilder& builder_;
    std::unordered_map<std::array<double, 3>, int, Hash> index_;
};

TriMeshRead read_binary_stl(const std::string& file, std::string_view data, std::uint32_t n)
{
    MeshBuilder builder(file, false, "triangle", "triangle", 0);
    CornerWelder welder(builder);
    std::vector<long long> corners(3);
    for (std::uint32_t t = 0; t < n; ++t) {
        const char* record = data.data() + 84 + 50 * static_cast<std::size_t>(t);
        for (int c = 0; c < 3; ++c) {
            Vec3 p;
            for (int k = 0; k < 3; ++k) {
                std::uint32_t bits;
                std::memcpy(&bits, record + 12 + 12 * c + 4 * k, 4);
                if constexpr (std::endian::native == std::endian::big)
                    bits = __builtin_bswap32(bits);
                p[k] = std::bit_cast<float>(bits);
            }
            corners[c] = welder.add(p, static_cast<int>(t));
        }
        builder.add_polygon(corners, static_cast<int>(t));
    }
    return builder.finish();
}

TriMeshRead read_ascii_stl(const std::string& file, std::string_view text)
{
    MeshBuilder builder(file, true, "", "", 0);
    CornerWelder welder(builder);
    LineReader lines(text);
    std::string_view line;
    std::vector<long long> corners;
    bool in_facet = false;
    bool in_loop = false;
    int facet_line = 0;
    while (lines.next(line)) {
        const int number = lines.line_number();
        std::string_view rest = line;
        std::string_view keyword = next_token(rest);
        if (keyword.empty() || keyword == "solid" || keyword == "endsolid") continue;
        if (keyword == "facet" && !in_facet) {
            in_facet = true;
            facet_line = number;
        } else if (keyword == "outer" && in_facet && !in_loop) {
            in_loop = true;
            corners.clear();
        } else if (keyword == "vertex" && in_loop) {
            Vec3 p;
            for (int k = 0; k < 3; ++k) {
                std::string_view token = next_token(rest);
                if (!parse_double(token, p[k])) {
                    fail(at_line(file, number), token.empty()
                                                    ? "vertex with fewer than 3 coordinates"
                                                    : "bad coordinate " + quoted(token));
                }
            }
            corners.push_back(welder.add(p, number));
        } else if (keyword == "endloop" && in_loop) {
            in_loop = false;
        } else if (keyword == "endfacet" && in_facet && !in_loop) {
            in_facet = false;
            builder.add_polygon(corners, facet_line);
            corners.clear();
        } else {
            fail(at_line(file, number), "unexpected " + quoted(keyword) + " in ASCII STL");
        }
    }
    if (in_facet) fail(file, "ends inside a facet (truncated?)");
    return builder.finish();
}

TriMeshRead read_stl(const std::string& file, std::string_view data)
{
    if (data.size() >= 84) {
        std::uint32_t n;
        std::memcpy(&n, data.data() + 80, 4);
        if constexpr (std::endian::native == std::endian::big) n = __builtin_bswap32(n);
        if (84 + 50 * static_cast<unsigned long long>(n) == data.size()) {
            return read_binary_stl(file, data, n);
        }
        if (data.substr(0, 5) != "solid") {
            fail(file, "binary STL declares " + std::to_string(n) + " triangles (" +
                           std::to_string(84 + 50 * static_cast<unsigned long long>(n)) +
                           " bytes) but the file has " + std::to_string(data.size()) +
                           " bytes: truncated or corrupt");
        }
    }
    if (data.substr(0, 5) != "solid") fail(file, "neither ASCII STL ('solid') nor binary STL");
    return read_ascii_stl(file, data);
}

// -------------------------------------------------------------------------------------- writing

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

template <typename T>
void append_little_endian(std::string& out, T value)
{
    std::array<char, sizeof(T)> bytes;
    std::memcpy(bytes.data(), &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
    out.append(bytes.data(), bytes.size());
}

std::string obj_text(const TriMesh& mesh)
{
    std::string out = "# written by skelhex\n";
    for (const Vec3& p : mesh.points) {
        out += "v";
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            append_number(out, p[k]);
        }
        out += '\n';
    }
    for (const auto& t : mesh.triangles) {
        out += "f";
        for (int c : t) {
            out += ' ';
            append_number(out, static_cast<long long>(c) + 1);
        }
        out += '\n';
    }
    return out;
}

std::string off_text(const TriMesh& mesh)
{
    std::string out = "OFF\n" + std::to_string(mesh.points.size()) + " " +
                      std::to_string(mesh.triangles.size()) + " 0\n";
    for (const Vec3& p : mesh.points) {
        for (int k = 0; k < 3; ++k) {
            if (k > 0) out += ' ';
            append_number(out, p[k]);
        }
        out += '\n';
    }
    for (const auto& t : mesh.triangles) {
        out += "3";
        for (int c : t) {
            out += ' ';
            append_number(out, static_cast<long long>(c));
        }
        out += '\n';
    }
    return out;
}

std::string ply_bytes(const TriMesh& mesh)
{
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by skelhex\n";
    out += "element vertex " + std::to_string(mesh.points.size()) + "\n";
    out += "property double x\nproperty double y\nproperty double z\n";
    out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
    out += "property list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : mesh.points) {
        for (int k = 0; k < 3; ++k) append_little_endian(out, p[k]);
    }
    for (const auto& t : mesh.triangles) {
        append_little_endian(out, std::uint8_t{3});
        for (int c : t) append_little_endian(out, static_cast<std::int32_t>(c));
    }
    return out;
}

std::string stl_bytes(const TriMesh& mesh)
{
    // The header must not start with "solid", or readers may take the file for ASCII.
    std::string out = "binary STL written by skelhex";
    out.resize(80, ' ');
    append_little_endian(out, static_cast<std::uint32_t>(mesh.triangles.size()));
    for (const auto& t : mesh.triangles) {
        const Vec3& a = mesh.points[t[0]];
        const Vec3& b = mesh.points[t[1]];
        const Vec3& c = mesh.points[t[2]];
        Vec3 n = (b - a).cross(c - a);
        if (n.norm() > 0) n.normalize();
        for (int k = 0; k < 3; ++k) append_little_endian(out, static_cast<float>(n[k]));
        for (const Vec3* p : {&a, &b, &c}) {
            for (int k = 0; k < 3; ++k) append_little_endian(out, static_cast<float>((*p)[k]));
        }
        append_little_endian(out, std::uint16_t{0});
    }
    return out;
}

/// The lower-case extension of a surface file; throws InputError for one that is not read.
std::string surface_extension(const std::filesystem::path& path)
{
    const std::string ext = lower_extension(path);
    if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".vtp" && ext != ".vtk") {
        throw InputError(path.string() + ": unsupported surface format '" + ext +
                         "' (use .obj, .off, .ply, .stl, .vtp or .vtk)");
    }
    return ext;
}

}  // namespace

TriMeshRead parse_tri_mesh(std::string_view data, const std::filesystem::path& name)
{
    const std::string file = name.string();
    const std::string ext = surface_extension(name);
    if (data.empty()) fail(file, "empty file");
    if (ext == ".obj") return read_obj(file, data);
    if (ext == ".off") return read_off(file, data);
    if (ext == ".ply") return read_ply(file, data);
    if (ext == ".vtp" || ext == ".vtk") return parse_vtk_surface(data, file, ext == ".vtp");
    return read_stl(file, data);
}

TriMeshRead read_tri_mesh(const std::filesystem::path& path)
{
    check_can_read(path);
    surface_extension(path);
    return parse_tri_mesh(read_whole_file(path), path);
}

void write_tri_mesh(const std::filesystem::path& path, const TriMesh& mesh)
{
    const std::string file = path.string();
    const int n = static_cast<int>(mesh.points.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int c : mesh.triangles[t]) {
            if (c < 0 || c >= n) {
                throw InputError("cannot write " + file + ": triangle " + std::to_string(t) +
                                 " has vertex index " + std::to_string(c) + " out of range (" +
                                 std::to_string(n) + " vertices)");
            }
        }
    }
    const std::string ext = lower_extension(path);
    if (ext == ".obj") {
        write_text_file(path, obj_text(mesh));
    } else if (ext == ".off") {
        write_text_file(path, off_text(mesh));
    } else if (ext == ".ply") {
        write_text_file(path, ply_bytes(mesh));
    } else if (ext == ".stl") {
        write_text_file(path, stl_bytes(mesh));
    } else {
        throw IoError("cannot write " + file + ": unsupported surface format '" + ext +
                      "' (use .obj, .off, .ply or .stl)");
    }
}

}  // namespace skelhex
