// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary bytes read as an OBJ surface, and every surface read repaired: the repair either
// gives a mesh that keeps its promises or throws InputError. Anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "skelhex/core/error.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/surface_repair.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using skelhex::fuzz::require;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const skelhex::TriMesh input =
            skelhex::parse_tri_mesh(bytes, "input" SKELHEX_FUZZ_EXTENSION).mesh;
        const skelhex::RepairedSurface repaired = skelhex::repair_surface(input);
        const skelhex::TriMesh& mesh = repaired.mesh;
        require(!mesh.triangles.empty(), "at least one triangle");
        const auto n = static_cast<int>(mesh.points.size());
        for (const auto& t : mesh.triangles) {
            for (const int c : t) require(c >= 0 && c < n, "triangle corners index points");
        }
        const skelhex::SurfaceDefects left = skelhex::inspect_surface(mesh);
        require(left.n_boundary_edges == 0, "a closed surface");
        require(left.n_nonmanifold_edges == 0, "a manifold surface");
        require(left.n_components == 1, "one component");
    } catch (const skelhex::InputError&) {
    }
    return 0;
}
