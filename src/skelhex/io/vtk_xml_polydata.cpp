// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <zlib.h>

#include "skelhex/core/error.h"
#include "skelhex/io/vtk_polydata.h"

namespace skelhex {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what)
{
    throw InputError(file + ": " + what);
}

std::string excerpt(std::string_view s)
{
    std::string out;
    for (const char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
    return "'" + out + (s.size() > 40 ? "...'" : "'");
}

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// ------------------------------------------------------------------------------------------
// XML tags

struct Tag {
    std::string name;  ///< without '/' for a closing tag
    bool closing = false;
    bool self_closing = false;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::size_t end = 0;  ///< position just after '>'

    std::optional<std::string> attribute(std::string_view key) const
    {
        for (const auto& [k, v] : attributes) {
            if (k == key) return v;
        }
        return std::nullopt;
    }
};

/// The next element tag at or after `pos` in `xml`, skipping declarations and comments.
std::optional<Tag> next_tag(const std::string& file, std::string_view xml, std::size_t pos)
{
    while (true) {
        const std::size_t open = xml.find('<', pos);
        if (open == std::string_view::npos) return std::nullopt;
        if (xml.substr(open, 4) == "<!--") {
            const std::size_t close = xml.find("-->", open);
            if (close == std::string_view::npos) fail(file, "unterminated XML comment");
            pos = close + 3;
            continue;
        }
        const std::size_t close = xml.find('>', open);
        if (close == std::string_view::npos) fail(file, "unterminated XML tag");
        if (xml[open + 1] == '?' || xml[open + 1] == '!') {
            pos = close + 1;
            continue;
        }
        Tag tag;
        tag.end = close + 1;
        std::string_view body = xml.substr(open + 1, close - open - 1);
        if (!body.empty() && body.front() == '/') {
            tag.closing = true;
            body.remove_prefix(1);
        }
        if (!body.empty() && body.back() == '/') {
            tag.self_closing = true;
            body.remove_suffix(1);
        }
        std::size_t i = 0;
        while (i < body.size() && !is_space(body[i])) ++i;
        tag.name = std::string(body.substr(0, i));
        if (tag.name.empty()) fail(file, "XML tag without a name");
        while (true) {
            while (i < body.size() && is_space(body[i])) ++i;
            if (i >= body.size()) break;
            const std::size_t eq = body.find('=', i);
            if (eq == std::string_view::npos) fail(file, "XML attribute without a value in <" + tag.name + ">");
            std::string_view key = body.substr(i, eq - i);
            while (!key.empty() && is_space(key.back())) key.remove_suffix(1);
            std::size_t q = eq + 1;
            while (q < body.size() && is_space(body[q])) ++q;
            if (q >= body.size() || (body[q] != '"' && body[q] != '\'')) {
                fail(file, "unquoted XML attribute '" + std::string(key) + "' in <" + tag.name + ">");
            }
            const std::size_t end = body.find(body[q], q + 1);
            if (end == std::string_view::npos) fail(file, "unterminated XML attribute in <" + tag.name + ">");
            tag.attributes.emplace_back(std::string(key), std::string(body.substr(q + 1, end - q - 1)));
            i = end + 1;
        }
        return tag;
    }
}

// ------------------------------------------------------------------------------------------
// Bytes of a data array

/// Decodes base64 four characters at a time; padding may occur inside the stream, where VTK
/// starts a new encoding (the header and each compressed block are encoded separately).
class Base64Reader {
public:
    Base64Reader(const std::string& file, std::string_view text) : file_(file), text_(text) {}

    std::string take(std::size_t n)
    {
        while (buffer_.size() - used_ < n) {
            if (!decode_quantum()) fail(file_, "base64 data ends before the array does");
        }
        std::string out = buffer_.substr(used_, n);
        used_ += n;
        if (used_ > (1u << 20)) {
            buffer_.erase(0, used_);
            used_ = 0;
        }
        return out;
    }

private:
    static int value_of(char c)
    {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    }

    bool decode_quantum()
    {
        char quantum[4];
        int n = 0;
        while (n < 4 && pos_ < text_.size()) {
            const char c = text_[pos_++];
            if (is_space(c)) continue;
            if (c != '=' && value_of(c) < 0) {
                if (n == 0) return false;  // the end of the data ('<' of a closing tag)
                fail(file_, "invalid base64 character " + excerpt(std::string_view(&c, 1)));
            }
            quantum[n++] = c;
        }
        if (n < 4) return false;
        int n_bytes = 3;
        if (quantum[3] == '=') n_bytes = quantum[2] == '=' ? 1 : 2;
        std::uint32_t bits = 0;
        for (int k = 0; k < 4; ++k) {
            const int v = quantum[k] == '=' ? 0 : value_of(quantum[k]);
            if (v < 0 || (quantum[k] == '=' && k < 2)) fail(file_, "malformed base64 padding");
            bits = bits << 6 | static_cast<std::uint32_t>(v);
        }
        for (int k = 0; k < n_bytes; ++k) buffer_ += static_cast<char>(bits >> (16 - 8 * k) & 0xff);
        return true;
    }

    const std::string& file_;
    std::string_view text_;
    std::size_t pos_ = 0;
    std::string buffer_;
    std::size_t used_ = 0;
};

/// Raw bytes or base64 text, handed out in order.
class ByteSource {
public:
    ByteSource(const std::string& file, std::string_view raw) : file_(file), raw_(raw), base64_(file, {}) {}
    ByteSource(const std::string& file, Base64Reader base64) : file_(file), base64_(std::move(base64)), is_base64_(true) {}

    std::string take(std::uint64_t n)
    {
        if (is_base64_) {
            if (n > std::uint64_t{1} << 40) fail(file_, "a data array claims " + std::to_string(n) + " bytes");
            return base64_.take(static_cast<std::size_t>(n));
        }
        if (n > raw_.size()) fail(file_, "appended data ends before the array does");
        std::string out(raw_.substr(0, static_cast<std::size_t>(n)));
        raw_.remove_prefix(static_cast<std::size_t>(n));
        return out;
    }

private:
    const std::string& file_;
    std::string_view raw_;
    Base64Reader base64_;
    bool is_base64_ = false;
};

struct Encoding {
    bool big_endian = false;
    int header_size = 4;  ///< bytes: UInt32 or UInt64
    bool zlib = false;
};

std::uint64_t unsigned_of(std::string_view bytes, bool big_endian)
{
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < bytes.size(); ++k) {
        const std::size_t i = big_endian ? k : bytes.size() - 1 - k;
        v = v << 8 | static_cast<unsigned char>(bytes[i]);
    }
    return v;
}

