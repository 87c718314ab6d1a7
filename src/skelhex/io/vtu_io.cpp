// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_formats.h"
#include "skelhex/io/hex_mesh_check.h"
#include "skelhex/io/mesh_data.h"
#include "skelhex/io/vtu_binary.h"

// VTK XML .vtu (unstructured grid).
namespace skelhex::detail {

namespace {

struct XmlTag {
    std::string_view name;
    std::string_view attributes;
    bool is_end = false;           ///< </name>
    bool is_self_closing = false;  ///< <name/>
    std::size_t begin = 0;         ///< the '<'
    std::size_t end = 0;           ///< one past the '>'
};

/// The next element tag at or after `pos` (comments, <?...?> and <!...> are skipped).
std::optional<XmlTag> next_tag(const Source& src, std::size_t pos)
{
    const std::string_view t = src.text;
    while (true) {
        const std::size_t open = t.find('<', pos);
        if (open == std::string_view::npos) return std::nullopt;
        if (t.compare(open, 4, "<!--") == 0) {
            const std::size_t close = t.find("-->", open + 4);
            if (close == std::string_view::npos) src.fail(open, "unterminated XML comment");
            pos = close + 3;
            continue;
        }
        const std::size_t close = t.find('>', open);
        if (close == std::string_view::npos) src.fail(open, "unterminated XML tag");
        if (open + 1 < t.size() && (t[open + 1] == '?' || t[open + 1] == '!')) {
            pos = close + 1;
            continue;
        }
        XmlTag tag;
        tag.begin = open;
        tag.end = close + 1;
        std::string_view inner = t.substr(open + 1, close - open - 1);
        if (!inner.empty() && inner.front() == '/') {
            tag.is_end = true;
            inner.remove_prefix(1);
        }
        if (!inner.empty() && inner.back() == '/') {
            tag.is_self_closing = true;
            inner.remove_suffix(1);
        }
        std::size_t name_end = 0;
        while (name_end < inner.size() && !is_blank(inner[name_end])) ++name_end;
        tag.name = inner.substr(0, name_end);
        tag.attributes = inner.substr(name_end);
        return tag;
    }
}

/// The value of attribute `key` of a tag (entities are not decoded).
std::optional<std::string_view> attribute(const XmlTag& tag, std::string_view key)
{
    const std::string_view a = tag.attributes;
    std::size_t i = 0;
    while (i < a.size()) {
        while (i < a.size() && is_blank(a[i])) ++i;
        const std::size_t name_begin = i;
        while (i < a.size() && a[i] != '=' && !is_blank(a[i])) ++i;
        const std::string_view name = a.substr(name_begin, i - name_begin);
        while (i < a.size() && is_blank(a[i])) ++i;
        if (i >= a.size() || a[i] != '=') {
            if (name.empty()) return std::nullopt;
            continue;  // an attribute without a value
        }
        ++i;
        while (i < a.size() && is_blank(a[i])) ++i;
        if (i >= a.size() || (a[i] != '"' && a[i] != '\'')) return std::nullopt;
        const char quote = a[i++];
        const std::size_t value_end = a.find(quote, i);
        if (value_end == std::string_view::npos) return std::nullopt;
        if (name == key) return a.substr(i, value_end - i);
        i = value_end + 1;
    }
    return std::nullopt;
}

/// The numbers of a DataArray whose content starts at `pos`; nested elements
/// (InformationKey ...) are skipped. `positions`, when given, receives where each number is.
/// Returns the numbers and the position just past </DataArray>.
template <typename T>
std::pair<std::vector<T>, std::size_t> read_data_array(const Source& src,
                                                       std::size_t pos,
                                                       std::vector<std::size_t>* positions)
{
    const std::string_view t = src.text;
    std::vector<T> values;
    int depth = 0;
    while (true) {
        while (pos < t.size() && is_blank(t[pos])) ++pos;
        if (pos >= t.size()) src.fail(pos, "unexpected end of file in a DataArray");
        if (t[pos] == '<') {
            const std::optional<XmlTag> tag = next_tag(src, pos);
            if (!tag) src.fail(pos, "unterminated XML tag");
            if (tag->is_end && depth == 0) {
                if (tag->name != "DataArray") {
                    src.fail(pos, "expected </DataArray>, found </" + std::string(tag->name) + ">");
                }
                return {std::move(values), tag->end};
            }
            if (tag->is_end) {
                --depth;
            } else if (!tag->is_self_closing) {
                ++depth;
            }
            pos = tag->end;
            continue;
        }
        std::size_t end = pos;
        while (end < t.size() && !is_blank(t[end]) && t[end] != '<') ++end;
        if (depth == 0) {
            const std::string_view token = t.substr(pos, end - pos);
            if constexpr (std::is_same_v<T, double>) {
                const std::optional<double> x = to_real(token);
                if (!x) src.fail(pos, "expected a number, found " + shown(token));
                values.push_back(*x);
            } else {
                const std::optional<long long> x = to_integer(token);
                if (!x) src.fail(pos, "expected an integer, found " + shown(token));
                values.push_back(*x);
            }
            if (positions) positions->push_back(pos);
        }
        pos = end;
    }
}

/// How the binary arrays of a file are stored: the layout, and the raw appended block.
struct VtuBinary {
    VtuBinaryLayout layout;
    bool little_endian = true;
    std::optional<std::string_view> appended;  ///< the bytes after the '_' of <AppendedData>
};

/// The values of a DataArray in binary (inline base64) or appended format, whose tag is `tag`.
template <typename T>
std::pair<std::vector<T>, std::size_t> read_binary_array(const Source& src,
                                                         const XmlTag& tag,
                                                         std::string_view format,
                                                         const VtuBinary& binary)
{
    if (!binary.little_endian) src.fail(tag.begin, "big-endian binary .vtu data is not supported");
    const std::string_view type = attribute(tag, "type").value_or("");
    if (vtu_type_size(type) == 0) src.fail(tag.begin, "DataArray of unknown type " + shown(type));
    std::vector<T> values;
    std::size_t used = 0;
    std::string error;
    std::size_t next = tag.end;
    bool ok = false;
    if (format == "appended") {
        if (!binary.appended)
            src.fail(tag.begin, "an appended DataArray, but no raw <AppendedData>");
        const std::optional<long long> offset = to_integer(attribute(tag, "offset").value_or(""));
        if (!offset || *offset < 0 || *offset > static_cast<long long>(binary.appended->size())) {
            src.fail(tag.begin, "appended DataArray offset " +
                                    shown(attribute(tag, "offset").value_or("")) +
                                    " is not in the appended data");
        }
        ok = decode_vtu_array(binary.appended->substr(static_cast<std::size_t>(*offset)), type,
                              binary.layout, values, used, error);
        if (!tag.is_self_closing) {
            next = src.text.find("</DataArray", tag.end);
            if (next == std::string_view::npos) src.fail(tag.begin, "unterminated DataArray");
        }
    } else {
        if (tag.is_self_closing) return {std::move(values), tag.end};
        const std::size_t end = src.text.find("</DataArray", tag.end);
        if (end == std::string_view::npos) src.fail(tag.begin, "unterminated DataArray");
        std::string bytes;
        if (!base64_decode(src.text.substr(tag.end, end - tag.end), bytes)) {
            src.fail(tag.begin, "a binary DataArray that is not base64");
        }
        ok = decode_vtu_array(std::string_view(bytes), type, binary.layout, values, used, error);
        next = end;
    }
    if (!ok)
        src.fail(tag.begin,
                 "DataArray " + shown(attribute(tag, "Name").value_or("")) + ": " + error);
    return {std::move(values), next};
}

/// One <Piece> of a .vtu file as read so far.
struct VtuPiece {
    std::size_t pos = 0;
    long long n_points = 0;
    long long n_cells = 0;
    std::optional<std::vector<double>> points;
    std::optional<std::vector<long long>> connectivity;
    std::optional<std::vector<long long>> offsets;
    std::optional<std::vector<long long>> types;
    std::vector<std::size_t> type_pos;
};

long long piece_count(const Source& src, const XmlTag& tag, std::string_view key)
{
    const std::optional<std::string_view> value = attribute(tag, key);
    if (!value) src.fail(tag.begin, "<Piece> without " + std::string(key));
    const std::optional<long long> n = to_integer(*value);
    if (!n || *n < 0) src.fail(tag.begin, std::string(key) + " is " + shown(*value));
    if (*n > INT_MAX || *n > static_cast<long long>(src.text.size())) {
        src.fail(tag.begin,
                 std::string(key) + " " + std::to_string(*n) + " is larger than the file can hold");
    }
    return *n;
}

void add_vtu_piece(const Source& src,
                   const VtuPiece& piece,
                   HexMesh& mesh,
                   std::vector<std::size_t>& hex_pos,
                   Naming& naming,
                   long long& cell_base)
{
    if (!piece.points && piece.n_points > 0) src.fail(piece.pos, "a Piece without Points");
    if ((!piece.connectivity || !piece.offsets || !piece.types) && piece.n_cells > 0) {
        src.fail(piece.pos, "a Piece without connectivity, offsets or types in Cells");
    }
    const std::vector<double> no_reals;
    const std::vector<long long> no_integers;
    const std::vector<double>& p = piece.points ? *piece.points : no_reals;
    const std::vector<long long>& conn = piece.connectivity ? *piece.connectivity : no_integers;
    const std::vector<long long>& off = piece.offsets ? *piece.offsets : no_integers;
    const std::vector<long long>& types = piece.types ? *piece.types : no_integers;
    if (static_cast<long long>(p.size()) != 3 * piece.n_points) {
        src.fail(piece.pos, "the Points array has " + std::to_string(p.size()) +
                                " numbers, expected 3 x NumberOfPoints = " +
                                std::to_string(3 * piece.n_points));
    }
    if (static_cast<long long>(off.size()) != piece.n_cells ||
        static_cast<long long>(types.size()) != piece.n_cells) {
        src.fail(piece.pos,
                 "offsets has " + std::to_string(off.size()) + " and types " +
                     std::to_string(types.size()) +
                     " entries, expected NumberOfCells = " + std::to_string(piece.n_cells));
    }
    const int base = static_cast<int>(mesh.points.size());
    for (long long v = 0; v < piece.n_points; ++v) {
        mesh.points.emplace_back(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
    }
    long long begin = 0;
    for (long long c = 0; c < piece.n_cells; ++c) {
        const long long end = off[c];
        if (end < begin || end > static_cast<long long>(conn.size())) {
            src.fail(piece.type_pos[c], "cell " + std::to_string(cell_base + c) + " has offset " +
                                            std::to_string(end) +
                                            ": offsets must grow and stay within " +
                                            std::to_string(conn.size()));
        }
        const long long type = types[c];
        if (type == vtk_hexahedron || type == vtk_voxel) {
            if (end - begin != 8) {
                src.fail(piece.type_pos[c], "cell " + std::to_string(cell_base + c) + " has type " +
                                                std::to_string(type) + " but " +
                                                std::to_string(end - begin) +
                                                " points instead of 8");
            }
            std::array<int, 8> hex{};
            for (int lv = 0; lv < 8; ++lv) {
                const long long id = conn[begin + (type == vtk_voxel ? voxel_to_hex[lv] : lv)];
                if (id < 0 || id >= piece.n_points) {
                    src.fail(piece.type_pos[c], "cell " + std::to_string(cell_base + c) +
                                                    " uses point " + std::to_string(id) +
                                                    ", but its Piece has " +
                                                    std::to_string(piece.n_points) + " points");
                }
                hex[lv] = base + static_cast<int>(id);
            }
            mesh.hexes.push_back(hex);
            hex_pos.push_back(piece.type_pos[c]);
            naming.hex_labels.push_back(cell_base + c);
        }
        begin = end;
    }
    cell_base += piece.n_cells;
}

/// A field name as XML attribute text.
std::string xml_name(const std::string& name, std::size_t i)
{
    if (name.empty()) return "field" + std::to_string(i);
    std::string out;
    for (const char c : name) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += static_cast<unsigned char>(c) < 32 ? ' ' : c;
        }
    }
    return out;
}

/// The binary layout that the <VTKFile> tag announces, and where the raw appended data is.
VtuBinary binary_storage(const Source& src, const XmlTag& file)
{
    VtuBinary binary;
    const std::string_view header = attribute(file, "header_type").value_or("UInt32");
    if (header != "UInt32" && header != "UInt64")
        src.fail(file.begin, "header_type " + shown(header));
    binary.layout.header_64 = header == "UInt64";
    const std::string_view compressor = attribute(file, "compressor").value_or("");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor") {
        src.fail(file.begin, "compressor " + shown(compressor) + " is not supported (only zlib)");
    }
    binary.layout.zlib = !compressor.empty();
    binary.little_endian = attribute(file, "byte_order").value_or("LittleEndian") == "LittleEndian";
    const std::size_t at = src.text.find("<AppendedData");
    if (at == std::string_view::npos) return binary;
    const std::optional<XmlTag> tag = next_tag(src, at);
    if (!tag) src.fail(at, "unterminated XML tag");
    const std::string_view encoding = attribute(*tag, "encoding").value_or("");
    if (encoding != "raw") {
        src.fail(at, "appended data encoded as " + shown(encoding) +
                         " is not supported (raw is; or save the arrays as binary or ASCII)");
    }
    const std::size_t underscore = src.text.find('_', tag->end);
    if (underscore == std::string_view::npos) src.fail(at, "<AppendedData> without its '_'");
    binary.appended = src.text.substr(underscore + 1);
    return binary;
}

}  // namespace

