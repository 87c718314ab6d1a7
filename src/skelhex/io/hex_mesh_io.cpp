// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_mesh_io.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstddef>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/input_file.h"

namespace skelhex {

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Common helpers
// ---------------------------------------------------------------------------------------------

enum class Format { medit, vtk, vtu, gmsh };

constexpr std::string_view supported_extensions = ".mesh, .vtk, .vtu, .msh";

/// VTK cell types read and written here.
constexpr int vtk_voxel = 11;
constexpr int vtk_hexahedron = 12;

/// Gmsh element type of the 8-node hexahedron.
constexpr int gmsh_hexahedron = 5;

/// VTK_VOXEL numbers its corners lexicographically; this picks them in hexahedron order.
constexpr std::array<int, 8> voxel_to_hex = {0, 1, 3, 2, 4, 5, 7, 6};

char lower(char c)
{
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

std::string lower(std::string_view s)
{
    std::string out(s);
    for (char& c : out) c = lower(c);
    return out;
}

/// ASCII comparison without case (keywords).
bool iequals(std::string_view a, std::string_view b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (lower(a[i]) != lower(b[i])) return false;
    }
    return true;
}

std::optional<Format> format_of(const fs::path& path)
{
    const std::string ext = lower(path.extension().string());
    if (ext == ".mesh") return Format::medit;
    if (ext == ".vtk") return Format::vtk;
    if (ext == ".vtu") return Format::vtu;
    if (ext == ".msh") return Format::gmsh;
    return std::nullopt;
}

std::string errno_message(int err)
{
    return std::error_code(err, std::generic_category()).message();
}

/// A token as it may appear in a message: short, printable.
std::string shown(std::string_view token)
{
    constexpr std::size_t max_shown = 24;
    std::string out;
    for (std::size_t i = 0; i < token.size() && i < max_shown; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
    }
    if (token.size() > max_shown) out += "...";
    return "'" + out + "'";
}

bool is_blank(char c)
{
    return c == ' ' || (c >= '\t' && c <= '\r');
}

std::optional<long long> to_integer(std::string_view s)
{
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    long long value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
}

std::optional<double> to_real(std::string_view s)
{
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
}

/// The text of a file being read, and the name its messages use.
struct Source {
    std::string_view text;
    std::string name;

    int line_of(std::size_t pos) const
    {
        pos = std::min(pos, text.size());
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
    }

    /// Throws an InputError naming the file and the line that holds byte `pos`.
    [[noreturn]] void fail(std::size_t pos, const std::string& message) const
    {
        throw InputError(name + ":" + std::to_string(line_of(pos)) + ": " + message);
    }

    /// Throws an InputError about the file as a whole.
    [[noreturn]] void fail_file(const std::string& message) const
    {
        throw InputError(name + ": " + message);
    }
};

/// Splits a text into blank-separated tokens; optional comments run from `comment` to the end
/// of the line. Numbers are parsed with std::from_chars (locale-independent).
class Scanner {
public:
    explicit Scanner(const Source& src, char comment = '\0', std::size_t pos = 0)
        : src_(src), comment_(comment), pos_(pos), last_(pos)
    {}

    std::size_t pos() const { return pos_; }

    /// Where the last token started (for messages).
    std::size_t last() const { return last_; }

    void seek(std::size_t pos) { pos_ = last_ = pos; }

    std::size_t remaining() const { return src_.text.size() - pos_; }

    /// Skips blanks and comments; true if a token follows.
    bool skip_blanks()
    {
        const std::string_view t = src_.text;
        while (pos_ < t.size()) {
            const char c = t[pos_];
            if (is_blank(c)) {
                ++pos_;
            } else if (comment_ != '\0' && c == comment_) {
                while (pos_ < t.size() && t[pos_] != '\n') ++pos_;
            } else {
                return true;
            }
        }
        return false;
    }

    /// The next token, or an empty view at the end of the text.
    std::string_view token()
    {
        if (!skip_blanks()) {
            last_ = pos_;
            return {};
        }
        const std::string_view t = src_.text;
        last_ = pos_;
        while (pos_ < t.size() && !is_blank(t[pos_])) ++pos_;
        return t.substr(last_, pos_ - last_);
    }

    std::string_view peek()
    {
        const std::size_t pos = pos_, last = last_;
        const std::string_view t = token();
        pos_ = pos;
        last_ = last;
        return t;
    }

