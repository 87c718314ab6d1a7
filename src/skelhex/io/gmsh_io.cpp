// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_formats.h"
#include "skelhex/io/hex_mesh_check.h"
#include "skelhex/io/mesh_data.h"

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

/// The values of a binary .msh 4.1 file (little-endian, 8-byte size_t), read from `pos`.
class MshBytes {
public:
    MshBytes(const Source& src, std::size_t pos) : src_(src), pos_(pos) {}

    std::size_t pos() const { return pos_; }

    template <typename T>
    T get(std::string_view what)
    {
        if (src_.text.size() - pos_ < sizeof(T)) {
            src_.fail(pos_, "unexpected end of file, expected " + std::string(what));
        }
        T value;
        std::memcpy(&value, src_.text.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return value;
    }

    int tag(std::string_view what) { return get<std::int32_t>(what); }

    /// A count of items of at least `bytes_per_item` bytes each, which must fit the rest of the
    /// file.
    int count(std::string_view what, std::size_t bytes_per_item)
    {
        const std::uint64_t n = get<std::uint64_t>("the number of " + std::string(what));
        if (n > INT_MAX || n * bytes_per_item > src_.text.size() - pos_) {
            src_.fail(pos_, "the number of " + std::string(what) + ", " + std::to_string(n) +
                                ", is larger than the file can hold");
        }
        return static_cast<int>(n);
    }

    [[noreturn]] void fail(const std::string& message) const { src_.fail(pos_, message); }

private:
    const Source& src_;
    std::size_t pos_;
};

/// Nodes per element of the Gmsh element types up to 19 (0: unknown).
int gmsh_element_nodes(int type)
{
    constexpr std::array<int, 20> nodes = {0, 2,  3,  4,  4,  8, 6, 5,  3,  6,
                                           9, 10, 27, 18, 14, 1, 8, 20, 15, 13};
    return type >= 0 && type < static_cast<int>(nodes.size()) ? nodes[type] : 0;
}

GmshNodes read_binary_nodes(MshBytes& in)
{
    GmshNodes nodes;
    const int n_blocks = in.count("node blocks", 20);
    const int n = in.count("nodes", 32);
    in.get<std::uint64_t>("the minimum node tag");
    in.get<std::uint64_t>("the maximum node tag");
    for (int b = 0; b < n_blocks; ++b) {
        const int entity_dim = in.tag("an entity dimension");
        in.tag("an entity tag");
        const int parametric = in.tag("the parametric flag");
        if (entity_dim < 0 || entity_dim > 3) {
            in.fail("entity dimension " + std::to_string(entity_dim) + ", expected 0 to 3");
        }
        const int extra = parametric != 0 ? entity_dim : 0;
        const int k = in.count("nodes in a block", 8 * (4 + extra));
        if (static_cast<long long>(nodes.tags.size()) + k > n) {
            in.fail("the node blocks hold more than the " + std::to_string(n) + " nodes announced");
        }
        for (int i = 0; i < k; ++i) {
            nodes.tags.push_back(static_cast<long long>(
                std::min<std::uint64_t>(in.get<std::uint64_t>("a node tag"), LLONG_MAX)));
        }
        for (int i = 0; i < k; ++i) {
            Vec3 p;
            for (int d = 0; d < 3; ++d) p[d] = in.get<double>("a node coordinate");
            for (int e = 0; e < extra; ++e) in.get<double>("a parametric coordinate");
            nodes.points.push_back(p);
        }
    }
    if (static_cast<int>(nodes.tags.size()) != n) {
        in.fail("the node blocks hold " + std::to_string(nodes.tags.size()) + " nodes, but " +
                std::to_string(n) + " were announced");
    }
    return nodes;
}

void read_binary_elements(MshBytes& in,
                          const NodeTags& map,
                          HexMesh& mesh,
                          std::vector<std::size_t>& hex_pos,
                          Naming& naming)
{
    const int n_blocks = in.count("element blocks", 20);
    const int n = in.count("elements", 16);
    in.get<std::uint64_t>("the minimum element tag");
    in.get<std::uint64_t>("the maximum element tag");
    long long n_read = 0;
    for (int b = 0; b < n_blocks; ++b) {
        in.tag("an entity dimension");
        in.tag("an entity tag");
        const int type = in.tag("an element type");
        const int n_nodes = gmsh_element_nodes(type);
        if (n_nodes == 0) in.fail("element type " + std::to_string(type) + " is not known");
        const int k = in.count("elements in a block", 8 * (1 + static_cast<std::size_t>(n_nodes)));
        n_read += k;
        if (n_read > n) {
            in.fail("the element blocks hold more than the " + std::to_string(n) +
                    " elements announced");
        }
        for (int i = 0; i < k; ++i) {
            const std::size_t pos = in.pos();
            const auto tag = static_cast<long long>(
                std::min<std::uint64_t>(in.get<std::uint64_t>("an element tag"), LLONG_MAX));
            std::array<int, 8> hex{};
            for (int lv = 0; lv < n_nodes; ++lv) {
                const std::uint64_t node = in.get<std::uint64_t>("a node tag");
                if (type != gmsh_hexahedron) continue;
                hex[lv] =
                    map.find(static_cast<long long>(std::min<std::uint64_t>(node, LLONG_MAX)));
                if (hex[lv] == no_index) {
                    in.fail("element " + std::to_string(tag) + " uses node " +
                            std::to_string(node) + ", which is not in $Nodes");
                }
            }
            if (type != gmsh_hexahedron) continue;
            mesh.hexes.push_back(hex);
            hex_pos.push_back(pos);
            naming.hex_labels.push_back(tag);
        }
    }
}

/// Moves past the next line end of a binary file (its binary data starts on the next line).
std::size_t after_line(const Source& src, std::size_t pos)
{
    const std::size_t eol = src.text.find('\n', pos);
    if (eol == std::string_view::npos) src.fail(pos, "unexpected end of file");
    return eol + 1;
}

/// Moves past a section that is not read, to its end keyword.
void skip_section(const Source& src, Scanner& in, std::string_view section)
{
    const std::string end = "$End" + std::string(section.substr(1));
    std::size_t p = in.pos();
    while (true) {
        p = src.text.find(end, p);
        if (p == std::string_view::npos) in.fail(std::string(section) + " without " + end);
        const std::size_t after = p + end.size();
        if ((p == 0 || is_blank(src.text[p - 1])) &&
            (after == src.text.size() || is_blank(src.text[after]))) {
            break;
        }
        p = after;
    }
    in.seek(p + end.size());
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
    if (file_type != 0 && file_type != 1)
        in.fail("file type " + std::to_string(file_type) + ", expected 0 or 1");
    const bool binary = file_type == 1;
    if (binary && !is_v41) in.fail("binary .msh files are read in version 4.1 only");
    const long long data_size = in.integer("the data size");
    if (binary) {
        if (data_size != 8)
            in.fail("binary .msh with data size " + std::to_string(data_size) + " (8 is read)");
        MshBytes bytes(src, after_line(src, in.pos()));
        if (bytes.tag("the byte order mark") != 1)
            bytes.fail("big-endian binary .msh is not supported");
        in.seek(bytes.pos());
    }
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
            if (binary) {
                MshBytes bytes(src, after_line(src, in.pos()));
                nodes = read_binary_nodes(bytes);
                in.seek(bytes.pos());
            } else {
                nodes = read_gmsh_nodes(in, is_v41);
            }
            map.emplace(src, nodes->tags, section_pos);
            in.expect("$EndNodes");
        } else if (t == "$Elements") {
            if (!nodes) in.fail("$Elements before $Nodes");
            if (has_elements) in.fail("a second $Elements section");
            has_elements = true;
            if (binary) {
                MshBytes bytes(src, after_line(src, in.pos()));
                read_binary_elements(bytes, *map, mesh, hex_pos, naming);
                in.seek(bytes.pos());
            } else {
                read_gmsh_elements(in, is_v41, *map, mesh, hex_pos, naming);
            }
            in.expect("$EndElements");
        } else {
            skip_section(src, in, t);
        }
    }
    if (!nodes) src.fail_file("no $Nodes section");
    if (!has_elements) src.fail_file("no $Elements section");
    mesh.points = std::move(nodes->points);
    naming.vertex_tags = &nodes->tags;
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

