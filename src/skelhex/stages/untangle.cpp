// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "skelhex/core/assert.h"
#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/core/timer.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/boundary_coverage.h"
#include <LBFGS.h>

namespace skelhex {
namespace {

/// ε once the mesh is valid: the energy is then a pure barrier-shape energy.
constexpr double tiny_epsilon = 1e-10;

/// Relative energy change under which an outer iteration counts as converged (docs/design.md).
constexpr double energy_converged_rel = 1e-5;

/// How many rings of hexes around those that still need work (inverted hexes, released points)
/// may move once the rest of the mesh is optimised.
constexpr int active_rings = 3;

/// Point v of a flat coordinate array (3 per point).
inline Eigen::Map<Vec3> point_at(std::vector<double>& pos, size_t v)
{
    return Eigen::Map<Vec3>(&pos[3 * v]);
}

inline Vec3 point_at(const std::vector<double>& pos, size_t v)
{
    return Eigen::Map<const Vec3>(&pos[3 * v]);
}

/// Per local corner lv, the frames (bit mask as in hex_quality.h) that contain it: the centre,
/// its own and those of its 3 neighbours.
constexpr std::array<unsigned, 8> frames_containing = [] {
    std::array<unsigned, 8> masks{};
    for (int lv = 0; lv < 8; ++lv) {
        masks[lv] = 1;
        for (int c = 0; c < 8; ++c) {
            const auto& f = hex_corner_frames[c];
            if (f[0] == lv || f[1] == lv || f[2] == lv || f[3] == lv) masks[lv] |= 1u << (c + 1);
        }
    }
    return masks;
}();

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

/// The regulariser χ(D, ε) of the energy (docs/design.md), without cancellation for D <= 0;
/// `root` = sqrt(ε² + D²).
inline double chi(double d, double eps2, double root)
{
    return d > 0 ? 0.5 * (d + root) : eps2 / (2 * (root - d));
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
    double evaluate(const double* pos, double eps, double* grad, double& min_det) const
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

private:
    /// Energy of the frames of hex h; with_gradient: its gradient with respect to the 8 corners
    /// goes to g[24].
    template <bool with_gradient>
    double hex_energy(size_t h, const double* pos, double eps2, double inv_eps2, double& dmin,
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

public:
    /// The points whose gradient evaluate() adds to: the corners of the hexes and the surface
    /// points, once each, in increasing order.
    const std::vector<int>& points() const
    {
        index_points();
        return points_;
    }

private:
    /// The corners of every point of points_, in hex order (CSR over the position in points_):
    /// a problem restricted to a few hexes of a large mesh costs what its hexes cost.
    void index_points() const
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

    /// grad[v] += the per-hex gradients of the corners at point v, in hex order.
    void gather_gradient(double* grad) const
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

    // Work buffers of evaluate(), kept between calls.
    mutable std::vector<double> hex_energy_, hex_min_det_, hex_gradient_;
    mutable std::vector<int> points_, first_, corner_;
};

/// Fills the per-hex inverse sizes of a problem.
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

/// The part of `full` that changes when only the points flagged in `active` move: the hexes
/// with an active corner (and their sizes), the surface terms of active points, and the active
/// ones of `free_points`.
struct ActivePart {
    Problem problem;
    std::vector<int> free_points;
};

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

/// The points of the `hexes` (of mesh) whose `sj` is <= threshold and of the hexes of mesh within
/// `rings` rings of them.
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

void check_input(const HexMesh& mesh,
                 const std::vector<bool>& is_locked,
                 const std::vector<double>& target_size)
{
    const size_t n = mesh.points.size();
    if (is_locked.size() != n) {
        throw InputError("untangle: is_locked has " + std::to_string(is_locked.size()) +
                         " entries for " + std::to_string(n) + " points");
    }
    if (target_size.size() != n) {
        throw InputError("untangle: target_size has " + std::to_string(target_size.size()) +
                         " entries for " + std::to_string(n) + " points");
    }
    for (size_t v = 0; v < n; ++v) {
        if (!(target_size[v] > 0) || !std::isfinite(target_size[v])) {
            throw InputError("untangle: target size of point " + std::to_string(v) +
                             " is not a positive number");
        }
        if (!mesh.points[v].allFinite()) {
            throw InputError("untangle: point " + std::to_string(v) + " is not finite");
        }
    }
    for (size_t h = 0; h < mesh.hexes.size(); ++h) {
        for (int v : mesh.hexes[h]) {
            if (v < 0 || static_cast<size_t>(v) >= n) {
                throw InputError("untangle: hex " + std::to_string(h) +
                                 " refers to a point that does not exist");
            }
        }
    }
}

/// Per-hex scaled Jacobians of the scaled positions.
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

struct SjSummary {
    int n_inverted = 0;
    double min = 1;
    double mean = 0;
};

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

/// The L-BFGS objective over the free coordinates; remembers the best point it has seen, since
/// LBFGS++ leaves x at a trial point when its line search throws.
class Objective {
public:
    Objective(const Problem& problem, std::vector<double>& pos, const std::vector<int>& free_points)
        : problem_(problem), pos_(pos), free_points_(free_points), grad_(pos.size())
    {}

    /// Thrown by operator() at the first valid point when stop_when_valid is set.
    struct ValidPointFound {};

    double eps = 1;
    int n_evaluations = 0;
    double best_energy = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_x;
    bool stop_when_valid = false;  ///< untangling: stop at the first point that is valid
    bool check_sj = false;         ///< valid also needs every hex SJ > min_sj_target
    double min_sj_target = 0;
    int n_sj_checks = 0;
    Eigen::VectorXd valid_x;

    const Progress* progress = nullptr;  ///< told the evaluations counted in `counter`
    std::int64_t* counter = nullptr;

    double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)
    {
        if (progress && counter) report_progress(*progress, ++*counter);
        scatter(x);
        for (int v : problem_.points()) {
            for (int j = 0; j < 3; ++j) grad_[3 * v + j] = 0;
        }
        double min_det;
        const double energy = problem_.evaluate<true>(pos_.data(), eps, grad_.data(), min_det);
        for (size_t k = 0; k < free_points_.size(); ++k) {
            for (int j = 0; j < 3; ++j) gradient[3 * k + j] = grad_[3 * free_points_[k] + j];
        }
        ++n_evaluations;
        if (energy < best_energy) {
            best_energy = energy;
            best_x = x;
        }
        if (stop_when_valid && min_det > 0) {
            bool is_valid = true;
            if (check_sj) {
                // As costly as an evaluation: look only at every fourth valid point.
                if (++n_sj_checks % 4 != 1) return energy;
                const SjSummary s = summarise(hex_sjs(problem_.hexes, pos_));
                is_valid = s.n_inverted == 0 && s.min > min_sj_target;
            }
            if (is_valid) {
                valid_x = x;
                throw ValidPointFound{};
            }
        }
        return energy;
    }

    void scatter(const Eigen::VectorXd& x)
    {
        for (size_t k = 0; k < free_points_.size(); ++k) {
            for (int j = 0; j < 3; ++j) pos_[3 * free_points_[k] + j] = x[3 * k + j];
        }
    }

    void gather(Eigen::VectorXd& x) const
    {
        x.resize(3 * free_points_.size());
        for (size_t k = 0; k < free_points_.size(); ++k) {
            for (int j = 0; j < 3; ++j) x[3 * k + j] = pos_[3 * free_points_[k] + j];
        }
    }

private:
    const Problem& problem_;
    std::vector<double>& pos_;
    const std::vector<int>& free_points_;
    std::vector<double> grad_;
};

/// Is state a (n_inverted, min SJ) at least as good as state b?
bool not_worse(const SjSummary& a, const SjSummary& b)
{
    return a.n_inverted < b.n_inverted || (a.n_inverted == b.n_inverted && a.min >= b.min);
}

bool not_worse(const UntangleStats& a, const UntangleStats& b)
{
    return not_worse(SjSummary{a.n_inverted_after, a.min_sj_after, a.mean_sj_after},
                     SjSummary{b.n_inverted_after, b.min_sj_after, b.mean_sj_after});
}

/// The local max-min scaled Jacobian update (polish). Points flagged in is_sliding move on a
/// surface: every trial position goes through `project`, which must be safe to call from several
/// threads at once, and no move of one whose hexes are valid may leave the surface less covered
/// than `coverage` allows.
class Polisher {
public:
    Polisher(const std::vector<std::array<int, 8>>& hexes,
             size_t n_points,
             const std::vector<bool>& is_movable,
             const std::vector<bool>& is_sliding,
             std::function<UntangleSurfacePoint(const Vec3&)> project,
             std::vector<double> min_edge,
             BoundaryCoverage coverage)
        : hexes_(hexes),
          is_movable_(is_movable),
          is_sliding_(is_sliding),
          project_(std::move(project)),
          min_edge_(std::move(min_edge)),
          coverage_(std::move(coverage))
    {
        PointCorners corners = point_corners(hexes, n_points);
        first_ = std::move(corners.first);
        incident_.reserve(corners.corner.size());
        for (int c : corners.corner) incident_.push_back({c / 8, c % 8});
        colour_points();
    }

