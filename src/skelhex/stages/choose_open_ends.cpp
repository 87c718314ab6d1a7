// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/choose_open_ends.h"

#include <algorithm>
#include <functional>
#include <utility>

namespace skelhex {
namespace {

double bounding_box_diagonal(const TriMesh& mesh)
{
    if (mesh.points.empty()) return 0;
    Vec3 lo = mesh.points.front(), hi = lo;
    for (const Vec3& p : mesh.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    return (hi - lo).norm();
}

int n_flat(const RepairedSurface& surface)
{
    return static_cast<int>(std::count_if(surface.holes.begin(), surface.holes.end(), [](const FilledHole& h) { return h.flat; }));
}

/// Whether `loop` is the loop of one of `ends`: the same centroid, up to the rounding of a loop
/// that the repair starts at another point.
bool is_loop_of(const std::vector<Vec3>& loop, const std::vector<OpenEnd>& ends)
{
    const OpenEnd end = fit_loop_plane(loop, Vec3::UnitZ());
    return std::any_of(ends.begin(), ends.end(), [&end](const OpenEnd& e) {
        return (e.centre - end.centre).norm() <= 1e-9 * e.radius;
    });
}

RepairedSurface repaired(const TriMesh& input, const ChooseOpenEndsOptions& options,
                         std::function<bool(const std::vector<Vec3>&)> fill_flat)
{
    SurfaceRepairOptions repair = options.repair;
    repair.fill_flat = std::move(fill_flat);
    return repair_surface(input, repair);
}

/// The ends of an extraction from `surface`, into `chosen`.
void extract_and_match(RepairedSurface surface, const ChooseOpenEndsOptions& options, ChosenOpenEnds& chosen)
{
    chosen.extracted = extract_skeleton(surface.mesh, options.extraction);
    ++chosen.stats.n_extractions;
    chosen.ends = find_open_ends(surface, chosen.extracted->skeleton, options.rule);
    chosen.surface = std::move(surface);
}

}  // namespace

ChosenOpenEnds choose_open_ends(const TriMesh& input, const std::optional<Skeleton>& skeleton,
                                const ChooseOpenEndsOptions& options)
{
    ChosenOpenEnds chosen;
    if (skeleton) {
        chosen.surface = repaired(input, options, [&](const std::vector<Vec3>& loop) {
            return leaf_ended_by(loop, *skeleton, options.rule) != no_index;
        });
        chosen.stats.n_holes = static_cast<int>(chosen.surface.holes.size());
        chosen.ends = find_open_ends(chosen.surface, *skeleton, options.rule);
        return chosen;
    }
    const double diagonal = bounding_box_diagonal(input);
    RepairedSurface surface = repaired(input, options, [&](const std::vector<Vec3>& loop) {
        return may_be_open_end(loop, diagonal, options.candidate);
    });
    chosen.stats.n_holes = static_cast<int>(surface.holes.size());
    chosen.stats.n_candidates = n_flat(surface);
    if (chosen.stats.n_candidates == 0) {
        chosen.surface = std::move(surface);
        return chosen;
    }
    extract_and_match(std::move(surface), options, chosen);
    if (static_cast<int>(chosen.ends.size()) == chosen.stats.n_candidates) return chosen;
    // A candidate that no leaf ends is a defect: faired, and the skeleton is the one of that surface.
    const std::vector<OpenEnd> kept = std::move(chosen.ends);
    chosen.ends.clear();
    surface = repaired(input, options, [&](const std::vector<Vec3>& loop) {
        return may_be_open_end(loop, diagonal, options.candidate) && is_loop_of(loop, kept);
    });
    if (n_flat(surface) == 0) {
        chosen.extracted.reset();
        chosen.surface = std::move(surface);
        return chosen;
    }
    extract_and_match(std::move(surface), options, chosen);
    return chosen;
}

}  // namespace skelhex
