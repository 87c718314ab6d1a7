// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/extract_skeleton.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>
#include <utility>

#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/core/timer.h"
#include "skelhex/mesh/skeleton_arcs.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/stages/clean_flow_graph.h"
#include "skelhex/stages/warranted_branches.h"

namespace skelhex {
namespace {

/// The kernel of the flow: Simple_cartesian under a name of our own, so that the flow's mesh
/// types are ours and its edges can be given the deterministic order below.
struct FlowKernel : CGAL::Simple_cartesian<double> {};

using Point3 = FlowKernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using Solver = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>;
using Flow =
    CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh, FlowKernel, CGAL::Default, Solver>;
using MesoSkeleton = Flow::Meso_skeleton;
using MesoEdge = boost::graph_traits<MesoSkeleton>::edge_descriptor;

/// Sets the id of every halfedge of the flow's mesh to its position in the mesh's list, which
/// the flow's weights assume and which the edge order below uses.
void renumber_halfedges(const Flow& flow)
{
    // The flow owns its mesh as a non-const member; ids are bookkeeping, not geometry.
    auto& mesh = const_cast<MesoSkeleton&>(flow.meso_skeleton());
    std::size_t id = 0;
    for (auto h : halfedges(mesh)) h->id() = id++;
}

}  // namespace
}  // namespace skelhex

/// CGAL's flow keeps the short edges to collapse in a std::set ordered by halfedge address, so
/// that the skeleton depends on where the allocator put the mesh: different from call to call.
/// Order them as CGAL does (an edge equals itself whichever halfedge holds it) but by halfedge
/// id instead of address: ids are renumbered before every collapse pass and collapses create no
/// halfedge, so the order depends only on the input.
template <>
struct std::less<skelhex::MesoEdge> {
    bool operator()(const skelhex::MesoEdge& a, const skelhex::MesoEdge& b) const
    {
        if (a == b) return false;
        return a.halfedge()->id() < b.halfedge()->id();
    }
};