namespace {

/// Writes numbers as ASCII text or as the binary values of a binary .msh file.
class MshOut {
public:
    MshOut(Writer& out, bool binary) : out_(out), binary_(binary) {}

    /// A size_t of binary files (counts, tags of nodes and elements), or an ASCII integer.
    MshOut& size(long long value) { return put<std::uint64_t>(value); }

    /// An int of binary files (dimensions, entity tags, types), or an ASCII integer.
    MshOut& tag(long long value) { return put<std::int32_t>(value); }

    MshOut& real(double value)
    {
        if (binary_) {
            out_ << std::string_view(reinterpret_cast<const char*>(&value), sizeof value);
        } else {
            out_ << (first_ ? "" : " ") << value;
        }
        first_ = false;
        return *this;
    }

    bool is_binary() const { return binary_; }

    /// The end of a line of the ASCII layout.
    void end_line()
    {
        if (!binary_) out_ << '\n';
        first_ = true;
    }

private:
    template <typename T>
    MshOut& put(long long value)
    {
        if (binary_) {
            const auto v = static_cast<T>(value);
            out_ << std::string_view(reinterpret_cast<const char*>(&v), sizeof v);
        } else {
            out_ << (first_ ? "" : " ") << value;
        }
        first_ = false;
        return *this;
    }

