// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/choose_size.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skelhex {

double enclosed_volume(const TriMesh& surface)
{
    double six_volume = 0;
    for (const auto& t : surface.triangles) {
        const Vec3& a = surface.points[t[0]];
        six_volume += (surface.points[t[1]] - a).cross(surface.points[t[2]] - a).dot(a);
    }
    return std::abs(six_volume) / 6;
}

double hexes_for_edge_length(double volume, double edge_length)
{
    return edge_length > 0 ? volume / (edge_length * edge_length * edge_length) : 0;
}

SizeChoice choose_size(const ArcLayers& layers, double target_hexes, const ChooseSizeOptions& options)
{
    SizeChoice best;
    best.target_hexes = target_hexes;
    double best_cost = std::numeric_limits<double>::infinity();
    const int n_aspects = 48;
    for (int n = 1; n <= options.max_refinement; ++n) {
        const double cube = static_cast<double>(n) * n * n;
        for (int i = 0; i <= n_aspects; ++i) {
            const double aspect = options.min_aspect *
                std::pow(options.max_aspect / options.min_aspect, static_cast<double>(i) / n_aspects);
            std::vector<int> splits = layer_splits(layers, aspect);
            const SplitCounts counts = split_counts(layers, splits);
            const std::int64_t fitted = counts.n_hexes + (options.pillow ? counts.n_boundary_quads : 0);
            const double predicted = cube * static_cast<double>(fitted);
            const double cost = std::abs(std::log(predicted / std::max(target_hexes, 1.0))) +
                                options.shape_weight * std::abs(std::log(aspect));
            if (!(cost < best_cost)) continue;
            best_cost = cost;
            best.cost = cost;
            best.refinement = n;
            best.aspect = aspect;
            best.layer_splits = std::move(splits);
            best.fitted_hexes = fitted;
            best.predicted_hexes = static_cast<std::int64_t>(predicted);
        }
    }
    best.n_layers = static_cast<int>(best.layer_splits.size());
    for (int m : best.layer_splits) {
        if (m > 1) ++best.n_layers_split;
        best.max_layer_splits = std::max(best.max_layer_splits, m);
    }
    return best;
}

std::vector<int> prime_factors(int factor)
{
    std::vector<int> primes;
    for (int p = 2; factor > 1; ++p) {
        while (factor % p == 0) {
            primes.push_back(p);
            factor /= p;
        }
    }
    return primes;
}

}  // namespace skelhex
