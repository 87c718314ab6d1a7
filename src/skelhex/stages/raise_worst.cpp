// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/raise_worst.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"
#include <LBFGS.h>

namespace skelhex {
namespace {

/// A point that moves: from `start`, along the columns of `basis` (3 in space, 2 on the
/// tangent plane of a surface), with its coordinates from `offset` in the variables, in units of
/// `unit`, the shortest edge at the point: a thin pillow hex beside large ones would otherwise
/// leave L-BFGS badly conditioned, and stalled at its iteration cap.
struct Mover {
    int point;
    Vec3 start;
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3> basis;
    int offset;
    double unit = 1;
    double anchor = 0;  ///< weight of |p - start|²
    // A surface point that moves in space: a penalty keeps it from going farther than `off`
    // from the tangent plane at its foot.
    bool in_band = false;
    Vec3 foot = Vec3::Zero(), normal = Vec3::Zero();
    double off = 0;
};

/// The energy of raise_worst as a function of the movers' coordinates.
class Energy {
public:
    Energy(const HexMesh& mesh,
           std::vector<Mover> movers,
           const std::vector<int>& hexes,
           const std::vector<double>& edge_floor,
           const RaiseWorstOptions& options)
        : mesh_(mesh),
          movers_(std::move(movers)),
          hexes_(hexes),
          options_(options),
          slot_(mesh.points.size(), -1),
          points_(mesh.points)
    {
        for (size_t k = 0; k < movers_.size(); ++k) slot_[movers_[k].point] = static_cast<int>(k);
        // Per mover, its corners among the hexes measured, in hex order (CSR).
        mover_first_.assign(movers_.size() + 1, 0);
        for (int h : hexes) {
            for (int v : mesh.hexes[h]) {
                if (slot_[v] >= 0) ++mover_first_[slot_[v] + 1];
            }
        }
        for (size_t k = 0; k < movers_.size(); ++k) mover_first_[k + 1] += mover_first_[k];
        mover_corner_.resize(mover_first_.back());
        std::vector<int> fill(mover_first_.begin(), mover_first_.end() - 1);
        for (size_t i = 0; i < hexes.size(); ++i) {
            for (int lv = 0; lv < 8; ++lv) {
                const int k = slot_[mesh.hexes[hexes[i]][lv]];
                if (k >= 0) mover_corner_[fill[k]++] = static_cast<int>(8 * i + lv);
            }
        }
        n_variables_ = movers_.empty() ? 0 : movers_.back().offset + movers_.back().basis.cols();
        double sum = 0;
        for (int h : hexes) {
            for (const auto& e : hex_edges) {
                const int a = mesh.hexes[h][e[0]], b = mesh.hexes[h][e[1]];
                const double length = (mesh.points[a] - mesh.points[b]).norm();
                sum += length;
                // An edge already below its floor is pushed back up to it.
                const double least =
                    std::max(min_length_ratio * length, 0.5 * (edge_floor[a] + edge_floor[b]));
                if (a < b)
                    edges_.push_back({a, b, least});
                else
                    edges_.push_back({b, a, least});
            }
        }
        if (sum > 0) band_unit_ = sum / (12.0 * static_cast<double>(hexes.size()));
        std::sort(edges_.begin(), edges_.end(), [](const Edge& e, const Edge& f) {
            return e.a < f.a || (e.a == f.a && e.b < f.b);
        });
        edges_.erase(
            std::unique(edges_.begin(), edges_.end(),
                        [](const Edge& e, const Edge& f) { return e.a == f.a && e.b == f.b; }),
            edges_.end());
    }

    int n_variables() const { return n_variables_; }

    /// The points at x (every point of the mesh; only the movers differ from it).
    const std::vector<Vec3>& place(const Eigen::VectorXd& x)
    {
        for (const Mover& m : movers_) {
            points_[m.point] = m.start + m.unit * m.basis * x.segment(m.offset, m.basis.cols());
        }
        return points_;
    }

    std::int64_t* counter = nullptr;  ///< evaluations so far, told to options.progress

    double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad)
    {
        if (counter) report_progress(options_.progress, ++*counter);
        place(x);
        const size_t n = hexes_.size();
        value_.resize(9 * n);
        edge_grad_.resize(9 * n);
        parallel_for(n, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) frames_of(i);
        });
        const double m = *std::min_element(value_.begin(), value_.end());
        if (m > best_min) {
            best_min = m;
            best_x = x;
        }