    /// The next token, which must exist.
    std::string_view required_token(std::string_view what)
    {
        const std::string_view t = token();
        if (t.empty()) fail("unexpected end of file, expected " + std::string(what));
        return t;
    }

    long long integer(std::string_view what)
    {
        const std::string_view t = required_token(what);
        const std::optional<long long> value = to_integer(t);
        if (!value) fail("expected " + std::string(what) + ", found " + shown(t));
        return *value;
    }

    double real(std::string_view what)
    {
        const std::string_view t = required_token(what);
        const std::optional<double> value = to_real(t);
        if (!value) fail("expected " + std::string(what) + ", found " + shown(t));
        return *value;
    }

    /// Reads a keyword that must come next (compared without case).
    void expect(std::string_view keyword)
    {
        const std::string_view t = required_token(keyword);
        if (!iequals(t, keyword)) {
            fail("expected " + std::string(keyword) + ", found " + shown(t));
        }
    }

    /// Reads an element count; it must be non-negative, fit an int and leave room in the rest
    /// of the file for `per_item` numbers per item (each one character and a blank at least).
    int count(std::string_view what, long long per_item)
    {
        const long long n = integer("the number of " + std::string(what));
        if (n < 0) fail("negative number of " + std::string(what) + ": " + std::to_string(n));
        const long long room = static_cast<long long>(remaining()) + 1;
        if (n > INT_MAX || 2 * n * std::max(per_item, 0LL) > room) {
            fail("the number of " + std::string(what) + ", " + std::to_string(n) +
                 ", is larger than the file can hold");
        }
        return static_cast<int>(n);
    }

    /// Moves past the end of the current line; fails at the end of the text.
    void skip_line()
    {
        const std::size_t eol = src_.text.find('\n', pos_);
        if (eol == std::string_view::npos) {
            pos_ = src_.text.size();
            fail("unexpected end of file");
        }
        pos_ = eol + 1;
    }

    [[noreturn]] void fail(const std::string& message) const { src_.fail(last_, message); }

private:
    const Source& src_;
    char comment_;
    std::size_t pos_;
    std::size_t last_;
};

/// How a format names hexes and vertices in messages.
struct Naming {
    Naming(std::string_view hex_noun, std::string_view vertex_noun, std::string_view plural)
        : hex(hex_noun), vertex(vertex_noun), vertices(plural)
    {}

    std::string_view hex;               ///< "hexahedron", "cell", "element"
    std::string_view vertex;            ///< "vertex", "point", "node"
    std::string_view vertices;          ///< the plural
    std::vector<long long> hex_labels;  ///< the file's number of each hex
    long long vertex_base = 0;          ///< vertex v is v + vertex_base in the file,
    const std::vector<long long>* vertex_tags = nullptr;  ///< or vertex_tags[v] when given
};

/// Checks that every hex uses existing vertices with finite coordinates; `hex_pos` holds
/// where each hex stands in the file.
void check_hexes(const Source& src,
                 const HexMesh& mesh,
                 const std::vector<std::size_t>& hex_pos,
                 const Naming& naming)
{
    if (mesh.hexes.empty()) src.fail_file("no hexahedra");
    const int n_points = static_cast<int>(mesh.points.size());
    std::vector<char> is_finite(mesh.points.size());
    bool all_finite = true;
    for (int v = 0; v < n_points; ++v) {
        is_finite[v] = mesh.points[v].allFinite() ? 1 : 0;
        all_finite = all_finite && is_finite[v];
    }
    const auto vertex_label = [&](int v) {
        const long long label =
            naming.vertex_tags ? (*naming.vertex_tags)[v] : v + naming.vertex_base;
        return std::string(naming.vertex) + " " + std::to_string(label);
    };
    const auto hex_label = [&](int h) {
        return std::string(naming.hex) + " " + std::to_string(naming.hex_labels[h]);
    };
    for (int h = 0; h < static_cast<int>(mesh.hexes.size()); ++h) {
        for (const int v : mesh.hexes[h]) {
            if (v < 0 || v >= n_points) {
                src.fail(hex_pos[h], hex_label(h) + " uses " + std::string(naming.vertex) + " " +
                                         std::to_string(v + naming.vertex_base) +
                                         ", but there are " + std::to_string(n_points) + " " +
                                         std::string(naming.vertices));
            }
            if (!all_finite && !is_finite[v]) {
                src.fail(hex_pos[h], hex_label(h) + " uses " + vertex_label(v) +
                                         ", whose coordinates are not finite");
            }
        }
    }
}

std::string read_file(const fs::path& path)
{
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw IoError("cannot read " + path.string() + ": a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError("cannot open " + path.string() + ": " + errno_message(errno));
    std::string data;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size > 0) {
        data.resize(static_cast<std::size_t>(size));
        in.read(data.data(), size);
        if (in.gcount() != size) throw IoError("cannot read " + path.string());
    }
    return data;
}

/// The line that starts at `pos`, without its end of line; `pos` moves to the next line.
std::string_view next_line(std::string_view text, std::size_t& pos)
{
    const std::size_t begin = std::min(pos, text.size());
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    pos = std::min(end + 1, text.size());
    std::string_view line = text.substr(begin, end - begin);
    while (!line.empty() && is_blank(line.back())) line.remove_suffix(1);
    while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
    return line;
}

// ---------------------------------------------------------------------------------------------
// MEDIT .mesh
// ---------------------------------------------------------------------------------------------

/// A section keyword starts with a letter; nan and inf are numbers.
bool is_medit_keyword(std::string_view t)
{
    if (t.empty()) return false;
    const char c = t[0];
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))) return false;
    const std::string l = lower(t);
    return l != "nan" && l != "inf" && l != "infinity" && l.rfind("nan(", 0) != 0;
}

