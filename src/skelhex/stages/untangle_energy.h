// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "skelhex/core/types.h"

/// The untangler's energy (docs/design.md) over the frames of the hexes, with the surface term,
/// in the scaled coordinates of an untangle run.
namespace skelhex::detail {

/// Point v of a flat coordinate array (3 per point).
inline Eigen::Map<Vec3> point_at(std::vector<double>& pos, size_t v)
{
    return Eigen::Map<Vec3>(&pos[3 * v]);
}

inline Vec3 point_at(const std::vector<double>& pos, size_t v)
{
    return Eigen::Map<const Vec3>(&pos[3 * v]);
}

/// The regulariser χ(D, ε) of the energy (docs/design.md), without cancellation for D <= 0;
/// `root` = sqrt(ε² + D²).
inline double chi(double d, double eps2, double root)
{
    return d > 0 ? 0.5 * (d + root) : eps2 / (2 * (root - d));
}

/// The optimisation problem in scaled coordinates u = (x - origin) / scale.
class Problem {
public:
    std::vector<std::array<int, 8>> hexes;
    std::vector<double> inv_h;  ///< 9 per hex: scale / h of corners 0..7, scale / (4 h) centre
    double theta = 0.5;
    bool use_centre_frame = true;

    // Surface term: point index, π and n (scaled), weights already divided by (h / scale)².
    std::vector<int> surface_points;
    std::vector<Vec3> surface_target;
    std::vector<Vec3> surface_normal;
    std::vector<double> surface_weight_normal;
    std::vector<double> surface_weight_tangent;

    /// Energy at `pos` (3 per point); adds the gradient to `grad` when with_gradient. The hexes
    /// are evaluated in parallel into per-hex buffers, which are then summed in a fixed order:
    /// the result does not depend on the number of threads.
    template <bool with_gradient>
    double evaluate(const double* pos, double eps, double* grad, double& min_det) const;

    /// The points whose gradient evaluate() adds to: the corners of the hexes and the surface
    /// points, once each, in increasing order.
    const std::vector<int>& points() const;

private:
    /// Energy of the frames of hex h; with_gradient: its gradient with respect to the 8 corners
    /// goes to g[24].
    template <bool with_gradient>
    double hex_energy(size_t h, const double* pos, double eps2, double inv_eps2, double& dmin,
                      double* g) const;

    /// The corners of every point of points_, in hex order (CSR over the position in points_):
    /// a problem restricted to a few hexes of a large mesh costs what its hexes cost.
    void index_points() const;

    /// grad[v] += the per-hex gradients of the corners at point v, in hex order.
    void gather_gradient(double* grad) const;

    // Work buffers of evaluate(), kept between calls.
    mutable std::vector<double> hex_energy_, hex_min_det_, hex_gradient_;
    mutable std::vector<int> points_, first_, corner_;
};

extern template double Problem::evaluate<true>(const double*, double, double*, double&) const;
extern template double Problem::evaluate<false>(const double*, double, double*, double&) const;

/// Fills the per-hex inverse sizes of a problem.
void set_sizes(Problem& problem, const std::vector<double>& target_size, double scale);

/// The part of `full` that changes when only the points flagged in `active` move: the hexes
/// with an active corner (and their sizes), the surface terms of active points, and the active
/// ones of `free_points`.
struct ActivePart {
    Problem problem;
    std::vector<int> free_points;
};

ActivePart restrict_to(const Problem& full, const std::vector<int>& free_points,
                       const std::vector<bool>& active);

}  // namespace skelhex::detail
