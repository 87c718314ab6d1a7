// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/hex_mesh_check.h"

#include <string>

namespace skelhex::detail {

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

}  // namespace skelhex::detail