/// Numbers per entry of the MEDIT sections skipped here; -1 means Dimension + 1, -2 Dimension.
int medit_entry_size(const std::string& keyword)
{
    static const std::unordered_map<std::string, int> sizes = {
        {"vertices", -1},
        {"edges", 3},
        {"triangles", 4},
        {"quadrilaterals", 5},
        {"quads", 5},
        {"tetrahedra", 5},
        {"prisms", 7},
        {"pyramids", 6},
        {"hexahedra", 9},
        {"hexaedra", 9},
        {"corners", 1},
        {"ridges", 1},
        {"requiredvertices", 1},
        {"requirededges", 1},
        {"requiredtriangles", 1},
        {"requiredquadrilaterals", 1},
        {"requiredtetrahedra", 1},
        {"requiredhexahedra", 1},
        {"normals", -2},
        {"tangents", -2},
        {"normalatvertices", 2},
        {"tangentatvertices", 2},
        {"normalattrianglevertices", 3},
        {"normalatquadrilateralvertices", 3},
        {"tangentatedges", 3},
        {"edgesp2", 4},
        {"trianglesp2", 7},
        {"quadrilateralsq2", 10},
        {"tetrahedrap2", 11},
        {"hexahedraq2", 28},
    };
    const auto it = sizes.find(keyword);
    return it == sizes.end() ? 0 : it->second;
}

/// Guesses the entry size of an unknown section from the numbers up to the next keyword.
int infer_medit_entry_size(const Source& src, Scanner in, int n, std::string_view keyword)
{
    const std::size_t start = in.last();
    long long numbers = 0;
    while (true) {
        const std::string_view t = in.token();
        if (t.empty() || is_medit_keyword(t)) break;
        ++numbers;
    }
    if (n == 0 || numbers % n != 0 || numbers / n > 1000) {
        src.fail(start, "cannot skip the unknown section " + std::string(keyword));
    }
    return static_cast<int>(numbers / n);
}

