// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_formats.h"

#include <algorithm>
#include <array>
#include <climits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_check.h"

// Gmsh .msh (4.1 and 2.2).
namespace skelhex::detail {

namespace {

/// Node tag -> node index, dense when the tags are, sorted pairs otherwise.
class NodeTags {
public:
    NodeTags(const Source& src, const std::vector<long long>& tags, std::size_t pos)
    {
        long long max_tag = 0;
        for (const long long t : tags) max_tag = std::max(max_tag, t);
        const auto n = static_cast<long long>(tags.size());
        if (max_tag <= 2 * n + 1024) {
            dense_.assign(static_cast<std::size_t>(max_tag) + 1, no_index);
            for (int v = 0; v < static_cast<int>(tags.size()); ++v) {
                int& slot = dense_[static_cast<std::size_t>(tags[v])];
                if (slot != no_index) duplicate(src, tags[v], pos);
                slot = v;
            }
        } else {
            sorted_.reserve(tags.size());
            for (int v = 0; v < static_cast<int>(tags.size()); ++v) {
                sorted_.emplace_back(tags[v], v);
            }
            std::sort(sorted_.begin(), sorted_.end());
            for (std::size_t i = 1; i < sorted_.size(); ++i) {
                if (sorted_[i].first == sorted_[i - 1].first) duplicate(src, sorted_[i].first, pos);
            }
        }
    }

    /// The index of the node with that tag, or no_index.
    int find(long long tag) const
    {
        if (!sorted_.empty()) {
            const auto it = std::lower_bound(sorted_.begin(), sorted_.end(),
                                             std::pair<long long, int>(tag, INT_MIN));
            return it != sorted_.end() && it->first == tag ? it->second : no_index;
        }
        if (tag < 0 || tag >= static_cast<long long>(dense_.size())) return no_index;
        return dense_[static_cast<std::size_t>(tag)];
    }

private:
    [[noreturn]] static void duplicate(const Source& src, long long tag, std::size_t pos)
    {
        src.fail(pos, "node tag " + std::to_string(tag) + " is defined twice in $Nodes");
    }

