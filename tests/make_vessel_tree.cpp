// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// Writes a generated vessel tree (tests/vessel_tree.h) and the surface of its tubes:
//   skelhex_make_vessel_tree SEED OUT.skel OUT_SURFACE [RADIUS_FACTOR] [--leaves N] [--cells C]
// The skeleton's radii are written times RADIUS_FACTOR (default 1), as a vessel-analysis tool
// that stores radii larger than the distance to the surface would. --leaves N: a tree of N
// leaves (default 100 to 140). --cells C: the surface sampled on a grid of C cells across the
// smallest radius (default 1.2; TubeSurfaceOptions::cells_per_radius).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/tube_surface.h"
#include "vessel_tree.h"

int main(int argc, char** argv)
{
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() < 3) {
        std::fprintf(
            stderr,
            "usage: %s SEED OUT.skel OUT_SURFACE [RADIUS_FACTOR] [--leaves N] [--cells C]\n",
            argv[0]);
        return 1;
    }
    try {
        skelhex::test::VesselTreeOptions options;
        options.seed = std::stoull(args[0]);
        options.max_leaves = 140;
        skelhex::TubeSurfaceOptions tube{.cells_per_radius = 1.2};
        double factor = 1.0;
        for (std::size_t k = 3; k < args.size(); ++k) {
            const bool has_value = k + 1 < args.size();
            if (args[k] == "--leaves" && has_value) {
                options.min_leaves = options.max_leaves = std::stoi(args[++k]);
            } else if (args[k] == "--cells" && has_value) {
                tube.cells_per_radius = std::stod(args[++k]);
            } else if (k == 3) {
                factor = std::stod(args[k]);
            } else {
                throw std::invalid_argument("unknown argument " + args[k]);
            }
        }
        const skelhex::Skeleton tree = skelhex::test::vessel_tree(options);
        const skelhex::TriMesh surface = skelhex::tube_surface(tree, tube);
        skelhex::write_tri_mesh(argv[3], surface);
        skelhex::Skeleton written = tree;
        for (double& r : written.radii) r *= factor;
        skelhex::write_skeleton(argv[2], written);

        int leaves = 0, junctions = 0;
        for (int v : skelhex::skeleton_valences(tree)) {
            leaves += v == 1;
            junctions += v > 2;
        }
        const auto [r_min, r_max] = std::minmax_element(tree.radii.begin(), tree.radii.end());
        std::printf("tree %s: %d leaves, %d junctions, radii %g .. %g; surface: %zu triangles\n",
                    argv[1], leaves, junctions, *r_min, *r_max, surface.triangles.size());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 2;
    }
    return 0;
}