HexMesh read_medit(const Source& src)
{
    if (src.text.substr(0, 4096).find('\0') != std::string_view::npos) {
        src.fail_file("binary data; binary .meshb files are not supported");
    }
    Scanner in(src, '#');
    if (!in.skip_blanks()) src.fail_file("the file is empty");

    HexMesh mesh;
    std::vector<std::size_t> hex_pos;
    bool has_vertices = false;
    constexpr int dim = 3;  // Dimension must be 3
    while (true) {
        const std::string_view raw = in.token();
        if (raw.empty()) break;
        const std::string keyword = lower(raw);
        if (keyword == "end") break;
        if (keyword == "meshversionformatted") {
            in.integer("a format version");
            continue;
        }
        if (keyword == "dimension") {
            const long long d = in.integer("the dimension");
            if (d != 3) in.fail("Dimension " + std::to_string(d) + " mesh, expected Dimension 3");
            continue;
        }
        if (raw[0] == '"') {  // a quoted string, e.g. after Geometry
            std::string_view t = raw;
            while (t.size() < 2 || t.back() != '"') {
                t = in.required_token("the end of a quoted string");
            }
            continue;
        }
        if (!is_medit_keyword(raw)) in.fail("expected a section keyword, found " + shown(raw));
        const std::string_view next = in.peek();
        if (next.empty() || !to_integer(next)) continue;  // a keyword without a count

        if (keyword == "vertices") {
            if (has_vertices) in.fail("a second Vertices section");
            has_vertices = true;
            const int n = in.count("vertices", dim + 1);
            mesh.points.resize(n);
            for (int v = 0; v < n; ++v) {
                for (int d = 0; d < 3; ++d) mesh.points[v][d] = in.real("a vertex coordinate");
                in.real("a vertex reference");
            }
        } else if (keyword == "hexahedra" || keyword == "hexaedra") {
            const int n = in.count("hexahedra", 9);
            const auto n_points = static_cast<long long>(mesh.points.size());
            mesh.hexes.reserve(mesh.hexes.size() + n);
            hex_pos.reserve(hex_pos.size() + n);
            for (int h = 0; h < n; ++h) {
                std::array<int, 8> hex{};
                in.skip_blanks();
                hex_pos.push_back(in.pos());
                for (int lv = 0; lv < 8; ++lv) {
                    const long long id = in.integer("a vertex id");
                    if (id < 1 || id > INT_MAX || (has_vertices && id > n_points)) {
                        in.fail("hexahedron " + std::to_string(mesh.hexes.size() + 1) +
                                " uses vertex " + std::to_string(id) + ", but there are " +
                                std::to_string(n_points) + " vertices");
                    }
                    hex[lv] = static_cast<int>(id - 1);
                }
                in.real("a hexahedron reference");
                mesh.hexes.push_back(hex);
            }
        } else {
            const long long section_start = static_cast<long long>(in.pos());
            int size = medit_entry_size(keyword);
            if (size == -1) size = dim + 1;
            if (size == -2) size = dim;
            const int n = in.count(keyword, std::max(size, 1));
            if (size == 0) size = infer_medit_entry_size(src, in, n, raw);
            const std::string what = "a number in " + std::string(raw);
            for (long long i = 0; i < static_cast<long long>(n) * size; ++i) {
                const std::string_view t = in.required_token(what);
                if (is_medit_keyword(t)) {
                    in.fail("expected a number in section " + std::string(raw) +
                            " (started at line " + std::to_string(src.line_of(section_start)) +
                            "), found " + shown(t));
                }
            }
        }
    }
    if (!has_vertices) src.fail_file("no Vertices section");
    Naming naming("hexahedron", "vertex", "vertices");
    naming.vertex_base = 1;
    naming.hex_labels.resize(mesh.hexes.size());
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
        naming.hex_labels[h] = static_cast<long long>(h) + 1;
    }
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

// ---------------------------------------------------------------------------------------------
// Legacy VTK .vtk
// ---------------------------------------------------------------------------------------------

/// The cells of a VTK file before their types are known.
struct VtkCells {
    std::vector<int> connectivity;
    std::vector<long long> offsets;  ///< n_cells + 1 entries
};

VtkCells read_vtk_classic_cells(Scanner& in, int n_cells, int n_points)
{
    const int size = in.count("CELLS entries", 1);
    if (n_cells > size) {
        in.fail("CELLS has " + std::to_string(n_cells) + " cells in " + std::to_string(size) +
                " numbers");
    }
    VtkCells cells;
    cells.connectivity.reserve(static_cast<std::size_t>(size - n_cells));
    cells.offsets.reserve(static_cast<std::size_t>(n_cells) + 1);
    cells.offsets.push_back(0);
    long long used = 0;
    for (int c = 0; c < n_cells; ++c) {
        const long long k = in.integer("the number of points of a cell");
        // Compared before adding: 1 + k may not fit a long long.
        if (k < 0 || k >= size - used) {
            in.fail("cell " + std::to_string(c) + " has " + std::to_string(k) +
                    " points, more than CELLS size " + std::to_string(size) + " allows");
        }
        used += 1 + k;
        for (long long i = 0; i < k; ++i) {
            const long long id = in.integer("a point id");
            if (id < 0 || id >= n_points) {
                in.fail("cell " + std::to_string(c) + " uses point " + std::to_string(id) +
                        ", but there are " + std::to_string(n_points) + " points");
            }
            cells.connectivity.push_back(static_cast<int>(id));
        }
        cells.offsets.push_back(static_cast<long long>(cells.connectivity.size()));
    }
    if (used != size) {
        in.fail("CELLS size is " + std::to_string(size) + " but its cells use " +
                std::to_string(used) + " numbers");
    }
    return cells;
}

