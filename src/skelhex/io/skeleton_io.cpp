// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/skeleton_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#include "skelhex/core/error.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/input_file.h"
#include "skelhex/io/swc_io.h"
#include "skelhex/io/vtk_polydata.h"

namespace skelhex {

namespace {

namespace fs = std::filesystem;

// Far above any real skeleton; keeps a wrong path (a disk image, say) from filling memory.
constexpr std::uintmax_t max_file_bytes = std::uintmax_t{1} << 30;

constexpr std::string_view supported_read = ".skel, .cg, .cgr, .obj, .swc, .vtp";
constexpr std::string_view supported_write = ".skel, .obj";

constexpr std::string_view skel_header = "ID Cx Cy Cz RADIUS #NEIGHBORS NEIGHBORS_LIST";

struct Line {
    int number;  // 1-based, as editors show it
    std::string_view text;
};

std::string lower_extension(const fs::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string errno_message(int err)
{
    return std::generic_category().message(err);
}

std::string read_text(const fs::path& path)
{
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) throw IoError(path.string() + ": cannot open: no such file");
    if (fs::is_directory(status)) throw IoError(path.string() + ": cannot open: is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path.string() + ": cannot open: " + errno_message(errno));
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) throw IoError(path.string() + ": cannot read");
    if (static_cast<std::uintmax_t>(size) > max_file_bytes) {
        throw InputError(path.string() + ": file of " + std::to_string(size) +
                         " bytes is too large for a skeleton");
    }
    in.seekg(0, std::ios::beg);
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), size);
    if (in.gcount() != size) throw IoError(path.string() + ": read error");
    return text;
}

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Rejects binary files early, so that random bytes give one clear message instead of
// whatever the line parser happens to trip over first.
void check_is_text(const std::string& name, std::string_view text)
{
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 && c != '\n' && !is_space(static_cast<char>(c))) || c == 0x7f) {
            constexpr char hex[] = "0123456789abcdef";
            const std::string byte = {'0', 'x', hex[c >> 4], hex[c & 15]};
            throw InputError(name + ": not a text file (byte " + byte + " at offset " +
                             std::to_string(i) + ")");
        }
    }
    if (std::all_of(text.begin(), text.end(), [](char c) { return c == '\n' || is_space(c); })) {
        throw InputError(name + ": file is empty");
    }
}

std::vector<Line> split_lines(std::string_view text)
{
    std::vector<Line> lines;
    int number = 1;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        const std::string_view line = text.substr(0, end);
        lines.push_back({number++, line});
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return lines;
}

std::vector<std::string_view> split_tokens(std::string_view line)
{
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
    return tokens;
}

bool is_blank(std::string_view line)
{
    return std::all_of(line.begin(), line.end(), is_space);
}

// A short printable excerpt of a line or token for error messages.
std::string excerpt(std::string_view s)
{
    constexpr std::size_t max_chars = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < s.size() && i < max_chars; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    if (s.size() > max_chars) out += "...";
    return out + "'";
}

std::optional<double> to_double(std::string_view s)
{
    // from_chars rejects the leading '+' that printf-style writers may emit.
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
}

std::optional<int> to_int(std::string_view s)
{
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    int value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
}

std::string format_double(double value)
{
    // Shortest text that reads back to the same double, independent of the locale.
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, end);
}

/// Error and warning texts of one file: "path:line: what".
class Reporter {
public:
    Reporter(std::string name, std::vector<std::string>& warnings)
        : name_(std::move(name)), warnings_(warnings)
    {}

    [[noreturn]] void fail(int line, const std::string& what) const
    {
        throw InputError(at(line) + what);
    }

    [[noreturn]] void fail(const std::string& what) const { throw InputError(name_ + ": " + what); }

    void warn(int line, const std::string& what) const { warnings_.push_back(at(line) + what); }

    void warn(const std::string& what) const { warnings_.push_back(name_ + ": " + what); }

    double number(const Line& line, std::string_view token, std::string_view what) const
    {
        const std::optional<double> value = to_double(token);
        if (!value)
            fail(line.number, excerpt(token) + " is not a number (" + std::string(what) + ")");
        return *value;
    }

    int integer(const Line& line, std::string_view token, std::string_view what) const
    {
        const std::optional<int> value = to_int(token);
        if (!value) {
            fail(line.number, excerpt(token) + " is not an integer (" + std::string(what) + ")");
        }
        return *value;
    }

private:
    std::string at(int line) const { return name_ + ":" + std::to_string(line) + ": "; }

