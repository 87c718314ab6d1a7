// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/surface_formats.h"

#include <string>
#include <string_view>
#include <vector>

#include "skelhex/io/surface_builder.h"
#include "skelhex/io/surface_text.h"

// Wavefront OBJ surfaces (ASCII).
namespace skelhex::surface_io {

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
            const Vec3 p = parse_point(rest, file, number);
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

}  // namespace skelhex::surface_io