VtkCells read_vtk51_cells(Scanner& in, int n_offsets, int n_points)
{
    const int size = in.count("CONNECTIVITY entries", 1);
    in.expect("OFFSETS");
    in.required_token("the OFFSETS data type");
    VtkCells cells;
    cells.offsets.reserve(static_cast<std::size_t>(n_offsets));
    for (int i = 0; i < n_offsets; ++i) {
        const long long offset = in.integer("an offset");
        const long long previous = cells.offsets.empty() ? 0 : cells.offsets.back();
        if (offset < previous || offset > size || (i == 0 && offset != 0)) {
            in.fail("OFFSETS entry " + std::to_string(i) + " is " + std::to_string(offset) +
                    ": offsets must start at 0, grow and stay within " + std::to_string(size));
        }
        cells.offsets.push_back(offset);
    }
    if (n_offsets > 0 && cells.offsets.back() != size) {
        in.fail("the last offset is " + std::to_string(cells.offsets.back()) +
                ", but CONNECTIVITY has " + std::to_string(size) + " entries");
    }
    if (n_offsets == 0) cells.offsets.push_back(0);
    in.expect("CONNECTIVITY");
    in.required_token("the CONNECTIVITY data type");
    cells.connectivity.reserve(static_cast<std::size_t>(size));
    for (int i = 0; i < size; ++i) {
        const long long id = in.integer("a point id");
        if (id < 0 || id >= n_points) {
            const auto it = std::upper_bound(cells.offsets.begin(), cells.offsets.end(), i);
            const auto c = static_cast<long long>(it - cells.offsets.begin()) - 1;
            in.fail("cell " + std::to_string(c) + " uses point " + std::to_string(id) +
                    ", but there are " + std::to_string(n_points) + " points");
        }
        cells.connectivity.push_back(static_cast<int>(id));
    }
    return cells;
}