std::string inflate_block(const std::string& file, const std::string& compressed, std::uint64_t size)
{
    if (size > 1100 * static_cast<std::uint64_t>(compressed.size()) + 1024) {
        fail(file, "a compressed block claims " + std::to_string(size) + " bytes from " +
                       std::to_string(compressed.size()));
    }
    std::string out(static_cast<std::size_t>(size), '\0');
    uLongf out_size = static_cast<uLongf>(size);
    const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &out_size,
                              reinterpret_cast<const Bytef*>(compressed.data()),
                              static_cast<uLong>(compressed.size()));
    if (rc != Z_OK || out_size != size) fail(file, "corrupt zlib-compressed data array");
    return out;
}

/// The bytes of one binary array: a header of sizes, then the data (compressed in blocks).
std::string binary_array_bytes(const std::string& file, ByteSource& source, const Encoding& enc)
{
    const auto header_value = [&] { return unsigned_of(source.take(enc.header_size), enc.big_endian); };
    if (!enc.zlib) return source.take(header_value());
    const std::uint64_t n_blocks = header_value();
    const std::uint64_t block_size = header_value();
    const std::uint64_t last_size = header_value();
    if (n_blocks > (std::uint64_t{1} << 32)) fail(file, "a compressed array claims " + std::to_string(n_blocks) + " blocks");
    std::vector<std::uint64_t> compressed_sizes;
    for (std::uint64_t b = 0; b < n_blocks; ++b) compressed_sizes.push_back(header_value());
    std::string out;
    for (std::uint64_t b = 0; b < n_blocks; ++b) {
        const std::uint64_t size = (b + 1 == n_blocks && last_size != 0) ? last_size : block_size;
        out += inflate_block(file, source.take(compressed_sizes[b]), size);
    }
    return out;
}