        // softmin(s) = min(s) - log(sum exp(-β (s - min(s)))) / β; the weights are its
        // derivatives with respect to each s. The exponentials are taken in parallel, the sums
        // in a fixed order.
        const double beta = options_.sharpness;
        weight_.resize(9 * n);
        hex_weight_.resize(9 * n);
        hex_softmin_.resize(n);
        hex_weight_sum_.resize(n);
        parallel_for(n, [&](size_t begin, size_t end) {
            for (size_t h = begin; h < end; ++h) {
                const double* v = &value_[9 * h];
                const double mh = *std::min_element(v, v + 9);
                double zh = 0;
                for (size_t j = 0; j < 9; ++j) {
                    weight_[9 * h + j] = std::exp(-beta * (v[j] - m));
                    zh += hex_weight_[9 * h + j] = std::exp(-beta * (v[j] - mh));
                }
                hex_softmin_[h] = mh - std::log(zh) / beta;
                hex_weight_sum_[h] = zh;
            }
        });
        double z = 0;
        for (double w : weight_) z += w;
        double energy = -(m - std::log(z) / beta);
        const double per_hex = options_.mean_weight / static_cast<double>(n);
        for (size_t h = 0; h < n; ++h) energy -= per_hex * hex_softmin_[h];
        parallel_for(n, [&](size_t begin, size_t end) {
            for (size_t k = 9 * begin; k < 9 * end; ++k) {
                weight_[k] = weight_[k] / z + per_hex * hex_weight_[k] / hex_weight_sum_[k / 9];
            }
        });

        corner_grad_.resize(8 * n);
        parallel_for(n, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) corner_gradients(i);
        });
        // Each mover's corners in hex order, as a loop over the hexes would add them: the same
        // bits, with the movers in parallel.
        grad.setZero(x.size());
        parallel_for(movers_.size(), [&](size_t begin, size_t end) {
            for (size_t k = begin; k < end; ++k) {
                for (int c = mover_first_[k]; c < mover_first_[k + 1]; ++c)
                    add_gradient(grad, movers_[k].point, -corner_grad_[mover_corner_[c]]);
            }
        });
        // A scaled Jacobian does not see an edge shrink: a penalty keeps every edge above half
        // its length and above its floor (or its length, when shorter).
        for (const Edge& e : edges_) {
            const Vec3 d = points_[e.a] - points_[e.b];
            const double length = d.norm();
            const double shortfall = 1 - length / e.least;
            if (!(shortfall > 0) || !(length > 0)) continue;
            energy += length_weight * shortfall * shortfall;
            const Vec3 g = -2 * length_weight * shortfall / e.least * d / length;
            add_gradient(grad, e.a, g);
            add_gradient(grad, e.b, -g);
        }
        // A surface point moving in space is kept in its band around the surface.
        for (const Mover& r : movers_) {
            if (!r.in_band) continue;
            const double d = (points_[r.point] - r.foot).dot(r.normal);
            const double excess = (std::abs(d) - r.off) / band_unit_;
            if (!(excess > 0)) continue;
            energy += band_weight * excess * excess;
            add_gradient(grad, r.point,
                         2 * band_weight * excess / band_unit_ * (d > 0 ? 1.0 : -1.0) * r.normal);
        }
        // A surface point is held near where the round found it.
        for (const Mover& r : movers_) {
            const Vec3 d = points_[r.point] - r.start;
            energy += r.anchor * d.squaredNorm();
            add_gradient(grad, r.point, 2 * r.anchor * d);
        }
        if (std::isfinite(energy) && energy < lowest_energy) {
            lowest_energy = energy;
            lowest_x = x;
        }
        return energy;
    }

    double lowest_energy = std::numeric_limits<double>::infinity();  ///< over the evaluations
    Eigen::VectorXd lowest_x;                                        ///< where it was reached
    double best_min = -std::numeric_limits<double>::infinity();      ///< over the evaluations
    Eigen::VectorXd best_x;                                          ///< where it was reached

