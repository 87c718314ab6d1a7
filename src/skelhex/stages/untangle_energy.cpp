// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangle_energy.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "skelhex/core/parallel.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex::detail {
namespace {

/// First guess of x^(-1/3) for x > 0 from the bits of x, relative error < 3.5 %; four Newton
/// steps y *= (4 - x y³) / 3 then give full double precision without a division (std::cbrt
/// would dominate the energy).
inline double inverse_cube_root_guess(double x)
{
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits = 0x553ef10000000000ULL - bits / 3;
    double y;
    std::memcpy(&y, &bits, sizeof y);
    return y;
}

/// The energy E_c of a frame (docs/design.md) summed over the first n (<= 9) frames of a hex, e[c]
/// holding the normalised edge vectors (the columns of J) of frame c. With with_gradient, e[c][i]
/// is replaced by dE_c/de_i. The work is done in phases over all frames so that the long dependency
/// chains of the frames (square root, division, cube root) overlap. `inv_eps2` = 1 / ε².
template <bool with_gradient>
[[gnu::always_inline]] inline double frames_energy(
    Vec3 (&e)[9][3], int n, double eps2, double inv_eps2, double theta, double& min_det)
{
    double d[9], norm2[9], inv_chi[9], inv_root[9], chi13[9];
    Vec3 k[9][3];
    for (int c = 0; c < n; ++c) {
        k[c][0] = e[c][1].cross(e[c][2]);  // cof(J): dD/dJ
        k[c][1] = e[c][2].cross(e[c][0]);
        k[c][2] = e[c][0].cross(e[c][1]);
        d[c] = e[c][0].dot(k[c][0]);
        norm2[c] = e[c][0].squaredNorm() + e[c][1].squaredNorm() + e[c][2].squaredNorm();
        min_det = std::min(min_det, d[c]);
    }
    for (int c = 0; c < n; ++c) {
        // 1/χ and 1/root, root = sqrt(ε² + D²), with one division and no cancellation:
        // χ = (D + root) / 2 for D > 0 and ε² / (2 (root - D)) otherwise.
        const double root = std::sqrt(eps2 + d[c] * d[c]);
        const double sum = root + std::abs(d[c]);
        const double q = 1 / (root * sum);
        inv_root[c] = q * sum;
        inv_chi[c] = d[c] > 0 ? 2 * q * root : 2 * sum * inv_eps2;
    }
    for (int c = 0; c < n; ++c) chi13[c] = inverse_cube_root_guess(inv_chi[c]);
    for (int step = 0; step < 4; ++step) {
        for (int c = 0; c < n; ++c) {
            const double y = chi13[c];
            chi13[c] = y * ((4.0 / 3.0) - (1.0 / 3.0) * inv_chi[c] * (y * y * y));
        }
    }
    double energy = 0;
    for (int c = 0; c < n; ++c) {
        const double inv_chi23 = inv_chi[c] * chi13[c];  // χ^(-2/3)
        const double f = norm2[c] * inv_chi23;
        const double g = (d[c] * d[c] + 1) * inv_chi[c];
        energy += (1 - theta) * f + theta * g;
        if constexpr (with_gradient) {
            // dE/dJ = a J + b cof(J), using χ'/χ = 1/root.
            const double a = (1 - theta) * 2 * inv_chi23;
            const double b = -(1 - theta) * (2.0 / 3.0) * f * inv_root[c] +
                             theta * (2 * d[c] * inv_chi[c] - g * inv_root[c]);
            for (int i = 0; i < 3; ++i) e[c][i] = a * e[c][i] + b * k[c][i];
        }
    }
    return energy;
}

}  // namespace

template <bool with_gradient>
double Problem::evaluate(const double* pos, double eps, double* grad, double& min_det) const
{
    const double eps2 = eps * eps;
    const double inv_eps2 = 1 / eps2;
    const size_t n_hexes = hexes.size();
    hex_energy_.resize(n_hexes);
    hex_min_det_.resize(n_hexes);
    if constexpr (with_gradient) hex_gradient_.resize(24 * n_hexes);
    parallel_for(n_hexes, [&](size_t begin, size_t end) {
        for (size_t h = begin; h < end; ++h) {
            double dmin = std::numeric_limits<double>::infinity();
            hex_energy_[h] = hex_energy<with_gradient>(h, pos, eps2, inv_eps2, dmin,
                                                       with_gradient ? &hex_gradient_[24 * h] : nullptr);
            hex_min_det_[h] = dmin;
        }
    });
    double energy = 0;
    double dmin = std::numeric_limits<double>::infinity();
    for (size_t h = 0; h < n_hexes; ++h) {
        energy += hex_energy_[h];
        dmin = std::min(dmin, hex_min_det_[h]);
    }
    if constexpr (with_gradient) gather_gradient(grad);
    for (size_t k = 0; k < surface_points.size(); ++k) {
        const int v = surface_points[k];
        const Vec3 r = Eigen::Map<const Vec3>(pos + 3 * v) - surface_target[k];
        const double rn = r.dot(surface_normal[k]);
        energy +=
            surface_weight_normal[k] * rn * rn + surface_weight_tangent[k] * r.squaredNorm();
        if constexpr (with_gradient) {
            Eigen::Map<Vec3>(grad + 3 * v) +=
                2 * surface_weight_normal[k] * rn * surface_normal[k] +
                2 * surface_weight_tangent[k] * r;
        }
    }
    min_det = dmin;
    return energy;
}

