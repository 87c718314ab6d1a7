// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary bytes read as a skeleton of the format SKELHEX_FUZZ_EXTENSION: the reader either
// gives a skeleton that keeps its promises or throws InputError. Anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "skelhex/core/error.h"
#include "skelhex/io/skeleton_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using skelhex::fuzz::require;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const skelhex::Skeleton skeleton =
            skelhex::parse_skeleton(bytes, "input" SKELHEX_FUZZ_EXTENSION).skeleton;
        const auto n = static_cast<int>(skeleton.points.size());
        require(skeleton.radii.size() == skeleton.points.size(), "one radius per node");
        for (const auto& e : skeleton.edges) {
            for (const int v : e) require(v >= 0 && v < n, "edge ends index nodes");
        }
    } catch (const skelhex::InputError&) {
    }
    return 0;
}