HexMesh read_vtk(const Source& src)
{
    const std::string_view text = src.text;
    std::size_t pos = 0;
    const std::string_view header = next_line(text, pos);
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        src.fail_file("the file is empty");
    }
    if (!iequals(header.substr(0, 14), "# vtk DataFile")) {
        src.fail(0, "not a legacy VTK file (the first line must be '# vtk DataFile Version ...')");
    }
    next_line(text, pos);  // title
    const std::size_t encoding_pos = pos;
    const std::string_view encoding = next_line(text, pos);
    if (iequals(encoding, "BINARY")) {
        src.fail(encoding_pos, "binary legacy VTK files are not supported (write them as ASCII)");
    }
    if (!iequals(encoding, "ASCII")) {
        src.fail(encoding_pos, "expected ASCII or BINARY, found " + shown(encoding));
    }

    Scanner in(src, '\0', pos);
    in.expect("DATASET");
    const std::string_view dataset = in.required_token("the dataset type");
    if (!iequals(dataset, "UNSTRUCTURED_GRID")) {
        in.fail("DATASET " + std::string(dataset) +
                " is not supported, expected UNSTRUCTURED_GRID");
    }

    HexMesh mesh;
    std::optional<VtkCells> cells;
    std::vector<std::size_t> hex_pos;
    Naming naming("cell", "point", "points");
    bool has_points = false;
    bool has_types = false;
    while (!has_types) {
        const std::string_view t = in.token();
        if (t.empty()) break;
        if (iequals(t, "POINTS")) {
            if (has_points) in.fail("a second POINTS section");
            has_points = true;
            const int n = in.count("points", 3);
            in.required_token("the POINTS data type");
            mesh.points.resize(n);
            for (int v = 0; v < n; ++v) {
                for (int d = 0; d < 3; ++d) mesh.points[v][d] = in.real("a point coordinate");
            }
        } else if (iequals(t, "CELLS")) {
            if (!has_points) in.fail("CELLS before POINTS");
            if (cells) in.fail("a second CELLS section");
            const int n = in.count("cells", 1);
            const auto n_points = static_cast<int>(mesh.points.size());
            if (iequals(in.peek(), "OFFSETS")) {
                in.fail("expected the CELLS size after the number of cells");
            }
            const std::size_t after_n = in.pos();
            in.integer("the CELLS size");
            const bool is_vtk51 = iequals(in.peek(), "OFFSETS");
            in.seek(after_n);
            cells = is_vtk51 ? read_vtk51_cells(in, n, n_points)
                             : read_vtk_classic_cells(in, n, n_points);
        } else if (iequals(t, "CELL_TYPES")) {
            if (!cells) in.fail("CELL_TYPES before CELLS");
            has_types = true;
            const int n_cells = static_cast<int>(cells->offsets.size()) - 1;
            const int n = in.count("cell types", 1);
            if (n != n_cells) {
                in.fail("CELL_TYPES has " + std::to_string(n) + " entries, but CELLS has " +
                        std::to_string(n_cells) + " cells");
            }
            for (int c = 0; c < n; ++c) {
                const long long type = in.integer("a cell type");
                if (type != vtk_hexahedron && type != vtk_voxel) continue;
                const long long begin = cells->offsets[c];
                const long long size = cells->offsets[c + 1] - begin;
                if (size != 8) {
                    in.fail("cell " + std::to_string(c) + " has type " + std::to_string(type) +
                            " but " + std::to_string(size) + " points instead of 8");
                }
                std::array<int, 8> hex{};
                for (int lv = 0; lv < 8; ++lv) {
                    const int l = type == vtk_voxel ? voxel_to_hex[lv] : lv;
                    hex[lv] = cells->connectivity[begin + l];
                }
                mesh.hexes.push_back(hex);
                hex_pos.push_back(in.last());
                naming.hex_labels.push_back(c);
            }
        }
        // Anything else (METADATA, FIELD, ...) is skipped token by token.
    }
    if (!has_points) src.fail_file("no POINTS section");
    if (!cells) src.fail_file("no CELLS section");
    if (!has_types) src.fail_file("no CELL_TYPES section");
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

// ---------------------------------------------------------------------------------------------
// VTK XML .vtu
// ---------------------------------------------------------------------------------------------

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
    const std::size_t appended = text.find("<AppendedData");
    if (appended != std::string_view::npos) {
        src.fail(appended, "binary/appended .vtu data is not supported (save as ASCII)");
    }

    HexMesh mesh;
    std::vector<std::size_t> hex_pos;
    Naming naming("cell", "point", "points");
    long long cell_base = 0;
    std::optional<VtuPiece> piece;
    std::string_view section;
    std::size_t pos = tag->end;
    while ((tag = next_tag(src, pos))) {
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
            const std::optional<std::string_view> format = attribute(*tag, "format");
            if (!format || *format != "ascii") {
                src.fail(tag->begin, "binary/appended .vtu data is not supported (format is " +
                                         shown(format.value_or("")) + ", save as ASCII)");
            }
            if (tag->is_self_closing) continue;  // an empty array
            const std::string_view array = attribute(*tag, "Name").value_or("");
            if (piece && section == "Points") {
                const std::string_view components =
                    attribute(*tag, "NumberOfComponents").value_or("1");
                if (components != "3") {
                    src.fail(tag->begin, "Points with NumberOfComponents " + shown(components) +
                                             ", expected 3");
                }
                auto [values, next] = read_data_array<double>(src, pos, nullptr);
                piece->points = std::move(values);
                pos = next;
            } else if (piece && section == "Cells" &&
                       (array == "connectivity" || array == "offsets" || array == "types")) {
                std::vector<std::size_t>* positions = array == "types" ? &piece->type_pos : nullptr;
                if (positions) positions->clear();
                auto [values, next] = read_data_array<long long>(src, pos, positions);
                if (array == "connectivity") piece->connectivity = std::move(values);
                if (array == "offsets") piece->offsets = std::move(values);
                if (array == "types") piece->types = std::move(values);
                pos = next;
            } else {
                const std::size_t end = text.find("</DataArray", pos);
                if (end == std::string_view::npos) src.fail(tag->begin, "unterminated DataArray");
                pos = end;
            }
        }
    }
    if (piece) src.fail(piece->pos, "unterminated Piece");
    check_hexes(src, mesh, hex_pos, naming);
    return mesh;
}

