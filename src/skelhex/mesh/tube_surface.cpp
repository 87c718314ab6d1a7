// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/tube_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include "skelhex/core/error.h"
#include "skelhex/mesh/plane_cut.h"
#include "skelhex/mesh/skeleton_arcs.h"

namespace skelhex {
namespace {

bool is_known(double radius)
{
    return std::isfinite(radius) && radius > 0;
}

/// A cone between two spheres, belonging to one arc.
struct Segment {
    Vec3 a, b;
    double ra = 0, rb = 0;
    int arc = 0;
};

/// Distance-like value of a capped cone (negative inside) and the radius at the closest point.
std::pair<double, double> segment_value(const Segment& s, const Vec3& p)
{
    const Vec3 ab = s.b - s.a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0 ? std::clamp((p - s.a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const double r = s.ra + t * (s.rb - s.ra);
    return {(p - (s.a + t * ab)).norm() - r, r};
}

/// Polynomial smooth minimum of width k.
double smooth_min(double a, double b, double k)
{
    if (k <= 0) return std::min(a, b);
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}

std::vector<Segment> segments_of(const Skeleton& s)
{
    std::vector<Segment> segments;
    const std::vector<SkeletonArc> arcs = skeleton_arcs(s);
    for (std::size_t a = 0; a < arcs.size(); ++a) {
        const std::vector<int>& nodes = arcs[a].nodes;
        for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
            segments.push_back({s.points[nodes[k]], s.points[nodes[k + 1]], s.radii[nodes[k]], s.radii[nodes[k + 1]],
                                static_cast<int>(a)});
        }
    }
    const std::vector<int> valence = skeleton_valences(s);
    for (std::size_t v = 0; v < s.points.size(); ++v) {
        if (valence[v] == 0) {
            segments.push_back({s.points[v], s.points[v], s.radii[v], s.radii[v], static_cast<int>(arcs.size() + v)});
        }
    }
    return segments;
}

/// The nearest arcs at a grid point: the smallest value of each of up to three arcs.
struct GridSample {
    static constexpr int n_kept = 3;
    std::array<float, n_kept> value;
    std::array<float, n_kept> radius;
    std::array<int, n_kept> arc;
    int n = 0;

    void add(double d, double r, int a)
    {
        for (int i = 0; i < n; ++i) {
            if (arc[i] == a) {
                if (d < value[i]) value[i] = static_cast<float>(d), radius[i] = static_cast<float>(r);
                return;
            }
        }
        if (n < n_kept) {
            value[n] = static_cast<float>(d), radius[n] = static_cast<float>(r), arc[n] = a;
            ++n;
            return;
        }
        const int worst = static_cast<int>(std::max_element(value.begin(), value.end()) - value.begin());
        if (d < value[worst]) value[worst] = static_cast<float>(d), radius[worst] = static_cast<float>(r), arc[worst] = a;
    }

    double nearest_radius() const
    {
        return radius[static_cast<int>(std::min_element(value.begin(), value.begin() + n) - value.begin())];
    }

    double combined(double blend) const
    {
        std::array<int, n_kept> order{0, 1, 2};
        for (int i = 1; i < n; ++i) {
            for (int j = i; j > 0 && value[order[j]] < value[order[j - 1]]; --j) std::swap(order[j], order[j - 1]);
        }
        double d = value[order[0]];
        for (int i = 1; i < n; ++i) {
            d = smooth_min(d, value[order[i]], blend * std::min(radius[order[0]], radius[order[i]]));
        }
        return d;
    }
};

struct Grid {
    Vec3 origin;
    double h = 0;
    std::array<std::int64_t, 3> n{};

    std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) const { return (i * n[1] + j) * n[2] + k; }
    std::array<std::int64_t, 3> index(std::int64_t key) const { return {key / (n[1] * n[2]), key / n[2] % n[1], key % n[2]}; }
    Vec3 point(std::int64_t key) const
    {
        const auto [i, j, k] = index(key);
        return origin + h * Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
    }
};

Grid grid_around(const std::vector<Segment>& segments, double h, double margin)
{
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (const Segment& s : segments) {
        const double r = std::max(s.ra, s.rb);
        lo = lo.cwiseMin(s.a.cwiseMin(s.b) - Vec3::Constant(r));
        hi = hi.cwiseMax(s.a.cwiseMax(s.b) + Vec3::Constant(r));
    }
    Grid grid;
    grid.h = h;
    grid.origin = lo - Vec3::Constant(margin);
    std::array<double, 3> n{};
    for (int c = 0; c < 3; ++c) n[c] = std::ceil((hi[c] - lo[c] + 2 * margin) / h) + 1;
    if (!(n[0] * n[1] * n[2] <= 4e18)) {
        throw InputError("the tube surface's grid would be too large: the skeleton spans " +
                         std::to_string((hi - lo).maxCoeff()) + " with a grid spacing of " + std::to_string(h));
    }
    for (int c = 0; c < 3; ++c) grid.n[c] = static_cast<std::int64_t>(n[c]);
    return grid;
}

std::int64_t band_points(const std::vector<Segment>& segments, double h, double band)
{
    double total = 0;
    for (const Segment& s : segments) {
        const double reach = std::max(s.ra, s.rb) + band;
        const Vec3 extent = (s.b - s.a).cwiseAbs() + Vec3::Constant(2 * reach);
        total += (extent.x() / h + 1) * (extent.y() / h + 1) * (extent.z() / h + 1);
    }
    return !(total <= 9e18) ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(total);
}

std::unordered_map<std::int64_t, GridSample> sample_band(const std::vector<Segment>& segments, const Grid& grid, double band)
{
    std::unordered_map<std::int64_t, GridSample> samples;
    for (const Segment& s : segments) {
        const double reach = std::max(s.ra, s.rb) + band;
        std::array<std::int64_t, 3> lo{}, hi{};
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((std::min(s.a[c], s.b[c]) - reach - grid.origin[c]) / grid.h)));
            hi[c] = std::min<std::int64_t>(grid.n[c] - 1, static_cast<std::int64_t>(std::ceil((std::max(s.a[c], s.b[c]) + reach - grid.origin[c]) / grid.h)));
        }
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
            for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
                for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
                    const std::int64_t key = grid.key(i, j, k);
                    const auto [d, r] = segment_value(s, grid.point(key));
                    if (d < band) samples[key].add(d, r, s.arc);
                }
            }
        }
    }
    return samples;
}