    std::string name_;
    std::vector<std::string>& warnings_;
};

std::uint64_t edge_key(int a, int b)
{
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
}

/// Collects undirected edges in the order they first appear, each once.
class EdgeSet {
public:
    /// Returns false when the edge (in either direction) is already there.
    bool add(int a, int b)
    {
        if (!keys_.insert(edge_key(a, b)).second) return false;
        edges_.push_back({a, b});
        return true;
    }

    std::vector<std::array<int, 2>> take() { return std::move(edges_); }

private:
    std::unordered_set<std::uint64_t> keys_;
    std::vector<std::array<int, 2>> edges_;
};

std::string edge_name(int a, int b)
{
    return std::to_string(a) + "-" + std::to_string(b);
}

// ------------------------------------------------------------------------------------------
// Skeleton Lab .skel: header line, node count, then "id x y z radius k nbr_1 .. nbr_k".

struct SkelNode {
    const Line* line;
    int id;
    std::vector<int> neighbour_ids;
};

SkelNode parse_skel_node(const Reporter& report, const Line& line, Skeleton& skeleton)
{
    const std::vector<std::string_view> t = split_tokens(line.text);
    if (t.size() < 6) {
        report.fail(line.number, "expected 'id x y z radius k neighbour_1 .. neighbour_k', found " +
                                     excerpt(line.text));
    }
    SkelNode node{&line, report.integer(line, t[0], "node id"), {}};
    if (node.id < 0) report.fail(line.number, "negative node id " + std::to_string(node.id));
    const std::string of_node = " of node " + std::to_string(node.id);
    const Vec3 p(report.number(line, t[1], "x" + of_node), report.number(line, t[2], "y" + of_node),
                 report.number(line, t[3], "z" + of_node));
    skeleton.points.push_back(p);
    skeleton.radii.push_back(report.number(line, t[4], "radius" + of_node));
    const int k = report.integer(line, t[5], "neighbour count" + of_node);
    if (k < 0 || static_cast<std::size_t>(k) != t.size() - 6) {
        report.fail(line.number, "node " + std::to_string(node.id) + " declares " +
                                     std::to_string(k) + " neighbours but lists " +
                                     std::to_string(t.size() - 6));
    }
    for (std::size_t i = 6; i < t.size(); ++i) {
        node.neighbour_ids.push_back(report.integer(line, t[i], "neighbour id" + of_node));
    }
    return node;
}

