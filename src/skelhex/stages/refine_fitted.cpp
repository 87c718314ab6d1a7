// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/refine_fitted.h"

#include <algorithm>

#include "skelhex/core/parallel.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/refine_structure.h"

namespace skelhex {
namespace {

/// Every hex split 2 x 2 x 2, the input's points keeping their indices.
HexMesh split_every_hex(const HexMesh& mesh)
{
    TubularStructure structure;
    structure.mesh = mesh;
    structure.labels.assign(mesh.hexes.size(), HexLabel{});
    structure.point_origin = mesh.points;
    return refine_structure(structure, 1).mesh;
}

/// Every hex split n x n x n, the input's points keeping their indices.
HexMesh split_every_hex(const HexMesh& mesh, int n)
{
    if (n == 2) return split_every_hex(mesh);
    TubularStructure structure;
    structure.mesh = mesh;
    structure.labels.assign(mesh.hexes.size(), HexLabel{});
    structure.point_origin = mesh.points;
    return subdivide_structure(structure, n).mesh;
}

std::vector<bool> boundary_points(const HexMesh& mesh)
{
    std::vector<bool> on_boundary(mesh.points.size(), false);
    for (const BoundaryQuad& quad : build_topology(mesh).boundary) {
        for (int v : quad.corners) on_boundary[v] = true;
    }
    return on_boundary;
}

}  // namespace

RefinedMesh refine_fitted(const HexMesh& mesh,
                          const SurfaceIndex& index,
                          int levels,
                          const RefineFittedOptions& options)
{
    return refine_fitted(mesh, index, std::vector<int>(static_cast<size_t>(std::max(levels, 0)), 2), options);
}

RefinedMesh refine_fitted(const HexMesh& mesh,
                          const SurfaceIndex& index,
                          const std::vector<int>& factors,
                          const RefineFittedOptions& options)
{
    const std::vector<double> input_sj = scaled_jacobians(mesh);
    const double input_min =
        input_sj.empty() ? 0 : *std::min_element(input_sj.begin(), input_sj.end());
    RefinedMesh result{mesh, boundary_points(mesh), {}, {}, {}};
    std::vector<bool> stopped_short(mesh.points.size(), false);
    std::int64_t final_count = static_cast<std::int64_t>(mesh.hexes.size());
    for (const int factor : factors) final_count *= static_cast<std::int64_t>(factor) * factor * factor;
    for (const int factor : factors) {
        const size_t n_old = result.mesh.points.size();
        result.mesh = split_every_hex(result.mesh, factor);
        result.stats.factor *= factor;
        result.on_surface = boundary_points(result.mesh);
        stopped_short.resize(result.mesh.points.size(), false);
        const std::vector<double> edge = shortest_edge_lengths(result.mesh);
        // The sag of a chord at its new points is about the same for every factor, their
        // shortest edge 2 / factor of a factor 2's: the move allowed keeps the same length.
        const double max_move = options.max_move * factor / 2;
        const size_t n_new = result.mesh.points.size() - n_old;
        std::vector<double> move(n_new, 0);
        parallel_for(n_new, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) {
                const size_t v = n_old + i;
                if (!result.on_surface[v]) continue;
                Vec3& p = result.mesh.points[v];
                const Vec3 to_foot = index.closest_point(p).point - p;
                move[i] = to_foot.norm() / edge[v];
                p += std::min(1.0, max_move / move[i]) * to_foot;
            }
        });
        result.stats.n_moved_points += static_cast<int>(
            std::count_if(result.on_surface.begin() + static_cast<long>(n_old),
                          result.on_surface.end(), [](bool b) { return b; }));
        for (size_t i = 0; i < n_new; ++i) {
            result.stats.max_move_rel = std::max(result.stats.max_move_rel, move[i]);
            if (move[i] <= max_move) continue;
            ++result.stats.n_short_moves;
            stopped_short[n_old + i] = true;
        }
        ++result.stats.n_levels;
        report_progress(options.progress, static_cast<std::int64_t>(result.mesh.hexes.size()), final_count);
    }
    const std::vector<double> sj = scaled_jacobians(result.mesh);
    result.stats.n_inverted =
        static_cast<int>(std::count_if(sj.begin(), sj.end(), [](double q) { return q <= 0; }));
    std::vector<bool> damaged(result.mesh.points.size(), false);
    for (size_t h = 0; h < sj.size(); ++h) {
        if (sj[h] >= input_min) continue;
        ++result.stats.n_damaged;
        for (int v : result.mesh.hexes[h]) damaged[v] = true;
    }
    result.is_free = grow_by_rings(result.mesh, std::move(damaged), options.free_rings);
    for (size_t v = 0; v < stopped_short.size(); ++v) {
        if (stopped_short[v]) result.on_surface[v] = false;
    }
    result.stopped_short = std::move(stopped_short);
    return result;
}

}  // namespace skelhex
