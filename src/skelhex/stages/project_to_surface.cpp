// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/project_to_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "skelhex/core/parallel.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_index.h"

namespace skelhex {
namespace {

// Barycentric coordinates of p (on the triangle's plane) in triangle abc.
Vec3 barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    if (area2 == 0) return Vec3::Constant(1.0 / 3);
    const double u = (c - b).cross(p - b).dot(n) / area2;
    const double v = (a - c).cross(p - c).dot(n) / area2;
    return {u, v, 1 - u - v};
}

// A sample of the input surface for the matching: a point and the area it stands for.
struct Sample {
    Vec3 point;
    double weight;
};

/// One sample per triangle of the surface (its centroid), or, when that would give more than
/// max_samples (> 0), one per cell of a grid sized for about max_samples and per dominant axis
/// of the triangles' normals (the two sides of a thin part stay apart): the area-weighted mean
/// of the centroids of its triangles. A fine input surface adds nothing to the matching of a
/// coarser boundary but queries.
std::vector<Sample> matching_samples(const TriMesh& surface, std::size_t max_samples)
{
    std::vector<Sample> samples;
    std::vector<int> sides;  // per sample, the dominant axis and sign of its normal
    samples.reserve(surface.triangles.size());
    for (const auto& t : surface.triangles) {
        const Vec3& a = surface.points[t[0]];
        const Vec3& b = surface.points[t[1]];
        const Vec3& c = surface.points[t[2]];
        const Vec3 n = (b - a).cross(c - a);
        const double area = 0.5 * n.norm();
        if (!(area > 0)) continue;
        int axis = 0;
        n.cwiseAbs().maxCoeff(&axis);
        samples.push_back({(a + b + c) / 3, area});
        sides.push_back(2 * axis + (n[axis] > 0 ? 1 : 0));
    }
    if (max_samples == 0 || samples.size() <= max_samples) return samples;

    double total_area = 0;
    Vec3 lo = Vec3::Constant(INFINITY);
    for (const Sample& s : samples) {
        total_area += s.weight;
        lo = lo.cwiseMin(s.point);
    }
    const double cell = std::sqrt(total_area / static_cast<double>(max_samples));
    std::vector<std::pair<std::array<long long, 4>, std::size_t>> keyed(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Vec3 q = (samples[i].point - lo) / cell;
        keyed[i] = {{static_cast<long long>(q.x()), static_cast<long long>(q.y()),
                     static_cast<long long>(q.z()), sides[i]},
                    i};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<Sample> merged;
    for (std::size_t begin = 0; begin < keyed.size();) {
        Vec3 sum = Vec3::Zero();
        double weight = 0;
        std::size_t end = begin;
        for (; end < keyed.size() && keyed[end].first == keyed[begin].first; ++end) {
            const Sample& s = samples[keyed[end].second];
            sum += s.weight * s.point;
            weight += s.weight;
        }
        merged.push_back({sum / weight, weight});
        begin = end;
    }
    return merged;
}

class Projector {
public:
    Projector(const HexMesh& mesh, const TriMesh& surface, const SurfaceIndex& index,
              const ProjectionOptions& options)
        : index_(index), options_(options), neighbours_(mesh.points.size()),
          surface_triangle_(mesh.points.size(), no_index)
    {
        for (const BoundaryQuad& quad : build_topology(mesh).boundary) {
            const auto& c = quad.corners;
            triangles_.push_back({c[0], c[1], c[2]});
            triangles_.push_back({c[0], c[2], c[3]});
            for (int i = 0; i < 4; ++i) {
                neighbours_[c[i]].push_back(c[(i + 1) % 4]);
                neighbours_[c[(i + 1) % 4]].push_back(c[i]);
            }
        }
        samples_ = matching_samples(
            surface, static_cast<std::size_t>(std::max(0.0, options.match_samples_per_triangle) *
                                              static_cast<double>(triangles_.size())));
        boundary_triangle_.assign(samples_.size(), no_index);
        for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v) {
            auto& n = neighbours_[v];
            if (n.empty()) continue;
            points_.push_back(v);
            std::sort(n.begin(), n.end());
            n.erase(std::unique(n.begin(), n.end()), n.end());
        }
    }

    const std::vector<int>& boundary_points() const { return points_; }
    int n_samples() const { return static_cast<int>(samples_.size()); }

    // Rays from the skeleton. A ray that goes much farther than its neighbours' has slipped
    // into another part of the shape; it, and a ray that misses, is replaced by the closest
    // surface point to where the neighbours' rays suggest it should land. Returns the number
    // of replaced rays.
    int cast_rays(std::vector<Vec3>& x, const std::vector<Vec3>& origin) const
    {
        constexpr double no_hit = -1;
        std::vector<double> reach(x.size(), no_hit);  // origin-to-hit distance, per point
        std::vector<Vec3> hit(x.size());
        for_each_point([&](std::size_t i) {
            const int v = points_[i];
            if (const auto h = ray_hit(x[v], origin[v])) {
                hit[v] = h->point;
                reach[v] = (h->point - origin[v]).norm();
                surface_triangle_[v] = h->triangle;
            }
        });
        std::vector<char> replaced(points_.size(), 0);
        for_each_point([&](std::size_t i) {
            const int v = points_[i];
            std::vector<double> around;
            for (int w : neighbours_[v]) {
                if (reach[w] != no_hit) around.push_back(reach[w]);
            }
            double expected = no_hit;
            if (!around.empty()) {
                const auto middle = around.begin() + around.size() / 2;
                std::nth_element(around.begin(), middle, around.end());
                expected = *middle;
            }
            if (reach[v] != no_hit &&
                (expected == no_hit || reach[v] <= options_.ray_outlier_factor * expected)) {
                return;
            }
            replaced[i] = 1;
            const Vec3 dir = (x[v] - origin[v]).normalized();
            const Vec3 guess = expected == no_hit || !dir.allFinite() ? x[v]
                                                                      : origin[v] + expected * dir;
            const SurfacePoint foot = index_.closest_point(guess);
            hit[v] = foot.point;
            surface_triangle_[v] = foot.triangle;
        });
        for (int v : points_) x[v] = hit[v];
        return static_cast<int>(std::count(replaced.begin(), replaced.end(), 1));
    }

    // Every point (or those flagged in `only`) moves toward the mean of its boundary
    // neighbours, tangentially, then back onto the surface.
    void relax(std::vector<Vec3>& x, const std::vector<char>& only = {}) const
    {
        std::vector<Vec3> moved = x;
        for_each_point([&](std::size_t i) {
            const int v = points_[i];
            if (!only.empty() && !only[v]) return;
            Vec3 mean = Vec3::Zero();
            for (int w : neighbours_[v]) mean += x[w];
            mean /= static_cast<double>(neighbours_[v].size());
            const SurfacePoint foot = index_.closest_point(x[v], surface_triangle_[v]);
            const Vec3 normal = index_.triangle_normal(foot.triangle);
            Vec3 move = options_.relax_step * (mean - x[v]);
            move -= move.dot(normal) * normal;
            const SurfacePoint to = index_.closest_point(x[v] + move, foot.triangle);
            moved[v] = to.point;
            surface_triangle_[v] = to.triangle;
        });
        x = std::move(moved);
    }

    // The points of the boundary quads folded by more than the angle whose cosine is given
    // (the two triangles of either diagonal split that far apart), and of their neighbours;
    // the count of those quads.
    int around_folds(const std::vector<Vec3>& x, double cos_angle, std::vector<char>& near) const
    {
        auto cos_between = [](const Vec3& u, const Vec3& v) {
            return u.dot(v) / (u.norm() * v.norm());
        };
        std::vector<char> folded(x.size(), 0);
        int n_folded = 0;
        for (std::size_t t = 0; t + 1 < triangles_.size(); t += 2) {
            const int a = triangles_[t][0], b = triangles_[t][1], c = triangles_[t][2];
            const int d = triangles_[t + 1][2];
            const double split_ac = cos_between((x[b] - x[a]).cross(x[c] - x[a]),
                                                (x[c] - x[a]).cross(x[d] - x[a]));
            const double split_bd = cos_between((x[b] - x[a]).cross(x[d] - x[a]),
                                                (x[d] - x[c]).cross(x[b] - x[c]));
            if (std::min(split_ac, split_bd) > cos_angle) continue;
            ++n_folded;
            folded[a] = folded[b] = folded[c] = folded[d] = 1;
        }
        near = folded;
        for (int v : points_) {
            if (!folded[v]) continue;
            for (int w : neighbours_[v]) near[w] = 1;
        }
        return n_folded;
    }

    // Surface-to-boundary matching: every surface sample is given to its closest point on the
    // boundary quads, split among the triangle's corners by barycentric weight; each boundary
    // point moves toward the weighted centroid of what it received. Uncovered tips and
    // concavities pull the nearest quads onto them.
    void match(std::vector<Vec3>& x) const
    {
        const SurfaceIndex boundary(TriMesh{x, triangles_});
        // The closest-point queries in parallel, the sums in sample order: the same bits
        // whatever the thread count.
        std::vector<Share> shares(samples_.size());
        parallel_for(samples_.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                shares[i] = share(boundary, samples_[i], x, boundary_triangle_[i]);
                boundary_triangle_[i] = shares[i].triangle;
            }
        });
        std::vector<Vec3> pull(x.size(), Vec3::Zero());
        std::vector<double> weight(x.size(), 0);
        // A sample far from the boundary (an uncovered tip or lobe) pulls harder.
        double mean_gap = 0;
        for (const Share& share : shares) mean_gap += share.gap;
        mean_gap /= static_cast<double>(std::max<std::size_t>(shares.size(), 1));
        for (std::size_t i = 0; i < samples_.size(); ++i) {
            const double boost =
                mean_gap > 0 ? 1 + options_.far_pull * shares[i].gap / mean_gap : 1;
            for (int k = 0; k < 3; ++k) {
                pull[shares[i].corners[k]] += boost * shares[i].weights[k] * samples_[i].point;
                weight[shares[i].corners[k]] += boost * shares[i].weights[k];
            }
        }
        for_each_point([&](std::size_t i) {
            const int v = points_[i];
            if (weight[v] == 0) return;
            const Vec3 centroid = pull[v] / weight[v];
            const SurfacePoint to = index_.closest_point(
                x[v] + options_.match_step * (centroid - x[v]), surface_triangle_[v]);
            x[v] = to.point;
            surface_triangle_[v] = to.triangle;
        });
    }