/// The function at a grid point and the radius of the nearest tube there.
struct GridValue {
    double value = 0;
    double radius = 0;
};

/// Marching tetrahedra over the six tetrahedra of each cube around the main diagonal (Kuhn's
/// subdivision, the same in every cube, so that neighbours share their faces' triangulation).
class TetrahedraMarcher {
public:
    TetrahedraMarcher(const Grid& grid, const std::unordered_map<std::int64_t, GridValue>& values, double outside)
        : grid_(grid), values_(values), outside_(outside)
    {
    }

    void cube(std::int64_t i, std::int64_t j, std::int64_t k)
    {
        std::array<std::int64_t, 8> key{};
        std::array<double, 8> value{};
        bool any_negative = false, any_positive = false;
        for (int c = 0; c < 8; ++c) {
            key[c] = grid_.key(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
            value[c] = value_at(key[c]);
            (value[c] < 0 ? any_negative : any_positive) = true;
        }
        if (!any_negative || !any_positive) return;
        static constexpr std::array<std::array<int, 2>, 6> paths{{{1, 2}, {1, 4}, {2, 1}, {2, 4}, {4, 1}, {4, 2}}};
        for (const auto& [first, second] : paths) {
            const std::array<int, 4> tet{0, first, first + second, 7};
            tetrahedron({key[tet[0]], key[tet[1]], key[tet[2]], key[tet[3]]},
                        {value[tet[0]], value[tet[1]], value[tet[2]], value[tet[3]]});
        }
    }

    TriMesh take() { return std::move(mesh_); }

    /// The radius of the nearest tube at every point of the mesh.
    std::vector<double> take_radii() { return std::move(radii_); }

private:
    double value_at(std::int64_t key) const
    {
        const auto it = values_.find(key);
        return it == values_.end() ? outside_ : it->second.value;
    }

    double radius_at(std::int64_t ka, std::int64_t kb) const
    {
        double r = std::numeric_limits<double>::max();
        for (const std::int64_t key : {ka, kb}) {
            const auto it = values_.find(key);
            if (it != values_.end()) r = std::min(r, it->second.radius);
        }
        return r;
    }

    int crossing(std::int64_t ka, double va, std::int64_t kb, double vb)
    {
        const auto edge = std::make_pair(std::min(ka, kb), std::max(ka, kb));
        const auto [it, fresh] = crossings_.try_emplace(edge, static_cast<int>(mesh_.points.size()));
        if (fresh) {
            const double t = std::clamp(va / (va - vb), 1e-3, 1 - 1e-3);
            mesh_.points.push_back(grid_.point(ka) + t * (grid_.point(kb) - grid_.point(ka)));
            radii_.push_back(radius_at(ka, kb));
        }
        return it->second;
    }

    void triangle(int a, int b, int c, const Vec3& outward)
    {
        const Vec3& pa = mesh_.points[a];
        const Vec3 normal = (mesh_.points[b] - pa).cross(mesh_.points[c] - pa);
        if (normal.dot(outward) < 0) std::swap(b, c);
        mesh_.triangles.push_back({a, b, c});
    }

    void tetrahedron(const std::array<std::int64_t, 4>& key, const std::array<double, 4>& value)
    {
        std::array<int, 4> inside{}, outside{};
        int n_in = 0, n_out = 0;
        for (int c = 0; c < 4; ++c) (value[c] < 0 ? inside[n_in++] : outside[n_out++]) = c;
        if (n_in == 0 || n_out == 0) return;
        Vec3 in_centre = Vec3::Zero(), out_centre = Vec3::Zero();
        for (int c = 0; c < n_in; ++c) in_centre += grid_.point(key[inside[c]]) / n_in;
        for (int c = 0; c < n_out; ++c) out_centre += grid_.point(key[outside[c]]) / n_out;
        const Vec3 outward = out_centre - in_centre;
        const auto cut = [&](int a, int b) { return crossing(key[a], value[a], key[b], value[b]); };
        if (n_in == 1 || n_out == 1) {
            const bool lone_inside = n_in == 1;
            const int lone = lone_inside ? inside[0] : outside[0];
            const std::array<int, 4>& others = lone_inside ? outside : inside;
            triangle(cut(lone, others[0]), cut(lone, others[1]), cut(lone, others[2]), outward);
            return;
        }
        const int q0 = cut(inside[0], outside[0]), q1 = cut(inside[0], outside[1]);
        const int q2 = cut(inside[1], outside[1]), q3 = cut(inside[1], outside[0]);
        triangle(q0, q1, q2, outward);
        triangle(q0, q2, q3, outward);
    }

    struct PairHash {
        std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& e) const
        {
            return std::hash<std::int64_t>()(e.first * 1000003 ^ e.second);
        }
    };