// ------------------------------------------------------------------------------------------
// Values of a data array

enum class Kind { signed_int, unsigned_int, real };

struct ValueType {
    Kind kind = Kind::real;
    int size = 4;
};

std::optional<ValueType> value_type(std::string_view name)
{
    if (name == "Float32") return ValueType{Kind::real, 4};
    if (name == "Float64") return ValueType{Kind::real, 8};
    for (const int bits : {8, 16, 32, 64}) {
        if (name == "Int" + std::to_string(bits)) return ValueType{Kind::signed_int, bits / 8};
        if (name == "UInt" + std::to_string(bits)) return ValueType{Kind::unsigned_int, bits / 8};
    }
    return std::nullopt;
}

double binary_value(std::string_view bytes, const ValueType& type, bool big_endian)
{
    const std::uint64_t u = unsigned_of(bytes, big_endian);
    if (type.kind == Kind::real) {
        if (type.size == 4) return std::bit_cast<float>(static_cast<std::uint32_t>(u));
        return std::bit_cast<double>(u);
    }
    if (type.kind == Kind::unsigned_int) return static_cast<double>(u);
    const int bits = 8 * type.size;
    const std::int64_t s = bits == 64 ? std::bit_cast<std::int64_t>(u)
                                      : static_cast<std::int64_t>(u << (64 - bits)) >> (64 - bits);
    return static_cast<double>(s);
}

std::vector<double> values_of_bytes(const std::string& file, const std::string& name, std::string_view bytes,
                                    const ValueType& type, bool big_endian)
{
    if (bytes.size() % type.size != 0) {
        fail(file, "data array '" + name + "' has " + std::to_string(bytes.size()) +
                       " bytes, not a whole number of values");
    }
    std::vector<double> values(bytes.size() / type.size);
    for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = binary_value(bytes.substr(i * type.size, type.size), type, big_endian);
    }
    return values;
}

std::vector<double> values_of_text(const std::string& file, const std::string& name, std::string_view text)
{
    std::vector<double> values;
    std::size_t i = 0;
    while (true) {
        while (i < text.size() && is_space(text[i])) ++i;
        if (i >= text.size()) break;
        std::size_t j = i;
        while (j < text.size() && !is_space(text[j])) ++j;
        const std::string_view token = text.substr(i, j - i);
        double v = 0;
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
        if (ec != std::errc() || end != token.data() + token.size()) {
            fail(file, "data array '" + name + "': " + excerpt(token) + " is not a number");
        }
        values.push_back(v);
        i = j;
    }
    return values;
}

struct ArrayRef {
    Tag tag;
    std::string_view content;  ///< between the tag and </DataArray>
};

struct Appended {
    std::string_view data;  ///< just after '_'
    bool base64 = false;
};

std::vector<double> array_values(const std::string& file, const ArrayRef& array, const Encoding& enc,
                                 const std::optional<Appended>& appended)
{
    const std::string name = array.tag.attribute("Name").value_or("(unnamed)");
    const std::string type_name = array.tag.attribute("type").value_or("");
    const std::optional<ValueType> type = value_type(type_name);
    if (!type) fail(file, "data array '" + name + "' has unsupported type " + excerpt(type_name));
    const std::string format = array.tag.attribute("format").value_or("ascii");
    if (format == "ascii") return values_of_text(file, name, array.content);
    if (format == "binary") {
        ByteSource source(file, Base64Reader(file, array.content));
        return values_of_bytes(file, name, binary_array_bytes(file, source, enc), *type, enc.big_endian);
    }
    if (format != "appended") fail(file, "data array '" + name + "' has unknown format " + excerpt(format));
    if (!appended) fail(file, "data array '" + name + "' is appended, but the file has no <AppendedData>");
    const std::string offset_text = array.tag.attribute("offset").value_or("");
    std::uint64_t offset = 0;
    const auto [end, ec] = std::from_chars(offset_text.data(), offset_text.data() + offset_text.size(), offset);
    if (ec != std::errc() || end != offset_text.data() + offset_text.size()) {
        fail(file, "data array '" + name + "' has a bad offset " + excerpt(offset_text));
    }
    if (offset >= appended->data.size()) {
        fail(file, "data array '" + name + "': offset " + std::to_string(offset) + " is past the end of the " +
                       std::to_string(appended->data.size()) + " bytes of appended data");
    }
    const std::string_view from = appended->data.substr(static_cast<std::size_t>(offset));
    ByteSource source = appended->base64 ? ByteSource(file, Base64Reader(file, from)) : ByteSource(file, from);
    return values_of_bytes(file, name, binary_array_bytes(file, source, enc), *type, enc.big_endian);
}