HexMesh read_vtu(const Source& src)
{
    const std::string_view text = src.text;
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        src.fail_file("the file is empty");
    }
    std::optional<XmlTag> tag = next_tag(src, 0);
    while (tag && (tag->name != "VTKFile" || tag->is_end)) tag = next_tag(src, tag->end);
    if (!tag) src.fail(0, "not a VTK XML file (no <VTKFile> element)");
    const std::optional<std::string_view> type = attribute(*tag, "type");
    if (!type || *type != "UnstructuredGrid") {
        src.fail(tag->begin,
                 "not a VTK UnstructuredGrid file (type is " + shown(type.value_or("")) + ")");
    }
    const VtuBinary binary = binary_storage(src, *tag);
    const Source xml{text.substr(0, std::min(text.size(), text.find("<AppendedData"))), src.name};

    HexMesh mesh;
    std::vector<std::size_t> hex_pos;
    Naming naming("cell", "point", "points");
    long long cell_base = 0;
    std::optional<VtuPiece> piece;
    std::string_view section;
    std::size_t pos = tag->end;
    while ((tag = next_tag(xml, pos))) {
        pos = tag->end;
        const std::string_view name = tag->name;
        if (name == "Piece") {
            if (tag->is_end) {
                if (!piece) src.fail(tag->begin, "</Piece> without <Piece>");
                add_vtu_piece(src, *piece, mesh, hex_pos, naming, cell_base);
                piece.reset();
            } else {
                if (piece) src.fail(tag->begin, "a Piece inside a Piece");
                piece.emplace();
                piece->pos = tag->begin;
                piece->n_points = piece_count(src, *tag, "NumberOfPoints");
                piece->n_cells = piece_count(src, *tag, "NumberOfCells");
                if (tag->is_self_closing) {
                    add_vtu_piece(src, *piece, mesh, hex_pos, naming, cell_base);
                    piece.reset();
                }
            }
        } else if (name == "Points" || name == "Cells" || name == "PointData" ||
                   name == "CellData" || name == "FieldData") {
            if (!tag->is_self_closing) section = tag->is_end ? std::string_view() : name;
        } else if (name == "DataArray" && !tag->is_end) {
            const std::string_view format = attribute(*tag, "format").value_or("");
            if (format != "ascii" && format != "binary" && format != "appended") {
                src.fail(tag->begin, "DataArray format " + shown(format) +
                                         ", expected ascii, binary or appended");
            }
            const bool is_ascii = format == "ascii";
            if (tag->is_self_closing && is_ascii) continue;  // an empty array
            const std::string_view array = attribute(*tag, "Name").value_or("");
            if (piece && section == "Points") {
                const std::string_view components =
                    attribute(*tag, "NumberOfComponents").value_or("1");
                if (components != "3") {
                    src.fail(tag->begin, "Points with NumberOfComponents " + shown(components) +
                                             ", expected 3");
                }
                auto [values, next] = is_ascii
                                          ? read_data_array<double>(xml, pos, nullptr)
                                          : read_binary_array<double>(xml, *tag, format, binary);
                piece->points = std::move(values);
                pos = next;
            } else if (piece && section == "Cells" &&
                       (array == "connectivity" || array == "offsets" || array == "types")) {
                std::vector<std::size_t>* positions = array == "types" ? &piece->type_pos : nullptr;
                if (positions) positions->clear();
                auto [values, next] = is_ascii
                                          ? read_data_array<long long>(xml, pos, positions)
                                          : read_binary_array<long long>(xml, *tag, format, binary);
                if (positions && !is_ascii) positions->assign(values.size(), tag->begin);
                if (array == "connectivity") piece->connectivity = std::move(values);
                if (array == "offsets") piece->offsets = std::move(values);
                if (array == "types") piece->types = std::move(values);
                pos = next;
            } else if (!tag->is_self_closing) {
                const std::size_t end = xml.text.find("</DataArray", pos);
                if (end == std::string_view::npos) src.fail(tag->begin, "unterminated DataArray");
                pos = end;
            }
        }
    }
    if (piece) src.fail(piece->pos, "unterminated Piece");
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