    const Grid& grid_;
    const std::unordered_map<std::int64_t, GridValue>& values_;
    double outside_;
    TriMesh mesh_;
    std::vector<double> radii_;
    std::unordered_map<std::pair<std::int64_t, std::int64_t>, int, PairHash> crossings_;
};


// ------------------------------------------------------------------------------------------
// Coarsening where the tubes are thick

namespace sms = CGAL::Surface_mesh_simplification;
using Kernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = CgalMesh::Vertex_index;
using RadiusMap = CgalMesh::Property_map<VertexIndex, double>;

/// Edges collapse shortest relative to the local radius first.
struct RelativeLengthCost {
    RadiusMap radius;

    template <class Profile, class Placement>
    boost::optional<typename Profile::FT> operator()(const Profile& profile, const Placement&) const
    {
        const double r = std::min(radius[profile.v0()], radius[profile.v1()]);
        return CGAL::squared_distance(profile.p0(), profile.p1()) / (r * r);
    }
};

struct RelativeLengthStop {
    double max_ratio;

    template <class FT, class Profile>
    bool operator()(const FT& cost, const Profile&, std::size_t, std::size_t) const
    {
        return cost > max_ratio * max_ratio;
    }
};

/// Lindstrom-Turk's placement, refused when it would fold a triangle over or make an edge
/// longer than max_ratio local radii.
struct BoundedPlacement {
    RadiusMap radius;
    double max_ratio;
    sms::Bounded_normal_change_placement<sms::Midpoint_placement<CgalMesh>> inner;