    /// Runs up to n_sweeps sweeps over the points of the given fraction of the hexes, worst
    /// first; returns the number of accepted moves. Each move raises the smallest scaled
    /// Jacobian around the point, or with raise_mean their sum, without lowering any below the
    /// minimum over all hexes at the start.
    int run(std::vector<double>& pos, std::vector<double>& sj, int n_sweeps, double fraction,
            bool raise_mean = false)
    {
        int n_moves = 0;
        const size_t n_hexes = hexes_.size();
        if (n_hexes == 0) return 0;
        raise_mean_ = raise_mean;
        floor_ = *std::min_element(sj.begin(), sj.end());
        const size_t n_worst = std::clamp<size_t>(
            static_cast<size_t>(std::ceil(fraction * static_cast<double>(n_hexes))), 1, n_hexes);
        std::vector<int> order(n_hexes);
        std::vector<char> seen(is_movable_.size(), 0);
        // A point none of whose hexes changed since its last try would fail again: skip it.
        std::vector<char> changed(n_hexes, 1), changing(n_hexes, 0);
        auto touches_change = [&](int v) {
            for (int k = first_[v]; k < first_[v + 1]; ++k) {
                if (changed[incident_[k].hex]) return true;
            }
            return false;
        };
        for (int sweep = 0; sweep < n_sweeps; ++sweep) {
            for (size_t h = 0; h < n_hexes; ++h) order[h] = static_cast<int>(h);
            std::partial_sort(
                order.begin(), order.begin() + n_worst, order.end(),
                [&](int a, int b) { return sj[a] < sj[b] || (sj[a] == sj[b] && a < b); });
            std::vector<int> points;
            for (size_t k = 0; k < n_worst; ++k) {
                for (int v : hexes_[order[k]]) {
                    if ((is_movable_[v] || is_sliding_[v]) && !seen[v] && touches_change(v)) {
                        seen[v] = 1;
                        points.push_back(v);
                    }
                }
            }
            for (int v : points) seen[v] = 0;
            // A sweep over every hex goes colour by colour, worst first within a colour: the
            // points of a colour share no hex, so they move in parallel, and the result does
            // not depend on the threads. A sweep over the worst hexes, short, goes in order.
            const bool by_colour = n_worst == n_hexes;
            if (by_colour) {
                std::stable_sort(points.begin(), points.end(),
                                 [&](int a, int b) { return colour_[a] < colour_[b]; });
            }
            std::vector<char> moved(points.size(), 0);
            for (size_t begin = 0; begin < points.size();) {
                size_t end = begin + 1;
                while (by_colour && end < points.size() &&
                       colour_[points[end]] == colour_[points[begin]]) {
                    ++end;
                }
                parallel_for(end - begin, [&](size_t first, size_t last) {
                    thread_local Scratch scratch;
                    for (size_t i = begin + first; i < begin + last; ++i)
                        moved[i] = static_cast<char>(improve_point(pos, sj, points[i], scratch));
                });
                begin = end;
            }
            int n_sweep_moves = 0;
            for (size_t i = 0; i < points.size(); ++i) {
                if (!moved[i]) continue;
                ++n_sweep_moves;
                const int v = points[i];
                for (int k = first_[v]; k < first_[v + 1]; ++k) changing[incident_[k].hex] = 1;
            }
            changed.swap(changing);
            std::fill(changing.begin(), changing.end(), 0);
            n_moves += n_sweep_moves;
            if (n_sweep_moves == 0) break;
        }
        return n_moves;
    }

private:
    struct Incidence {
        int hex;
        int lv;
    };

