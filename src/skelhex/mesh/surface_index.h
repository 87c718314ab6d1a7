// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <optional>

#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

/// A point on the surface and the triangle it lies on.
struct SurfacePoint {
    Vec3 point;
    int triangle = no_index;
};

/// Spatial queries on a closed triangle surface: closest points on our own TriangleBvh, which is
/// faster at them, and inside tests and ray hits on CGAL's AABB tree (built on the first such
/// query, so an index used only for closest points never builds it). The only place that
/// includes CGAL's AABB tree; both are hidden behind a pimpl. Thread-safe for concurrent queries.
class SurfaceIndex {
public:
    explicit SurfaceIndex(const TriMesh& mesh);
    ~SurfaceIndex();
    SurfaceIndex(SurfaceIndex&&) noexcept;
    SurfaceIndex& operator=(SurfaceIndex&&) noexcept;

    /// The closest point of the surface to p. `hint`: a triangle likely near the answer, which
    /// makes the query faster and does not change its answer (see TriangleBvh::closest).
    SurfacePoint closest_point(const Vec3& p, int hint = no_index) const;

    /// Distance from p to the surface.
    double distance(const Vec3& p) const;

    /// True when p is strictly inside the closed surface (exact predicates: a point on the
    /// surface is not inside).
    bool contains(const Vec3& p) const;

    /// The first intersection of the ray origin + t dir (t > 0) with the surface. Triangles
    /// within 1e-12 bbox diagonals of the origin are ignored, so a ray may start on the surface.
    std::optional<SurfacePoint> first_hit(const Vec3& origin, const Vec3& dir) const;

    /// Outward unit normal of a triangle.
    Vec3 triangle_normal(int triangle) const;

    /// Length of the bounding-box diagonal of the surface.
    double bbox_diagonal() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace skelhex