    template <class Profile>
    boost::optional<typename Profile::Point> operator()(const Profile& profile) const
    {
        boost::optional<typename Profile::Point> placed = inner(profile);
        if (!placed) return placed;
        const double r = std::min(radius[profile.v0()], radius[profile.v1()]);
        for (const VertexIndex v : profile.link()) {
            const double bound = max_ratio * std::min(r, radius[v]);
            if (CGAL::squared_distance(*placed, profile.surface_mesh().point(v)) > bound * bound) return boost::none;
        }
        return placed;
    }
};

/// The merged vertex keeps the smaller radius of the two.
struct KeepSmallerRadius : sms::Edge_collapse_visitor_base<CgalMesh> {
    RadiusMap radius;
    double pending = 0;

    explicit KeepSmallerRadius(RadiusMap map) : radius(map) {}

    template <class Profile, class Placement>
    void OnCollapsing(const Profile& profile, const Placement&)
    {
        pending = std::min(radius[profile.v0()], radius[profile.v1()]);
    }

    template <class Profile>
    void OnCollapsed(const Profile&, VertexIndex v)
    {
        radius[v] = pending;
    }
};

/// The mesh with its edges collapsed until each is about max_ratio times the local radius:
/// where the tubes are thicker than the thinnest, the grid's triangles are smaller than needed.
TriMesh coarsened(const TriMesh& mesh, const std::vector<double>& radii, double max_ratio)
{
    CgalMesh cgal;
    RadiusMap radius = cgal.add_property_map<VertexIndex, double>("v:radius", 0.0).first;
    std::vector<VertexIndex> vertex;
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        const Vec3& p = mesh.points[v];
        vertex.push_back(cgal.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
        radius[vertex.back()] = radii[v];
    }
    for (const auto& t : mesh.triangles) {
        if (cgal.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]) == CgalMesh::null_face()) return mesh;
    }
    sms::edge_collapse(cgal, RelativeLengthStop{max_ratio},
                       CGAL::parameters::get_cost(RelativeLengthCost{radius})
                           .get_placement(BoundedPlacement{radius, max_ratio, {}})
                           .visitor(KeepSmallerRadius(radius)));
    cgal.collect_garbage();
    TriMesh out;
    for (const VertexIndex v : cgal.vertices()) {
        const Kernel::Point_3& p = cgal.point(v);
        out.points.emplace_back(p.x(), p.y(), p.z());
    }
    for (const CgalMesh::Face_index f : cgal.faces()) {
        std::array<int, 3> t{};
        int k = 0;
        for (const VertexIndex v : cgal.vertices_around_face(cgal.halfedge(f))) t[k++] = static_cast<int>(v.idx());
        out.triangles.push_back(t);
    }
    return out;
}

}  // namespace