Skeleton read_skel(const Reporter& report, const std::vector<Line>& lines)
{
    std::vector<const Line*> content;
    for (const Line& line : lines) {
        if (!is_blank(line.text)) content.push_back(&line);
    }
    std::size_t next = 0;

    const std::vector<std::string_view> first = split_tokens(content[next]->text);
    if (first.size() == 1 && to_int(first[0])) {
        report.warn(content[next]->number,
                    "header line missing, expected '" + std::string(skel_header) + "'");
    } else {
        std::string head(first[0]);
        std::transform(head.begin(), head.end(), head.begin(),
                       [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
        if (head != "ID") {
            report.warn(content[next]->number,
                        "damaged header line ignored: " + excerpt(content[next]->text));
        }
        ++next;
    }

    if (next == content.size()) report.fail("file is truncated: no node count after the header");
    const Line& count_line = *content[next++];
    const std::vector<std::string_view> count_tokens = split_tokens(count_line.text);
    const std::optional<int> declared =
        count_tokens.size() == 1 ? to_int(count_tokens[0]) : std::nullopt;
    if (!declared || *declared < 0) {
        report.fail(count_line.number,
                    "expected the node count (an integer >= 0), found " + excerpt(count_line.text));
    }
    const int n_nodes = *declared;
    const std::size_t available = content.size() - next;
    if (static_cast<std::size_t>(n_nodes) > available) {
        report.fail(count_line.number, "file is truncated: declares " + std::to_string(n_nodes) +
                                           " nodes, but only " + std::to_string(available) +
                                           " node lines follow");
    }
    if (available > static_cast<std::size_t>(n_nodes)) {
        report.warn(content[next + n_nodes]->number,
                    std::to_string(available - n_nodes) + " lines after the last of the " +
                        std::to_string(n_nodes) + " declared nodes ignored");
    }

    Skeleton skeleton;
    std::vector<SkelNode> nodes;
    nodes.reserve(n_nodes);
    std::unordered_map<int, int> index_of_id;
    bool ids_in_order = true;
    for (int v = 0; v < n_nodes; ++v) {
        const Line& line = *content[next + v];
        nodes.push_back(parse_skel_node(report, line, skeleton));
        const auto [it, inserted] = index_of_id.emplace(nodes.back().id, v);
        if (!inserted) {
            report.fail(line.number, "node id " + std::to_string(nodes.back().id) +
                                         " is already used on line " +
                                         std::to_string(nodes[it->second].line->number));
        }
        ids_in_order = ids_in_order && nodes.back().id == v;
    }
    if (!ids_in_order) {
        report.warn("node ids are not 0.." + std::to_string(n_nodes - 1) +
                    " in order; nodes renumbered in file order");
    }

    // Each edge should be listed by both ends; remember which ends did.
    EdgeSet edges;
    std::unordered_map<std::uint64_t, unsigned> listed_by;  // bit 0: lower index, bit 1: higher
    for (int v = 0; v < n_nodes; ++v) {
        for (const int id : nodes[v].neighbour_ids) {
            const auto it = index_of_id.find(id);
            if (it == index_of_id.end()) {
                report.fail(nodes[v].line->number, "node " + std::to_string(nodes[v].id) +
                                                       " lists neighbour " + std::to_string(id) +
                                                       ", but there is no node " +
                                                       std::to_string(id));
            }
            const int w = it->second;
            edges.add(v, w);
            listed_by[edge_key(v, w)] |= (v <= w) ? 1u : 2u;
        }
    }
    skeleton.edges = edges.take();

    int n_one_sided = 0;
    std::string first_one_sided;
    for (const auto& [a, b] : skeleton.edges) {
        if (a == b || listed_by[edge_key(a, b)] == 3u) continue;
        // Edges are stored as (lister, listed), so a one-sided edge was listed by a.
        if (n_one_sided++ == 0) {
            first_one_sided = "node " + std::to_string(nodes[a].id) + " lists node " +
                              std::to_string(nodes[b].id) + ", not the reverse";
        }
    }
    if (n_one_sided > 0) {
        report.warn(std::to_string(n_one_sided) +
                    " edges are listed by one end only, kept as edges (first: " + first_one_sided +
                    ")");
    }
    return skeleton;
}

// ------------------------------------------------------------------------------------------
// .cg / .cgr: "# D:3 NV:n NE:m", "v x y z [r]", "e i j".

struct CgEdge {
    int line;
    int a, b;
};

std::optional<int> header_count(const std::vector<std::string_view>& tokens, std::string_view key)
{
    for (std::string_view token : tokens) {
        while (!token.empty() && token.front() == '#') token.remove_prefix(1);
        if (token.substr(0, key.size()) == key) return to_int(token.substr(key.size()));
    }
    return std::nullopt;
}

// How starlab and CGoGN .cg files are told apart (both use the same header and line kinds):
// starlab numbers nodes from 1 and writes every edge in both directions, CGoGN numbers them
// from 0 and writes each edge once. An index 0 can only be 0-based and an index NV only
// 1-based. When neither occurs, the file is 1-based if every edge also appears reversed (the
// starlab habit), and 0-based otherwise. .cgr files come from CGoGN only: always 0-based.
int cg_index_base(const std::vector<CgEdge>& edges, int n_nodes)
{
    const auto directed_key = [](int from, int to) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
               static_cast<std::uint32_t>(to);
    };
    bool has_zero = false, has_n = false;
    std::unordered_set<std::uint64_t> directed;
    for (const CgEdge& e : edges) {
        has_zero = has_zero || e.a == 0 || e.b == 0;
        has_n = has_n || e.a == n_nodes || e.b == n_nodes;
        directed.insert(directed_key(e.a, e.b));
    }
    if (has_zero) return 0;
    if (has_n) return 1;
    if (edges.empty()) return 0;
    const bool both_directions = std::all_of(edges.begin(), edges.end(), [&](const CgEdge& e) {
        return directed.count(directed_key(e.b, e.a)) > 0;
    });
    return both_directions ? 1 : 0;
}

Skeleton read_cg(const Reporter& report, const std::vector<Line>& lines, bool is_cgr)
{
    Skeleton skeleton;
    std::vector<CgEdge> cg_edges;
    std::optional<int> declared_nodes, declared_edges;
    int header_line = 0, first_zero_line = 0;
    for (const Line& line : lines) {
        const std::vector<std::string_view> t = split_tokens(line.text);
        if (t.empty()) continue;
        if (t[0].front() == '#') {
            if (header_line == 0 && header_count(t, "NV:")) {
                header_line = line.number;
                declared_nodes = header_count(t, "NV:");
                declared_edges = header_count(t, "NE:");
            }
        } else if (t[0] == "v") {
            if (t.size() != 4 && t.size() != 5) {
                report.fail(line.number,
                            "expected 'v x y z [radius]', found " + excerpt(line.text));
            }
            const std::string of_node = " of node " + std::to_string(skeleton.points.size());
            skeleton.points.emplace_back(report.number(line, t[1], "x" + of_node),
                                         report.number(line, t[2], "y" + of_node),
                                         report.number(line, t[3], "z" + of_node));
            skeleton.radii.push_back(t.size() == 5 ? report.number(line, t[4], "radius" + of_node)
                                                   : 0.0);
        } else if (t[0] == "e") {
            if (t.size() != 3) {
                report.fail(line.number, "expected 'e i j', found " + excerpt(line.text));
            }
            cg_edges.push_back({line.number, report.integer(line, t[1], "edge end"),
                                report.integer(line, t[2], "edge end")});
            if (first_zero_line == 0 && (cg_edges.back().a == 0 || cg_edges.back().b == 0)) {
                first_zero_line = line.number;
            }
        } else {
            report.fail(line.number, "unexpected " + excerpt(t[0]) +
                                         " (a .cg file has only '#', 'v' and 'e' lines)");
        }
    }

    const int n_nodes = static_cast<int>(skeleton.points.size());
    const int n_edge_lines = static_cast<int>(cg_edges.size());
    if (declared_nodes && *declared_nodes > n_nodes) {
        report.fail(header_line,
                    "file is truncated: header declares NV:" + std::to_string(*declared_nodes) +
                        ", but there are only " + std::to_string(n_nodes) + " 'v' lines");
    }
    if (declared_edges && *declared_edges > n_edge_lines) {
        report.fail(header_line,
                    "file is truncated: header declares NE:" + std::to_string(*declared_edges) +
                        ", but there are only " + std::to_string(n_edge_lines) + " 'e' lines");
    }
    if (declared_nodes && *declared_nodes < n_nodes) {
        report.warn(header_line, "header declares NV:" + std::to_string(*declared_nodes) +
                                     ", but there are " + std::to_string(n_nodes) +
                                     " 'v' lines; all are used");
    }
    if (declared_edges && *declared_edges < n_edge_lines) {
        report.warn(header_line, "header declares NE:" + std::to_string(*declared_edges) +
                                     ", but there are " + std::to_string(n_edge_lines) +
                                     " 'e' lines; all are used");
    }
    if (header_line == 0 && !lines.empty()) {
        report.warn(1, "no '# D:3 NV:n NE:m' header line");
    }

    const int base = is_cgr ? 0 : cg_index_base(cg_edges, n_nodes);
    const std::string numbering =
        base == 1 ? "numbered from 1"
        : is_cgr  ? "numbered from 0"
        : first_zero_line > 0
            ? "numbered from 0, since line " + std::to_string(first_zero_line) + " uses index 0"
            : "numbered from 0";
    EdgeSet edges;
    int n_repeated = 0;
    for (const CgEdge& e : cg_edges) {
        for (const int i : {e.a, e.b}) {
            if (i < base || i - base >= n_nodes) {
                report.fail(e.line, "edge " + edge_name(e.a, e.b) + " refers to node " +
                                        std::to_string(i) + ", but there are " +
                                        std::to_string(n_nodes) + " nodes (" + numbering + ")");
            }
        }
        if (!edges.add(e.a - base, e.b - base)) ++n_repeated;
    }
    // starlab writes each edge twice on purpose; only CGoGN-style repeats deserve a word.
    if (base == 0 && n_repeated > 0) {
        report.warn(std::to_string(n_repeated) + " repeated edges dropped");
    }
    skeleton.edges = edges.take();
    return skeleton;
}

// ------------------------------------------------------------------------------------------
// Polyline .obj: "v x y z [r]", "l i j [k ...]", and our "# r radius" line before a "v".

Skeleton read_obj(const Reporter& report, const std::vector<Line>& lines)
{
    Skeleton skeleton;

    struct ObjIndex {
        int line;
        int index;  // 0-based, not yet range-checked
        std::string_view token;
    };

    std::vector<std::vector<ObjIndex>> polylines;
    std::optional<double> pending_radius;
    int n_faces = 0, first_face_line = 0, extra_values_line = 0;
    for (const Line& line : lines) {
        const std::vector<std::string_view> t = split_tokens(line.text);
        if (t.empty()) continue;
        if (t[0] == "#") {
            // Other comments may say anything, so a "# r" that is not a number is one of them.
            if (t.size() == 3 && t[1] == "r") pending_radius = to_double(t[2]);
        } else if (t[0] == "v") {
            if (t.size() < 4) {
                report.fail(line.number, "expected 'v x y z', found " + excerpt(line.text));
            }
            const std::string of_node = " of vertex " + std::to_string(skeleton.points.size() + 1);
            skeleton.points.emplace_back(report.number(line, t[1], "x" + of_node),
                                         report.number(line, t[2], "y" + of_node),
                                         report.number(line, t[3], "z" + of_node));
            double radius = pending_radius.value_or(0.0);
            if (t.size() == 5) {
                radius = report.number(line, t[4], "radius" + of_node);
            } else if (t.size() > 5 && extra_values_line == 0) {
                extra_values_line = line.number;
            }
            skeleton.radii.push_back(radius);
            pending_radius.reset();
        } else if (t[0] == "l") {
            std::vector<ObjIndex>& polyline = polylines.emplace_back();
            for (std::size_t i = 1; i < t.size(); ++i) {
                // "l 3/7 4/8" pairs a vertex with a texture coordinate; keep the vertex.
                const std::string_view token = t[i].substr(0, t[i].find('/'));
                const int index = report.integer(line, token, "polyline vertex");
                if (index == 0) report.fail(line.number, "vertex index 0 (OBJ counts from 1)");
                const int n_so_far = static_cast<int>(skeleton.points.size());
                if (index < -n_so_far) {
                    report.fail(line.number, "relative vertex index " + std::to_string(index) +
                                                 ", but only " + std::to_string(n_so_far) +
                                                 " vertices precede it");
                }
                polyline.push_back({line.number, index < 0 ? n_so_far + index : index - 1, token});
            }
            if (polyline.size() < 2) {
                report.warn(line.number, "a polyline with fewer than 2 vertices has no edge");
            }
        } else if (t[0] == "f") {
            if (n_faces++ == 0) first_face_line = line.number;
        }
    }

    if (n_faces > 0 && polylines.empty()) {
        report.fail(first_face_line, "this is a surface mesh (" + std::to_string(n_faces) +
                                         " 'f' lines, no 'l' line), not a skeleton");
    }
    if (n_faces > 0) report.warn(first_face_line, std::to_string(n_faces) + " 'f' lines ignored");
    if (extra_values_line > 0) {
        report.warn(extra_values_line, "'v' lines with more than 4 values: values after z ignored");
    }

    const int n_nodes = static_cast<int>(skeleton.points.size());
    EdgeSet edges;
    for (const std::vector<ObjIndex>& polyline : polylines) {
        for (const ObjIndex& i : polyline) {
            if (i.index >= n_nodes) {
                report.fail(i.line, "vertex index " + std::string(i.token) + ", but there are " +
                                        std::to_string(n_nodes) + " vertices");
            }
        }
        for (std::size_t k = 1; k < polyline.size(); ++k) {
            edges.add(polyline[k - 1].index, polyline[k].index);
        }
    }
    skeleton.edges = edges.take();
    return skeleton;
}

// ------------------------------------------------------------------------------------------
// Writing

void check_edge_ends(const fs::path& path, const Skeleton& skeleton)
{
    const int n_nodes = static_cast<int>(skeleton.points.size());
    for (std::size_t e = 0; e < skeleton.edges.size(); ++e) {
        for (const int v : skeleton.edges[e]) {
            if (v < 0 || v >= n_nodes) {
                throw InputError(path.string() + ": cannot write skeleton edge " +
                                 std::to_string(e) + ": it refers to node " + std::to_string(v) +
                                 ", but there are " + std::to_string(n_nodes) + " nodes");
            }
        }
    }
}

double radius_of(const Skeleton& skeleton, int v)
{
    return static_cast<std::size_t>(v) < skeleton.radii.size() ? skeleton.radii[v] : 0.0;
}

std::string skel_text(const Skeleton& skeleton)
{
    const int n_nodes = static_cast<int>(skeleton.points.size());
    std::vector<std::vector<int>> neighbours(n_nodes);
    for (const auto& [a, b] : skeleton.edges) {
        neighbours[a].push_back(b);
        if (a != b) neighbours[b].push_back(a);
    }
    std::string text = std::string(skel_header) + "\n" + std::to_string(n_nodes) + "\n";
    for (int v = 0; v < n_nodes; ++v) {
        const Vec3& p = skeleton.points[v];
        text += std::to_string(v) + ' ' + format_double(p.x()) + ' ' + format_double(p.y()) + ' ' +
                format_double(p.z()) + ' ' + format_double(radius_of(skeleton, v)) + ' ' +
                std::to_string(neighbours[v].size());
        for (const int w : neighbours[v]) text += ' ' + std::to_string(w);
        text += '\n';
    }
    return text;
}

std::string obj_text(const Skeleton& skeleton)
{
    const int n_nodes = static_cast<int>(skeleton.points.size());
    std::string text = "# skelhex curve-skeleton: " + std::to_string(n_nodes) + " nodes, " +
                       std::to_string(skeleton.edges.size()) +
                       " edges; '# r' gives the radius of the next vertex\n";
    for (int v = 0; v < n_nodes; ++v) {
        const Vec3& p = skeleton.points[v];
        text += "# r " + format_double(radius_of(skeleton, v)) + "\nv " + format_double(p.x()) +
                ' ' + format_double(p.y()) + ' ' + format_double(p.z()) + '\n';
    }
    for (const auto& [a, b] : skeleton.edges) {
        text += "l " + std::to_string(a + 1) + ' ' + std::to_string(b + 1) + '\n';
    }
    return text;
}

std::string output_extension(const fs::path& path)
{
    const std::string ext = lower_extension(path);
    if (ext != ".skel" && ext != ".obj") {
        throw IoError(path.string() + ": cannot write skeleton format " + excerpt(ext) +
                      " (supported: " + std::string(supported_write) + ")");
    }
    return ext;
}

/// The lower-case extension of a skeleton file; throws IoError for one that is not read.
std::string skeleton_extension(const fs::path& path)
{
    const std::string ext = lower_extension(path);
    if (ext != ".skel" && ext != ".cg" && ext != ".cgr" && ext != ".obj" && ext != ".swc" && ext != ".vtp") {
        const std::string format = ext.empty() ? "no extension" : "unknown format " + excerpt(ext);
        throw IoError(path.string() + ": " + format + " for a skeleton" +
                      " (supported: " + std::string(supported_read) + ")");
    }
    return ext;
}

}  // namespace

