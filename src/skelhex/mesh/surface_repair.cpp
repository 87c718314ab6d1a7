// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/surface_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

// Hole fairing solves a sparse system with Eigen, which CGAL only uses when told so.
#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <Eigen/Geometry>

#include "skelhex/core/assert.h"
#include "skelhex/core/error.h"

namespace skelhex {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

class UnionFind {
public:
    explicit UnionFind(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

    int find(int i)
    {
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    }

    void join(int a, int b)
    {
        a = find(a);
        b = find(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }

private:
    std::vector<int> parent_;
};

constexpr double max_coordinate = 1e150;

bool is_finite(const Vec3& p)
{
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

Point to_point(const Vec3& p)
{
    return {p.x(), p.y(), p.z()};
}

/// A triangle side, keyed by its sorted end points.
struct Side {
    std::uint64_t key;
    int triangle;
    int corner;  ///< the side goes from corner `corner` to the next one
    bool ascending;
};

/// The corner (3 t + k) of the side's triangle at vertex `v`, one of the side's end points.
int corner_of(const Side& side, int v, const TriMesh& mesh)
{
    const int k = side.corner;
    return 3 * side.triangle + (mesh.triangles[side.triangle][k] == v ? k : (k + 1) % 3);
}

/// Counts what orient_polygon_soup does; CGAL copies the visitor, so the counts live outside.
struct OrientationCounts {
    std::size_t n_nonmanifold_edges = 0;
    std::size_t n_nonmanifold_vertices = 0;
    std::size_t n_reversed = 0;
};

struct OrientationVisitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor {
    OrientationCounts* counts;

    explicit OrientationVisitor(OrientationCounts* c) : counts(c) {}

    void non_manifold_edge(std::size_t, std::size_t, std::size_t) { ++counts->n_nonmanifold_edges; }

    void non_manifold_vertex(std::size_t, std::size_t) { ++counts->n_nonmanifold_vertices; }

    void polygon_orientation_reversed(std::size_t) { ++counts->n_reversed; }
};

std::string counted(std::size_t n, const char* one, const char* many)
{
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

bool is_clean(const SurfaceDefects& d)
{
    return d.n_boundary_edges == 0 && d.n_nonmanifold_edges == 0 && d.n_nonmanifold_vertices == 0 &&
           d.n_components == 1 && d.n_degenerate_triangles == 0 && d.n_misoriented_edges == 0 &&
           d.n_unreferenced_points == 0 && !d.is_inward;
}

std::string describe(const SurfaceDefects& d)
{
    std::string text;
    auto add = [&text](int n, const char* what) {
        if (n == 0) return;
        if (!text.empty()) text += ", ";
        text += std::to_string(n) + " " + what;
    };
    add(d.n_boundary_edges, "boundary edges");
    add(d.n_nonmanifold_edges, "non-manifold edges");
    add(d.n_nonmanifold_vertices, "non-manifold vertices");
    if (d.n_components != 1) add(d.n_components, "components");
    add(d.n_degenerate_triangles, "degenerate triangles");
    add(d.n_misoriented_edges, "misoriented edges");
    add(d.n_unreferenced_points, "unreferenced points");
    if (d.is_inward) add(1, "inward orientation");
    return text;
}

void check_input(const TriMesh& mesh)
{
    if (mesh.triangles.empty()) throw InputError("surface has no triangles");
    const int n = static_cast<int>(mesh.points.size());
    for (int i = 0; i < n; ++i) {
        if (!is_finite(mesh.points[i])) {
            throw InputError("surface point " + std::to_string(i) + " has a non-finite coordinate");
        }
        // Squared distances and the points made to fill holes stay finite below this.
        if (mesh.points[i].cwiseAbs().maxCoeff() > max_coordinate) {
            throw InputError("surface point " + std::to_string(i) +
                             " has a coordinate beyond +-1e150 (its geometry would overflow)");
        }
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int c : mesh.triangles[t]) {
            if (c < 0 || c >= n) {
                throw InputError("surface triangle " + std::to_string(t) + " has point index " +
                                 std::to_string(c) + " out of range (" + std::to_string(n) +
                                 " points)");
            }
        }
    }
}

std::vector<Vec3> loop_points(const Mesh& sm, const std::vector<int>& loop)
{
    std::vector<Vec3> points;
    points.reserve(loop.size());
    for (int v : loop) {
        const Point& p = sm.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(v)));
        points.emplace_back(p.x(), p.y(), p.z());
    }
    return points;
}

/// Fills every hole of `sm`, recording each in `holes` by the indices that the repaired mesh
/// will have (sm holds no garbage, and filling removes nothing).
void fill_holes(Mesh& sm,
                const SurfaceRepairOptions& options,
                std::vector<std::string>& repairs,
                std::vector<FilledHole>& holes)
{
    std::vector<Mesh::Halfedge_index> cycles;
    CGAL::Polygon_mesh_processing::extract_boundary_cycles(sm, std::back_inserter(cycles));
    if (cycles.empty()) return;
    SKH_ASSERT(!sm.has_garbage());
    std::vector<int> sizes;
    std::vector<std::vector<int>> loops;
    for (Mesh::Halfedge_index h : cycles) {
        std::vector<int> loop;
        for (Mesh::Halfedge_index g : CGAL::halfedges_around_face(h, sm))
            loop.push_back(static_cast<int>(sm.target(g).idx()));
        sizes.push_back(static_cast<int>(loop.size()));
        loops.push_back(std::move(loop));
    }
    // Holes filled flat are open ends, not defects: the limits are for the others.
    std::vector<bool> flat(cycles.size(), false);
    int n_flat = 0, n_faired = 0, largest = 0;
    for (std::size_t i = 0; i < cycles.size(); ++i) {
        flat[i] = options.fill_flat && options.fill_flat(loop_points(sm, loops[i]));
        n_flat += flat[i];
        if (flat[i]) continue;
        ++n_faired;
        largest = std::max(largest, sizes[i]);
    }
    if (n_faired > options.max_holes || largest > options.max_hole_edges) {
        throw InputError("surface is not closed: " + std::to_string(n_faired) +
                         " holes, largest has " + std::to_string(largest) +
                         " boundary edges (at most " + std::to_string(options.max_holes) +
                         " holes of up to " + std::to_string(options.max_hole_edges) +
                         " edges are filled)");
    }
    for (std::size_t i = 0; i < cycles.size(); ++i) {
        FilledHole hole;
        hole.loop = loops[i];
        hole.flat = flat[i];
        std::vector<Mesh::Face_index> faces;
        std::vector<Mesh::Vertex_index> vertices;
        if (hole.flat) {
            // Refining inserts points on the triangles of the loop's triangulation only, so a
            // planar loop gives a planar patch.
            CGAL::Polygon_mesh_processing::triangulate_and_refine_hole(
                sm, cycles[i], std::back_inserter(faces), std::back_inserter(vertices));
        } else {
            CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole(
                sm, cycles[i], std::back_inserter(faces), std::back_inserter(vertices));
        }
        for (Mesh::Face_index f : faces) hole.patch.push_back(static_cast<int>(f.idx()));
        holes.push_back(std::move(hole));
    }
    std::sort(sizes.begin(), sizes.end());
    std::string list;
    for (int n : sizes) list += (list.empty() ? "" : ", ") + std::to_string(n);
    repairs.push_back(counted(cycles.size(), "hole", "holes") + " filled (boundary edges: " + list +
                      ")" + (n_flat > 0 ? ", " + std::to_string(n_flat) + " of them flat" : ""));
}

TriMesh to_tri_mesh(Mesh& sm)
{
    sm.collect_garbage();
    TriMesh mesh;
    mesh.points.reserve(sm.number_of_vertices());
    for (Mesh::Vertex_index v : sm.vertices()) {
        const Point& p = sm.point(v);
        mesh.points.emplace_back(p.x(), p.y(), p.z());
    }
    mesh.triangles.reserve(sm.number_of_faces());
    for (Mesh::Face_index f : sm.faces()) {
        std::array<int, 3> t{};
        int k = 0;
        for (Mesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
            if (k < 3) t[k] = static_cast<int>(v.idx());
            ++k;
        }
        SKH_ASSERT(k == 3);
        mesh.triangles.push_back(t);
    }
    return mesh;
}

struct Analysis {
    SurfaceDefects defects;
    std::vector<int> component_sizes;  ///< in triangles, largest first
    double volume = 0;                 ///< enclosed, signed (negative when inward)
    double bbox_diagonal = 0;
};

Analysis analyse(const TriMesh& mesh)
{
    Analysis analysis;
    SurfaceDefects& d = analysis.defects;
    const int n_points = static_cast<int>(mesh.points.size());
    const int n_triangles = static_cast<int>(mesh.triangles.size());

    // Triangles with an index out of range or a repeated corner have no sides.
    std::vector<char> has_sides(n_triangles, 0);
    std::vector<char> referenced(n_points, 0);
    for (int t = 0; t < n_triangles; ++t) {
        const auto& tri = mesh.triangles[t];
        bool in_range = true;
        for (int c : tri) in_range = in_range && c >= 0 && c < n_points;
        if (!in_range) {
            ++d.n_degenerate_triangles;
            continue;
        }
        for (int c : tri) referenced[c] = 1;
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
            ++d.n_degenerate_triangles;
            continue;
        }
        has_sides[t] = 1;
        const Vec3& a = mesh.points[tri[0]];
        const Vec3& b = mesh.points[tri[1]];
        const Vec3& c = mesh.points[tri[2]];
        if (!is_finite(a) || !is_finite(b) || !is_finite(c) ||
            CGAL::collinear(to_point(a), to_point(b), to_point(c))) {
            ++d.n_degenerate_triangles;
        }
    }
    d.n_unreferenced_points = static_cast<int>(std::count(referenced.begin(), referenced.end(), 0));

