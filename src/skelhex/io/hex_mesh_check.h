// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "skelhex/io/text_scanner.h"
#include "skelhex/mesh/hex_mesh.h"

namespace skelhex::detail {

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
                 const Naming& naming);

}  // namespace skelhex::detail