// ---------------------------------------------------------------------------------------------
// Gmsh .msh
// ---------------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------------------

/// Buffered text output; numbers are formatted with std::to_chars (locale-independent).
class Writer {
public:
    explicit Writer(std::ostream& file) : file_(file) { buffer_.reserve(buffer_size + 256); }

    Writer& operator<<(std::string_view s)
    {
        buffer_ += s;
        if (buffer_.size() >= buffer_size) flush();
        return *this;
    }

    Writer& operator<<(char c)
    {
        buffer_ += c;
        return *this;
    }

    Writer& operator<<(long long value)
    {
        std::array<char, 24> digits{};
        const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), value);
        return *this << std::string_view(digits.data(), result.ptr - digits.data());
    }

    Writer& operator<<(int value) { return *this << static_cast<long long>(value); }

    Writer& operator<<(std::size_t value) { return *this << static_cast<long long>(value); }

    /// 17 significant digits: reading the number back gives the same double.
    Writer& operator<<(double value)
    {
        std::array<char, 40> digits{};
        const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), value,
                                          std::chars_format::general, 17);
        return *this << std::string_view(digits.data(), result.ptr - digits.data());
    }

    void flush()
    {
        // A failed stream ignores the rest; write_file_atomically reports it once closed.
        file_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }

private:
    static constexpr std::size_t buffer_size = 1 << 20;
    std::ostream& file_;
    std::string buffer_;
};

/// Writes through a Writer to a temporary file in the same folder, then renames it over `path`.
template <typename Body>
void write_atomically(const fs::path& path, Body&& body)
{
    write_file_atomically(path, [&](std::ostream& file) {
        Writer out(file);
        body(out);
        out.flush();
    });
}

/// A field name without blanks or control characters (legacy VTK).
std::string vtk_name(const std::string& name, std::size_t i)
{
    if (name.empty()) return "field" + std::to_string(i);
    std::string out = name;
    for (char& c : out) {
        if (static_cast<unsigned char>(c) <= 32 || c == 127) c = '_';
    }
    return out;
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

void write_point(Writer& out, const Vec3& p)
{
    out << p[0] << ' ' << p[1] << ' ' << p[2];
}

void write_medit(Writer& out, const HexMesh& mesh, const std::vector<CellField>& fields)
{
    out << "MeshVersionFormatted 1\nDimension 3\n\nVertices\n" << mesh.points.size() << '\n';
    for (const Vec3& p : mesh.points) {
        write_point(out, p);
        out << " 0\n";
    }
    out << "\nHexahedra\n" << mesh.hexes.size() << '\n';
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
        for (const int v : mesh.hexes[h]) out << v + 1 << ' ';
        out << (fields.empty() ? 0 : fields[0].values[h]) << '\n';
    }
    out << "\nEnd\n";
}

void write_vtk(Writer& out, const HexMesh& mesh, const std::vector<CellField>& fields)
{
    const auto n_hexes = static_cast<long long>(mesh.hexes.size());
    out << "# vtk DataFile Version 3.0\nskelhex hex mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    out << "POINTS " << mesh.points.size() << " double\n";
    for (const Vec3& p : mesh.points) {
        write_point(out, p);
        out << '\n';
    }
    out << "CELLS " << n_hexes << ' ' << 9 * n_hexes << '\n';
    for (const auto& hex : mesh.hexes) {
        out << '8';
        for (const int v : hex) out << ' ' << v;
        out << '\n';
    }
    out << "CELL_TYPES " << n_hexes << '\n';
    for (long long h = 0; h < n_hexes; ++h) out << "12\n";
    if (fields.empty()) return;
    out << "CELL_DATA " << n_hexes << '\n';
    for (std::size_t f = 0; f < fields.size(); ++f) {
        out << "SCALARS " << vtk_name(fields[f].name, f) << " int 1\nLOOKUP_TABLE default\n";
        for (const int value : fields[f].values) out << value << '\n';
    }
}