    // The sides in the order of (key, triangle): bucketed by their lower end point, each
    // bucket filled in triangle order and then sorted, which is far cheaper than one sort.
    std::vector<int> bucket_first(n_points + 1, 0);
    for (int t = 0; t < n_triangles; ++t) {
        if (!has_sides[t]) continue;
        for (int k = 0; k < 3; ++k) {
            ++bucket_first[std::min(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]) + 1];
        }
    }
    for (int v = 0; v < n_points; ++v) bucket_first[v + 1] += bucket_first[v];
    std::vector<Side> sides(bucket_first.back());
    std::vector<int> bucket_end(bucket_first.begin(), bucket_first.end() - 1);
    for (int t = 0; t < n_triangles; ++t) {
        if (!has_sides[t]) continue;
        for (int k = 0; k < 3; ++k) {
            const int u = mesh.triangles[t][k];
            const int v = mesh.triangles[t][(k + 1) % 3];
            const auto lo = static_cast<std::uint64_t>(std::min(u, v));
            const auto hi = static_cast<std::uint64_t>(std::max(u, v));
            sides[bucket_end[lo]++] = {(lo << 32) | hi, t, k, u < v};
        }
    }
    for (int v = 0; v < n_points; ++v) {
        std::sort(sides.begin() + bucket_first[v], sides.begin() + bucket_first[v + 1],
                  [](const Side& a, const Side& b) {
                      return a.key != b.key ? a.key < b.key : a.triangle < b.triangle;
                  });
    }

