// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "skelhex/core/types.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/boundary_coverage.h"
#include "skelhex/stages/untangle.h"

namespace skelhex::detail {

/// The local max-min scaled Jacobian update (polish). Points flagged in is_sliding move on a
/// surface: every trial position goes through `project`, which must be safe to call from several
/// threads at once, and no move of one whose hexes are valid may leave the surface less covered
/// than `coverage` allows.
class Polisher {
public:
    Polisher(const std::vector<std::array<int, 8>>& hexes,
             size_t n_points,
             const std::vector<bool>& is_movable,
             const std::vector<bool>& is_sliding,
             std::function<UntangleSurfacePoint(const Vec3&)> project,
             std::vector<double> min_edge,
             BoundaryCoverage coverage);

    /// Runs up to n_sweeps sweeps over the points of the given fraction of the hexes, worst
    /// first; returns the number of accepted moves. Each move raises the smallest scaled
    /// Jacobian around the point, or with raise_mean their sum, without lowering any below the
    /// minimum over all hexes at the start.
    int run(std::vector<double>& pos, std::vector<double>& sj, int n_sweeps, double fraction,
            bool raise_mean = false);

private:
    struct Incidence {
        int hex;
        int lv;
    };

    /// Buffers of one point's update, reused from point to point.
    struct Scratch {
        std::vector<double> values, new_sj;
        std::vector<Vec3> grads;
        std::vector<int> owners;          ///< the incidence each of values comes from
        std::vector<FramesBound> fixed;   ///< per incidence of the point being moved
    };

    /// Greedy colours, in point order, such that no two points of a hex have the same.
    void colour_points();

    /// Smallest SJ over the frames of v's hexes that contain v, and a softmin ascent direction.
    double point_quality(const std::vector<double>& pos, int v, Vec3* direction, double* length,
                         Scratch& scratch) const;

    /// A few ascent steps on point v; returns 1 if it moved.
    int improve_point(std::vector<double>& pos, std::vector<double>& sj, int v,
                      Scratch& scratch) const;

    /// False when an edge at v, moved there from `start`, is now shorter than both its floor
    /// (the mean of min_edge_ at its ends) and its length from `start`.
    bool keeps_edges(const std::vector<double>& pos, int v, const Vec3& start) const;

    std::array<Vec3, 8> corners_of(const std::vector<double>& pos, int h) const;

    const std::vector<std::array<int, 8>>& hexes_;
    const std::vector<bool>& is_movable_;
    const std::vector<bool>& is_sliding_;
    std::function<UntangleSurfacePoint(const Vec3&)> project_;
    std::vector<double> min_edge_;  ///< per point, in scaled coordinates; empty: no limit
    BoundaryCoverage coverage_;     ///< of the surface, by the sliding points' quads
    std::vector<int> first_;
    std::vector<Incidence> incident_;
    bool raise_mean_ = false;
    double floor_ = 0;  ///< raise_mean_: no hex may fall below it
    std::vector<int> colour_;  ///< per point
};

}  // namespace skelhex::detail