namespace skelhex {
namespace {

// ---------------------------------------------------------------------------------------------
// Input check

/// The surface with unreferenced points dropped, and its genus.
struct CheckedSurface {
    TriMesh mesh;
    int genus = 0;
};

/// Checks that every edge has exactly two triangles of opposite winding and that the triangles
/// around every point form one fan; computes the genus from V - E + F = 2 (C - g).
CheckedSurface check_closed_manifold(const TriMesh& surface)
{
    if (surface.triangles.empty()) throw InputError("surface has no triangle");
    const int n_points = static_cast<int>(surface.points.size());
    std::vector<int> new_index(surface.points.size(), no_index);
    CheckedSurface checked;
    for (size_t t = 0; t < surface.triangles.size(); ++t) {
        const auto& tri = surface.triangles[t];
        for (int c : tri) {
            if (c < 0 || c >= n_points)
                throw InputError("triangle " + std::to_string(t) + " refers to point " +
                                 std::to_string(c) + ", which does not exist");
            if (!surface.points[c].allFinite())
                throw InputError("point " + std::to_string(c) + " is not finite");
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
            throw InputError("triangle " + std::to_string(t) + " repeats a corner");
        std::array<int, 3> renumbered{};
        for (int k = 0; k < 3; ++k) {
            int& index = new_index[tri[k]];
            if (index == no_index) {
                index = static_cast<int>(checked.mesh.points.size());
                checked.mesh.points.push_back(surface.points[tri[k]]);
            }
            renumbered[k] = index;
        }
        checked.mesh.triangles.push_back(renumbered);
    }

    // Directed edges: (a, b) -> triangle; each must appear once, with its opposite.
    const auto& triangles = checked.mesh.triangles;
    const int n = static_cast<int>(checked.mesh.points.size());
    std::vector<std::vector<std::pair<int, int>>> outgoing(n);  // a -> (b, triangle)
    for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
        for (int k = 0; k < 3; ++k)
            outgoing[triangles[t][k]].push_back({triangles[t][(k + 1) % 3], t});
    for (int a = 0; a < n; ++a) {
        auto& out = outgoing[a];
        std::sort(out.begin(), out.end());
        for (size_t k = 1; k < out.size(); ++k)
            if (out[k].first == out[k - 1].first)
                throw InputError("surface is not manifold: edge of triangles " +
                                 std::to_string(out[k - 1].second) + " and " +
                                 std::to_string(out[k].second) + " has the same winding twice");
    }
    auto has_edge = [&](int a, int b) {
        const auto& out = outgoing[a];
        const auto it = std::lower_bound(out.begin(), out.end(), std::pair<int, int>{b, -1});
        return it != out.end() && it->first == b;
    };
    long long n_directed = 0;
    for (int a = 0; a < n; ++a)
        for (const auto& [b, t] : outgoing[a]) {
            ++n_directed;
            if (!has_edge(b, a))
                throw InputError("surface is not closed: triangle " + std::to_string(t) +
                                 " has an edge on no other triangle (or of the same winding)");
        }

    // One fan per point: in triangle (a, b, c), the next outgoing edge around a after (a, b)
    // is (a, c); following that from any edge must visit all of a's edges.
    for (int a = 0; a < n; ++a) {
        const auto& out = outgoing[a];
        std::vector<int> next(out.size());
        for (size_t k = 0; k < out.size(); ++k) {
            const auto& tri = triangles[out[k].second];
            const int corner = tri[0] == a ? 0 : tri[1] == a ? 1 : 2;
            const int c = tri[(corner + 2) % 3];
            next[k] = static_cast<int>(
                std::lower_bound(out.begin(), out.end(), std::pair<int, int>{c, -1}) - out.begin());
        }
        size_t length = 0;
        int k = 0;
        do {
            k = next[k];
            ++length;
        } while (k != 0 && length <= out.size());
        if (length != out.size())
            throw InputError("surface is not manifold at point " + std::to_string(a) +
                             ": its triangles form several fans");
    }

    // Components through shared edges.
    std::vector<int> parent(triangles.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    int n_components = static_cast<int>(triangles.size());
    for (int a = 0; a < n; ++a)
        for (size_t k = 1; k < outgoing[a].size(); ++k) {
            const int r0 = find(outgoing[a][0].second), r1 = find(outgoing[a][k].second);
            if (r0 != r1) {
                parent[r0] = r1;
                --n_components;
            }
        }
    const long long euler = n - n_directed / 2 + static_cast<long long>(triangles.size());
    checked.genus = static_cast<int>((2LL * n_components - euler) / 2);
    return checked;
}

// ---------------------------------------------------------------------------------------------
// Decimation and flow

SurfaceMesh to_surface_mesh(const TriMesh& mesh)
{
    SurfaceMesh out;
    out.reserve(mesh.points.size(), mesh.points.size() + mesh.triangles.size(),
                mesh.triangles.size());
    std::vector<SurfaceMesh::Vertex_index> vertex;
    vertex.reserve(mesh.points.size());
    for (const Vec3& p : mesh.points) vertex.push_back(out.add_vertex(Point3(p.x(), p.y(), p.z())));
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        if (out.add_face(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]]) ==
            SurfaceMesh::null_face())
            throw InputError("surface is not manifold at triangle " + std::to_string(t));
    }
    return out;
}

/// The raw skeleton of the flow: nodes and edges, without radii.
Skeleton run_flow(const SurfaceMesh& mesh,
                  const ExtractSkeletonOptions& options,
                  ExtractSkeletonStats& stats)
{
    Flow flow(mesh);
    flow.set_quality_speed_tradeoff(options.quality_speed_tradeoff);
    flow.set_is_medially_centered(options.medially_centered_speed_tradeoff > 0);
    if (options.medially_centered_speed_tradeoff > 0)
        flow.set_medially_centered_speed_tradeoff(options.medially_centered_speed_tradeoff);

    // CGAL's contract_until_convergence(), with the iterations counted.
    const double original_area = CGAL::Polygon_mesh_processing::area(mesh);
    double last_area = 0;
    for (int iteration = 1;; ++iteration) {
        renumber_halfedges(flow);
        flow.contract_geometry();
        flow.collapse_edges();
        flow.split_faces();
        flow.detect_degeneracies();
        stats.n_iterations = iteration;
        const double area = CGAL::Polygon_mesh_processing::area(flow.meso_skeleton());
        if (!std::isfinite(area)) throw InputError("mean curvature flow diverged");
        if (std::abs(last_area - area) < options.area_variation_factor * original_area) break;
        if (iteration >= options.max_iterations) break;
        last_area = area;
    }
    Flow::Skeleton graph;
    renumber_halfedges(flow);
    flow.convert_to_skeleton(graph);

    Skeleton skeleton;
    const auto n = boost::num_vertices(graph);
    for (std::size_t v = 0; v < n; ++v) {
        const Point3& p = graph[v].point;
        const Vec3 q(p.x(), p.y(), p.z());
        if (!q.allFinite()) throw InputError("mean curvature flow gave a non-finite node");
        skeleton.points.push_back(q);
    }
    for (const auto& e : CGAL::make_range(boost::edges(graph))) {
        const int a = static_cast<int>(boost::source(e, graph));
        const int b = static_cast<int>(boost::target(e, graph));
        if (a != b) skeleton.edges.push_back({std::min(a, b), std::max(a, b)});
    }
    std::sort(skeleton.edges.begin(), skeleton.edges.end());
    skeleton.edges.erase(std::unique(skeleton.edges.begin(), skeleton.edges.end()),
                         skeleton.edges.end());
    return skeleton;
}

/// Rounds of Laplacian smoothing of the nodes of valence 2, each moving half-way to the
/// midpoint of its two neighbours; their radii are measured again. The flow's path can zigzag
/// at a thin bend, out of the surface and back, where recentring steps along the zigzag.
void smooth_paths(Skeleton& s, const SurfaceIndex& index, int rounds)
{
    if (rounds <= 0) return;
    const auto adjacency = skeleton_adjacency(s);
    for (int round = 0; round < rounds; ++round) {
        std::vector<Vec3> moved = s.points;
        for (size_t v = 0; v < s.points.size(); ++v) {
            if (adjacency[v].size() != 2) continue;
            const Vec3 mid = 0.5 * (s.points[adjacency[v][0]] + s.points[adjacency[v][1]]);
            moved[v] = s.points[v] + 0.5 * (mid - s.points[v]);
        }
        s.points = std::move(moved);
    }
    for (size_t v = 0; v < s.points.size(); ++v) {
        if (adjacency[v].size() == 2) s.radii[v] = index.distance(s.points[v]);
    }
}

/// Moves every node of valence 2, within the plane normal to the skeleton there, towards the
/// centre of its largest inscribed disc: steps away from the closest surface point, shrinking
/// geometrically, kept when the distance to the surface grew. The flow cuts the inside of bends
/// and lags in thin parts; this puts such nodes back on the medial ridge.
int recenter_nodes(Skeleton& s, const SurfaceIndex& index)
{
    const auto adjacency = skeleton_adjacency(s);
    std::vector<Vec3> moved = s.points;
    std::vector<double> radii = s.radii;
    std::vector<char> is_moved(s.points.size(), 0);
    // Each node on its own, in parallel; each query hinted by the one before it, which only
    // makes it faster (deep inside the shape a query visits much of the tree).
    parallel_for(s.points.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            if (adjacency[v].size() != 2) continue;
            const Vec3 tangent = s.points[adjacency[v][1]] - s.points[adjacency[v][0]];
            if (tangent.norm() <= 0) continue;
            const Vec3 t = tangent.normalized();
            const Vec3 start = s.points[v];
            SurfacePoint foot = index.closest_point(start);
            const double r0 = (foot.point - start).norm();
            Vec3 p = start;
            double step = 0.3 * r0;  // at most r0 in all
            for (int k = 0; k < 12; ++k, step *= 0.7) {
                foot = index.closest_point(p, foot.triangle);
                Vec3 away = p - foot.point;
                away -= away.dot(t) * t;
                if (away.norm() < 1e-12 * (1 + r0)) break;
                p += step * away.normalized();
            }
            const double r = (index.closest_point(p, foot.triangle).point - p).norm();
            if (r > r0) {
                moved[v] = p;
                radii[v] = r;
                is_moved[v] = 1;
            }
        }
    });
    s.points = std::move(moved);
    s.radii = std::move(radii);
    return static_cast<int>(std::count(is_moved.begin(), is_moved.end(), 1));
}

