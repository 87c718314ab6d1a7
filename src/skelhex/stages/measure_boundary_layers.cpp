// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/measure_boundary_layers.h"

#include <algorithm>
#include <cmath>

#include "skelhex/core/assert.h"

namespace skelhex {
namespace {

double median_of(std::vector<double> values)
{
    if (values.empty()) return 0;
    const auto middle = values.begin() + static_cast<long>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    if (values.size() % 2 == 1) return *middle;
    return (*middle + *std::max_element(values.begin(), middle)) / 2;
}

double hex_layer_thickness(const HexMesh& mesh, const std::array<int, 8>& h)
{
    const auto p = [&](int i) -> const Vec3& { return mesh.points[h[i]]; };
    const Vec3 inner = (p(0) + p(1) + p(2) + p(3)) / 4;
    const Vec3 outer = (p(4) + p(5) + p(6) + p(7)) / 4;
    const Vec3 normal = (p(6) - p(4)).cross(p(7) - p(5));
    const double length = normal.norm();
    return length > 0 ? (outer - inner).dot(normal) / length : 0;
}

}  // namespace

std::vector<LayerThickness> measure_boundary_layers(const HexMesh& mesh,
                                                    size_t first_hex,
                                                    const std::vector<int>& layer,
                                                    const std::vector<double>& asked)
{
    SKH_ASSERT(layer.size() == asked.size() && first_hex + layer.size() <= mesh.hexes.size());
    const int n = layer.empty() ? 0 : *std::max_element(layer.begin(), layer.end()) + 1;
    std::vector<std::vector<double>> thickness(static_cast<size_t>(n)), ratio(static_cast<size_t>(n)),
        wanted(static_cast<size_t>(n));
    for (size_t i = 0; i < layer.size(); ++i) {
        const double t = hex_layer_thickness(mesh, mesh.hexes[first_hex + i]);
        const auto k = static_cast<size_t>(layer[i]);
        thickness[k].push_back(t);
        wanted[k].push_back(asked[i]);
        ratio[k].push_back(asked[i] > 0 ? t / asked[i] : 0);
    }
    std::vector<LayerThickness> out;
    for (int k = 0; k < n; ++k) {
        const auto& t = thickness[static_cast<size_t>(k)];
        const auto& r = ratio[static_cast<size_t>(k)];
        if (t.empty()) continue;
        out.push_back({k, static_cast<int>(t.size()), median_of(wanted[static_cast<size_t>(k)]), median_of(t),
                       *std::min_element(t.begin(), t.end()), *std::max_element(t.begin(), t.end()),
                       median_of(r), *std::min_element(r.begin(), r.end()),
                       *std::max_element(r.begin(), r.end())});
    }
    return out;
}

bool layers_within(const std::vector<LayerThickness>& layers, double tolerance)
{
    return std::all_of(layers.begin(), layers.end(), [tolerance](const LayerThickness& l) {
        return std::abs(l.ratio_median - 1) <= tolerance;
    });
}

}  // namespace skelhex