// ------------------------------------------------------------------------------------------
// The PolyData structure

struct PieceArrays {
    std::int64_t n_points = 0;
    std::int64_t n_lines = 0, n_polys = 0, n_strips = 0;
    std::optional<ArrayRef> points;
    std::vector<ArrayRef> point_data;
    std::optional<ArrayRef> line_connectivity, line_offsets;
    std::optional<ArrayRef> poly_connectivity, poly_offsets;
    std::optional<ArrayRef> strip_connectivity, strip_offsets;
};

std::int64_t count_attribute(const std::string& file, const Tag& piece, std::string_view key)
{
    const std::string text = piece.attribute(key).value_or("0");
    std::int64_t n = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc() || end != text.data() + text.size() || n < 0 || n > (std::int64_t{1} << 40)) {
        fail(file, "<Piece> has a bad " + std::string(key) + " " + excerpt(text));
    }
    return n;
}

std::int64_t integer_of(const std::string& file, const std::string& what, double v)
{
    if (!(v >= -9.0e15 && v <= 9.0e15) || v != std::floor(v)) {
        fail(file, what + " holds " + std::to_string(v) + ", not an integer");
    }
    return static_cast<std::int64_t>(v);
}

/// Cells from their connectivity and offsets (end offsets, or start offsets with a leading 0).
VtkCells read_cells(const std::string& file, const std::string& kind, std::int64_t n_cells,
                    const std::vector<double>& connectivity, const std::vector<double>& offsets,
                    std::int64_t n_points)
{
    VtkCells cells;
    std::size_t first = 0;
    if (offsets.size() == static_cast<std::size_t>(n_cells) + 1 && offsets.front() == 0) {
        first = 1;
    } else if (offsets.size() != static_cast<std::size_t>(n_cells)) {
        fail(file, kind + ": " + std::to_string(offsets.size()) + " offsets for " + std::to_string(n_cells) + " cells");
    }
    for (std::size_t c = first; c < offsets.size(); ++c) {
        const std::int64_t end = integer_of(file, kind + " offsets", offsets[c]);
        if (end < cells.offsets.back() || end > static_cast<std::int64_t>(connectivity.size())) {
            fail(file, kind + ": offset " + std::to_string(end) + " of cell " + std::to_string(c - first) +
                           " is out of order or past the " + std::to_string(connectivity.size()) + " point ids");
        }
        cells.offsets.push_back(end);
    }
    const std::int64_t used = cells.offsets.back();
    cells.connectivity.reserve(static_cast<std::size_t>(used));
    for (std::int64_t i = 0; i < used; ++i) {
        const std::int64_t id = integer_of(file, kind + " connectivity", connectivity[i]);
        if (id < 0 || id >= n_points) {
            fail(file, kind + ": point id " + std::to_string(id) + " out of range (" + std::to_string(n_points) + " points)");
        }
        cells.connectivity.push_back(id);
    }
    return cells;
}

void append_cells(VtkCells& all, const VtkCells& piece, std::int64_t point_base)
{
    const std::int64_t base = all.offsets.back();
    for (std::size_t c = 1; c < piece.offsets.size(); ++c) all.offsets.push_back(base + piece.offsets[c]);
    for (const std::int64_t id : piece.connectivity) all.connectivity.push_back(id + point_base);
}

struct Context {
    const std::string& file;
    Encoding enc;
    std::optional<Appended> appended;
};

