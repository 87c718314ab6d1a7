// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/surface_formats.h"

#include <string>
#include <string_view>
#include <vector>

#include "skelhex/io/surface_builder.h"
#include "skelhex/io/surface_text.h"

// OFF surfaces (ASCII).
namespace skelhex::surface_io {

namespace {

/// Returns the next line that holds more than comments and blanks, without its comment.
bool next_content_line(LineReader& lines, std::string_view& content)
{
    std::string_view line;
    while (lines.next(line)) {
        content = strip_comment(line);
        if (!is_blank(content)) return true;
    }
    return false;
}

}  // namespace

TriMeshRead read_off(const std::string& file, std::string_view text)
{
    LineReader lines(text);
    std::string_view content;
    if (!next_content_line(lines, content)) fail(file, "no OFF header or counts");
    std::string_view rest = content;
    std::string_view first = next_token(rest);
    if (first.size() >= 3 && first.substr(first.size() - 3) == "OFF") {
        std::string_view prefix = first.substr(0, first.size() - 3);
        if (prefix.find_first_not_of("STCN") != std::string_view::npos) {
            fail(at_line(file, lines.line_number()), "unsupported OFF variant " + quoted(first));
        }
        std::string_view peek = rest;
        if (next_token(peek) == "BINARY")
            fail(at_line(file, lines.line_number()), "binary OFF is not supported");
        if (is_blank(rest) && !next_content_line(lines, rest)) fail(file, "missing OFF counts");
    } else {
        rest = content;  // the header keyword is optional
    }
    const std::string where = at_line(file, lines.line_number());
    const long long n_vertices = parse_count(where, next_token(rest), "vertex");
    const long long n_faces = parse_count(where, next_token(rest), "face");
    // No vertex line is shorter than "0 0 0\n" and no face line shorter than "0\n"; the last
    // line may lack its newline.
    const long long needed = 6 * n_vertices + 2 * n_faces - 1;
    if (needed > static_cast<long long>(lines.remaining_bytes())) {
        fail(where, "declares " + std::to_string(n_vertices) + " vertices and " +
                        std::to_string(n_faces) + " faces, more than the " +
                        std::to_string(lines.remaining_bytes()) + " bytes left can hold");
    }

    MeshBuilder builder(file, true, "", "", 0);
    for (long long i = 0; i < n_vertices; ++i) {
        if (!next_content_line(lines, content)) {
            fail(file, "ends after " + std::to_string(i) + " of " + std::to_string(n_vertices) +
                           " vertices");
        }
        const int number = lines.line_number();
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            std::string_view token = next_token(content);
            if (!parse_double(token, p[k])) {
                fail(at_line(file, number), token.empty() ? "vertex with fewer than 3 coordinates"
                                                          : "bad coordinate " + quoted(token));
            }
        }
        builder.add_point(p, number);
    }
    std::vector<long long> corners;
    for (long long i = 0; i < n_faces; ++i) {
        if (!next_content_line(lines, content)) {
            fail(file,
                 "ends after " + std::to_string(i) + " of " + std::to_string(n_faces) + " faces");
        }
        const int number = lines.line_number();
        long long n = 0;
        std::string_view token = next_token(content);
        if (!parse_integer(token, n)) fail(at_line(file, number), "bad face size " + quoted(token));
        if (n < 0) fail(at_line(file, number), "negative face size " + std::to_string(n));
        corners.clear();
        for (long long k = 0; k < n; ++k) {
            token = next_token(content);
            long long index = 0;
            if (token.empty()) {
                fail(at_line(file, number), "face declares " + std::to_string(n) +
                                                " vertices but lists " + std::to_string(k));
            }
            if (!parse_integer(token, index)) {
                fail(at_line(file, number), "bad face index " + quoted(token));
            }
            corners.push_back(index);
        }
        builder.add_polygon(corners, number);
    }
    return builder.finish();
}

std::string off_text(const TriMesh& mesh)
{
    std::string out = "OFF\n" + std::to_string(mesh.points.size()) + " " +
                      std::to_string(mesh.triangles.size()) + " 0\n";
    for (const Vec3& p : mesh.points) {
        for (int k = 0; k < 3; ++k) {
            if (k > 0) out += ' ';
            append_number(out, p[k]);
        }
        out += '\n';
    }
    for (const auto& t : mesh.triangles) {
        out += "3";
        for (int c : t) {
            out += ' ';
            append_number(out, static_cast<long long>(c));
        }
        out += '\n';
    }
    return out;
}

}  // namespace skelhex::surface_io
