// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/choose_open_ends.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "skelhex/mesh/surface_index.h"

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

std::vector<Vec3> loop_points(const RepairedSurface& surface, const FilledHole& hole)
{
    std::vector<Vec3> loop;
    for (int v : hole.loop) loop.push_back(surface.mesh.points[v]);
    return loop;
}

/// `s` with a branch out to `loop` when the rule says the extraction stopped short of it: from
/// the nearest node to leaf_depth loop radii behind the centre, nodes half a loop radius apart,
/// their radii from the node's to the loop's (the distance to the surface falls to 0 at the
/// cap). Returns whether it grew.
bool reach_loop(Skeleton& s, const std::vector<Vec3>& loop, const ChooseOpenEndsOptions& options)
{
    if (s.points.empty() || leaf_ended_by(loop, s, options.extracted_rule) != no_index) return false;
    const Vec3 centre = fit_loop_plane(loop, Vec3::UnitZ()).centre;
    int from = 0;
    for (int v = 1; v < static_cast<int>(s.points.size()); ++v)
        if ((s.points[v] - centre).norm() < (s.points[from] - centre).norm()) from = v;
    const Vec3 ahead = centre - s.points[from];
    const OpenEnd end = fit_loop_plane(loop, ahead);
    const double d = ahead.norm(), r = s.radii[from];
    const ReachOpenEndsRule& rule = options.reach;
    const bool beyond = d > rule.min_beyond * r && d <= rule.max_reach * end.radius;
    const bool facing = ahead.dot(end.normal) >= rule.min_facing * d;
    const bool alike = r > 0 && std::max(r / end.radius, end.radius / r) <= options.extracted_rule.max_radius_ratio;
    if (!beyond || !facing || !alike) return false;
    const Vec3 leaf = end.centre - rule.leaf_depth * end.radius * end.normal;
    const int n_steps = std::max(1, static_cast<int>(std::ceil((leaf - s.points[from]).norm() / (0.5 * end.radius))));
    int previous = from;
    for (int k = 1; k <= n_steps; ++k) {
        const Vec3 p = s.points[from] + (leaf - s.points[from]) * (static_cast<double>(k) / n_steps);
        s.points.push_back(p);
        s.radii.push_back(r + (end.radius - r) * static_cast<double>(k) / n_steps);
        const int v = static_cast<int>(s.points.size()) - 1;
        s.edges.push_back({previous, v});
        previous = v;
    }
    return true;
}

/// The ends of an extraction from `surface`, into `chosen`: the flow's graph reached out to the
/// candidates it stopped short of, then refined as the extraction refines it.
void extract_and_match(RepairedSurface surface, const ChooseOpenEndsOptions& options, ChosenOpenEnds& chosen)
{
    chosen.extracted = extract_skeleton(surface.mesh, options.extraction);
    ++chosen.stats.n_extractions;
    ExtractedSkeleton& extracted = *chosen.extracted;
    const SurfaceIndex index(surface.mesh);
    int n_reached = 0;
    for (const FilledHole& hole : surface.holes) {
        if (hole.flat && reach_loop(extracted.cleaned, loop_points(surface, hole), options)) ++n_reached;
    }
    if (n_reached > 0) extracted.skeleton = refine_extracted_skeleton(extracted.cleaned, index, options.extraction);
    chosen.stats.n_reached = n_reached;
    chosen.ends = find_open_ends(surface, extracted.skeleton, options.extracted_rule);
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