    std::vector<int> dense_;
    std::vector<std::pair<long long, int>> sorted_;
};

/// A node tag or element tag: positive (0 is tolerated).
long long read_tag(Scanner& in, std::string_view what)
{
    const long long tag = in.integer(what);
    if (tag < 0) in.fail("negative " + std::string(what) + ": " + std::to_string(tag));
    return tag;
}

struct GmshNodes {
    std::vector<Vec3> points;
    std::vector<long long> tags;
};

GmshNodes read_gmsh_nodes(Scanner& in, bool is_v41)
{
    GmshNodes nodes;
    if (!is_v41) {
        const int n = in.count("nodes", 4);
        nodes.points.resize(n);
        nodes.tags.resize(n);
        for (int v = 0; v < n; ++v) {
            nodes.tags[v] = read_tag(in, "a node tag");
            for (int d = 0; d < 3; ++d) nodes.points[v][d] = in.real("a node coordinate");
        }
        return nodes;
    }
    const int n_blocks = in.count("node blocks", 4);
    const int n = in.count("nodes", 4);
    in.integer("the minimum node tag");
    in.integer("the maximum node tag");
    nodes.points.reserve(n);
    nodes.tags.reserve(n);
    for (int b = 0; b < n_blocks; ++b) {
        const long long entity_dim = in.integer("an entity dimension");
        in.integer("an entity tag");
        const long long parametric = in.integer("the parametric flag");
        if (entity_dim < 0 || entity_dim > 3) {
            in.fail("entity dimension " + std::to_string(entity_dim) + ", expected 0 to 3");
        }
        const int extra = parametric != 0 ? static_cast<int>(entity_dim) : 0;
        const int k = in.count("nodes in a block", 4 + extra);
        if (static_cast<long long>(nodes.tags.size()) + k > n) {
            in.fail("the node blocks hold more than the " + std::to_string(n) + " nodes announced");
        }
        const std::size_t first = nodes.tags.size();
        for (int i = 0; i < k; ++i) nodes.tags.push_back(read_tag(in, "a node tag"));
        nodes.points.resize(first + k);
        for (int i = 0; i < k; ++i) {
            for (int d = 0; d < 3; ++d) nodes.points[first + i][d] = in.real("a node coordinate");
            for (int e = 0; e < extra; ++e) in.real("a parametric coordinate");
        }
    }
    if (static_cast<int>(nodes.tags.size()) != n) {
        in.fail("the node blocks hold " + std::to_string(nodes.tags.size()) + " nodes, but " +
                std::to_string(n) + " were announced");
    }
    return nodes;
}

/// Reads one hexahedron's 8 node tags and maps them to node indices.
std::array<int, 8> read_gmsh_hex(Scanner& in, const NodeTags& map, long long element)
{
    std::array<int, 8> hex{};
    for (int lv = 0; lv < 8; ++lv) {
        const long long tag = in.integer("a node tag");
        hex[lv] = map.find(tag);
        if (hex[lv] == no_index) {
            in.fail("element " + std::to_string(element) + " uses node " + std::to_string(tag) +
                    ", which is not in $Nodes");
        }
    }
    return hex;
}

void read_gmsh_elements(Scanner& in,
                        bool is_v41,
                        const NodeTags& map,
                        HexMesh& mesh,
                        std::vector<std::size_t>& hex_pos,
                        Naming& naming)
{
    if (!is_v41) {
        const int n = in.count("elements", 4);
        for (int e = 0; e < n; ++e) {
            in.skip_blanks();
            const std::size_t pos = in.pos();
            const long long tag = read_tag(in, "an element tag");
            const long long type = in.integer("an element type");
            if (type == gmsh_hexahedron) {
                const long long n_tags = in.integer("the number of element tags");
                if (n_tags < 0 || n_tags > 1000) {
                    in.fail("element " + std::to_string(tag) + " has " + std::to_string(n_tags) +
                            " tags");
                }
                for (long long i = 0; i < n_tags; ++i) in.integer("an element tag");
                mesh.hexes.push_back(read_gmsh_hex(in, map, tag));
                hex_pos.push_back(pos);
                naming.hex_labels.push_back(tag);
            }
            in.skip_line();
        }
        return;
    }
    const int n_blocks = in.count("element blocks", 4);
    const int n = in.count("elements", 2);
    in.integer("the minimum element tag");
    in.integer("the maximum element tag");
    long long n_read = 0;
    for (int b = 0; b < n_blocks; ++b) {
        in.integer("an entity dimension");
        in.integer("an entity tag");
        const long long type = in.integer("an element type");
        const int k = in.count("elements in a block", 2);
        n_read += k;
        if (n_read > n) {
            in.fail("the element blocks hold more than the " + std::to_string(n) +
                    " elements announced");
        }
        if (type == gmsh_hexahedron) {
            for (int i = 0; i < k; ++i) {
                in.skip_blanks();
                const std::size_t pos = in.pos();
                const long long tag = read_tag(in, "an element tag");
                mesh.hexes.push_back(read_gmsh_hex(in, map, tag));
                hex_pos.push_back(pos);
                naming.hex_labels.push_back(tag);
            }
        } else {
            in.skip_line();  // the rest of the block header
            for (int i = 0; i < k; ++i) in.skip_line();
        }
    }
}

/// A field name as a Gmsh string tag (inside double quotes).
std::string gmsh_name(const std::string& name, std::size_t i)
{
    if (name.empty()) return "field" + std::to_string(i);
    std::string out = name;
    for (char& c : out) {
        if (c == '"') c = '\'';
        if (static_cast<unsigned char>(c) < 32) c = ' ';
    }
    return out;
}

}  // namespace

HexMesh read_gmsh(const Source& src)
{
    Scanner in(src);
    if (!in.skip_blanks()) src.fail_file("the file is empty");
    const std::string_view first = in.token();
    if (first != "$MeshFormat") {
        in.fail("not a Gmsh file (expected $MeshFormat, found " + shown(first) + ")");
    }
    const std::string_view version = in.required_token("the format version");
    const std::optional<double> v = to_real(version);
    const bool is_v41 = v && *v >= 4.1 && *v < 5.0;
    const bool is_v2 = v && *v >= 2.0 && *v < 3.0;
    if (!is_v41 && !is_v2) {
        in.fail("Gmsh format version " + std::string(version) +
                " is not supported (4.1 and 2.2 are)");
    }
    const long long file_type = in.integer("the file type");
    if (file_type != 0) in.fail("binary .msh files are not supported (save as ASCII)");
    in.integer("the data size");
    in.expect("$EndMeshFormat");

    HexMesh mesh;
    std::vector<std::size_t> hex_pos;
    Naming naming("element", "node", "nodes");
    std::optional<GmshNodes> nodes;
    std::optional<NodeTags> map;
    bool has_elements = false;
    while (true) {
        const std::string_view t = in.token();
        if (t.empty()) break;
        if (t.size() < 2 || t[0] != '$') in.fail("expected a $Section, found " + shown(t));
        const std::size_t section_pos = in.last();
        if (t == "$Nodes") {
            if (nodes) in.fail("a second $Nodes section");
            nodes = read_gmsh_nodes(in, is_v41);
            map.emplace(src, nodes->tags, section_pos);
            in.expect("$EndNodes");
        } else if (t == "$Elements") {
            if (!nodes) in.fail("$Elements before $Nodes");
            if (has_elements) in.fail("a second $Elements section");
            has_elements = true;
            read_gmsh_elements(in, is_v41, *map, mesh, hex_pos, naming);
            in.expect("$EndElements");
        } else {
            const std::string end = "$End" + std::string(t.substr(1));
            std::size_t p = in.pos();
            while (true) {
                p = src.text.find(end, p);
                if (p == std::string_view::npos) in.fail(std::string(t) + " without " + end);
                const std::size_t after = p + end.size();
                if ((p == 0 || is_blank(src.text[p - 1])) &&
                    (after == src.text.size() || is_blank(src.text[after]))) {
                    break;
                }
                p = after;
            }
            in.seek(p + end.size());
        }
    }
    if (!nodes) src.fail_file("no $Nodes section");
    if (!has_elements) src.fail_file("no $Elements section");
    mesh.points = std::move(nodes->points);
    naming.vertex_tags = &nodes->tags;
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

void write_gmsh(Writer& out, const HexMesh& mesh, const std::vector<CellField>& fields)
{
    const auto n_points = static_cast<long long>(mesh.points.size());
    const auto n_hexes = static_cast<long long>(mesh.hexes.size());
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    bool first = true;
    for (const Vec3& p : mesh.points) {
        if (!p.allFinite()) continue;
        lo = first ? p : Vec3(lo.cwiseMin(p));
        hi = first ? p : Vec3(hi.cwiseMax(p));
        first = false;
    }
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    out << "$Entities\n0 0 0 1\n1 ";
    write_point(out, lo);
    out << ' ';
    write_point(out, hi);
    out << " 0 0\n$EndEntities\n";
    out << "$Nodes\n1 " << n_points << " 1 " << n_points << '\n';
    out << "3 1 0 " << n_points << '\n';
    for (long long v = 1; v <= n_points; ++v) out << v << '\n';
    for (const Vec3& p : mesh.points) {
        write_point(out, p);
        out << '\n';
    }
    out << "$EndNodes\n";
    out << "$Elements\n1 " << n_hexes << " 1 " << n_hexes << '\n';
    out << "3 1 " << gmsh_hexahedron << ' ' << n_hexes << '\n';
    for (long long h = 0; h < n_hexes; ++h) {
        out << h + 1;
        for (const int v : mesh.hexes[h]) out << ' ' << v + 1;
        out << '\n';
    }
    out << "$EndElements\n";
    for (std::size_t f = 0; f < fields.size(); ++f) {
        out << "$ElementData\n1\n\"" << gmsh_name(fields[f].name, f) << "\"\n1\n0\n3\n0\n1\n"
            << n_hexes << '\n';
        for (long long h = 0; h < n_hexes; ++h) out << h + 1 << ' ' << fields[f].values[h] << '\n';
        out << "$EndElementData\n";
    }
}

}  // namespace skelhex::detail