VtkCells piece_cells(const Context& ctx, const std::string& kind, std::int64_t n_cells,
                     const std::optional<ArrayRef>& connectivity, const std::optional<ArrayRef>& offsets,
                     std::int64_t n_points)
{
    if (n_cells == 0) return {};
    if (!connectivity || !offsets) fail(ctx.file, "<" + kind + "> lacks its connectivity or offsets array");
    return read_cells(ctx.file, kind, n_cells, array_values(ctx.file, *connectivity, ctx.enc, ctx.appended),
                      array_values(ctx.file, *offsets, ctx.enc, ctx.appended), n_points);
}

void add_piece(const Context& ctx, const PieceArrays& piece, VtkPolyData& out)
{
    const std::string& file = ctx.file;
    const std::int64_t base = static_cast<std::int64_t>(out.points.size());
    if (piece.n_points > 0) {
        if (!piece.points) fail(file, "<Piece> has points but no <Points> array");
        const std::vector<double> xyz = array_values(file, *piece.points, ctx.enc, ctx.appended);
        if (xyz.size() != static_cast<std::size_t>(3 * piece.n_points)) {
            fail(file, "<Points> holds " + std::to_string(xyz.size()) + " values for " +
                           std::to_string(piece.n_points) + " points of 3 coordinates");
        }
        for (std::size_t i = 0; i < xyz.size(); i += 3) {
            const Vec3 p(xyz[i], xyz[i + 1], xyz[i + 2]);
            if (!p.allFinite()) fail(file, "point " + std::to_string(base + static_cast<std::int64_t>(i / 3)) + " is not finite");
            out.points.push_back(p);
        }
    }
    for (const ArrayRef& array : piece.point_data) {
        const std::string name = array.tag.attribute("Name").value_or("");
        const std::string components = array.tag.attribute("NumberOfComponents").value_or("1");
        int n_components = 0;
        const auto [end, ec] = std::from_chars(components.data(), components.data() + components.size(), n_components);
        if (ec != std::errc() || n_components < 1 || n_components > 64) {
            fail(file, "point array '" + name + "' has a bad NumberOfComponents " + excerpt(components));
        }
        std::vector<double> values = array_values(file, array, ctx.enc, ctx.appended);
        if (values.size() != static_cast<std::size_t>(piece.n_points) * n_components) {
            fail(file, "point array '" + name + "' holds " + std::to_string(values.size()) + " values for " +
                           std::to_string(piece.n_points) + " points");
        }
        VtkPointArray& all = out.point_arrays[name];
        if (base > 0 && all.values.size() != static_cast<std::size_t>(base) * all.n_components) {
            fail(file, "point array '" + name + "' is missing from an earlier piece");
        }
        all.n_components = n_components;
        all.values.insert(all.values.end(), values.begin(), values.end());
    }
    append_cells(out.lines, piece_cells(ctx, "Lines", piece.n_lines, piece.line_connectivity, piece.line_offsets, piece.n_points), base);
    append_cells(out.polys, piece_cells(ctx, "Polys", piece.n_polys, piece.poly_connectivity, piece.poly_offsets, piece.n_points), base);
    append_cells(out.strips, piece_cells(ctx, "Strips", piece.n_strips, piece.strip_connectivity, piece.strip_offsets, piece.n_points), base);
}

Encoding encoding_of(const std::string& file, const Tag& root)
{
    if (root.attribute("type").value_or("") != "PolyData") {
        fail(file, "not VTK PolyData (VTKFile type " + excerpt(root.attribute("type").value_or("missing")) + ")");
    }
    Encoding enc;
    const std::string order = root.attribute("byte_order").value_or("LittleEndian");
    if (order != "LittleEndian" && order != "BigEndian") fail(file, "unknown byte_order " + excerpt(order));
    enc.big_endian = order == "BigEndian";
    const std::string header = root.attribute("header_type").value_or("UInt32");
    if (header != "UInt32" && header != "UInt64") fail(file, "unsupported header_type " + excerpt(header));
    enc.header_size = header == "UInt64" ? 8 : 4;
    const std::string compressor = root.attribute("compressor").value_or("");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor") {
        fail(file, "unsupported compressor " + excerpt(compressor) + " (only vtkZLibDataCompressor)");
    }
    enc.zlib = !compressor.empty();
    return enc;
}