    /// Buffers of one point's update, reused from point to point.
    struct Scratch {
        std::vector<double> values, new_sj;
        std::vector<Vec3> grads;
        std::vector<int> owners;          ///< the incidence each of values comes from
        std::vector<FramesBound> fixed;   ///< per incidence of the point being moved
    };

    /// Greedy colours, in point order, such that no two points of a hex have the same.
    void colour_points()
    {
        const size_t n_points = first_.size() - 1;
        colour_.assign(n_points, -1);
        std::vector<int> taken_by;  // per colour, the last point that found it taken
        for (size_t v = 0; v < n_points; ++v) {
            for (int k = first_[v]; k < first_[v + 1]; ++k) {
                for (int w : hexes_[incident_[k].hex]) {
                    if (colour_[w] >= 0) taken_by[colour_[w]] = static_cast<int>(v);
                }
            }
            int c = 0;
            while (c < static_cast<int>(taken_by.size()) && taken_by[c] == static_cast<int>(v)) ++c;
            if (c == static_cast<int>(taken_by.size())) taken_by.push_back(-1);
            colour_[v] = c;
        }
    }

    /// Smallest SJ over the frames of v's hexes that contain v, and a softmin ascent direction.
    double point_quality(const std::vector<double>& pos, int v, Vec3* direction, double* length,
                         Scratch& scratch) const
    {
        constexpr double beta = 30;
        double q = std::numeric_limits<double>::infinity();
        scratch.values.clear();
        scratch.grads.clear();
        scratch.owners.clear();
        double edge_sum = 0;
        int n_edges = 0;
        for (int k = first_[v]; k < first_[v + 1]; ++k) {
            const auto [h, lv] = incident_[k];
            std::array<Vec3, 8> p;
            for (int i = 0; i < 8; ++i) p[i] = Eigen::Map<const Vec3>(&pos[3 * hexes_[h][i]]);
            for (int c = 0; c < 9; ++c) {
                Vec3 g;
                Vec3 ga, gb, gc;
                double s;
                if (c < 8) {
                    const auto& f = hex_corner_frames[c];
                    const int slot = f[0] == lv   ? 0
                                     : f[1] == lv ? 1
                                     : f[2] == lv ? 2
                                     : f[3] == lv ? 3
                                                  : -1;
                    if (slot < 0) continue;
                    const Vec3 a = p[f[1]] - p[c], b = p[f[2]] - p[c], d = p[f[3]] - p[c];
                    if (!direction) {
                        q = std::min(q, frame_scaled_jacobian(a, b, d));
                        continue;
                    }
                    s = frame_scaled_jacobian(a, b, d, ga, gb, gc);
                    g = slot == 0 ? Vec3(-(ga + gb + gc)) : slot == 1 ? ga : slot == 2 ? gb : gc;
                    if (slot == 0) {
                        edge_sum += a.norm() + b.norm() + d.norm();
                        n_edges += 3;
                    }
                } else {
                    const Vec3 a = hex_centre_axis(p, 0), b = hex_centre_axis(p, 1),
                               d = hex_centre_axis(p, 2);
                    if (!direction) {
                        q = std::min(q, frame_scaled_jacobian(a, b, d));
                        continue;
                    }
                    s = frame_scaled_jacobian(a, b, d, ga, gb, gc);
                    g = hex_centre_sign[0][lv] * ga + hex_centre_sign[1][lv] * gb +
                        hex_centre_sign[2][lv] * gc;
                }
                q = std::min(q, s);
                scratch.values.push_back(s);
                scratch.grads.push_back(g);
                scratch.owners.push_back(k);
            }
        }
        if (direction) {
            Vec3 sum = Vec3::Zero();
            if (raise_mean_) {
                // The gradient of the sum over the hexes of the softmin of each hex's frames.
                for (size_t i = 0; i < scratch.values.size();) {
                    size_t end = i;
                    double hex_min = scratch.values[i];
                    while (end < scratch.values.size() && scratch.owners[end] == scratch.owners[i])
                        hex_min = std::min(hex_min, scratch.values[end++]);
                    Vec3 hex_sum = Vec3::Zero();
                    double weight_sum = 0;
                    for (; i < end; ++i) {
                        const double w = std::exp(-beta * (scratch.values[i] - hex_min));
                        hex_sum += w * scratch.grads[i];
                        weight_sum += w;
                    }
                    sum += hex_sum / weight_sum;
                }
            } else {
                for (size_t i = 0; i < scratch.values.size(); ++i) {
                    sum += std::exp(-beta * (scratch.values[i] - q)) * scratch.grads[i];
                }
            }
            *direction = sum;
            *length = n_edges > 0 ? edge_sum / n_edges : 0;
        }
        return q;
    }