    Writer& out_;
    bool binary_;
    bool first_ = true;
};

void write_box(MshOut& out, const HexMesh& mesh)
{
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    bool first = true;
    for (const Vec3& p : mesh.points) {
        if (!p.allFinite()) continue;
        lo = first ? p : Vec3(lo.cwiseMin(p));
        hi = first ? p : Vec3(hi.cwiseMax(p));
        first = false;
    }
    for (int d = 0; d < 3; ++d) out.real(lo[d]);
    for (int d = 0; d < 3; ++d) out.real(hi[d]);
}

/// The boundary groups that hold quads: surface entity g + 1, physical group g + 1.
std::vector<int> used_groups(const MeshData& data)
{
    std::vector<char> used(data.group_names.size(), 0);
    for (const BoundaryFace& face : data.boundary) used[face.group] = 1;
    std::vector<int> groups;
    for (int g = 0; g < static_cast<int>(used.size()); ++g) {
        if (used[g]) groups.push_back(g);
    }
    return groups;
}

void write_physical_names(Writer& out, const std::vector<int>& groups, const MeshData& data)
{
    out << "$PhysicalNames\n" << groups.size() + 1 << "\n3 1 \"volume\"\n";
    for (const int g : groups)
        out << "2 " << g + 1 << " \"" << gmsh_name(data.group_names[g], g) << "\"\n";
    out << "$EndPhysicalNames\n";
}

void write_entities(MshOut& out, const HexMesh& mesh, const std::vector<int>& groups)
{
    out.size(0).size(0).size(static_cast<long long>(groups.size())).size(1).end_line();
    for (const int g : groups) {
        out.tag(g + 1);
        write_box(out, mesh);
        out.size(1).tag(g + 1).size(0).end_line();
    }
    out.tag(1);
    write_box(out, mesh);
    if (groups.empty()) {
        out.size(0);  // no physical groups at all
    } else {
        out.size(1).tag(1);
    }
    out.size(static_cast<long long>(groups.size()));
    for (const int g : groups) out.tag(g + 1);
    out.end_line();
}

void write_nodes(MshOut& out, const HexMesh& mesh)
{
    const auto n = static_cast<long long>(mesh.points.size());
    out.size(1).size(n).size(1).size(n).end_line();
    out.tag(3).tag(1).tag(0).size(n).end_line();
    for (long long v = 1; v <= n; ++v) out.size(v).end_line();
    for (const Vec3& p : mesh.points) out.real(p[0]).real(p[1]).real(p[2]).end_line();
}

void write_elements(MshOut& out,
                    const HexMesh& mesh,
                    const std::vector<int>& groups,
                    const MeshData& data)
{
    const auto n_hexes = static_cast<long long>(mesh.hexes.size());
    const auto n_all = n_hexes + static_cast<long long>(data.boundary.size());
    out.size(1 + static_cast<long long>(groups.size())).size(n_all).size(1).size(n_all).end_line();
    out.tag(3).tag(1).tag(gmsh_hexahedron).size(n_hexes).end_line();
    for (long long h = 0; h < n_hexes; ++h) {
        out.size(h + 1);
        for (const int v : mesh.hexes[h]) out.size(v + 1);
        out.end_line();
    }
    long long element = n_hexes;
    for (const int g : groups) {
        long long n = 0;
        for (const BoundaryFace& face : data.boundary) n += face.group == g ? 1 : 0;
        out.tag(2).tag(g + 1).tag(gmsh_quadrangle).size(n).end_line();
        for (const BoundaryFace& face : data.boundary) {
            if (face.group != g) continue;
            out.size(++element);
            for (const int v : face.corners) out.size(v + 1);
            out.end_line();
        }
    }
}

/// $ElementData or $NodeData of one array; the tags of ASCII text, the values binary or not.
/// `element_of` gives, per element or node tag - 1, the index of its value in the array: a
/// boundary quad carries the value of the hex it bounds, so that every element has one.
void write_data(Writer& text,
                MshOut& out,
                std::string_view section,
                const DataArray& array,
                std::size_t i,
                const std::vector<int>& element_of)
{
    const auto n = static_cast<long long>(element_of.size());
    text << '$' << section << "\n1\n\"" << gmsh_name(array.name, i) << "\"\n1\n0\n3\n0\n1\n"
         << n << '\n';
    for (long long e = 0; e < n; ++e) {
        const int k = element_of[e];
        out.tag(e + 1).real(array.is_real ? array.reals[k] : array.integers[k]).end_line();
    }
    if (out.is_binary()) text << '\n';
    text << "$End" << section << '\n';
}

/// Per element in file order (hexes, then the quads by group): its hex.
std::vector<int> element_hexes(const HexMesh& mesh,
                               const std::vector<int>& groups,
                               const MeshData& data)
{
    std::vector<int> hex(mesh.hexes.size());
    for (int h = 0; h < static_cast<int>(hex.size()); ++h) hex[h] = h;
    for (const int g : groups) {
        for (const BoundaryFace& face : data.boundary) {
            if (face.group == g) hex.push_back(face.hex);
        }
    }
    return hex;
}

}  // namespace