std::optional<Appended> appended_of(const std::string& file, std::string_view data, std::size_t& xml_end)
{
    xml_end = data.find("<AppendedData");
    if (xml_end == std::string_view::npos) {
        xml_end = data.size();
        return std::nullopt;
    }
    const std::optional<Tag> tag = next_tag(file, data, xml_end);
    std::size_t start = tag->end;
    while (start < data.size() && is_space(data[start])) ++start;
    if (start >= data.size() || data[start] != '_') fail(file, "<AppendedData> does not start with '_'");
    const std::string encoding = tag->attribute("encoding").value_or("");
    if (encoding != "raw" && encoding != "base64") fail(file, "<AppendedData> has unknown encoding " + excerpt(encoding));
    return Appended{data.substr(start + 1), encoding == "base64"};
}

}  // namespace

VtkPolyData parse_vtk_xml_polydata(std::string_view data, const std::string& file)
{
    std::size_t xml_end = 0;
    const std::optional<Appended> appended = appended_of(file, data, xml_end);
    const std::string_view xml = data.substr(0, xml_end);

    std::optional<Context> ctx;
    VtkPolyData out;
    std::optional<PieceArrays> piece;
    std::string section;  // Points, PointData, Lines, Polys, Strips, or another
    std::size_t pos = 0;
    bool seen_polydata = false;
    while (const std::optional<Tag> tag = next_tag(file, xml, pos)) {
        pos = tag->end;
        if (tag->name == "VTKFile" && !tag->closing) {
            ctx.emplace(Context{file, encoding_of(file, *tag), appended});
        } else if (!ctx) {
            fail(file, "not a VTK XML file (no <VTKFile> before <" + tag->name + ">)");
        } else if (tag->name == "PolyData") {
            seen_polydata = true;
        } else if (tag->name == "Piece") {
            if (tag->closing) {
                if (piece) add_piece(*ctx, *piece, out);
                piece.reset();
            } else {
                piece.emplace();
                piece->n_points = count_attribute(file, *tag, "NumberOfPoints");
                piece->n_lines = count_attribute(file, *tag, "NumberOfLines");
                piece->n_polys = count_attribute(file, *tag, "NumberOfPolys");
                piece->n_strips = count_attribute(file, *tag, "NumberOfStrips");
            }
        } else if (tag->name == "DataArray" && !tag->closing) {
            ArrayRef array{*tag, {}};
            if (!tag->self_closing) {
                const std::size_t close = xml.find("</DataArray", tag->end);
                if (close == std::string_view::npos) fail(file, "<DataArray> without </DataArray>");
                array.content = xml.substr(tag->end, close - tag->end);
                pos = close;
            }
            if (!piece) continue;  // field data outside a piece
            const std::string name = tag->attribute("Name").value_or("");
            if (section == "Points") {
                piece->points = array;
            } else if (section == "PointData") {
                piece->point_data.push_back(array);
            } else if (section == "Lines" || section == "Polys" || section == "Strips") {
                auto [connectivity, offsets] = section == "Lines"   ? std::tie(piece->line_connectivity, piece->line_offsets)
                                                : section == "Polys" ? std::tie(piece->poly_connectivity, piece->poly_offsets)
                                                                     : std::tie(piece->strip_connectivity, piece->strip_offsets);
                if (name == "connectivity") connectivity = array;
                if (name == "offsets") offsets = array;
            }
        } else if (!tag->self_closing && tag->name != "DataArray") {
            section = tag->closing ? "" : tag->name;
        }
    }
    if (!ctx) fail(file, "not a VTK XML file (no <VTKFile>)");
    if (!seen_polydata) fail(file, "no <PolyData> element");
    if (piece) fail(file, "<Piece> is not closed");
    if (out.points.empty()) fail(file, "no points");
    for (const auto& [name, array] : out.point_arrays) {
        if (array.values.size() != out.points.size() * array.n_components) {
            fail(file, "point array '" + name + "' does not cover the points of every piece");
        }
    }
    return out;
}

}  // namespace skelhex