    /// A few ascent steps on point v; returns 1 if it moved.
    int improve_point(std::vector<double>& pos, std::vector<double>& sj, int v,
                      Scratch& scratch) const
    {
        const int n_steps = raise_mean_ ? 1 : 3;
        constexpr int n_halvings = 12;
        constexpr double min_gain = 1e-4;  // smallest scaled Jacobian gain worth a move
        // Only v moves: the frames of its hexes that do not contain it are measured once.
        scratch.fixed.clear();
        for (int k = first_[v]; k < first_[v + 1]; ++k) {
            scratch.fixed.push_back(frames_bound(corners_of(pos, incident_[k].hex),
                                          all_frames & ~frames_containing[incident_[k].lv]));
        }
        int moved = 0;
        for (int step = 0; step < n_steps; ++step) {
            Vec3 direction;
            double length;
            const double q0 = point_quality(pos, v, &direction, &length, scratch);
            const double norm = direction.norm();
            if (!(norm > 0) || !(length > 0)) break;
            direction /= norm;
            scratch.new_sj.resize(first_[v + 1] - first_[v]);
            double old_min = std::numeric_limits<double>::infinity();
            double old_sum = 0;
            for (int k = first_[v]; k < first_[v + 1]; ++k) {
                old_min = std::min(old_min, sj[incident_[k].hex]);
                old_sum += sj[incident_[k].hex];
            }
            const Vec3 start = point_at(pos, v);
            // A sliding point tries positions on the tangent plane, and only one that passes
            // goes onto the surface (one closest-point query, not one per trial).
            Vec3 normal = Vec3::Zero();
            if (is_sliding_[v]) {
                const UntangleSurfacePoint foot = project_(start);
                if (foot.normal.squaredNorm() > 0) normal = foot.normal.normalized();
                direction -= direction.dot(normal) * normal;
                if (!(direction.norm() > 1e-12)) break;
                direction.normalize();
            }
            // Every trial's floor: no hex around v may fall below it.
            const double lowest = raise_mean_ ? std::min(old_min, floor_) : old_min;
            double gain = 0;  // of the last trial that passed the floor: local minimum or sum
            auto covers = [&] {
                return !is_sliding_[v] || !(old_min > 0) || coverage_.holds_at(pos, v);
            };
            auto passes = [&](double required_gain) {
                // Untangling comes first: a point of an inverted hex may move anywhere.
                if (old_min > 0 && !keeps_edges(pos, v, start)) return false;
                if (!raise_mean_) {
                    gain = point_quality(pos, v, nullptr, nullptr, scratch) - q0;
                    if (!(gain > required_gain)) return false;
                }
                double new_sum = 0;
                for (int k = first_[v]; k < first_[v + 1]; ++k) {
                    const auto [h, lv] = incident_[k];
                    const double s = scaled_jacobian(corners_of(pos, h), frames_containing[lv],
                                                     scratch.fixed[k - first_[v]])
                                         .scaled;
                    if ((sj[h] > 0 && s <= 0) || !(s >= lowest)) return false;
                    new_sum += s;
                    scratch.new_sj[k - first_[v]] = s;
                }
                if (!raise_mean_) return covers();
                gain = new_sum - old_sum;
                return gain > required_gain && covers();
            };
            const bool on_plane = is_sliding_[v] && normal.squaredNorm() > 0;
            double t = 0.25 * length;
            // One trial at the smallest step first, which must gain at all: most points that
            // cannot gain fail there already, at the cost of one trial instead of n_halvings.
            // Its gain bounds the others': where the quality is concave along the direction,
            // the gain grows at most linearly with the step, so no step shorter than `shortest`
            // gains min_gain, and none is tried.
            const double t_small = std::ldexp(t, 1 - n_halvings);
            const Vec3 x_small = start + t_small * direction;
            point_at(pos, v) = is_sliding_[v] && !on_plane ? project_(x_small).point : x_small;
            if (!passes(0)) {
                point_at(pos, v) = start;
                break;
            }
            const double shortest = min_gain / gain * t_small;
            bool accepted = false;
            for (int i = 0; i < n_halvings && !accepted && t >= shortest; ++i, t *= 0.5) {
                const Vec3 x = start + t * direction;
                point_at(pos, v) = is_sliding_[v] && !on_plane ? project_(x).point : x;
                if (!passes(min_gain)) continue;
                if (on_plane) {
                    point_at(pos, v) = project_(x).point;
                    if (!passes(min_gain)) continue;
                }
                accepted = true;
            }
            if (!accepted) {
                point_at(pos, v) = start;
                break;
            }
            for (int k = first_[v]; k < first_[v + 1]; ++k)
                sj[incident_[k].hex] = scratch.new_sj[k - first_[v]];
            moved = 1;
        }
        return moved;
    }

    /// False when an edge at v, moved there from `start`, is now shorter than both its floor
    /// (the mean of min_edge_ at its ends) and its length from `start`.
    bool keeps_edges(const std::vector<double>& pos, int v, const Vec3& start) const
    {
        if (min_edge_.empty()) return true;
        const Vec3 x = point_at(pos, v);
        for (int k = first_[v]; k < first_[v + 1]; ++k) {
            const auto [h, lv] = incident_[k];
            for (int j = 1; j < 4; ++j) {
                const int w = hexes_[h][hex_corner_frames[lv][j]];
                const Vec3 y = point_at(pos, w);
                const double length = (x - y).norm();
                if (length < 0.5 * (min_edge_[v] + min_edge_[w]) && length < (start - y).norm())
                    return false;
            }
        }
        return true;
    }

    std::array<Vec3, 8> corners_of(const std::vector<double>& pos, int h) const
    {
        std::array<Vec3, 8> p;
        for (int j = 0; j < 8; ++j) p[j] = Eigen::Map<const Vec3>(&pos[3 * hexes_[h][j]]);
        return p;
    }

    const std::vector<std::array<int, 8>>& hexes_;
    const std::vector<bool>& is_movable_;
    const std::vector<bool>& is_sliding_;
    std::function<UntangleSurfacePoint(const Vec3&)> project_;
    std::vector<double> min_edge_;  ///< per point, in scaled coordinates; empty: no limit
    BoundaryCoverage coverage_;     ///< of the surface, by the sliding points' quads
    std::vector<int> first_;
    std::vector<Incidence> incident_;
    bool raise_mean_ = false;
    double floor_ = 0;  ///< raise_mean_: no hex may fall below it
    std::vector<int> colour_;  ///< per point
};

/// Area-weighted normals of the boundary quads at every point (zero off the boundary).
std::vector<Vec3> boundary_normals(const std::vector<BoundaryQuad>& boundary,
                                   const std::vector<double>& pos)
{
    std::vector<Vec3> normal(pos.size() / 3, Vec3::Zero());
    for (const BoundaryQuad& quad : boundary) {
        const auto& c = quad.corners;
        auto p = [&](int i) { return Vec3(Eigen::Map<const Vec3>(&pos[3 * c[i]])); };
        const Vec3 n = (p(2) - p(0)).cross(p(3) - p(1));
        for (int v : c) normal[v] += n;
    }
    return normal;
}

class Untangler {
public:
    Untangler(const HexMesh& mesh,
              const std::vector<bool>& is_locked,
              const std::vector<double>& target_size,
              const SurfaceAttraction* surface,
              const std::vector<bool>& is_sliding,
              const UntangleOptions& options)
        : mesh_(mesh),
          is_locked_(is_locked),
          target_size_(target_size),
          surface_(surface),
          is_sliding_(is_sliding),
          options_(options)
    {}

