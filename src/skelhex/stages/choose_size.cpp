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

namespace {

/// Over the hexes of the layers, the mean of |ln| (or of ln) of their cells' length along the
/// arc over their width, after the splits.
double mean_log_aspect(const ArcLayers& layers, const std::vector<int>& splits, bool absolute = true)
{
    double sum = 0, weight = 0;
    for (size_t i = 0; i < layers.layers.size(); ++i) {
        const ArcLayers::Layer& l = layers.layers[i];
        if (!(l.along > 0 && l.across > 0)) continue;
        const double log_aspect = std::log(l.along / (splits[i] * l.across));
        sum += l.n_hexes * (absolute ? std::abs(log_aspect) : log_aspect);
        weight += l.n_hexes;
    }
    return weight > 0 ? sum / weight : 0;
}

double mean_signed_log_aspect(const ArcLayers& layers, const std::vector<int>& splits)
{
    return mean_log_aspect(layers, splits, false);
}

}  // namespace

SizeChoice choose_size(const ArcLayers& layers, double target_hexes, const ChooseSizeOptions& options)
{
    SizeChoice best;
    best.target_hexes = target_hexes;
    double best_cost = std::numeric_limits<double>::infinity();
    const int n_aspects = 48;
    const SplitCounts plain = split_counts(layers, std::vector<int>(layers.layers.size(), 1));
    const double reference = std::max(
        1.0, options.reference_fitted_hexes > 0
                 ? options.reference_fitted_hexes
                 : static_cast<double>(plain.n_hexes + (options.pillow ? plain.n_boundary_quads : 0)));
    best.layer_splits.assign(layers.layers.size(), 1);
    best.fitted_hexes = plain.n_hexes + (options.pillow ? plain.n_boundary_quads : 0);
    best.predicted_hexes = best.fitted_hexes;
    // The aspects asked, and the layers left as they are (the default's fitted mesh).
    std::vector<double> aspects;
    for (int i = 0; i <= n_aspects; ++i)
        aspects.push_back(options.min_aspect * std::pow(options.max_aspect / options.min_aspect, static_cast<double>(i) / n_aspects));
    aspects.push_back(std::numeric_limits<double>::infinity());
    for (const double aspect : aspects) {
        std::vector<int> splits = std::isinf(aspect) ? std::vector<int>(layers.layers.size(), 1) : layer_splits(layers, aspect);
        const SplitCounts counts = split_counts(layers, splits);
        const std::int64_t fitted = counts.n_hexes + (options.pillow ? counts.n_boundary_quads : 0);
        const double shape = mean_log_aspect(layers, splits);
        const double finer = std::log(std::max(static_cast<double>(fitted), 1.0) / reference);
        const double fit_cost = finer > 0 ? options.fit_weight * finer : -options.coarse_fit_weight * finer;
        for (int n = 1; n <= options.max_refinement; ++n) {
            const double predicted = static_cast<double>(n) * n * n * static_cast<double>(fitted);
            const double miss = std::abs(std::log(predicted / std::max(target_hexes, 1.0)));
            const double cost =
                miss > std::log(options.count_tolerance)
                    ? 10 + miss
                    : 0.2 * miss + options.shape_weight * shape +
                          fit_cost;
            if (!(cost < best_cost)) continue;
            best_cost = cost;
            best.cost = cost;
            best.refinement = n;
            best.aspect = std::isinf(aspect) ? std::exp(mean_signed_log_aspect(layers, splits)) : aspect;
            best.layer_splits = splits;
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
