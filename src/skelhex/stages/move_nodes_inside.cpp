// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/move_nodes_inside.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/mesh/skeleton_arcs.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/stages/clean_skeleton.h"

namespace skelhex {

namespace {

constexpr int n_ray_samples = 32;            ///< distance samples along a ray into the shape
constexpr int n_refine_steps = 20;           ///< golden-section steps around the best sample
constexpr double plateau_tolerance = 0.005;  ///< relative drop of distance that ends a plateau
constexpr int n_chords = 8;                  ///< chords of the cross-section, in 8 directions
constexpr int n_plane_iterations = 4;
constexpr double recentre_reach = 1.25;  ///< a node moves at most this times its new radius

std::string point_text(const Vec3& p)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << '(' << p.x() << ", " << p.y() << ", " << p.z() << ')';
    return out.str();
}

/// Moves c, within the plane through it orthogonal to `tangent`, towards the centre of the
/// cross-section while that increases its distance to the surface.
MedialPoint centre_in_cross_section(MedialPoint c, const Vec3& tangent, const SurfaceIndex& surface)
{
    const Vec3 t = tangent.normalized();
    const Vec3 seed = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 e1 = t.cross(seed).normalized();
    const Vec3 e2 = t.cross(e1);
    for (int iteration = 0; iteration < n_plane_iterations; ++iteration) {
        Vec3 sum = Vec3::Zero();
        for (int k = 0; k < n_chords; ++k) {
            const double angle = std::numbers::pi * k / n_chords;
            const Vec3 dir = std::cos(angle) * e1 + std::sin(angle) * e2;
            const auto forward = surface.first_hit(c.point, dir);
            const auto backward = surface.first_hit(c.point, -dir);
            if (!forward || !backward) return c;
            sum += 0.5 * (forward->point + backward->point);
        }
        // Chord midpoints through c average to c + (o - c) / 2 on a circle of centre o.
        const Vec3 centre = 2 * sum / n_chords - c.point;
        if (!surface.contains(centre)) return c;
        const double radius = surface.distance(centre);
        if (!(radius > c.radius)) return c;
        c = {centre, radius};
    }
    return c;
}

/// The first local maximum of the distance to the surface on the ray from q (on the surface)
/// into the shape along u, before the ray leaves it or goes max_length: a centre of the
/// cross-section there.
std::optional<MedialPoint> deepest_on_ray(
    const Vec3& q,
    const Vec3& u,
    const SurfaceIndex& surface,
    double max_length = std::numeric_limits<double>::infinity())
{
    const double diagonal = surface.bbox_diagonal();
    const auto far_side = surface.first_hit(q + 1e-9 * diagonal * u, u);
    if (!far_side) return std::nullopt;
    const double chord = std::min((far_side->point - q).norm(), max_length);
    auto depth = [&](double s) { return surface.distance(q + s * u); };
    const double step = chord / (n_ray_samples + 1);
    double best_s = 0, best_depth = 0;
    for (int k = 1; k <= n_ray_samples; ++k) {
        const double d = depth(k * step);
        if (!(d > best_depth)) break;
        best_s = k * step;
        best_depth = d;
    }
    if (best_s == 0) return std::nullopt;
    // Golden-section search for the maximum within one step of the best sample.
    const double ratio = (std::sqrt(5.0) - 1) / 2;
    double lo = best_s - step, hi = std::min(best_s + step, chord);
    for (int k = 0; k < n_refine_steps; ++k) {
        const double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
        if (depth(x1) < depth(x2)) {
            lo = x1;
        } else {
            hi = x2;
        }
    }
    double s = best_s;
    if (depth(0.5 * (lo + hi)) > best_depth) {
        s = 0.5 * (lo + hi);
        best_depth = depth(s);
    }
    // Where the distance levels off (a tube seen along its axis from its tip), take the start
    // of the plateau: the centre of the tip's sphere.
    double below = 0;
    for (int k = 0; k < n_refine_steps; ++k) {
        const double mid = 0.5 * (below + s);
        if (depth(mid) >= (1 - plateau_tolerance) * best_depth) {
            s = mid;
        } else {
            below = mid;
        }
    }
    const Vec3 centre = q + s * u;
    if (!surface.contains(centre)) return std::nullopt;
    const double radius = surface.distance(centre);
    if (!(radius > 0)) return std::nullopt;
    return MedialPoint{centre, radius};
}

}  // namespace

