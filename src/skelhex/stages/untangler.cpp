// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <utility>

#include "skelhex/core/timer.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/untangle_polish.h"
#include "skelhex/stages/untangle_quality.h"
#include <LBFGS.h>

namespace skelhex::detail {
namespace {

/// ε once the mesh is valid: the energy is then a pure barrier-shape energy.
constexpr double tiny_epsilon = 1e-10;

/// Relative energy change under which an outer iteration counts as converged (docs/design.md).
constexpr double energy_converged_rel = 1e-5;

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

}  // namespace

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

}  // namespace skelhex::detail
