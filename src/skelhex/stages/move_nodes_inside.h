// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "skelhex/mesh/skeleton.h"

namespace skelhex {

class SurfaceIndex;

/// Moves skeleton nodes that lie outside the surface (or on it) back inside, to the medial
/// position of the nearest cross-section: published skeletons have such nodes, and so may the
/// resampling of a bent arc.

/// The centre and radius of an inscribed sphere.
struct MedialPoint {
    Vec3 point = Vec3::Zero();
    double radius = 0;
};

/// A medial point near p, strictly inside the surface, or nothing. From q, the closest surface
/// point to p, rays go into the shape (against the normal at q and, when p is outside, on from
/// p through q); on each, the first local maximum of the distance to the surface (sampled, then
/// refined) is a centre of the cross-section, the deepest of them wins. When `tangent` is not
/// zero the point then moves, within the plane through it orthogonal to `tangent`, towards the
/// centre of the 8 chords of that cross-section, as long as its distance to the surface grows.
/// Radius = distance to the surface.
std::optional<MedialPoint> medial_point_near(const Vec3& p,
                                             const Vec3& tangent,
                                             const SurfaceIndex& surface);

/// Farther outside the surface than this fraction of its bbox diagonal, a node is not moved
/// inside: the skeleton is in another frame or scale, or of another shape. Published skeletons
/// stray at most 1.2 % outside (ARMADILLO), extracted ones 1.5 % (rockerarm); SANTA's in the
/// other frame 27 %.
inline constexpr double max_node_outside = 0.05;

/// A skeleton with every node strictly inside the surface.
struct MovedInside {
    Skeleton skeleton;
    int n_moved = 0;      ///< nodes outside moved to a medial point (radius reset to its radius)
    int n_recentred = 0;  ///< nodes inside but off-centre moved to a medial point
    int n_dropped = 0;    ///< nodes that could not be moved, removed with their neighbours joined
    std::vector<std::string> warnings;
};

/// Moves every node that is not strictly inside to medial_point_near (the tangent is the local arc
/// direction; none at junctions). A node more than max_node_outside outside throws InputError. A node that
/// cannot be moved is dropped when that keeps the graph connected and simple (an inner arc node
/// whose neighbours are then joined, or a leaf), with a warning; otherwise throws InputError naming
/// it. With recentre_factor > 0, a node inside at depth d (distance to the surface) on a chord of
/// half-length h through it and its closest point, with d < recentre_factor h, moves too when the
/// medial point's radius R has d < recentre_factor R and the node lies within 1.25 R of that point:
/// published skeletons have nodes on the surface, whose tiny spheres would make the resampling
/// needlessly dense. Surviving nodes keep their order.
MovedInside move_nodes_inside(const Skeleton& skeleton,
                              const SurfaceIndex& surface,
                              double recentre_factor = 0);

}  // namespace skelhex