void write_vtu(Writer& out, const HexMesh& mesh, const std::vector<CellField>& fields)
{
    const auto n_hexes = static_cast<long long>(mesh.hexes.size());
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <UnstructuredGrid>\n"
           "    <Piece NumberOfPoints=\""
        << mesh.points.size() << "\" NumberOfCells=\"" << n_hexes << "\">\n";
    out << "      <Points>\n"
           "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
           "format=\"ascii\">\n";
    for (const Vec3& p : mesh.points) {
        out << "          ";
        write_point(out, p);
        out << '\n';
    }
    out << "        </DataArray>\n      </Points>\n      <Cells>\n"
           "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& hex : mesh.hexes) {
        out << "         ";
        for (const int v : hex) out << ' ' << v;
        out << '\n';
    }
    out << "        </DataArray>\n"
           "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (long long h = 0; h < n_hexes; ++h) out << "          " << 8 * (h + 1) << '\n';
    out << "        </DataArray>\n"
           "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (long long h = 0; h < n_hexes; ++h) out << "          12\n";
    out << "        </DataArray>\n      </Cells>\n";
    if (!fields.empty()) {
        out << "      <CellData Scalars=\"" << xml_name(fields[0].name, 0) << "\">\n";
        for (std::size_t f = 0; f < fields.size(); ++f) {
            out << "        <DataArray type=\"Int32\" Name=\"" << xml_name(fields[f].name, f)
                << "\" format=\"ascii\">\n";
            for (const int value : fields[f].values) out << "          " << value << '\n';
            out << "        </DataArray>\n";
        }
        out << "      </CellData>\n";
    }
    out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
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

Format output_format(const fs::path& path)
{
    const std::optional<Format> format = format_of(path);
    if (!format) {
        throw IoError("cannot write " + path.string() + ": unknown hex mesh extension '" +
                      path.extension().string() +
                      "' (supported: " + std::string(supported_extensions) + ")");
    }
    return *format;
}

/// The format of a hex mesh file; throws IoError for an extension that is not read.
Format input_format(const fs::path& path)
{
    const std::optional<Format> format = format_of(path);
    if (!format) {
        throw IoError("cannot read " + path.string() + ": unknown hex mesh extension '" +
                      path.extension().string() +
                      "' (supported: " + std::string(supported_extensions) + ")");
    }
    return *format;
}

}  // namespace

void check_hex_mesh_output(const std::filesystem::path& path)
{
    output_format(path);
    check_can_write(path);
}

void write_hex_mesh(const std::filesystem::path& path,
                    const HexMesh& mesh,
                    const std::vector<CellField>& fields)
{
    const Format format = output_format(path);
    for (const CellField& field : fields) {
        if (field.values.size() != mesh.hexes.size()) {
            throw InputError("cannot write " + path.string() + ": cell field '" + field.name +
                             "' has " + std::to_string(field.values.size()) +
                             " values, but the mesh has " + std::to_string(mesh.hexes.size()) +
                             " hexes");
        }
    }
    const auto n_points = static_cast<int>(mesh.points.size());
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
        for (const int v : mesh.hexes[h]) {
            if (v < 0 || v >= n_points) {
                throw InputError("cannot write " + path.string() + ": hex " + std::to_string(h) +
                                 " uses point " + std::to_string(v) + ", but the mesh has " +
                                 std::to_string(n_points) + " points");
            }
        }
    }
    write_atomically(path, [&](Writer& out) {
        switch (format) {
            case Format::medit:
                write_medit(out, mesh, fields);
                break;
            case Format::vtk:
                write_vtk(out, mesh, fields);
                break;
            case Format::vtu:
                write_vtu(out, mesh, fields);
                break;
            case Format::gmsh:
                write_gmsh(out, mesh, fields);
                break;
        }
    });
}

HexMesh parse_hex_mesh(std::string_view data, const std::filesystem::path& name)
{
    const Format format = input_format(name);
    const Source src{data, name.string()};
    switch (format) {
        case Format::medit:
            return read_medit(src);
        case Format::vtk:
            return read_vtk(src);
        case Format::vtu:
            return read_vtu(src);
        case Format::gmsh:
            return read_gmsh(src);
    }
    return {};
}

HexMesh read_hex_mesh(const std::filesystem::path& path)
{
    check_can_read(path);
    input_format(path);
    return parse_hex_mesh(read_file(path), path);
}

}  // namespace skelhex