namespace {

template <typename T>
std::string_view bytes_of(const std::vector<T>& values)
{
    return {reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)};
}

/// Writes DataArrays, inline as ASCII or into the appended block as raw binary.
class VtuArrays {
public:
    VtuArrays(Writer& out, bool binary) : out_(out), binary_(binary) {}

    /// An array of `components` values per tuple, written `per_line` values a line in ASCII.
    template <typename T>
    void write(std::string_view type,
               const std::string& name,
               int components,
               const std::vector<T>& values,
               int per_line = 0)
    {
        out_ << "        <DataArray type=\"" << type << "\" Name=\"" << name << '"';
        if (components > 1) out_ << " NumberOfComponents=\"" << components << '"';
        if (per_line == 0) per_line = components;
        if (binary_) {
            out_ << " format=\"appended\" offset=\"" << appended_.size() << "\"/>\n";
            appended_ += encode_vtu_array(bytes_of(values), layout);
            return;
        }
        out_ << " format=\"ascii\">\n";
        for (std::size_t i = 0; i < values.size(); i += per_line) {
            out_ << "         ";
            for (int c = 0; c < per_line; ++c) out_ << ' ' << widen(values[i + c]);
            out_ << '\n';
        }
        out_ << "        </DataArray>\n";
    }

    void write(const DataArray& array, std::size_t i)
    {
        if (array.is_real) {
            write("Float64", xml_name(array.name, i), 1, array.reals);
        } else {
            write("Int32", xml_name(array.name, i), 1, array.integers);
        }
    }