private:
    static constexpr double min_length_ratio = 0.5;
    static constexpr double length_weight = 10;
    static constexpr double band_weight = 1;

    struct Edge {
        int a, b;
        double least;  ///< shorter is penalised
    };

    /// The 9 frame values of hex hexes_[i] and their gradients with respect to the 3 edges.
    void frames_of(size_t i)
    {
        std::array<Vec3, 8> p;
        for (int k = 0; k < 8; ++k) p[k] = points_[mesh_.hexes[hexes_[i]][k]];
        for (int c = 0; c < 8; ++c) {
            const auto& f = hex_corner_frames[c];
            auto& g = edge_grad_[9 * i + c];
            value_[9 * i + c] = frame_scaled_jacobian(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]],
                                                      p[f[3]] - p[f[0]], g[0], g[1], g[2]);
        }
        auto& g = edge_grad_[9 * i + 8];
        value_[9 * i + 8] = frame_scaled_jacobian(hex_centre_axis(p, 0), hex_centre_axis(p, 1),
                                                  hex_centre_axis(p, 2), g[0], g[1], g[2]);
    }

    /// The weighted sum of the frame gradients of hex hexes_[i], per corner.
    void corner_gradients(size_t i)
    {
        Vec3* out = &corner_grad_[8 * i];
        for (int lv = 0; lv < 8; ++lv) out[lv].setZero();
        for (int c = 0; c < 8; ++c) {
            const auto& f = hex_corner_frames[c];
            const auto& g = edge_grad_[9 * i + c];
            const double w = weight_[9 * i + c];
            out[f[0]] -= w * (g[0] + g[1] + g[2]);
            out[f[1]] += w * g[0];
            out[f[2]] += w * g[1];
            out[f[3]] += w * g[2];
        }
        const auto& g = edge_grad_[9 * i + 8];
        const double w = weight_[9 * i + 8];
        for (int lv = 0; lv < 8; ++lv) {
            out[lv] += w * (hex_centre_sign[0][lv] * g[0] + hex_centre_sign[1][lv] * g[1] +
                            hex_centre_sign[2][lv] * g[2]);
        }
    }

    /// Adds the gradient g with respect to point v's position to the variables' gradient.
    void add_gradient(Eigen::VectorXd& grad, int v, const Vec3& g) const
    {
        const int k = slot_[v];
        if (k < 0) return;
        const Mover& mover = movers_[k];
        grad.segment(mover.offset, mover.basis.cols()) += mover.unit * mover.basis.transpose() * g;
    }

    const HexMesh& mesh_;
    std::vector<Mover> movers_;
    const std::vector<int>& hexes_;
    const RaiseWorstOptions& options_;
    std::vector<int> slot_;  ///< per point, its index in movers_ or -1
    std::vector<int> mover_first_, mover_corner_;  ///< per mover, its corners 8 i + lv
    std::vector<Vec3> points_;
    int n_variables_ = 0;
    double band_unit_ = 1;  ///< the mean edge length of the hexes measured
    std::vector<double> value_;                   ///< per hex, its 9 frames' scaled Jacobians
    std::vector<std::array<Vec3, 3>> edge_grad_;  ///< per frame, ∂s/∂ of its 3 edges
    std::vector<double> weight_;                  ///< per frame, ∂(-energy)/∂s
    std::vector<double> hex_weight_;              ///< per frame, exp(-β (s - its hex's min))
    std::vector<double> hex_softmin_;             ///< per hex, the soft minimum of its frames
    std::vector<double> hex_weight_sum_;          ///< per hex, the sum of its hex_weight_
    std::vector<Vec3> corner_grad_;               ///< per hex corner, ∂(-energy)/∂ of it
    std::vector<Edge> edges_;                     ///< of the hexes measured, once each
};

double minimum(const std::vector<double>& values)
{
    return values.empty() ? 0 : *std::min_element(values.begin(), values.end());
}

double mean(const std::vector<double>& values)
{
    return values.empty() ? 0
                          : std::accumulate(values.begin(), values.end(), 0.0) /
                                static_cast<double>(values.size());
}

/// A point on the surface moves on its tangent plane, or in space within a band around the
/// surface; any other point moves in space.
struct MoverBuilder {
    const SurfaceAttraction& surface;
    double on_surface_tolerance;

    bool on_surface(size_t v) const { return !surface.on_surface.empty() && surface.on_surface[v]; }

