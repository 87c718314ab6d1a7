// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangle_quality.h"

#include <algorithm>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex::detail {

std::vector<double> hex_sjs(const std::vector<std::array<int, 8>>& hexes,
                            const std::vector<double>& pos)
{
    std::vector<double> sj(hexes.size());
    for (size_t h = 0; h < hexes.size(); ++h) {
        std::array<Vec3, 8> p;
        for (int i = 0; i < 8; ++i) p[i] = Eigen::Map<const Vec3>(&pos[3 * hexes[h][i]]);
        sj[h] = scaled_jacobian(p).scaled;
    }
    return sj;
}

SjSummary summarise(const std::vector<double>& sj)
{
    SjSummary s;
    if (sj.empty()) return s;
    s.min = std::numeric_limits<double>::infinity();
    for (double q : sj) {
        if (q <= 0) ++s.n_inverted;
        s.min = std::min(s.min, q);
        s.mean += q;
    }
    s.mean /= static_cast<double>(sj.size());
    return s;
}

bool not_worse(const SjSummary& a, const SjSummary& b)
{
    return a.n_inverted < b.n_inverted || (a.n_inverted == b.n_inverted && a.min >= b.min);
}

bool not_worse(const UntangleStats& a, const UntangleStats& b)
{
    return not_worse(SjSummary{a.n_inverted_after, a.min_sj_after, a.mean_sj_after},
                     SjSummary{b.n_inverted_after, b.min_sj_after, b.mean_sj_after});
}

std::vector<bool> near_poor(const HexMesh& mesh,
                            const std::vector<std::array<int, 8>>& hexes,
                            const std::vector<double>& sj,
                            double threshold,
                            int rings)
{
    std::vector<bool> near(mesh.points.size(), false);
    for (size_t h = 0; h < hexes.size(); ++h) {
        if (sj[h] > threshold) continue;
        for (int v : hexes[h]) near[v] = true;
    }
    return grow_by_rings(mesh, std::move(near), rings);
}

std::vector<bool> near_poor(const HexMesh& mesh, int rings, double threshold)
{
    return near_poor(mesh, mesh.hexes, scaled_jacobians(mesh), threshold, rings);
}

}  // namespace skelhex::detail