SkeletonRead parse_skeleton(std::string_view text, const std::filesystem::path& name)
{
    const std::string ext = skeleton_extension(name);
    const std::string file = name.string();
    if (ext == ".vtp") return parse_vtp_centerlines(text, file);
    check_is_text(file, text);
    if (ext == ".swc") return parse_swc(text, file);
    const std::vector<Line> lines = split_lines(text);

    SkeletonRead result;
    const Reporter report(file, result.warnings);
    if (ext == ".skel") {
        result.skeleton = read_skel(report, lines);
    } else if (ext == ".cg" || ext == ".cgr") {
        result.skeleton = read_cg(report, lines, ext == ".cgr");
    } else {
        result.skeleton = read_obj(report, lines);
    }
    return result;
}

SkeletonRead read_skeleton(const std::filesystem::path& path)
{
    check_can_read(path);
    skeleton_extension(path);
    return parse_skeleton(read_text(path), path);
}

void check_skeleton_output(const std::filesystem::path& path)
{
    output_extension(path);
    check_can_write(path);
}

void write_skeleton(const std::filesystem::path& path, const Skeleton& skeleton)
{
    const std::string ext = output_extension(path);
    check_edge_ends(path, skeleton);
    write_text_file(path, ext == ".skel" ? skel_text(skeleton) : obj_text(skeleton));
}

}  // namespace skelhex