    // Corners (3 t + k) of one vertex join when their triangles share a side through it; the
    // vertex is manifold when all its corners end up in one fan.
    UnionFind fans(3 * n_triangles);
    UnionFind components(n_triangles);
    UnionFind boundary_loops(n_points);
    std::vector<char> on_boundary(n_points, 0);
    for (std::size_t i = 0; i < sides.size();) {
        std::size_t j = i;
        while (j < sides.size() && sides[j].key == sides[i].key) ++j;
        const int count = static_cast<int>(j - i);
        const int lo = static_cast<int>(sides[i].key >> 32);
        const int hi = static_cast<int>(sides[i].key & 0xffffffffu);
        if (count == 1) {
            ++d.n_boundary_edges;
            boundary_loops.join(lo, hi);
            on_boundary[lo] = on_boundary[hi] = 1;
        } else if (count > 2) {
            ++d.n_nonmanifold_edges;
        } else if (sides[i].ascending == sides[i + 1].ascending) {
            ++d.n_misoriented_edges;
        }
        for (std::size_t k = i + 1; k < j; ++k) {
            components.join(sides[i].triangle, sides[k].triangle);
        }
        // Non-manifold sides join fans too, so that their end points count as non-manifold
        // vertices only when their triangles also fall apart elsewhere.
        for (std::size_t k = i + 1; k < j; ++k) {
            fans.join(corner_of(sides[i], lo, mesh), corner_of(sides[k], lo, mesh));
            fans.join(corner_of(sides[i], hi, mesh), corner_of(sides[k], hi, mesh));
        }
        i = j;
    }

