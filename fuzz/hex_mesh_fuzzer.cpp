// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary bytes read as a hex mesh of the format SKELHEX_FUZZ_EXTENSION: the reader either
// gives a mesh that keeps its promises or throws InputError. Anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using skelhex::fuzz::require;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const skelhex::HexMesh mesh =
            skelhex::parse_hex_mesh(bytes, "input" SKELHEX_FUZZ_EXTENSION);
        require(!mesh.hexes.empty(), "at least one hex");
        const auto n = static_cast<int>(mesh.points.size());
        for (const auto& hex : mesh.hexes) {
            for (const int v : hex) {
                require(v >= 0 && v < n, "hex corners index points");
                require(mesh.points[v].allFinite(), "hex corners are finite");
            }
        }
    } catch (const skelhex::InputError&) {
    }
    return 0;
}