/// A straight line fitted to the stretch of an arc that leaves a junction j between arc
/// lengths 1.5 r_j and 3 r_j (short of the zone of the arc's other end), where the flow's
/// skeleton is accurate; and the nodes before that stretch, which the flow bends.
struct LeavingLine {
    Vec3 centre;
    Vec3 direction;
    std::vector<int> bent;  ///< inner nodes between the junction and the stretch
    int first_kept = no_index;
};

std::optional<LeavingLine> fit_leaving_line(const Skeleton& s,
                                            const std::vector<int>& valence,
                                            const std::vector<double>& scale,
                                            const std::vector<int>& path)
{
    const int j = path.front(), e = path.back();
    const double r = scale[j];
    std::vector<double> at(path.size(), 0);
    for (size_t k = 1; k < path.size(); ++k)
        at[k] = at[k - 1] + (s.points[path[k]] - s.points[path[k - 1]]).norm();
    const double end_zone = valence[e] >= 3 ? 1.5 * scale[e] : 0.5 * r;
    const double lo = 1.5 * r, hi = std::min(3.0 * r, at.back() - end_zone);
    if (hi - lo < 0.5 * r) return std::nullopt;
    std::vector<Vec3> stretch;
    LeavingLine line;
    for (size_t k = 1; k < path.size(); ++k) {
        if (at[k] < lo) continue;
        if (at[k] > hi) break;
        if (line.first_kept == no_index) line.first_kept = path[k];
        stretch.push_back(s.points[path[k]]);
    }
    if (stretch.size() < 3) return std::nullopt;
    for (size_t k = 1; k < path.size() && path[k] != line.first_kept; ++k)
        line.bent.push_back(path[k]);

    line.centre = Vec3::Zero();
    for (const Vec3& p : stretch) line.centre += p;
    line.centre /= static_cast<double>(stretch.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Vec3& p : stretch) covariance += (p - line.centre) * (p - line.centre).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    line.direction = eigen.eigenvectors().col(2);
    if (line.direction.dot(stretch.back() - stretch.front()) < 0) line.direction = -line.direction;
    for (const Vec3& p : stretch) {
        const Vec3 offset = p - line.centre;
        if ((offset - offset.dot(line.direction) * line.direction).norm() > 0.1 * r)
            return std::nullopt;  // not straight
    }
    return line;
}