private:
    // What one surface sample gives to the corners of its closest boundary triangle.
    struct Share {
        std::array<int, 3> corners{};
        std::array<double, 3> weights{};
        double gap = 0;  ///< distance from the sample to the boundary
        int triangle = no_index;  ///< of the boundary, that the sample is closest to
    };

    Share share(const SurfaceIndex& boundary, const Sample& s, const std::vector<Vec3>& x,
                int hint) const
    {
        const SurfacePoint q = boundary.closest_point(s.point, hint);
        const auto& t = triangles_[q.triangle];
        const Vec3 lambda = barycentric(q.point, x[t[0]], x[t[1]], x[t[2]]).cwiseMax(0);
        const double total = lambda.sum();
        Share result{t, {}, (q.point - s.point).norm(), q.triangle};
        for (int k = 0; k < 3; ++k) result.weights[k] = s.weight * lambda[k] / total;
        return result;
    }

    // The surface point the ray from origin through p first hits, when it hits the surface
    // from inside.
    std::optional<SurfacePoint> ray_hit(const Vec3& p, const Vec3& origin) const
    {
        const Vec3 dir = p - origin;
        const double length = dir.norm();
        if (!(length > 0)) return std::nullopt;
        const auto hit = index_.first_hit(origin, dir / length);
        if (hit && index_.triangle_normal(hit->triangle).dot(dir) > 0) return hit;
        return std::nullopt;
    }

    // Calls body(i) for every boundary point points_[i]; body may write only to that point.
    template <class Body>
    void for_each_point(const Body& body) const
    {
        parallel_for(points_.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) body(i);
        });
    }

    const SurfaceIndex& index_;
    const ProjectionOptions& options_;
    std::vector<Sample> samples_;
    std::vector<std::vector<int>> neighbours_;
    std::vector<int> points_;
    std::vector<std::array<int, 3>> triangles_;  ///< the boundary quads, two triangles each
    // The triangles of the last answers, per boundary point (of the surface) and per sample (of
    // the boundary): hints that make the next closest-point queries faster.
    mutable std::vector<int> surface_triangle_;
    mutable std::vector<int> boundary_triangle_;
};

}  // namespace