std::optional<MedialPoint> medial_point_near(const Vec3& p,
                                             const Vec3& tangent,
                                             const SurfaceIndex& surface)
{
    const double diagonal = surface.bbox_diagonal();
    const SurfacePoint q = surface.closest_point(p);
    if (q.triangle == no_index) return std::nullopt;
    // Two ways in: against the normal of the closest triangle, and on the line through p and
    // q (the better one where q is a vertex or an edge, as at a tip).
    std::vector<Vec3> ways = {-surface.triangle_normal(q.triangle)};
    const Vec3 to_surface = q.point - p;
    if (to_surface.norm() > 1e-9 * diagonal) {
        const Vec3 u =
            surface.contains(p) ? Vec3(-to_surface.normalized()) : to_surface.normalized();
        if (u.dot(ways[0]) > 0 && u.dot(ways[0]) < 1 - 1e-6) ways.push_back(u);
    }
    std::optional<MedialPoint> best;
    for (const Vec3& u : ways) {
        const auto deepest = deepest_on_ray(q.point, u, surface);
        if (deepest && (!best || deepest->radius > best->radius)) best = deepest;
    }
    if (best && tangent.norm() > 0) best = centre_in_cross_section(*best, tangent, surface);
    return best;
}

namespace {

/// Whether p, inside, is nearer the surface than recentre_factor times half the chord through
/// p and its closest surface point.
bool is_off_centre(const Vec3& p, const SurfaceIndex& surface, double recentre_factor)
{
    const Vec3 q = surface.closest_point(p).point;
    const double depth = (p - q).norm();
    if (!(depth > 0)) return true;
    const auto far_side = surface.first_hit(p, (p - q) / depth);
    if (!far_side) return false;
    const double half_chord = 0.5 * (depth + (far_side->point - p).norm());
    return depth < recentre_factor * half_chord;
}

/// What move_nodes_inside needs to know about one node: whether it is inside, whether it must
/// move (outside, or off-centre), and where to. Reads only the node, its neighbours' input
/// positions and the surface, so the nodes can be inspected in parallel.
struct Inspection {
    bool is_inside = false;
    bool must_move = false;
    double distance = 0;  ///< to the surface, when it must move
    std::optional<MedialPoint> medial;
};

Inspection inspect(const Skeleton& input,
                   int v,
                   const std::vector<int>& around,
                   const SurfaceIndex& surface,
                   double recentre_factor)
{
    Inspection result;
    const Vec3& p = input.points[v];
    result.is_inside = surface.contains(p);
    if (result.is_inside && !(recentre_factor > 0 && is_off_centre(p, surface, recentre_factor)))
        return result;
    result.must_move = true;
    result.distance = surface.distance(p);
    // The local arc direction, from the input positions (not the moved ones).
    Vec3 tangent = Vec3::Zero();
    if (around.size() == 2) tangent = input.points[around[1]] - input.points[around[0]];
    if (around.size() == 1) tangent = p - input.points[around[0]];
    result.medial = medial_point_near(p, tangent, surface);
    if (!result.is_inside && around.size() == 1) {
        // A leaf beyond the tip: also look back along its segment, from where it enters.
        const Vec3 back = input.points[around[0]] - p;
        const double length = back.norm();
        const auto entry = length > 0 ? surface.first_hit(p, back / length) : std::nullopt;
        if (entry && (entry->point - p).norm() < length) {
            auto tip = deepest_on_ray(entry->point, back / length, surface,
                                      length - (entry->point - p).norm());
            if (tip) tip = centre_in_cross_section(*tip, back, surface);
            if (tip && (!result.medial || tip->radius > result.medial->radius))
                result.medial = tip;
        }
    }
    return result;
}

}  // namespace