Skeleton with_known_radii(const Skeleton& skeleton)
{
    Skeleton out = skeleton;
    out.radii.resize(out.points.size(), 0.0);
    const std::vector<std::vector<int>> adjacency = skeleton_adjacency(out);
    std::vector<int> frontier;
    std::vector<bool> done(out.points.size(), false);
    for (std::size_t v = 0; v < out.points.size(); ++v) {
        if (is_known(out.radii[v])) {
            done[v] = true;
            frontier.push_back(static_cast<int>(v));
        }
    }
    while (!frontier.empty()) {
        std::vector<int> next;
        for (const int v : frontier) {
            for (const int w : adjacency[v]) {
                if (!done[w]) next.push_back(w);
            }
        }
        std::sort(next.begin(), next.end());
        next.erase(std::unique(next.begin(), next.end()), next.end());
        for (const int w : next) {
            double sum = 0;
            int n = 0;
            for (const int u : adjacency[w]) {
                if (done[u]) sum += out.radii[u], ++n;
            }
            out.radii[w] = sum / n;
        }
        for (const int w : next) done[w] = true;
        frontier = std::move(next);
    }
    for (std::size_t v = 0; v < out.points.size(); ++v) {
        if (!done[v]) throw InputError("no radius is known on the skeleton's component of node " + std::to_string(v));
    }
    return out;
}

TriMesh tube_surface(const Skeleton& skeleton, const TubeSurfaceOptions& options)
{
    if (skeleton.points.empty()) throw InputError("the skeleton has no nodes");
    for (std::size_t v = 0; v < skeleton.points.size(); ++v) {
        if (!skeleton.points[v].allFinite()) throw InputError("skeleton node " + std::to_string(v) + " is not finite");
    }
    const Skeleton s = with_known_radii(skeleton);
    const std::vector<Segment> segments = segments_of(s);
    const double r_min = *std::min_element(s.radii.begin(), s.radii.end());
    const double r_max = *std::max_element(s.radii.begin(), s.radii.end());
    const double h = options.grid_spacing > 0 ? options.grid_spacing : r_min / options.cells_per_radius;
    const double band = 2 * h + options.blend * r_max;
    if (!(h > 0) || !std::isfinite(h)) throw InputError("the tube surface's grid spacing is not a positive number");
    const std::int64_t n_points = band_points(segments, h, band);
    if (n_points > options.max_grid_points) {
        throw InputError("the tube surface would need " + std::to_string(n_points) + " grid points (radii from " +
                         std::to_string(r_min) + " to " + std::to_string(r_max) + "), more than " +
                         std::to_string(options.max_grid_points));
    }
    const Grid grid = grid_around(segments, h, band + 2 * h);

    const std::unordered_map<std::int64_t, GridSample> samples = sample_band(segments, grid, band);

    std::unordered_map<std::int64_t, GridValue> values;
    values.reserve(samples.size());
    for (const auto& [key, sample] : samples) values.emplace(key, GridValue{sample.combined(options.blend), sample.nearest_radius()});
    std::vector<std::int64_t> near_surface;
    for (const auto& [key, value] : values) {
        if (value.value < 0 && value.value > -3 * h) near_surface.push_back(key);
    }
    std::vector<std::int64_t> cubes;
    for (const std::int64_t key : near_surface) {
        const auto [i, j, k] = grid.index(key);
        for (int c = 0; c < 8; ++c) {
            const std::int64_t ci = i - (c & 1), cj = j - (c >> 1 & 1), ck = k - (c >> 2 & 1);
            if (ci >= 0 && cj >= 0 && ck >= 0 && ci + 1 < grid.n[0] && cj + 1 < grid.n[1] && ck + 1 < grid.n[2]) {
                cubes.push_back(grid.key(ci, cj, ck));
            }
        }
    }
    std::sort(cubes.begin(), cubes.end());
    cubes.erase(std::unique(cubes.begin(), cubes.end()), cubes.end());
    TetrahedraMarcher marcher(grid, values, band);
    for (const std::int64_t key : cubes) {
        const auto [i, j, k] = grid.index(key);
        marcher.cube(i, j, k);
    }
    TriMesh mesh = marcher.take();
    if (options.max_edge_ratio > 0) mesh = coarsened(mesh, marcher.take_radii(), options.max_edge_ratio);
    return options.open_ends ? cut_at_planes(mesh, leaf_planes(s)) : mesh;
}

}  // namespace skelhex