    // A vertex is non-manifold when its corners fall in more than one fan.
    std::vector<int> vertex_fan(n_points, -1);
    std::vector<char> is_split(n_points, 0);
    std::vector<int> component_size(n_triangles, 0);
    for (int t = 0; t < n_triangles; ++t) {
        if (!has_sides[t]) continue;
        ++component_size[components.find(t)];
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.triangles[t][k];
            const int fan = fans.find(3 * t + k);
            if (vertex_fan[v] < 0) vertex_fan[v] = fan;
            if (vertex_fan[v] != fan) is_split[v] = 1;
        }
    }
    d.n_nonmanifold_vertices = static_cast<int>(std::count(is_split.begin(), is_split.end(), 1));
    for (int size : component_size) {
        if (size > 0) analysis.component_sizes.push_back(size);
    }
    std::sort(analysis.component_sizes.rbegin(), analysis.component_sizes.rend());
    d.n_components = static_cast<int>(analysis.component_sizes.size());
    std::vector<int> loop_root;
    for (int v = 0; v < n_points; ++v) {
        if (on_boundary[v]) loop_root.push_back(boundary_loops.find(v));
    }
    std::sort(loop_root.begin(), loop_root.end());
    d.n_holes =
        static_cast<int>(std::unique(loop_root.begin(), loop_root.end()) - loop_root.begin());

    // Divergence theorem, about the bounding-box centre to limit cancellation.
    Vec3 lo = Vec3::Constant(INFINITY);
    Vec3 hi = Vec3::Constant(-INFINITY);
    for (int v = 0; v < n_points; ++v) {
        if (referenced[v] && is_finite(mesh.points[v])) {
            lo = lo.cwiseMin(mesh.points[v]);
            hi = hi.cwiseMax(mesh.points[v]);
        }
    }
    const Vec3 centre = 0.5 * (lo + hi);
    double volume = 0;
    for (int t = 0; t < n_triangles; ++t) {
        if (!has_sides[t]) continue;
        const Vec3 a = mesh.points[mesh.triangles[t][0]] - centre;
        const Vec3 b = mesh.points[mesh.triangles[t][1]] - centre;
        const Vec3 c = mesh.points[mesh.triangles[t][2]] - centre;
        const double v = a.dot(b.cross(c));
        if (std::isfinite(v)) volume += v;
    }
    d.is_inward = volume < 0;
    analysis.volume = volume / 6;
    analysis.bbox_diagonal = (hi - lo).norm();
    return analysis;
}

[[noreturn]] void throw_components(std::size_t n, const std::vector<int>& sizes)
{
    throw InputError("surface has " + std::to_string(n) +
                     " connected components (the largest have " + std::to_string(sizes[0]) +
                     " and " + std::to_string(sizes[1]) +
                     " triangles); one closed surface is needed");
}

/// Splitting non-manifold edges can cut loose fins of a few triangles; those go. Pieces of any
/// size mean the input was several surfaces glued at edges or points, which is rejected.
void remove_cut_off_pieces(Mesh& sm, std::vector<std::string>& repairs)
{
    auto component = sm.add_property_map<Mesh::Face_index, std::size_t>("f:skelhex_cc", 0).first;
    const std::size_t n = CGAL::Polygon_mesh_processing::connected_components(sm, component);
    std::vector<int> sizes(n, 0);
    for (Mesh::Face_index f : sm.faces()) ++sizes[component[f]];
    sm.remove_property_map(component);
    if (n <= 1) return;
    std::sort(sizes.rbegin(), sizes.rend());
    const int n_small = std::max(10, sizes[0] / 1000);
    if (sizes[1] > n_small) throw_components(n, sizes);
    CGAL::Polygon_mesh_processing::keep_largest_connected_components(sm, 1);
    sm.collect_garbage();
    repairs.push_back(
        counted(n - 1, "small piece", "small pieces") + " cut off at non-manifold edges removed (" +
        counted(std::accumulate(sizes.begin() + 1, sizes.end(), 0), "triangle", "triangles") + ")");
}

/// A closed surface that encloses no volume (two triangles back to back, a flattened box) has
/// no inside for a skeleton or a hex.
void check_encloses_volume(const Analysis& a)
{
    if (!(std::abs(a.volume) > 1e-9 * a.bbox_diagonal * a.bbox_diagonal * a.bbox_diagonal)) {
        throw InputError("surface encloses no volume (it is flat); the closed surface of a solid "
                         "is needed");
    }
}

