// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/core/timer.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/untangle_energy.h"
#include "skelhex/stages/untangle_quality.h"
#include "skelhex/stages/untangler.h"

namespace skelhex {
namespace {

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

using detail::active_rings;
using detail::near_poor;
using detail::not_worse;
using detail::summarise;
using detail::Untangler;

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