void write_gmsh(Writer& out, const HexMesh& mesh, const MeshData& data)
{
    MshOut values(out, data.binary);
    const std::vector<int> groups = used_groups(data);
    out << "$MeshFormat\n4.1 " << (data.binary ? 1 : 0) << " 8\n";
    if (data.binary) {
        values.tag(1);
        out << '\n';
    }
    out << "$EndMeshFormat\n";
    if (!groups.empty()) write_physical_names(out, groups, data);
    const auto section = [&](std::string_view name, const auto& body) {
        out << '$' << name << '\n';
        body();
        if (data.binary) out << '\n';
        out << "$End" << name << '\n';
    };
    section("Entities", [&] { write_entities(values, mesh, groups); });
    section("Nodes", [&] { write_nodes(values, mesh); });
    section("Elements", [&] { write_elements(values, mesh, groups, data); });
    const std::vector<int> hex_of = element_hexes(mesh, groups, data);
    for (std::size_t f = 0; f < data.cells.size(); ++f) {
        write_data(out, values, "ElementData", data.cells[f], f, hex_of);
    }
    std::vector<int> node(mesh.points.size());
    for (int v = 0; v < static_cast<int>(node.size()); ++v) node[v] = v;
    for (std::size_t f = 0; f < data.points.size(); ++f) {
        write_data(out, values, "NodeData", data.points[f], f, node);
    }
}

}  // namespace skelhex::detail
