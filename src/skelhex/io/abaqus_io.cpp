// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_formats.h"
#include "skelhex/io/hex_mesh_check.h"

// Abaqus .inp (ASCII): nodes, C3D8 elements, element sets per skeleton part, a node set and an
// element-face surface per boundary group.
namespace skelhex::detail {

namespace {

/// The fields of a data line, split at commas, blanks trimmed.
std::vector<std::string_view> split_fields(std::string_view line)
{
    std::vector<std::string_view> fields;
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = line.find(',', begin);
        std::string_view field =
            line.substr(begin, comma == std::string_view::npos ? comma : comma - begin);
        while (!field.empty() && is_blank(field.front())) field.remove_prefix(1);
        while (!field.empty() && is_blank(field.back())) field.remove_suffix(1);
        fields.push_back(field);
        if (comma == std::string_view::npos) return fields;
        begin = comma + 1;
    }
}

/// The value of `key` among the parameters of a keyword line ("*ELEMENT, TYPE=C3D8"), upper case.
std::string parameter(std::string_view line, std::string_view key)
{
    const std::vector<std::string_view> fields = split_fields(line);
    for (std::size_t i = 1; i < fields.size(); ++i) {
        const std::size_t eq = fields[i].find('=');
        if (eq == std::string_view::npos) continue;
        std::string_view name = fields[i].substr(0, eq);
        while (!name.empty() && is_blank(name.back())) name.remove_suffix(1);
        if (!iequals(name, key)) continue;
        std::string value = lower(fields[i].substr(eq + 1));
        for (char& c : value) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
        while (!value.empty() && is_blank(value.front())) value.erase(0, 1);
        return value;
    }
    return {};
}

std::string_view keyword_of(std::string_view line)
{
    const std::size_t comma = line.find(',');
    std::string_view keyword = line.substr(0, comma);
    while (!keyword.empty() && is_blank(keyword.back())) keyword.remove_suffix(1);
    return keyword;
}

long long integer_field(const Source& src,
                        std::size_t pos,
                        std::string_view field,
                        std::string_view what)
{
    const std::optional<long long> value = to_integer(field);
    if (!value) src.fail(pos, "expected " + std::string(what) + ", found " + shown(field));
    return *value;
}

double real_field(const Source& src, std::size_t pos, std::string_view field)
{
    const std::optional<double> value = to_real(field);
    if (!value) src.fail(pos, "expected a node coordinate, found " + shown(field));
    return *value;
}

/// An Abaqus name: letters, digits and underscores, starting with a letter.
std::string abaqus_name(const std::string& name, std::string_view fallback)
{
    std::string out;
    for (const char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        out += ok ? c : '_';
    }
    if (out.empty() || !((out[0] >= 'a' && out[0] <= 'z') || (out[0] >= 'A' && out[0] <= 'Z'))) {
        out = std::string(fallback) + out;
    }
    return out.substr(0, 80);
}

/// Ids 16 to a line, as Abaqus reads set data.
void write_ids(Writer& out, const std::vector<long long>& ids)
{
    for (std::size_t i = 0; i < ids.size(); ++i) {
        out << ids[i] << (i + 1 == ids.size() || i % 16 == 15 ? "\n" : ", ");
    }
}

/// Element sets per part kind and per skeleton node or arc of the part.
void write_part_sets(Writer& out, const std::vector<HexOrigin>& origin)
{
    std::map<int, std::vector<long long>> by_kind;
    std::map<std::pair<int, int>, std::vector<long long>> by_index;
    for (std::size_t h = 0; h < origin.size(); ++h) {
        const int kind = static_cast<int>(origin[h].part);
        by_kind[kind].push_back(static_cast<long long>(h) + 1);
        if (origin[h].index != no_index)
            by_index[{kind, origin[h].index}].push_back(static_cast<long long>(h) + 1);
    }
    for (const auto& [kind, ids] : by_kind) {
        out << "*ELSET, ELSET=" << hex_part_names[kind] << '\n';
        write_ids(out, ids);
    }
    for (const auto& [key, ids] : by_index) {
        out << "*ELSET, ELSET=" << hex_part_names[key.first] << '_' << key.second << '\n';
        write_ids(out, ids);
    }
}

void write_boundary_groups(Writer& out, const MeshData& data)
{
    for (std::size_t g = 0; g < data.group_names.size(); ++g) {
        const std::string name = abaqus_name(data.group_names[g], "group_");
        std::vector<char> in_group;
        std::vector<long long> nodes;
        std::vector<std::pair<long long, int>> faces;
        for (const BoundaryFace& face : data.boundary) {
            if (face.group != static_cast<int>(g)) continue;
            faces.emplace_back(face.hex + 1, face.local_face + 1);
            for (const int v : face.corners) {
                if (static_cast<std::size_t>(v) >= in_group.size()) in_group.resize(v + 1, 0);
                if (!in_group[v]) nodes.push_back(v + 1);
                in_group[v] = 1;
            }
        }
        if (faces.empty()) continue;
        std::sort(nodes.begin(), nodes.end());
        out << "*NSET, NSET=" << name << '\n';
        write_ids(out, nodes);
        // hex_faces are in the order of the C3D8 faces S1 .. S6.
        out << "*SURFACE, NAME=" << name << ", TYPE=ELEMENT\n";
        for (const auto& [hex, face] : faces) out << hex << ", S" << face << '\n';
    }
}

}  // namespace

