// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/surface_index.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/internal/Side_of_triangle_mesh/Point_inside_vertical_ray_cast.h>
#include <Eigen/Geometry>

#include "skelhex/core/assert.h"
#include "skelhex/core/error.h"
#include "skelhex/mesh/triangle_bvh.h"

namespace skelhex {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point to_point(const Vec3& p)
{
    return {p.x(), p.y(), p.z()};
}

Vec3 to_vec(const Point& p)
{
    return {p.x(), p.y(), p.z()};
}

}  // namespace

struct SurfaceIndex::Impl {
    std::vector<Triangle> triangles;  ///< the non-degenerate triangles, which the tree holds
    std::vector<int> triangle_id;     ///< index in the input mesh of each of `triangles`
    std::vector<Vec3> normals;        ///< one per input triangle; zero when degenerate
    Tree tree;                        ///< for contains and first_hit
    TriangleBvh bvh;                  ///< for closest points: faster than the tree at those
    double diagonal = 0;

    int id(TriangleIterator it) const { return triangle_id[it - triangles.begin()]; }
};

SurfaceIndex::SurfaceIndex(const TriMesh& mesh) : impl_(std::make_unique<Impl>())
{
    const int n = static_cast<int>(mesh.points.size());
    for (int i = 0; i < n; ++i) {
        const Vec3& p = mesh.points[i];
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
            throw InputError("surface point " + std::to_string(i) + " has a non-finite coordinate");
        }
    }
    Vec3 lo = Vec3::Constant(INFINITY);
    Vec3 hi = Vec3::Constant(-INFINITY);
    impl_->normals.reserve(mesh.triangles.size());
    impl_->triangles.reserve(mesh.triangles.size());
    std::vector<BvhTriangle> bvh_triangles;
    bvh_triangles.reserve(mesh.triangles.size());
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
        for (int c : mesh.triangles[t]) {
            if (c < 0 || c >= n) {
                throw InputError("surface triangle " + std::to_string(t) + " has point index " +
                                 std::to_string(c) + " out of range (" + std::to_string(n) +
                                 " points)");
            }
        }
        const Vec3& a = mesh.points[mesh.triangles[t][0]];
        const Vec3& b = mesh.points[mesh.triangles[t][1]];
        const Vec3& c = mesh.points[mesh.triangles[t][2]];
        const Vec3 normal = (b - a).cross(c - a);
        impl_->normals.push_back(normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::Zero());
        Triangle triangle(to_point(a), to_point(b), to_point(c));
        // Zero-area triangles add nothing to a closed surface and upset distance queries.
        if (triangle.is_degenerate()) continue;
        impl_->triangles.push_back(triangle);
        impl_->triangle_id.push_back(t);
        bvh_triangles.push_back({{a, b, c}, t});
        for (const Vec3* p : {&a, &b, &c}) {
            lo = lo.cwiseMin(*p);
            hi = hi.cwiseMax(*p);
        }
    }
    if (impl_->triangles.empty()) throw InputError("surface has no non-degenerate triangle");
    impl_->diagonal = (hi - lo).norm();
    // CGAL builds the tree on the first query that needs it (once, under a lock): an index
    // asked only for closest points never does.
    impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
    impl_->bvh = TriangleBvh(std::move(bvh_triangles));
}

SurfaceIndex::~SurfaceIndex() = default;
SurfaceIndex::SurfaceIndex(SurfaceIndex&&) noexcept = default;
SurfaceIndex& SurfaceIndex::operator=(SurfaceIndex&&) noexcept = default;

SurfacePoint SurfaceIndex::closest_point(const Vec3& p, int hint) const
{
    const BvhHit hit = impl_->bvh.closest(p, hint);
    return {hit.point, hit.id};
}

double SurfaceIndex::distance(const Vec3& p) const
{
    return std::sqrt(impl_->bvh.closest(p).squared_distance);
}

bool SurfaceIndex::contains(const Vec3& p) const
{
    // CGAL's Side_of_triangle_mesh test on our own tree: exact predicates, and a retry with
    // random rays when a ray grazes an edge or a vertex.
    const CGAL::internal::Point_inside_vertical_ray_cast<Kernel, Tree> side;
    return side(to_point(p), impl_->tree) == CGAL::ON_BOUNDED_SIDE;
}

std::optional<SurfacePoint> SurfaceIndex::first_hit(const Vec3& origin, const Vec3& dir) const
{
    if (!(dir.norm() > 0) || !std::isfinite(dir.norm())) return std::nullopt;
    const Point source = to_point(origin);
    const Kernel::Ray_3 ray(source, Kernel::Vector_3(dir.x(), dir.y(), dir.z()));
    // Hits at the origin itself (t = 0, a ray leaving the surface) do not count.
    const double tolerance = 1e-12 * impl_->diagonal;
    const double tolerance2 = tolerance * tolerance;
    auto at_origin = [&](TriangleIterator it) {
        return CGAL::squared_distance(source, *it) <= tolerance2;
    };
    const auto hit = impl_->tree.first_intersection(ray, at_origin);
    if (!hit) return std::nullopt;
    SurfacePoint result;
    result.triangle = impl_->id(hit->second);
    if (const Point* p = boost::get<Point>(&hit->first)) {
        result.point = to_vec(*p);
    } else if (const auto* s = boost::get<Kernel::Segment_3>(&hit->first)) {
        // The ray runs in the triangle's plane; it enters at the segment end nearer the origin.
        const bool source_first = CGAL::squared_distance(source, s->source()) <=
                                  CGAL::squared_distance(source, s->target());
        result.point = to_vec(source_first ? s->source() : s->target());
    }
    return result;
}

Vec3 SurfaceIndex::triangle_normal(int triangle) const
{
    SKH_ASSERT(triangle >= 0 && triangle < static_cast<int>(impl_->normals.size()));
    return impl_->normals[triangle];
}

double SurfaceIndex::bbox_diagonal() const
{
    return impl_->diagonal;
}

}  // namespace skelhex