template <bool with_gradient>
double Problem::hex_energy(size_t h, const double* pos, double eps2, double inv_eps2, double& dmin,
                           double* g) const
{
    const int n_frames = use_centre_frame ? 9 : 8;
    const std::array<int, 8>& hex = hexes[h];
    const double* ih = &inv_h[9 * h];
    std::array<Vec3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = Eigen::Map<const Vec3>(pos + 3 * hex[i]);
    Vec3 e[9][3];
    for (int c = 0; c < 8; ++c) {
        const auto& f = hex_corner_frames[c];
        for (int i = 0; i < 3; ++i) e[c][i] = (p[f[i + 1]] - p[c]) * ih[c];
    }
    for (int i = 0; i < 3; ++i) e[8][i] = hex_centre_axis(p, i) * ih[8];
    const double energy = frames_energy<with_gradient>(e, n_frames, eps2, inv_eps2, theta, dmin);
    if constexpr (with_gradient) {
        Vec3 gp[8];
        for (Vec3& v : gp) v.setZero();
        for (int c = 0; c < 8; ++c) {
            const auto& f = hex_corner_frames[c];
            for (int i = 0; i < 3; ++i) {
                const Vec3 gi = e[c][i] * ih[c];
                gp[f[i + 1]] += gi;
                gp[c] -= gi;
            }
        }
        if (n_frames == 9) {
            for (int i = 0; i < 3; ++i) e[8][i] *= ih[8];
            for (int lv = 0; lv < 8; ++lv) {
                gp[lv] += hex_centre_sign[0][lv] * e[8][0] + hex_centre_sign[1][lv] * e[8][1] +
                          hex_centre_sign[2][lv] * e[8][2];
            }
        }
        for (int i = 0; i < 8; ++i) Eigen::Map<Vec3>(g + 3 * i) = gp[i];
    }
    return energy;
}

template double Problem::evaluate<true>(const double*, double, double*, double&) const;
template double Problem::evaluate<false>(const double*, double, double*, double&) const;

const std::vector<int>& Problem::points() const
{
    index_points();
    return points_;
}

void Problem::index_points() const
{
    if (!first_.empty()) return;
    for (const auto& hex : hexes) points_.insert(points_.end(), hex.begin(), hex.end());
    points_.insert(points_.end(), surface_points.begin(), surface_points.end());
    std::sort(points_.begin(), points_.end());
    points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
    first_.assign(points_.size() + 1, 0);
    auto position = [&](int v) {
        return std::lower_bound(points_.begin(), points_.end(), v) - points_.begin();
    };
    std::vector<int> slot(8 * hexes.size());
    for (size_t c = 0; c < slot.size(); ++c) {
        slot[c] = static_cast<int>(position(hexes[c / 8][c % 8]));
        ++first_[slot[c] + 1];
    }
    for (size_t k = 0; k < points_.size(); ++k) first_[k + 1] += first_[k];
    corner_.resize(slot.size());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (size_t c = 0; c < slot.size(); ++c) corner_[fill[slot[c]]++] = static_cast<int>(c);
}

void Problem::gather_gradient(double* grad) const
{
    index_points();
    parallel_for(points_.size(), [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) {
            Vec3 sum = Vec3::Zero();
            for (int c = first_[k]; c < first_[k + 1]; ++c) {
                sum += Eigen::Map<const Vec3>(&hex_gradient_[3 * corner_[c]]);
            }
            Eigen::Map<Vec3>(grad + 3 * points_[k]) += sum;
        }
    });
}

void set_sizes(Problem& problem, const std::vector<double>& target_size, double scale)
{
    problem.inv_h.resize(9 * problem.hexes.size());
    for (size_t h = 0; h < problem.hexes.size(); ++h) {
        double sum = 0;
        for (int c = 0; c < 8; ++c) {
            const double size = target_size[problem.hexes[h][c]];
            problem.inv_h[9 * h + c] = scale / size;
            sum += size;
        }
        problem.inv_h[9 * h + 8] = scale / (4 * (sum / 8));
    }
}

ActivePart restrict_to(const Problem& full, const std::vector<int>& free_points,
                       const std::vector<bool>& active)
{
    ActivePart part;
    Problem& p = part.problem;
    p.theta = full.theta;
    p.use_centre_frame = full.use_centre_frame;
    for (size_t h = 0; h < full.hexes.size(); ++h) {
        const auto& hex = full.hexes[h];
        if (std::none_of(hex.begin(), hex.end(), [&](int v) { return active[v]; })) continue;
        p.hexes.push_back(hex);
        p.inv_h.insert(p.inv_h.end(), full.inv_h.begin() + 9 * h, full.inv_h.begin() + 9 * h + 9);
    }
    for (size_t k = 0; k < full.surface_points.size(); ++k) {
        if (!active[full.surface_points[k]]) continue;
        p.surface_points.push_back(full.surface_points[k]);
        p.surface_target.push_back(full.surface_target[k]);
        p.surface_normal.push_back(full.surface_normal[k]);
        p.surface_weight_normal.push_back(full.surface_weight_normal[k]);
        p.surface_weight_tangent.push_back(full.surface_weight_tangent[k]);
    }
    for (int v : free_points) {
        if (active[v]) part.free_points.push_back(v);
    }
    return part;
}

}  // namespace skelhex::detail
