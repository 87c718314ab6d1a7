// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>

#include "skelhex/mesh/skeleton.h"

namespace skelhex {

class SurfaceIndex;

/// How the size of a skeleton compares with the size of its surface, from geometry alone: a
/// skeleton in metres inside a surface in millimetres is a dot in the middle of the shape, and
/// its mesh misses the surface everywhere.
struct SkeletonScale {
    /// The surface's bounding-box diagonal over the bounding-box diagonal of the skeleton's
    /// spheres (each node grown by its radius, the file's where valid, but at most its distance
    /// to the surface, 0 outside). 1 when they agree; 1000 for a skeleton in metres and a
    /// surface in millimetres, even with its radii ignored.
    double extent_factor = 1;
    /// The median, over the nodes inside the surface with a valid radius in the file, of each
    /// node's distance to the surface over its radius (the median, for published skeletons have
    /// nodes on the surface). 1 when the radii are inscribed spheres; nothing when no node has
    /// both.
    std::optional<double> radius_factor;
    int n_radii_compared = 0;
};

/// Measures `skeleton` (checked: see check_skeleton) against `surface`.
SkeletonScale measure_skeleton_scale(const Skeleton& skeleton, const SurfaceIndex& surface);

/// Extents or radii that disagree by more than this factor, either way, are refused. On the
/// shared models the extent factor lies within 1.00-1.06 with their given skeletons and
/// 1.00-1.21 with extracted ones (rockerarm), the radius factor within 0.68-1.07 (DINOSAUR's
/// radii are the largest against their room); a mistake of units is a factor of 10 or more
/// (mm against cm), so 3 keeps a margin of 2.5 from the models and of 3 from the units. A
/// factor of 2.54 (cm against inches) passes.
inline constexpr double max_scale_factor = 3;

/// Why the skeleton and the surface are not at the same scale (one line naming the factor and
/// the units it suggests), or nothing when the factors are within max_scale_factor. With
/// `compare_radii = false` (the radii are to be estimated: --recompute-radii) only the extent
/// counts.
std::optional<std::string> scale_mismatch(const SkeletonScale& scale, bool compare_radii = true);

}  // namespace skelhex
