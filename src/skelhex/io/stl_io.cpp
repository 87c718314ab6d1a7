// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/surface_formats.h"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "skelhex/io/surface_builder.h"
#include "skelhex/io/surface_text.h"

// STL surfaces (ASCII or binary).
namespace skelhex::surface_io {

namespace {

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
            const Vec3 p = parse_point(rest, file, number);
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

}  // namespace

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

}  // namespace skelhex::surface_io
