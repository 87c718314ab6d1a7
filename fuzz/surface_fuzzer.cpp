// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary bytes read as a surface of the format SKELHEX_FUZZ_EXTENSION: the reader either
// gives a mesh that keeps its promises or throws InputError. Anything else is a finding.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "skelhex/core/error.h"
#include "skelhex/io/tri_mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using skelhex::fuzz::require;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const skelhex::TriMesh mesh =
            skelhex::parse_tri_mesh(bytes, "input" SKELHEX_FUZZ_EXTENSION).mesh;
        require(!mesh.triangles.empty(), "at least one triangle");
        const auto n = static_cast<int>(mesh.points.size());
        for (const auto& t : mesh.triangles) {
            for (const int c : t) require(c >= 0 && c < n, "triangle corners index points");
        }
        for (const auto& p : mesh.points) require(p.allFinite(), "finite coordinates");
    } catch (const skelhex::InputError&) {
    }
    return 0;
}