MovedInside move_nodes_inside(const Skeleton& skeleton,
                              const SurfaceIndex& surface,
                              double recentre_factor)
{
    MovedInside result;
    Skeleton& s = result.skeleton;
    s = skeleton;
    std::vector<std::vector<int>> adjacency = skeleton_adjacency(s);
    // Every node inspected at once; a node whose neighbours changed since (a neighbour was
    // dropped) is inspected again in turn.
    std::vector<Inspection> inspections(s.points.size());
    parallel_for(s.points.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            if (adjacency[v].empty()) continue;
            inspections[v] =
                inspect(skeleton, static_cast<int>(v), adjacency[v], surface, recentre_factor);
        }
    });
    std::vector<char> is_changed(s.points.size(), 0);
    bool any_dropped = false;
    for (int v = 0; v < static_cast<int>(s.points.size()); ++v) {
        if (adjacency[v].empty()) continue;
        const Inspection inspection =
            is_changed[v] ? inspect(skeleton, v, adjacency[v], surface, recentre_factor)
                          : inspections[v];
        if (!inspection.must_move) continue;
        if (!inspection.is_inside) {
            const double outside = inspection.distance / surface.bbox_diagonal();
            if (outside > max_node_outside) {
                std::ostringstream message;
                message.imbue(std::locale::classic());
                message << "skeleton node " << v << " at " << point_text(s.points[v]) << " lies "
                        << std::fixed << std::setprecision(1) << 100 * outside
                        << " % of the surface's bounding-box diagonal outside the surface (a node "
                           "outside is moved inside when within "
                        << 100 * max_node_outside
                        << " %): is the skeleton in the surface's frame and scale?";
                throw InputError(message.str());
            }
        }
        const std::vector<int>& around = adjacency[v];
        const std::optional<MedialPoint>& medial = inspection.medial;
        if (inspection.is_inside) {
            // Off-centre: moved only when the sphere there is clearly bigger than the node's and
            // near, holding the node (not the centre of some thicker part further in).
            if (medial && inspection.distance < recentre_factor * medial->radius &&
                (medial->point - s.points[v]).norm() <= recentre_reach * medial->radius) {
                s.points[v] = medial->point;
                s.radii[v] = medial->radius;
                ++result.n_recentred;
            }
            continue;
        }
        if (medial) {
            s.points[v] = medial->point;
            s.radii[v] = medial->radius;
            ++result.n_moved;
            continue;
        }

        const std::string where =
            "skeleton node " + std::to_string(v) + " at " + point_text(s.points[v]);
        const bool is_leaf = around.size() == 1 && adjacency[around[0]].size() >= 2;
        const bool is_inner =
            around.size() == 2 && !std::binary_search(adjacency[around[0]].begin(),
                                                      adjacency[around[0]].end(), around[1]);
        if (!is_leaf && !is_inner) {
            throw InputError(where + " lies outside the surface and cannot be moved inside");
        }
        const std::vector<int> neighbours = around;
        std::erase_if(s.edges, [&](const std::array<int, 2>& e) { return e[0] == v || e[1] == v; });
        for (const int w : neighbours) {
            std::erase(adjacency[w], v);
            is_changed[w] = 1;
        }
        adjacency[v].clear();
        if (is_inner) {
            s.edges.push_back({neighbours[0], neighbours[1]});
            for (const auto& [a, b] : {std::pair{neighbours[0], neighbours[1]},
                                       std::pair{neighbours[1], neighbours[0]}}) {
                adjacency[a].insert(std::upper_bound(adjacency[a].begin(), adjacency[a].end(), b),
                                    b);
            }
        }
        ++result.n_dropped;
        any_dropped = true;
        result.warnings.push_back(where +
                                  " lies outside the surface and cannot be moved inside: dropped");
    }
    if (any_dropped) s = detail::drop_isolated_nodes(s);
    return result;
}

}  // namespace skelhex