    UntangleResult run();

private:
    void refresh_surface();
    BoundaryCoverage boundary_coverage();
    /// The mesh's boundary quads, built on first use.
    const std::vector<BoundaryQuad>& boundary()
    {
        if (!have_boundary_) {
            boundary_ = build_topology(mesh_).boundary;
            have_boundary_ = true;
        }
        return boundary_;
    }
    void minimise(Objective& objective, Eigen::VectorXd& x);

    const HexMesh& mesh_;
    const std::vector<bool>& is_locked_;
    const std::vector<double>& target_size_;
    const SurfaceAttraction* surface_;
    const std::vector<bool>& is_sliding_;  ///< locked, but the polish slides them on the surface
    const UntangleOptions& options_;

    Problem problem_;
    Vec3 origin_ = Vec3::Zero();
    double scale_ = 1;
    std::vector<double> pos_;
    std::vector<int> free_points_;
    std::vector<BoundaryQuad> boundary_;
    bool have_boundary_ = false;
    UntangleStats stats_;
};

void Untangler::refresh_surface()
{
    std::vector<Vec3> fallback;
    for (size_t k = 0; k < problem_.surface_points.size(); ++k) {
        const int v = problem_.surface_points[k];
        const Vec3 x = origin_ + scale_ * Vec3(point_at(pos_, v));
        const UntangleSurfacePoint sp = surface_->closest_on_surface(x);
        problem_.surface_target[k] = (sp.point - origin_) / scale_;
        Vec3 n = sp.normal;
        if (!(n.squaredNorm() > 0)) n = x - sp.point;
        if (!(n.norm() > 1e-9 * target_size_[v])) {
            if (fallback.empty()) fallback = boundary_normals(boundary(), pos_);
            n = fallback[v];
        }
        const double length = n.norm();
        problem_.surface_normal[k] =
            length > 0 && std::isfinite(length) ? Vec3(n / length) : Vec3::Zero();
    }
}

/// The surface's coverage by the boundary now, which the polish keeps (polish_coverage).
BoundaryCoverage Untangler::boundary_coverage()
{
    if (!surface_ || surface_->coverage_samples.empty() || options_.polish_coverage < 0) return {};
    std::vector<Vec3> samples;
    samples.reserve(surface_->coverage_samples.size());
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (const Vec3& p : surface_->coverage_samples) {
        samples.push_back((p - origin_) / scale_);
        lo = lo.cwiseMin(samples.back());
        hi = hi.cwiseMax(samples.back());
    }
    return BoundaryCoverage(boundary(), pos_, samples, options_.polish_coverage * (hi - lo).norm());
}

void Untangler::minimise(Objective& objective, Eigen::VectorXd& x)
{
    LBFGSpp::LBFGSParam<double> param;
    param.m = 7;
    param.epsilon = options_.gradient_tol * std::sqrt(static_cast<double>(x.size()));
    param.epsilon_rel = 0;
    param.max_iterations = std::max(1, options_.max_lbfgs_iterations);
    param.max_linesearch = 60;
    param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
    param.past = 10;
    param.delta = 10 * options_.energy_tol;
    objective.best_energy = std::numeric_limits<double>::infinity();
    double energy = 0;
    try {
        LBFGSpp::LBFGSSolver<double> solver(param);
        stats_.n_lbfgs_iterations += solver.minimize(objective, x, energy);
    } catch (const Objective::ValidPointFound&) {
        x = objective.valid_x;
        objective.scatter(x);
        return;
    } catch (const std::exception&) {
        // LBFGS++ throws when its line search fails, typically close to convergence.
        ++stats_.n_line_search_failures;
    }
    if (objective.best_x.size() == x.size()) x = objective.best_x;
    objective.scatter(x);
}

UntangleResult Untangler::run()
{
    const Timer timer;
    const size_t n_points = mesh_.points.size();
    UntangleResult result;
    result.mesh = mesh_;

    // Scaled coordinates: the mesh centred at its bbox centre, in units of the mean target size.
    if (n_points > 0) {
        Vec3 lo = mesh_.points[0], hi = mesh_.points[0];
        double sum = 0;
        for (size_t v = 0; v < n_points; ++v) {
            lo = lo.cwiseMin(mesh_.points[v]);
            hi = hi.cwiseMax(mesh_.points[v]);
            sum += target_size_[v];
        }
        origin_ = 0.5 * (lo + hi);
        scale_ = sum / static_cast<double>(n_points);
    }
    pos_.resize(3 * n_points);
    for (size_t v = 0; v < n_points; ++v) {
        point_at(pos_, v) = (mesh_.points[v] - origin_) / scale_;
    }
    // Hexes whose corners all stay put add a constant: leave them out.
    for (const auto& hex : mesh_.hexes) {
        const bool moves = std::any_of(hex.begin(), hex.end(), [&](int v) {
            return !is_locked_[v] || (static_cast<size_t>(v) < is_sliding_.size() && is_sliding_[v]);
        });
        if (moves) problem_.hexes.push_back(hex);
    }
    problem_.theta = options_.theta;
    problem_.use_centre_frame = options_.use_centre_frame;
    set_sizes(problem_, target_size_, scale_);

    std::vector<bool> is_movable(n_points, false);  // free and not attracted: the polish moves it
    for (size_t v = 0; v < n_points; ++v) {
        if (is_locked_[v]) continue;
        free_points_.push_back(static_cast<int>(v));
        const bool attracted = surface_ && !surface_->on_surface.empty() && surface_->on_surface[v];
        if (attracted) {
            const double w = std::pow(scale_ / target_size_[v], 2);
            problem_.surface_points.push_back(static_cast<int>(v));
            problem_.surface_weight_normal.push_back(options_.surface_normal_weight * w);
            problem_.surface_weight_tangent.push_back(options_.surface_tangent_weight * w);
        } else {
            is_movable[v] = true;
        }
    }
    problem_.surface_target.assign(problem_.surface_points.size(), Vec3::Zero());
    problem_.surface_normal.assign(problem_.surface_points.size(), Vec3::Zero());
    const bool has_surface = !problem_.surface_points.empty();

    std::vector<double> sj = hex_sjs(problem_.hexes, pos_);
    SjSummary current = summarise(sj);
    stats_.n_inverted_before = current.n_inverted;
    stats_.min_sj_before = current.min;

    const bool has_sliding =
        std::find(is_sliding_.begin(), is_sliding_.end(), true) != is_sliding_.end();
    if ((!free_points_.empty() || has_sliding) && !problem_.hexes.empty()) {
        Objective objective(problem_, pos_, free_points_);
        std::int64_t n_evaluations = 0;
        objective.progress = &options_.progress;
        objective.counter = &n_evaluations;
        Eigen::VectorXd x;
        objective.gather(x);
        double min_det;

        // Untangling: the ε schedule of docs/design.md. A mesh with no locked and no attracted
        // point has no scale but the volume term's, and at ε = 1 collapsing it to a point costs
        // less than a cube (2θ/ε per frame against 3 - θ): start it at a smaller ε.
        const bool is_anchored = free_points_.size() < n_points || has_surface;
        double eps = is_anchored ? options_.initial_epsilon : 0.1 * options_.initial_epsilon;
        if (has_surface) refresh_surface();
        double e_prev = problem_.evaluate<false>(pos_.data(), eps, nullptr, min_det);
        const int n_outer = free_points_.empty() ? 0 : options_.max_outer_iterations;
        std::vector<int> n_inverted_after;  // per outer iteration
        int fewest_inverted = std::numeric_limits<int>::max();  // after an iteration (at large ε
        int fewest_at = 0;                                       // the count may rise at first)
        double eps_prev = eps;
        for (int it = 0; it < n_outer; ++it) {
            if (current.n_inverted == 0 && current.min > options_.min_sj_target) break;
            if (has_surface && it > 0) refresh_surface();
            // The first iteration leaves few hexes inverted, scattered: from then on only the
            // points near them move, at a fraction of the cost.
            std::optional<ActivePart> part;
            if (it > 0) {
                part = restrict_to(problem_, free_points_,
                                   near_poor(mesh_, problem_.hexes, sj, 0, active_rings));
                if (part->free_points.empty()) break;  // nothing near them may move
            }
            const Problem& problem = part ? part->problem : problem_;
            Objective part_objective(problem, pos_, part ? part->free_points : free_points_);
            part_objective.progress = &options_.progress;
            part_objective.counter = &n_evaluations;
            Objective& active = part ? part_objective : objective;
            Eigen::VectorXd part_x;
            Eigen::VectorXd& y = part ? part_x : x;
            if (part) {
                part_objective.gather(part_x);
                e_prev = problem.evaluate<false>(pos_.data(), eps_prev, nullptr, min_det);
            }
            active.eps = eps;
            active.stop_when_valid = true;
            active.check_sj = options_.min_sj_target > 0 || !options_.use_centre_frame;
            active.min_sj_target = options_.min_sj_target;
            minimise(active, y);
            active.stop_when_valid = false;
            if (part) objective.n_evaluations += part_objective.n_evaluations;
            const double e = problem.evaluate<false>(pos_.data(), eps, nullptr, min_det);
            ++stats_.n_outer_iterations;
            sj = hex_sjs(problem_.hexes, pos_);
            current = summarise(sj);
            if (current.n_inverted == 0 && current.min > options_.min_sj_target) break;
            n_inverted_after.push_back(current.n_inverted);
            if (current.n_inverted < fewest_inverted) {
                fewest_inverted = current.n_inverted;
                fewest_at = it;
            }
            if (it - fewest_at >= options_.stall_iterations) break;
            const int k = options_.slow_iterations;
            if (it >= k && current.n_inverted >= options_.slow_min_inverted &&
                current.n_inverted > (1 - options_.slow_gain) * n_inverted_after[it - k]) {
                break;
            }
            if (min_det > 0 && std::abs(e_prev - e) < energy_converged_rel * std::abs(e)) break;
            const double sigma = std::max(1 - e / e_prev, 0.1);
            const double root = std::sqrt(eps * eps + min_det * min_det);
            const double mu = (1 - sigma) * chi(min_det, eps * eps, root);
            eps_prev = eps;
            eps = min_det < mu ? std::max(2 * std::sqrt(mu * (mu - min_det)), tiny_epsilon)
                               : tiny_epsilon;
            e_prev = e;
        }
        objective.gather(x);  // the restricted iterations moved pos_ without x
        stats_.min_sj_untangled = current.min;

        // Smoothing at ε tiny. The energy optimum is not the max-min SJ one, so smoothing may
        // lower the minimum: the best (n_inverted, min SJ) state seen goes on to the polish.
        std::vector<double> best_pos = pos_;
        SjSummary best = current;
        objective.eps = tiny_epsilon;
        e_prev = problem_.evaluate<false>(pos_.data(), tiny_epsilon, nullptr, min_det);
        const int n_smooth = free_points_.empty() ? 0 : options_.smooth_iterations;
        for (int it = 0; it < n_smooth; ++it) {
            if (has_surface) refresh_surface();
            minimise(objective, x);
            ++stats_.n_smooth_iterations;
            const double e = problem_.evaluate<false>(pos_.data(), tiny_epsilon, nullptr, min_det);
            current = summarise(hex_sjs(problem_.hexes, pos_));
            if (current.n_inverted > best.n_inverted) break;
            if (not_worse(current, best)) {
                best_pos = pos_;
                best = current;
            }
            if (std::abs(e_prev - e) < energy_converged_rel * std::abs(e)) break;
            e_prev = e;
        }

        // Polish: local max-min SJ moves of the interior points of the worst hexes.
        std::vector<bool> is_sliding(n_points, false);
        for (size_t v = 0; v < is_sliding_.size(); ++v) is_sliding[v] = is_sliding_[v] && surface_;
        std::vector<double> min_edge;  // in scaled coordinates
        if (options_.polish_min_edge > 0) {
            min_edge.resize(n_points);
            for (size_t v = 0; v < n_points; ++v)
                min_edge[v] = options_.polish_min_edge * target_size_[v] / scale_;
        }
        if (not_worse(best, current) && !not_worse(current, best)) pos_ = std::move(best_pos);
        Polisher polisher(problem_.hexes, n_points, is_movable, is_sliding, [this](const Vec3& u) {
            UntangleSurfacePoint foot = surface_->closest_on_surface(origin_ + scale_ * u);
            foot.point = (foot.point - origin_) / scale_;
            return foot;
        }, min_edge, boundary_coverage());
        std::vector<double> polished_sj = hex_sjs(problem_.hexes, pos_);
        stats_.n_polish_moves =
            polisher.run(pos_, polished_sj, options_.polish_all_sweeps, 1.0) +
            polisher.run(pos_, polished_sj, options_.polish_mean_sweeps, 1.0, true) +
            polisher.run(pos_, polished_sj, options_.polish_iterations, options_.polish_fraction);
        stats_.n_evaluations = objective.n_evaluations;
    } else {
        stats_.min_sj_untangled = current.min;
    }

    for (size_t v = 0; v < n_points; ++v) {
        const bool has_moved = !is_locked_[v] || (v < is_sliding_.size() && is_sliding_[v]);
        if (has_moved) result.mesh.points[v] = origin_ + scale_ * Vec3(point_at(pos_, v));
    }
    const SjSummary after = summarise(scaled_jacobians(result.mesh));
    stats_.n_inverted_after = after.n_inverted;
    stats_.min_sj_after = after.min;
    stats_.mean_sj_after = after.mean;
    if (has_surface) {
        for (int v : problem_.surface_points) {
            const Vec3& x = result.mesh.points[v];
            const double d = (x - surface_->closest_on_surface(x).point).norm() / target_size_[v];
            stats_.max_surface_distance_rel = std::max(stats_.max_surface_distance_rel, d);
        }
    }
    stats_.seconds = timer.seconds();
    result.stats = stats_;
    return result;
}

/// Iteration counts of `run` added to `total`.
void add_work(UntangleStats& total, const UntangleStats& run)
{
    total.n_outer_iterations += run.n_outer_iterations;
    total.n_smooth_iterations += run.n_smooth_iterations;
    total.n_lbfgs_iterations += run.n_lbfgs_iterations;
    total.n_evaluations += run.n_evaluations;
    total.n_line_search_failures += run.n_line_search_failures;
    total.n_polish_moves += run.n_polish_moves;
}


/// The points of the hexes of mesh of scaled Jacobian <= threshold and of the hexes within
/// `rings` rings of them.
std::vector<bool> near_poor(const HexMesh& mesh, int rings, double threshold)
{
    return near_poor(mesh, mesh.hexes, scaled_jacobians(mesh), threshold, rings);
}

/// `options` with the stall stop off, for a run that no release round follows.
UntangleOptions without_stall_stop(UntangleOptions options)
{
    options.stall_iterations = options.max_outer_iterations;
    options.slow_iterations = options.max_outer_iterations;
    return options;
}

/// Rings of hexes around the inverted ones whose surface points the first release frees.
constexpr int release_rings = 2;

}  // namespace

UntangleResult untangle(const HexMesh& mesh,
                        const std::vector<bool>& is_locked,
                        const std::vector<double>& target_size,
                        const UntangleOptions& options)
{
    check_input(mesh, is_locked, target_size);
    // No release follows: no stall stop.
    return Untangler(mesh, is_locked, target_size, nullptr, {}, without_stall_stop(options)).run();
}

UntangleResult untangle(const HexMesh& mesh,
                        const std::vector<bool>& is_locked,
                        const std::vector<double>& target_size,
                        const SurfaceAttraction& surface,
                        const UntangleOptions& options)
{
    const Timer timer;
    check_input(mesh, is_locked, target_size);
    if (!surface.on_surface.empty() && surface.on_surface.size() != mesh.points.size()) {
        throw InputError("untangle: on_surface has " + std::to_string(surface.on_surface.size()) +
                         " entries for " + std::to_string(mesh.points.size()) + " points");
    }
    bool has_surface = false;
    for (size_t v = 0; v < surface.on_surface.size(); ++v)
        has_surface |= surface.on_surface[v] && !is_locked[v];
    if (!has_surface) return untangle(mesh, is_locked, target_size, options);
    if (!surface.closest_on_surface) throw InputError("untangle: closest_on_surface is not set");

    const size_t n_points = mesh.points.size();
    UntangleStats work;  // iteration counts over every run
    // One run with the `held` surface points sliding on S; only the `active` points (all when
    // empty) move.
    auto run = [&](const HexMesh& start, const std::vector<bool>& held,
                   const std::vector<bool>& active, const UntangleOptions& run_options) {
        std::vector<bool> locked = is_locked;
        std::vector<bool> sliding = held;
        for (size_t v = 0; v < n_points; ++v) {
            const bool moves = active.empty() || active[v];
            locked[v] = locked[v] || held[v] || !moves;
            sliding[v] = sliding[v] && moves;
        }
        UntangleOptions counted = run_options;
        if (options.progress) {
            counted.progress = [&, base = work.n_evaluations](std::int64_t done, std::int64_t) {
                options.progress(base + done, 0);
            };
        }
        UntangleResult r = Untangler(start, locked, target_size, &surface, sliding, counted).run();
        add_work(work, r.stats);
        for (size_t v = 0; v < n_points; ++v) {
            r.stats.n_released_points += surface.on_surface[v] && !is_locked[v] && !held[v];
        }
        return r;
    };
    auto finish = [&](UntangleResult r) {
        const UntangleStats s = r.stats;
        r.stats = work;
        r.stats.n_inverted_after = s.n_inverted_after;
        r.stats.min_sj_after = s.min_sj_after;
        r.stats.mean_sj_after = s.mean_sj_after;
        r.stats.max_surface_distance_rel = s.max_surface_distance_rel;
        r.stats.n_released_points = s.n_released_points;
        r.stats.seconds = timer.seconds();
        return r;
    };

    // The surface points start held where the projection put them (snapped onto S), sliding on
    // S in the polish only, so the fit to the surface survives. Where hexes stay inverted, the
    // surface points around them are released (attracted to S, not held on it), in growing
    // neighbourhoods.
    HexMesh snapped = mesh;
    std::vector<bool> held(n_points, false);
    for (size_t v = 0; v < n_points; ++v) {
        if (!surface.on_surface[v] || is_locked[v]) continue;
        snapped.points[v] = surface.closest_on_surface(snapped.points[v]).point;
        held[v] = true;
    }
    UntangleResult best = run(snapped, held, {}, options);
    work.n_inverted_before = best.stats.n_inverted_before;
    work.min_sj_before = best.stats.min_sj_before;
    work.min_sj_untangled = best.stats.min_sj_untangled;
    bool any_released = false;
    // A release round starts from a nearly valid mesh, which a large ε would first unravel.
    UntangleOptions nearly_valid = options;
    nearly_valid.initial_epsilon = 0.1 * options.initial_epsilon;
    for (int round = 0; round < options.release_rounds && best.stats.n_inverted_after > 0; ++round) {
        const int rings = release_rings << round;
        const std::vector<bool> near = near_poor(best.mesh, rings, 0);
        for (size_t v = 0; v < n_points; ++v) {
            any_released = any_released || (held[v] && near[v]);
            held[v] = held[v] && !near[v];
        }
        UntangleResult next =
            run(best.mesh, held, near_poor(best.mesh, rings + active_rings, 0), nearly_valid);
        if (next.stats.n_inverted_after <= best.stats.n_inverted_after) best = std::move(next);
    }
    // Released points end near S, not on it: snap them and hold every surface point once more,
    // kept unless it leaves more hexes inverted or lowers a minimum scaled Jacobian that is
    // below release_below_sj. After a valid result only a valid run is kept, and from a snapped
    // mesh with an inverted hex the run is not even tried: on the benchmark's models and their
    // perturbed skeletons, 9 such runs took 21 to 100 outer iterations (DINOPET through
    // extraction 4.9 s) and none ended valid; the untangling had released those points because
    // held on S they could not untangle.
    auto snap_and_hold = [&]() {
        if (!options.final_projection) return;
        HexMesh projected = best.mesh;
        std::vector<bool> released(n_points, false);
        for (size_t v = 0; v < n_points; ++v) {
            released[v] = surface.on_surface[v] && !is_locked[v] && !held[v];
            held[v] = surface.on_surface[v] && !is_locked[v];
            if (held[v]) projected.points[v] = surface.closest_on_surface(projected.points[v]).point;
        }
        const bool valid = best.stats.n_inverted_after == 0;
        if (valid && summarise(scaled_jacobians(projected)).n_inverted > 0) return;
        UntangleResult held_run =
            run(projected, held, grow_by_rings(best.mesh, released, active_rings), options);
        const bool fair = held_run.stats.min_sj_after >= options.release_below_sj;
        if (not_worse(held_run.stats, best.stats) ||
            (fair && held_run.stats.n_inverted_after <= best.stats.n_inverted_after)) {
            best = std::move(held_run);
        }
    };
    // Failing that, the released points are snapped onto S wherever that lowers no hex below
    // the minimum scaled Jacobian: all at once, then the points of every hex that fell below it
    // go back, until none does.
    auto snap_where_harmless = [&](UntangleResult& r) {
        const HexMesh& from = r.mesh;
        const double floor = r.stats.min_sj_after;
        HexMesh moved = from;
        std::vector<bool> pending(n_points, false);
        for (size_t v = 0; v < n_points; ++v) {
            pending[v] = surface.on_surface[v] && !is_locked[v];
            if (pending[v]) moved.points[v] = surface.closest_on_surface(from.points[v]).point;
        }
        while (true) {
            const std::vector<double> sj = scaled_jacobians(moved);
            bool reverted = false;
            for (size_t h = 0; h < sj.size(); ++h) {
                if (sj[h] >= floor) continue;
                for (int v : moved.hexes[h]) {
                    if (!pending[v]) continue;
                    pending[v] = false;
                    moved.points[v] = from.points[v];
                    reverted = true;
                }
            }
            if (!reverted) {
                r.mesh = std::move(moved);
                r.stats.min_sj_after = *std::min_element(sj.begin(), sj.end());
                r.stats.mean_sj_after = std::accumulate(sj.begin(), sj.end(), 0.0) / sj.size();
                return;
            }
        }
    };
    if (best.stats.n_inverted_after == 0) {
        if (any_released) snap_and_hold();
        if (best.stats.n_released_points > 0) snap_where_harmless(best);
        // A valid mesh whose worst hexes are poor: release the surface around them once (more
        // rounds raise the minimum little and cost the fit to S).
        if (best.stats.min_sj_after < options.release_below_sj) {
            std::vector<bool> freer = held;
            const double below = options.release_below_sj;
            const std::vector<bool> near = near_poor(best.mesh, release_rings, below);
            for (size_t v = 0; v < n_points; ++v) freer[v] = freer[v] && !near[v];
            UntangleResult next =
                run(best.mesh, freer, near_poor(best.mesh, release_rings + active_rings, below), options);
            if (next.stats.n_inverted_after == 0) snap_where_harmless(next);
            if (next.stats.n_inverted_after == 0 && next.stats.min_sj_after > best.stats.min_sj_after) {
                best = std::move(next);
            }
        }
        return finish(std::move(best));
    }

    // Last resort: every surface point free and attracted, with no stall stop, then snapped and
    // held.
    UntangleResult free_run =
        run(mesh, std::vector<bool>(n_points, false), {}, without_stall_stop(options));
    if (free_run.stats.n_inverted_after < best.stats.n_inverted_after) best = std::move(free_run);
    snap_and_hold();
    return finish(std::move(best));
}

namespace detail {

UntangleEnergy untangle_energy(const HexMesh& mesh,
                               const std::vector<double>& target_size,
                               double epsilon,
                               const UntangleOptions& options)
{
    check_input(mesh, std::vector<bool>(mesh.points.size(), false), target_size);
    Problem problem;
    problem.hexes = mesh.hexes;
    problem.theta = options.theta;
    problem.use_centre_frame = options.use_centre_frame;
    set_sizes(problem, target_size, 1.0);
    std::vector<double> pos(3 * mesh.points.size());
    for (size_t v = 0; v < mesh.points.size(); ++v) point_at(pos, v) = mesh.points[v];
    UntangleEnergy result;
    result.gradient.assign(pos.size(), 0.0);
    result.energy =
        problem.evaluate<true>(pos.data(), epsilon, result.gradient.data(), result.min_det);
    return result;
}

}  // namespace detail

}  // namespace skelhex