/// Moves every junction whose arcs all have a straight stretch to the point nearest to their
/// lines, when the lines nearly meet there, and drops the nodes bent by the flow between the
/// junction and those stretches. The flow pulls a junction of tubes that meet at an angle
/// towards the fork by about its radius; straight arcs show where it belongs. Returns the
/// number of junctions moved.
int recenter_junctions(Skeleton& s, const SurfaceIndex& index)
{
    const auto valence = skeleton_valences(s);
    const auto arcs = skeleton_arcs(s);
    const auto scale = node_scales(s);
    Skeleton out = s;
    std::vector<bool> remove(s.points.size(), false);
    int n_moved = 0;
    for (int j = 0; j < static_cast<int>(s.points.size()); ++j) {
        if (valence[j] < 3) continue;
        const double r = scale[j];
        const auto paths = arcs_leaving(arcs, j);
        std::vector<LeavingLine> lines;
        for (const auto& path : paths) {
            if (path.back() == j) break;  // a cycle arc: leave the junction alone
            auto line = fit_leaving_line(s, valence, scale, path);
            if (!line) break;
            lines.push_back(std::move(*line));
        }
        if (lines.size() != paths.size()) continue;

        Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
        Vec3 rhs = Vec3::Zero();
        for (const auto& line : lines) {
            const Eigen::Matrix3d projector =
                Eigen::Matrix3d::Identity() - line.direction * line.direction.transpose();
            m += projector;
            rhs += projector * line.centre;
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
        if (eigen.eigenvalues()(0) < 0.1) continue;  // (nearly) parallel lines
        const Vec3 x = m.ldlt().solve(rhs);
        bool meet = true;
        for (const auto& line : lines) {
            const Vec3 offset = line.centre - x;
            const double along = offset.dot(line.direction);
            meet = meet && along > 0 && (offset - along * line.direction).norm() < 0.25 * r;
        }
        if (!meet || (x - s.points[j]).norm() > 2 * r || !index.contains(x)) continue;
        // The flow pulls a junction into the fork, where the inscribed ball is smaller: the
        // right place has a larger one.
        const double radius = index.distance(x);
        if (radius < s.radii[j]) continue;

        out.points[j] = x;
        out.radii[j] = radius;
        for (const auto& line : lines) {
            for (int v : line.bent) remove[v] = true;
            out.edges.push_back({std::min(j, line.first_kept), std::max(j, line.first_kept)});
        }
        ++n_moved;
    }
    if (n_moved > 0) s = compact(out, remove, {});
    return n_moved;
}

/// Splits every edge longer than max_spacing times the smaller end radius; every cycle arc
/// keeps at least two inner nodes so that no two edges join the same pair.
Skeleton densify(const Skeleton& s, const SurfaceIndex& index, double max_spacing)
{
    Skeleton out;
    out.points = s.points;
    out.radii = s.radii;
    for (const auto& [a, b] : s.edges) {
        const double length = (s.points[a] - s.points[b]).norm();
        const double r = std::max(std::min(s.radii[a], s.radii[b]), 1e-300);
        const double pieces = std::ceil(length / (max_spacing * r));
        const int n_pieces = static_cast<int>(std::clamp(pieces, 1.0, 1e6));
        int previous = a;
        for (int k = 1; k < n_pieces; ++k) {
            const double t = static_cast<double>(k) / n_pieces;
            const Vec3 p = (1 - t) * s.points[a] + t * s.points[b];
            const int v = static_cast<int>(out.points.size());
            out.points.push_back(p);
            out.radii.push_back(index.distance(p));
            out.edges.push_back({previous, v});
            previous = v;
        }
        out.edges.push_back({previous, b});
    }
    // A cycle of fewer than three nodes, or parallel arcs without inner nodes, cannot happen
    // after the splitting above unless an arc is far shorter than its radius; split once more.
    std::map<std::array<int, 2>, int> seen;
    std::vector<std::array<int, 2>> edges;
    for (auto [a, b] : out.edges) {
        if (a > b) std::swap(a, b);
        if (seen[{a, b}]++ == 0) {
            edges.push_back({a, b});
            continue;
        }
        const Vec3 p = 0.5 * (out.points[a] + out.points[b]);
        const int v = static_cast<int>(out.points.size());
        out.points.push_back(p);
        out.radii.push_back(index.distance(p));
        edges.push_back({a, v});
        edges.push_back({v, b});
    }
    out.edges = std::move(edges);
    return out;
}

/// The steps after the clean-up: path smoothing, recentring, densifying.
Skeleton refine(Skeleton s,
                const SurfaceIndex& index,
                const ExtractSkeletonOptions& options,
                ExtractSkeletonStats& stats)
{
    smooth_paths(s, index, options.path_smoothing_rounds);
    if (options.recenter_nodes) stats.n_nodes_recentred = recenter_nodes(s, index);
    if (options.recenter_junctions) stats.n_junctions_recentred = recenter_junctions(s, index);
    return densify(s, index, options.max_spacing);
}

/// How many triangles the flow gets (ExtractSkeletonOptions::max_triangles).
std::size_t flow_triangle_budget(double warranted, const ExtractSkeletonOptions& options)
{
    const double wanted = std::max(static_cast<double>(options.max_triangles),
                                   options.triangles_per_warranted_branch * warranted);
    const double budget = std::min(wanted, static_cast<double>(options.max_flow_triangles));
    return static_cast<std::size_t>(std::max(budget, 4.0));
}

/// extract_skeleton on a checked surface, `index` being of its triangles in their order.
ExtractedSkeleton extract_checked(const CheckedSurface& checked,
                                  const SurfaceIndex& index,
                                  const ExtractSkeletonOptions& options,
                                  const Timer& timer)
{
    ExtractedSkeleton result;
    ExtractSkeletonStats& stats = result.stats;
    stats.genus = checked.genus;
    stats.warranted_branches = warranted_branches(checked.mesh, index).count;

    Skeleton s;
    try {
        const Timer decimation_timer;
        SurfaceMesh mesh = to_surface_mesh(checked.mesh);
        const auto n_faces = flow_triangle_budget(stats.warranted_branches, options);
        if (mesh.number_of_faces() > n_faces) {
            namespace SMS = CGAL::Surface_mesh_simplification;
            SMS::Count_stop_predicate<SurfaceMesh> stop(n_faces * 3 / 2);
            // Shortest edge first, collapsed to its midpoint: 3.5 times faster than CGAL's
            // default (Lindstrom-Turk) on torus.obj (0.15 against 0.54 s) and as good a
            // start for the flow, which remeshes as it contracts (bench/README.md, design notes).
            SMS::edge_collapse(mesh, stop,
                               CGAL::parameters::get_cost(SMS::Edge_length_cost<SurfaceMesh>())
                                   .get_placement(SMS::Midpoint_placement<SurfaceMesh>()));
            mesh.collect_garbage();
        }
        stats.n_triangles_used = static_cast<int>(mesh.number_of_faces());
        stats.seconds_decimation = decimation_timer.seconds();

        const Timer flow_timer;
        s = run_flow(mesh, options, stats);
        stats.seconds_flow = flow_timer.seconds();
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(std::string("skeleton extraction failed: ") + e.what());
    }
    stats.n_flow_nodes = static_cast<int>(s.points.size());
    if (s.points.empty()) throw InputError("mean curvature flow gave an empty skeleton");

    s.radii.resize(s.points.size());
    for (size_t v = 0; v < s.points.size(); ++v) s.radii[v] = index.distance(s.points[v]);
    s = largest_component(s);

    s = clean_flow_graph(std::move(s), index, checked.genus,
                         options.warranted_arc_factor * stats.warranted_branches, options, stats);
    result.cleaned = s;
    s = refine(std::move(s), index, options, stats);

    const auto valence = skeleton_valences(s);
    stats.n_nodes = static_cast<int>(s.points.size());
    stats.n_leaves = static_cast<int>(std::count(valence.begin(), valence.end(), 1));
    stats.n_junctions = static_cast<int>(
        std::count_if(valence.begin(), valence.end(), [](int d) { return d >= 3; }));
    stats.n_cycles = skeleton_cycles(s);
    result.skeleton = std::move(s);
    stats.seconds = timer.seconds();
    return result;
}

}  // namespace

ExtractedSkeleton extract_skeleton(const TriMesh& surface, const ExtractSkeletonOptions& options)
{
    const Timer timer;
    const CheckedSurface checked = check_closed_manifold(surface);
    return extract_checked(checked, SurfaceIndex(checked.mesh), options, timer);
}

ExtractedSkeleton extract_skeleton(const TriMesh& surface,
                                   const SurfaceIndex& index,
                                   const ExtractSkeletonOptions& options)
{
    const Timer timer;
    // Renumbering the points keeps the triangles and their order, so `index` answers for
    // the checked surface too.
    return extract_checked(check_closed_manifold(surface), index, options, timer);
}

Skeleton refine_extracted_skeleton(const Skeleton& cleaned,
                                   const SurfaceIndex& index,
                                   const ExtractSkeletonOptions& options)
{
    ExtractSkeletonStats unused;
    return refine(cleaned, index, options, unused);
}

}  // namespace skelhex