ProjectedMesh project_to_surface(const HexMesh& mesh,
                                 const std::vector<Vec3>& point_origin,
                                 const TriMesh& surface,
                                 const SurfaceIndex& index,
                                 const ProjectionOptions& options)
{
    const Projector projector(mesh, surface, index, options);
    ProjectedMesh result{mesh, std::vector<bool>(mesh.points.size(), false), {}};
    for (int v : projector.boundary_points()) result.is_boundary[v] = true;
    std::vector<Vec3>& x = result.mesh.points;
    result.stats.n_boundary_points = static_cast<int>(projector.boundary_points().size());
    result.stats.n_match_samples = projector.n_samples();
    result.stats.n_closest_fallbacks = projector.cast_rays(x, point_origin);
    result.stats.n_ray_hits = result.stats.n_boundary_points - result.stats.n_closest_fallbacks;
    for (int i = 0; i < options.relax_iterations; ++i) projector.relax(x);
    for (int i = 0; i < options.match_iterations; ++i) {
        projector.match(x);
        projector.relax(x);
    }
    // The matching can crumple quads over small features (fingers); more relaxation around
    // them, only, smooths them out without undoing the fit elsewhere.
    const double cos_fold = std::cos(options.fold_angle * M_PI / 180);
    std::vector<char> near_folds;
    result.stats.n_folded_quads = projector.around_folds(x, cos_fold, near_folds);
    result.stats.n_folded_quads_left = result.stats.n_folded_quads;
    for (int i = 0; i < options.unfold_iterations && result.stats.n_folded_quads > 0; ++i) {
        projector.relax(x, near_folds);
        result.stats.n_folded_quads_left = projector.around_folds(x, cos_fold, near_folds);
        if (result.stats.n_folded_quads_left == 0) break;
    }
    return result;
}

}  // namespace skelhex
