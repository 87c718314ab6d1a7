// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/surface_formats.h"

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "skelhex/io/surface_builder.h"
#include "skelhex/io/surface_text.h"

// PLY surfaces (ASCII, binary little or big endian).
namespace skelhex::surface_io {

namespace {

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

}  // namespace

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

}  // namespace skelhex::surface_io