    /// A surface point with a band (> 0), or that the untangling left off the surface
    /// (released), moves in space, kept by a penalty within the band or its distance to the
    /// tangent plane at its foot, whichever is wider.
    std::optional<Mover> operator()(int v, const Vec3& at, int offset, double band) const
    {
        Mover m{v, at, Eigen::Matrix3d::Identity(), offset};
        if (!on_surface(v)) return m;
        const UntangleSurfacePoint foot = surface.closest_on_surface(at);
        if (!(foot.normal.squaredNorm() > 0)) return std::nullopt;
        const Vec3 n = foot.normal.normalized();
        if (band > 0 || !((foot.point - at).norm() <= on_surface_tolerance)) {
            m.in_band = true;
            m.foot = foot.point;
            m.normal = n;
            m.off = std::max(band, std::abs((at - foot.point).dot(n)));
            return m;
        }
        const Vec3 t =
            (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
        m.start = foot.point;
        m.basis.resize(3, 2);
        m.basis << t, n.cross(t);
        return m;
    }
};

double bbox_diagonal(const std::vector<Vec3>& points)
{
    if (points.empty()) return 0;
    Vec3 lo = points[0], hi = lo;
    for (const Vec3& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

}  // namespace

RaiseWorstResult raise_worst(const HexMesh& mesh,
                             const std::vector<bool>& is_locked,
                             const SurfaceAttraction& surface,
                             const RaiseWorstOptions& options)
{
    const size_t n_points = mesh.points.size();
    if (is_locked.size() != n_points) {
        throw InputError("raise_worst: is_locked has " + std::to_string(is_locked.size()) +
                         " entries for " + std::to_string(n_points) + " points");
    }
    if (!surface.on_surface.empty() && surface.on_surface.size() != n_points) {
        throw InputError("raise_worst: on_surface has " +
                         std::to_string(surface.on_surface.size()) + " entries for " +
                         std::to_string(n_points) + " points");
    }
    const MoverBuilder make_mover{surface, 1e-9 * bbox_diagonal(mesh.points)};
    for (size_t v = 0; v < n_points; ++v) {
        if (make_mover.on_surface(v) && !is_locked[v] && !surface.closest_on_surface) {
            throw InputError("raise_worst: closest_on_surface is not set");
        }
    }

    RaiseWorstResult result{mesh, {}};
    std::vector<double> sj = scaled_jacobians(mesh);
    result.stats.min_sj_before = result.stats.min_sj_after = minimum(sj);
    result.stats.mean_sj_before = result.stats.mean_sj_after = mean(sj);
    if (sj.empty()) return result;
    const PointCorners corners_at = point_corners(mesh.hexes, n_points);
    const std::vector<double> mean_edge = mean_edge_lengths(mesh);
    const std::vector<double> shortest_edge = shortest_edge_lengths(mesh);
    std::vector<double> band_width = mean_edge, edge_floor = mean_edge;
    for (double& w : band_width) w *= options.surface_band;
    for (double& w : edge_floor) w *= options.min_edge;
    const size_t n_hexes = sj.size();
    const size_t n_worst = std::clamp<size_t>(
        static_cast<size_t>(std::ceil(options.fraction * static_cast<double>(n_hexes))), 1,
        std::min<size_t>(n_hexes, std::max(options.max_worst, 1)));

    std::int64_t n_evaluations = 0;
    for (int round = 0; round < options.rounds; ++round) {
        std::vector<int> worst(n_hexes);
        std::iota(worst.begin(), worst.end(), 0);
        std::partial_sort(worst.begin(), worst.begin() + n_worst, worst.end(),
                          [&](int a, int b) { return sj[a] < sj[b] || (sj[a] == sj[b] && a < b); });
        worst.resize(n_worst);
        std::vector<bool> seeds(n_points, false);
        for (int h : worst) {
            for (int v : mesh.hexes[h]) seeds[v] = true;
        }
        const std::vector<bool> banded =
            options.surface_band > 0 ? grow_by_rings(mesh, seeds, 1) : std::vector<bool>();
        const std::vector<bool> region = grow_by_rings(mesh, std::move(seeds), options.rings);
        std::vector<Mover> movers;
        int n_variables = 0;
        for (size_t v = 0; v < n_points; ++v) {
            if (!region[v] || is_locked[v]) continue;
            const double band = banded.empty() || !banded[v] ? 0 : band_width[v];
            const Vec3& at = result.mesh.points[v];
            if (auto m = make_mover(static_cast<int>(v), at, n_variables, band)) {
                m->unit = shortest_edge[v] > 0 ? shortest_edge[v] : mean_edge[v];
                if (make_mover.on_surface(v))
                    m->anchor = options.surface_anchor / (mean_edge[v] * mean_edge[v]);
                n_variables += static_cast<int>(m->basis.cols());
                movers.push_back(std::move(*m));
            }
        }
        if (movers.empty()) break;
        std::vector<int> touched;  // the hexes that a mover is a corner of
        std::vector<char> is_touched(n_hexes, 0);
        for (const Mover& m : movers) {
            for (int c = corners_at.first[m.point]; c < corners_at.first[m.point + 1]; ++c) {
                const int h = corners_at.corner[c] / 8;
                if (!is_touched[h]) touched.push_back(h);
                is_touched[h] = 1;
            }
        }
        std::sort(touched.begin(), touched.end());
        std::vector<double> old_sj(touched.size());
        for (size_t k = 0; k < touched.size(); ++k) old_sj[k] = sj[touched[k]];
        const double old_min = minimum(old_sj);

        Energy energy(result.mesh, movers, touched, edge_floor, options);
        energy.counter = &n_evaluations;
        Eigen::VectorXd x = Eigen::VectorXd::Zero(energy.n_variables());
        LBFGSpp::LBFGSParam<double> param;
        param.m = 7;
        param.epsilon = 1e-6;
        param.max_iterations = options.max_iterations;
        param.max_linesearch = 40;
        param.past = 10;  // stop once 10 iterations lowered the energy by less than 1e-4 of it
        param.delta = 1e-4;
        param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
        double value = 0;
        try {
            LBFGSpp::LBFGSSolver<double> solver(param);
            solver.minimize(energy, x, value);
        } catch (const std::exception&) {
            // The line search fails near convergence; x may then be anywhere, so the points
            // tried below are the ones the energy recorded.
        }

        // Two candidates: the lowest energy seen and the highest minimum seen. Each goes back
        // onto the surface (its points not in a band) and is measured exactly; the better by
        // min + mean_weight * mean over the touched hexes wins, if it lowers none of them below
        // their old minimum. Points in a band stay where they are: pulling one that overshot its
        // band back, even by a few percent of it, can undo the whole gain of the worst hexes.
        struct Candidate {
            std::vector<Vec3> points;  ///< per mover
            std::vector<double> sj;    ///< per touched hex
            double score = -std::numeric_limits<double>::infinity();
        };

        auto measure = [&](const Eigen::VectorXd& at) {
            Candidate c;
            const std::vector<Vec3>& moved = energy.place(at);
            std::vector<Vec3> points = moved;
            for (const Mover& m : movers) {
                if (make_mover.on_surface(m.point) && !m.in_band)
                    points[m.point] = surface.closest_on_surface(moved[m.point]).point;
                c.points.push_back(points[m.point]);
            }
            for (int h : touched) {
                std::array<Vec3, 8> p;
                for (int i = 0; i < 8; ++i) p[i] = points[mesh.hexes[h][i]];
                c.sj.push_back(scaled_jacobian(p).scaled);
            }
            if (minimum(c.sj) >= old_min)
                c.score = minimum(c.sj) + options.mean_weight * mean(c.sj);
            return c;
        };
        Candidate best;
        for (const Eigen::VectorXd* at : {&energy.lowest_x, &energy.best_x}) {
            if (at->size() != x.size()) continue;
            Candidate c = measure(*at);
            if (c.score > best.score) best = std::move(c);
        }
        if (!(best.score > old_min + options.mean_weight * mean(old_sj) + 1e-9)) break;
        for (size_t k = 0; k < movers.size(); ++k)
            result.mesh.points[movers[k].point] = best.points[k];
        for (size_t k = 0; k < touched.size(); ++k) sj[touched[k]] = best.sj[k];
        ++result.stats.n_rounds_kept;
        result.stats.n_moved_points += static_cast<int>(movers.size());
    }
    result.stats.min_sj_after = minimum(sj);
    result.stats.mean_sj_after = mean(sj);
    return result;
}

}  // namespace skelhex