HexMesh read_abaqus(const Source& src)
{
    const std::string_view text = src.text;
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        src.fail_file("the file is empty");
    HexMesh mesh;
    std::vector<long long> node_tags;
    std::unordered_map<long long, int> node_index;
    std::vector<std::size_t> hex_pos;
    std::vector<std::vector<long long>> hex_tags;  // per hex: its node ids, mapped at the end
    Naming naming("element", "node", "nodes");
    enum class Block { none, nodes, hexes } block = Block::none;
    std::vector<long long> pending;  // the ids of an element continued on the next line
    std::size_t pending_pos = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t line_pos = pos;
        const std::string_view line = next_line(text, pos);
        if (line.empty() || line.substr(0, 2) == "**") continue;
        if (line[0] == '*') {
            if (!pending.empty())
                src.fail(pending_pos,
                         "element " + std::to_string(pending[0]) + " has fewer than 8 nodes");
            const std::string_view keyword = keyword_of(line);
            block = Block::none;
            if (iequals(keyword, "*NODE")) block = Block::nodes;
            if (iequals(keyword, "*ELEMENT")) {
                const std::string type = parameter(line, "TYPE");
                if (type.rfind("C3D8", 0) == 0 &&
                    (type.size() == 4 || type[4] == 'R' || type[4] == 'I' || type[4] == 'H')) {
                    block = Block::hexes;
                }
            }
            continue;
        }
        if (block == Block::none) continue;
        std::vector<std::string_view> fields = split_fields(line);
        if (!fields.empty() && fields.back().empty()) fields.pop_back();  // a trailing comma
        if (block == Block::nodes) {
            if (fields.size() < 2 || fields.size() > 4) {
                src.fail(line_pos, "a node line needs an id and up to 3 coordinates, found " +
                                       std::to_string(fields.size()) + " fields");
            }
            const long long id = integer_field(src, line_pos, fields[0], "a node id");
            Vec3 p = Vec3::Zero();
            for (std::size_t d = 1; d < fields.size(); ++d)
                p[d - 1] = real_field(src, line_pos, fields[d]);
            if (!node_index.emplace(id, static_cast<int>(mesh.points.size())).second) {
                src.fail(line_pos, "node " + std::to_string(id) + " is defined twice");
            }
            node_tags.push_back(id);
            mesh.points.push_back(p);
            continue;
        }
        if (pending.empty()) pending_pos = line_pos;
        for (const std::string_view field : fields)
            pending.push_back(integer_field(src, line_pos, field, "an element or node id"));
        if (pending.size() > 9)
            src.fail(pending_pos,
                     "element " + std::to_string(pending[0]) + " has more than 8 nodes");
        if (pending.size() < 9) continue;
        hex_tags.emplace_back(pending.begin() + 1, pending.end());
        hex_pos.push_back(pending_pos);
        naming.hex_labels.push_back(pending[0]);
        pending.clear();
    }
    if (!pending.empty())
        src.fail(pending_pos, "element " + std::to_string(pending[0]) + " has fewer than 8 nodes");
    for (std::size_t h = 0; h < hex_tags.size(); ++h) {
        std::array<int, 8> hex{};
        for (int lv = 0; lv < 8; ++lv) {
            const auto it = node_index.find(hex_tags[h][lv]);
            if (it == node_index.end()) {
                src.fail(hex_pos[h], "element " + std::to_string(naming.hex_labels[h]) +
                                         " uses node " + std::to_string(hex_tags[h][lv]) +
                                         ", which is not in *NODE");
            }
            hex[lv] = it->second;
        }
        mesh.hexes.push_back(hex);
    }
    naming.vertex_tags = &node_tags;
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

void write_abaqus(Writer& out, const HexMesh& mesh, const MeshData& data)
{
    out << "*HEADING\nskelhex hex mesh\n*NODE\n";
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        const Vec3& p = mesh.points[v];
        out << static_cast<long long>(v) + 1 << ", " << p[0] << ", " << p[1] << ", " << p[2]
            << '\n';
    }
    out << "*ELEMENT, TYPE=C3D8, ELSET=hexes\n";
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
        out << static_cast<long long>(h) + 1;
        for (const int v : mesh.hexes[h]) out << ", " << v + 1;
        out << '\n';
    }
    write_part_sets(out, data.origin);
    write_boundary_groups(out, data);
}

}  // namespace skelhex::detail
