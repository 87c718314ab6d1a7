// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/sphere_containment.h"

#include <algorithm>
#include <limits>

namespace skelhex {
namespace {

double side_containment(const Vec3& a, const Vec3& b, const Vec3& s) { return a.cross(b).dot(s); }

}  // namespace

double containment(const std::vector<Vec3>& corners,
                   const std::vector<std::array<int, 4>>& quads,
                   const std::vector<Vec3>& directions)
{
    double result = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < directions.size(); ++i) {
        for (int k = 0; k < 4; ++k) {
            result = std::min(result, side_containment(corners[quads[i][k]], corners[quads[i][(k + 1) % 4]], directions[i]));
        }
    }
    return result;
}

std::vector<std::vector<int>> quad_neighbours(int n_corners, const std::vector<std::array<int, 4>>& quads)
{
    std::vector<std::vector<int>> neighbours(n_corners);
    for (const auto& q : quads) {
        for (int k = 0; k < 4; ++k) {
            neighbours[q[k]].push_back(q[(k + 1) % 4]);
            neighbours[q[(k + 1) % 4]].push_back(q[k]);
        }
    }
    return neighbours;
}

void relax_containment(std::vector<Vec3>& c,
                       const std::vector<std::array<int, 4>>& quads,
                       const std::vector<Vec3>& dirs,
                       const std::vector<std::vector<int>>& neighbours,
                       const std::vector<bool>& movable,
                       const ContainmentRelaxation& relaxation)
{
    constexpr double step = 0.05, smoothing = 0.05;
    const size_t n = c.size();
    std::vector<Vec3> best_corners = relaxation.keep_best ? c : std::vector<Vec3>();
    double best = -std::numeric_limits<double>::infinity();
    int best_iteration = 0;
    std::vector<Vec3> gradient(n);
    for (int iteration = 0; iteration < relaxation.max_iterations; ++iteration) {
        std::fill(gradient.begin(), gradient.end(), Vec3::Zero());
        double worst = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < dirs.size(); ++i) {
            const auto& q = quads[i];
            for (int k = 0; k < 4; ++k) {
                const int a = q[k], b = q[(k + 1) % 4];
                const double g = side_containment(c[a], c[b], dirs[i]);
                worst = std::min(worst, g);
                const double violation = relaxation.margin - g;
                if (violation <= 0) continue;
                gradient[a] += violation * c[b].cross(dirs[i]);
                gradient[b] += violation * dirs[i].cross(c[a]);
            }
        }
        const bool progress = worst > best + 1e-4;
        if (progress) best_iteration = iteration;
        if (relaxation.keep_best ? worst > best : progress) {
            best = worst;
            if (relaxation.keep_best) best_corners = c;
        } else if (iteration - best_iteration > relaxation.patience) {
            break;
        }
        if (worst >= relaxation.margin) break;
        const double smoothing_now = relaxation.smooth_while_uncontained || worst > 0 ? smoothing : 0.0;
        for (size_t v = 0; v < n; ++v) {
            if (!movable[v]) continue;
            Vec3 mean = Vec3::Zero();
            for (int w : neighbours[v]) mean += c[w];
            mean /= static_cast<double>(neighbours[v].size());
            const Vec3 move = step * gradient[v] + smoothing_now * (mean - c[v]);
            c[v] = (c[v] + move - move.dot(c[v]) * c[v]).normalized();
        }
    }
    if (relaxation.keep_best) c = best_corners;
}

}  // namespace skelhex