    void finish()
    {
        if (!binary_) return;
        out_ << "  <AppendedData encoding=\"raw\">\n   _";
        out_ << std::string_view(appended_);
        out_ << "\n  </AppendedData>\n";
    }

    static constexpr VtuBinaryLayout layout{.header_64 = true, .zlib = true};

private:
    static double widen(double x) { return x; }

    static long long widen(long long x) { return x; }

    static long long widen(int x) { return x; }

    static long long widen(std::uint8_t x) { return x; }

    Writer& out_;
    bool binary_;
    std::string appended_;
};

void write_data(VtuArrays& arrays,
                Writer& out,
                std::string_view section,
                const std::vector<DataArray>& data)
{
    if (data.empty()) return;
    out << "      <" << section << " Scalars=\"" << xml_name(data[0].name, 0) << "\">\n";
    for (std::size_t i = 0; i < data.size(); ++i) arrays.write(data[i], i);
    out << "      </" << section << ">\n";
}

}  // namespace

void write_vtu(Writer& out, const HexMesh& mesh, const MeshData& data)
{
    const auto n_hexes = static_cast<long long>(mesh.hexes.size());
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\"";
    if (data.binary) out << " compressor=\"vtkZLibDataCompressor\"";
    out << ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << mesh.points.size()
        << "\" NumberOfCells=\"" << n_hexes << "\">\n";
    VtuArrays arrays(out, data.binary);
    std::vector<double> xyz;
    xyz.reserve(3 * mesh.points.size());
    for (const Vec3& p : mesh.points) xyz.insert(xyz.end(), {p[0], p[1], p[2]});
    out << "      <Points>\n";
    arrays.write("Float64", "Points", 3, xyz);
    out << "      </Points>\n      <Cells>\n";
    std::vector<long long> connectivity, offsets(mesh.hexes.size());
    connectivity.reserve(8 * mesh.hexes.size());
    for (const auto& hex : mesh.hexes)
        connectivity.insert(connectivity.end(), hex.begin(), hex.end());
    for (long long h = 0; h < n_hexes; ++h) offsets[h] = 8 * (h + 1);
    arrays.write("Int64", "connectivity", 1, connectivity, 8);
    arrays.write("Int64", "offsets", 1, offsets);
    arrays.write("UInt8", "types", 1, std::vector<std::uint8_t>(mesh.hexes.size(), vtk_hexahedron));
    out << "      </Cells>\n";
    write_data(arrays, out, "PointData", data.points);
    write_data(arrays, out, "CellData", data.cells);
    out << "    </Piece>\n  </UnstructuredGrid>\n";
    arrays.finish();
    out << "</VTKFile>\n";
}

}  // namespace skelhex::detail