/// Whether nothing is wrong with a surface but, perhaps, its orientation.
bool is_clean_but_for_orientation(SurfaceDefects d)
{
    d.is_inward = false;
    return is_clean(d);
}

/// Turns r's surface outward when `a`, its analysis, finds it inward, and checks that it
/// encloses a volume.
void orient_outward(RepairedSurface& r, const Analysis& a)
{
    if (a.defects.is_inward) {
        for (auto& t : r.mesh.triangles) std::swap(t[1], t[2]);
        r.repairs.push_back("surface was oriented inward; reversed");
    }
    check_encloses_volume(a);
}

/// Points at the same place merged into the first of them, the triangles that leaves with a
/// repeated corner dropped and the points no triangle uses removed, all in input order; the
/// repairs are reported as the polygon-soup path reports them.
RepairedSurface merge_coincident_points(const TriMesh& mesh)
{
    RepairedSurface result;
    const int n_points = static_cast<int>(mesh.points.size());
    std::vector<int> order(n_points);
    std::iota(order.begin(), order.end(), 0);
    auto less = [&mesh](int a, int b) {
        const Vec3& p = mesh.points[a];
        const Vec3& q = mesh.points[b];
        if (p.x() != q.x()) return p.x() < q.x();
        if (p.y() != q.y()) return p.y() < q.y();
        if (p.z() != q.z()) return p.z() < q.z();
        return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    std::vector<int> same(n_points);
    std::iota(same.begin(), same.end(), 0);
    std::size_t n_merged = 0;
    for (int i = 1; i < n_points; ++i) {
        if (mesh.points[order[i]] != mesh.points[order[i - 1]]) continue;
        same[order[i]] = same[order[i - 1]];
        ++n_merged;
    }
    std::vector<int> new_index(n_points, -1);
    std::size_t n_dropped = 0;
    for (const auto& t : mesh.triangles) {
        const std::array<int, 3> c{same[t[0]], same[t[1]], same[t[2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) {
            ++n_dropped;
            continue;
        }
        for (int v : c) new_index[v] = 0;
        result.mesh.triangles.push_back(c);
    }
    std::size_t n_unreferenced = 0;
    for (int v = 0; v < n_points; ++v) {
        if (new_index[v] < 0) {
            n_unreferenced += same[v] == v;
            continue;
        }
        new_index[v] = static_cast<int>(result.mesh.points.size());
        result.mesh.points.push_back(mesh.points[v]);
    }
    for (auto& t : result.mesh.triangles) {
        for (int& c : t) c = new_index[c];
    }
    auto report = [&result](std::size_t n, const char* one, const char* many, const char* what) {
        if (n > 0) result.repairs.push_back(counted(n, one, many) + " " + what);
    };
    report(n_merged, "duplicate point", "duplicate points", "merged");
    report(n_unreferenced, "unreferenced point", "unreferenced points", "removed");
    report(n_dropped, "degenerate triangle", "degenerate triangles", "removed");
    return result;
}

}  // namespace

SurfaceDefects inspect_surface(const TriMesh& mesh)
{
    return analyse(mesh).defects;
}

RepairedSurface repair_surface(const TriMesh& mesh, const SurfaceRepairOptions& options)
{
    check_input(mesh);
    RepairedSurface result;
    const Analysis analysis = analyse(mesh);
    result.defects = analysis.defects;
    const SurfaceDefects& d = result.defects;
    if (is_clean_but_for_orientation(d)) {
        result.mesh = mesh;
        orient_outward(result, analysis);
        return result;
    }
    // A few points at the same place, and the triangles squeezed flat between them, are the
    // commonest defect: merged and dropped directly when that leaves a clean surface. The
    // polygon-soup path below gives the same surface (star6.obj), 4 to 6 times slower.
    const bool only_flat_or_unused = d.n_boundary_edges == 0 && d.n_nonmanifold_edges == 0 &&
                                     d.n_nonmanifold_vertices == 0 && d.n_components == 1 &&
                                     d.n_misoriented_edges == 0;
    if (only_flat_or_unused) {
        RepairedSurface merged = merge_coincident_points(mesh);
        const Analysis after = analyse(merged.mesh);
        if (is_clean_but_for_orientation(after.defects)) {
            orient_outward(merged, after);
            merged.defects = d;
            return merged;
        }
    }
    if (d.n_nonmanifold_edges > options.max_nonmanifold_edges) {
        throw InputError("surface has " + std::to_string(d.n_nonmanifold_edges) +
                         " non-manifold edges (at most " +
                         std::to_string(options.max_nonmanifold_edges) + " are repaired)");
    }
    if (d.n_components > 1) throw_components(d.n_components, analysis.component_sizes);
    std::vector<std::string>& repairs = result.repairs;
    auto report = [&repairs](std::size_t n, const char* one, const char* many, const char* what) {
        if (n > 0) repairs.push_back(counted(n, one, many) + " " + what);
    };

    std::vector<Point> points;
    points.reserve(mesh.points.size());
    for (const Vec3& p : mesh.points) points.push_back(to_point(p));
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    }

    // Corners at the same place become one point, so triangles squeezed between them show a
    // repeated corner and go.
    report(PMP::merge_duplicate_points_in_polygon_soup(points, polygons), "duplicate point",
           "duplicate points", "merged");
    const std::size_t n_before = polygons.size();
    polygons.erase(std::remove_if(polygons.begin(), polygons.end(),
                                  [](const std::vector<std::size_t>& t) {
                                      return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
                                  }),
                   polygons.end());
    const std::size_t n_repeated = n_before - polygons.size();
    // A triangle listed twice is a zero-volume fin; dropping every copy leaves at worst a
    // small hole, which is filled below.
    report(PMP::merge_duplicate_polygons_in_polygon_soup(
               points, polygons, CGAL::parameters::erase_all_duplicates(true)),
           "duplicated triangle", "duplicated triangles", "removed (all copies)");
    report(PMP::remove_isolated_points_in_polygon_soup(points, polygons), "unreferenced point",
           "unreferenced points", "removed");
    if (polygons.empty()) throw InputError("surface has no non-degenerate triangle");

    OrientationCounts counts;
    PMP::orient_polygon_soup(points, polygons,
                             CGAL::parameters::visitor(OrientationVisitor(&counts)));
    if (d.n_nonmanifold_edges > 0 && d.n_nonmanifold_vertices > 0) {
        repairs.push_back(
            counted(d.n_nonmanifold_edges, "non-manifold edge", "non-manifold edges") + " and " +
            counted(d.n_nonmanifold_vertices, "non-manifold vertex", "non-manifold vertices") +
            " split apart");
    } else {
        report(d.n_nonmanifold_edges, "non-manifold edge", "non-manifold edges", "split apart");
        report(d.n_nonmanifold_vertices, "non-manifold vertex", "non-manifold vertices",
               "split apart");
    }
    report(counts.n_reversed, "triangle", "triangles",
           "reversed to make the orientation consistent");

    Mesh sm;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
    // Stitching also rejoins what the split of non-manifold edges cut open.
    const std::size_t n_stitched = PMP::stitch_borders(sm);
    if (d.n_boundary_edges > 0) {
        report(n_stitched, "pair of boundary edges", "pairs of boundary edges", "stitched");
    }
    report(PMP::duplicate_non_manifold_vertices(sm), "non-manifold vertex", "non-manifold vertices",
           "duplicated");
    const std::size_t n_faces = sm.number_of_faces();
    PMP::remove_degenerate_faces(sm);
    sm.collect_garbage();
    report(n_repeated + n_faces - sm.number_of_faces(), "degenerate triangle",
           "degenerate triangles", "removed");
    if (sm.is_empty()) throw InputError("surface has no non-degenerate triangle");

    remove_cut_off_pieces(sm, repairs);
    fill_holes(sm, options, repairs, result.holes);
    if (!CGAL::is_closed(sm)) throw InputError("surface repair failed: a hole could not be filled");
    if (!PMP::is_outward_oriented(sm)) {
        PMP::reverse_face_orientations(sm);
        repairs.push_back("surface was oriented inward; reversed");
    }

    result.mesh = to_tri_mesh(sm);
    const Analysis after = analyse(result.mesh);
    if (!is_clean(after.defects))
        throw InputError("surface repair failed: " + describe(after.defects));
    check_encloses_volume(after);
    return result;
}

}  // namespace skelhex
