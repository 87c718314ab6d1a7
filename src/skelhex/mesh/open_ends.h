// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/core/types.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/surface_repair.h"

namespace skelhex {

/// A boundary loop of the input surface kept open, an inlet or outlet where a skeleton branch
/// ends: the hex mesh ends there in a flat cap in the loop's best-fit plane.
struct OpenEnd {
    std::vector<Vec3> loop;        ///< its boundary, in order
    Vec3 centre = Vec3::Zero();    ///< the loop's centroid, its points weighted by their edges
    Vec3 normal = Vec3::UnitZ();   ///< of the best-fit plane, unit, out of the volume
    double radius = 0;             ///< mean distance of the loop to the centre
    double flatness = 0;           ///< largest distance of a loop point to the plane
    int leaf = no_index;           ///< the skeleton node whose branch it ends
};

/// The best-fit plane of a closed loop of points (least squares through the centroid); the
/// normal is turned to agree with `outward`.
OpenEnd fit_loop_plane(const std::vector<Vec3>& loop, const Vec3& outward);

/// When a loop ends a branch: the skeleton leaf nearest the loop's centre lies within
/// `max_centre_distance` loop radii of it, and the loop's radius and the leaf's differ by at
/// most `max_radius_ratio` (a leaf of unknown radius, 0, passes that test).
struct OpenEndRule {
    double max_centre_distance = 1.0;
    double max_radius_ratio = 2.0;
};

/// The leaf of `skeleton` whose branch the loop ends, by the rule, or no_index: what
/// SurfaceRepairOptions::fill_flat asks of each hole for a surface with open ends.
int leaf_ended_by(const std::vector<Vec3>& loop, const Skeleton& skeleton, const OpenEndRule& rule = {});

/// When a hole may be an inlet or outlet before any skeleton says so (for an extraction, which
/// needs the surface closed first): large, at least `min_points` points and a mean radius of at
/// least `min_radius` of the surface's bounding-box diagonal, and roughly round, its nearest
/// point to the centre at least `min_roundness` as far as its farthest, and every point within
/// `max_flatness` radii of its best-fit plane. Vessel cuts pass it with room (the VMTK case's
/// three loops: 70 to 88 points, radii 4.5 to 7.9 % of the diagonal, roundness .81 to .91, flat);
/// the scanning holes of DINOSAUR fail it (at most 12 points, radii under 0.5 %, roundness
/// under .3 for those of more than 6 points).
struct CandidateEndRule {
    int min_points = 12;
    double min_radius = 0.005;
    double min_roundness = 0.5;
    double max_flatness = 0.25;
};

/// Whether a hole's loop may be an open end (CandidateEndRule), on a surface of bounding-box
/// diagonal `diagonal`.
bool may_be_open_end(const std::vector<Vec3>& loop, double diagonal, const CandidateEndRule& rule = {});

/// The holes of a repaired surface filled flat that end a branch of `skeleton` (leaf_ended_by),
/// each leaf taking at most its nearest loop; in the order of their leaves' node indices (the
/// cap numbering). The normals point out of the repaired surface.
std::vector<OpenEnd> find_open_ends(const RepairedSurface& surface,
                                    const Skeleton& skeleton,
                                    const OpenEndRule& rule = {});

}  // namespace skelhex
