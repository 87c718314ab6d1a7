// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangle_polish.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "skelhex/core/parallel.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/stages/untangle_energy.h"

namespace skelhex::detail {
namespace {

/// Per local corner lv, the frames (bit mask as in hex_quality.h) that contain it: the centre,
/// its own and those of its 3 neighbours.
constexpr std::array<unsigned, 8> frames_containing = [] {
    std::array<unsigned, 8> masks{};
    for (int lv = 0; lv < 8; ++lv) {
        masks[lv] = 1;
        for (int c = 0; c < 8; ++c) {
            const auto& f = hex_corner_frames[c];
            if (f[0] == lv || f[1] == lv || f[2] == lv || f[3] == lv) masks[lv] |= 1u << (c + 1);
        }
    }
    return masks;
}();

}  // namespace

Polisher::Polisher(const std::vector<std::array<int, 8>>& hexes,
                   size_t n_points,
                   const std::vector<bool>& is_movable,
                   const std::vector<bool>& is_sliding,
                   std::function<UntangleSurfacePoint(const Vec3&)> project,
                   std::vector<double> min_edge,
                   BoundaryCoverage coverage)
    : hexes_(hexes),
      is_movable_(is_movable),
      is_sliding_(is_sliding),
      project_(std::move(project)),
      min_edge_(std::move(min_edge)),
      coverage_(std::move(coverage))
{
    PointCorners corners = point_corners(hexes, n_points);
    first_ = std::move(corners.first);
    incident_.reserve(corners.corner.size());
    for (int c : corners.corner) incident_.push_back({c / 8, c % 8});
    colour_points();
}

int Polisher::run(std::vector<double>& pos, std::vector<double>& sj, int n_sweeps, double fraction,
                  bool raise_mean)
{
    int n_moves = 0;
    const size_t n_hexes = hexes_.size();
    if (n_hexes == 0) return 0;
    raise_mean_ = raise_mean;
    floor_ = *std::min_element(sj.begin(), sj.end());
    const size_t n_worst = std::clamp<size_t>(
        static_cast<size_t>(std::ceil(fraction * static_cast<double>(n_hexes))), 1, n_hexes);
    std::vector<int> order(n_hexes);
    std::vector<char> seen(is_movable_.size(), 0);
    // A point none of whose hexes changed since its last try would fail again: skip it.
    std::vector<char> changed(n_hexes, 1), changing(n_hexes, 0);
    auto touches_change = [&](int v) {
        for (int k = first_[v]; k < first_[v + 1]; ++k) {
            if (changed[incident_[k].hex]) return true;
        }
        return false;
    };
    for (int sweep = 0; sweep < n_sweeps; ++sweep) {
        for (size_t h = 0; h < n_hexes; ++h) order[h] = static_cast<int>(h);
        std::partial_sort(
            order.begin(), order.begin() + n_worst, order.end(),
            [&](int a, int b) { return sj[a] < sj[b] || (sj[a] == sj[b] && a < b); });
        std::vector<int> points;
        for (size_t k = 0; k < n_worst; ++k) {
            for (int v : hexes_[order[k]]) {
                if ((is_movable_[v] || is_sliding_[v]) && !seen[v] && touches_change(v)) {
                    seen[v] = 1;
                    points.push_back(v);
                }
            }
        }
        for (int v : points) seen[v] = 0;
        // A sweep over every hex goes colour by colour, worst first within a colour: the
        // points of a colour share no hex, so they move in parallel, and the result does
        // not depend on the threads. A sweep over the worst hexes, short, goes in order.
        const bool by_colour = n_worst == n_hexes;
        if (by_colour) {
            std::stable_sort(points.begin(), points.end(),
                             [&](int a, int b) { return colour_[a] < colour_[b]; });
        }
        std::vector<char> moved(points.size(), 0);
        for (size_t begin = 0; begin < points.size();) {
            size_t end = begin + 1;
            while (by_colour && end < points.size() &&
                   colour_[points[end]] == colour_[points[begin]]) {
                ++end;
            }
            parallel_for(end - begin, [&](size_t first, size_t last) {
                thread_local Scratch scratch;
                for (size_t i = begin + first; i < begin + last; ++i)
                    moved[i] = static_cast<char>(improve_point(pos, sj, points[i], scratch));
            });
            begin = end;
        }
        int n_sweep_moves = 0;
        for (size_t i = 0; i < points.size(); ++i) {
            if (!moved[i]) continue;
            ++n_sweep_moves;
            const int v = points[i];
            for (int k = first_[v]; k < first_[v + 1]; ++k) changing[incident_[k].hex] = 1;
        }
        changed.swap(changing);
        std::fill(changing.begin(), changing.end(), 0);
        n_moves += n_sweep_moves;
        if (n_sweep_moves == 0) break;
    }
    return n_moves;
}

void Polisher::colour_points()
{
    const size_t n_points = first_.size() - 1;
    colour_.assign(n_points, -1);
    std::vector<int> taken_by;  // per colour, the last point that found it taken
    for (size_t v = 0; v < n_points; ++v) {
        for (int k = first_[v]; k < first_[v + 1]; ++k) {
            for (int w : hexes_[incident_[k].hex]) {
                if (colour_[w] >= 0) taken_by[colour_[w]] = static_cast<int>(v);
            }
        }
        int c = 0;
        while (c < static_cast<int>(taken_by.size()) && taken_by[c] == static_cast<int>(v)) ++c;
        if (c == static_cast<int>(taken_by.size())) taken_by.push_back(-1);
        colour_[v] = c;
    }
}

double Polisher::point_quality(const std::vector<double>& pos, int v, Vec3* direction,
                               double* length, Scratch& scratch) const
{
    constexpr double beta = 30;
    double q = std::numeric_limits<double>::infinity();
    scratch.values.clear();
    scratch.grads.clear();
    scratch.owners.clear();
    double edge_sum = 0;
    int n_edges = 0;
    for (int k = first_[v]; k < first_[v + 1]; ++k) {
        const auto [h, lv] = incident_[k];
        std::array<Vec3, 8> p;
        for (int i = 0; i < 8; ++i) p[i] = Eigen::Map<const Vec3>(&pos[3 * hexes_[h][i]]);
        for (int c = 0; c < 9; ++c) {
            Vec3 g;
            Vec3 ga, gb, gc;
            double s;
            if (c < 8) {
                const auto& f = hex_corner_frames[c];
                const int slot = f[0] == lv   ? 0
                                 : f[1] == lv ? 1
                                 : f[2] == lv ? 2
                                 : f[3] == lv ? 3
                                              : -1;
                if (slot < 0) continue;
                const Vec3 a = p[f[1]] - p[c], b = p[f[2]] - p[c], d = p[f[3]] - p[c];
                if (!direction) {
                    q = std::min(q, frame_scaled_jacobian(a, b, d));
                    continue;
                }
                s = frame_scaled_jacobian(a, b, d, ga, gb, gc);
                g = slot == 0 ? Vec3(-(ga + gb + gc)) : slot == 1 ? ga : slot == 2 ? gb : gc;
                if (slot == 0) {
                    edge_sum += a.norm() + b.norm() + d.norm();
                    n_edges += 3;
                }
            } else {
                const Vec3 a = hex_centre_axis(p, 0), b = hex_centre_axis(p, 1),
                           d = hex_centre_axis(p, 2);
                if (!direction) {
                    q = std::min(q, frame_scaled_jacobian(a, b, d));
                    continue;
                }
                s = frame_scaled_jacobian(a, b, d, ga, gb, gc);
                g = hex_centre_sign[0][lv] * ga + hex_centre_sign[1][lv] * gb +
                    hex_centre_sign[2][lv] * gc;
            }
            q = std::min(q, s);
            scratch.values.push_back(s);
            scratch.grads.push_back(g);
            scratch.owners.push_back(k);
        }
    }
    if (direction) {
        Vec3 sum = Vec3::Zero();
        if (raise_mean_) {
            // The gradient of the sum over the hexes of the softmin of each hex's frames.
            for (size_t i = 0; i < scratch.values.size();) {
                size_t end = i;
                double hex_min = scratch.values[i];
                while (end < scratch.values.size() && scratch.owners[end] == scratch.owners[i])
                    hex_min = std::min(hex_min, scratch.values[end++]);
                Vec3 hex_sum = Vec3::Zero();
                double weight_sum = 0;
                for (; i < end; ++i) {
                    const double w = std::exp(-beta * (scratch.values[i] - hex_min));
                    hex_sum += w * scratch.grads[i];
                    weight_sum += w;
                }
                sum += hex_sum / weight_sum;
            }
        } else {
            for (size_t i = 0; i < scratch.values.size(); ++i) {
                sum += std::exp(-beta * (scratch.values[i] - q)) * scratch.grads[i];
            }
        }
        *direction = sum;
        *length = n_edges > 0 ? edge_sum / n_edges : 0;
    }
    return q;
}

int Polisher::improve_point(std::vector<double>& pos, std::vector<double>& sj, int v,
                            Scratch& scratch) const
{
    const int n_steps = raise_mean_ ? 1 : 3;
    constexpr int n_halvings = 12;
    constexpr double min_gain = 1e-4;  // smallest scaled Jacobian gain worth a move
    // Only v moves: the frames of its hexes that do not contain it are measured once.
    scratch.fixed.clear();
    for (int k = first_[v]; k < first_[v + 1]; ++k) {
        scratch.fixed.push_back(frames_bound(corners_of(pos, incident_[k].hex),
                                      all_frames & ~frames_containing[incident_[k].lv]));
    }
    int moved = 0;
    for (int step = 0; step < n_steps; ++step) {
        Vec3 direction;
        double length;
        const double q0 = point_quality(pos, v, &direction, &length, scratch);
        const double norm = direction.norm();
        if (!(norm > 0) || !(length > 0)) break;
        direction /= norm;
        scratch.new_sj.resize(first_[v + 1] - first_[v]);
        double old_min = std::numeric_limits<double>::infinity();
        double old_sum = 0;
        for (int k = first_[v]; k < first_[v + 1]; ++k) {
            old_min = std::min(old_min, sj[incident_[k].hex]);
            old_sum += sj[incident_[k].hex];
        }
        const Vec3 start = point_at(pos, v);
        // A sliding point tries positions on the tangent plane, and only one that passes
        // goes onto the surface (one closest-point query, not one per trial).
        Vec3 normal = Vec3::Zero();
        if (is_sliding_[v]) {
            const UntangleSurfacePoint foot = project_(start);
            if (foot.normal.squaredNorm() > 0) normal = foot.normal.normalized();
            direction -= direction.dot(normal) * normal;
            if (!(direction.norm() > 1e-12)) break;
            direction.normalize();
        }
        // Every trial's floor: no hex around v may fall below it.
        const double lowest = raise_mean_ ? std::min(old_min, floor_) : old_min;
        double gain = 0;  // of the last trial that passed the floor: local minimum or sum
        auto covers = [&] {
            return !is_sliding_[v] || !(old_min > 0) || coverage_.holds_at(pos, v);
        };
        auto passes = [&](double required_gain) {
            // Untangling comes first: a point of an inverted hex may move anywhere.
            if (old_min > 0 && !keeps_edges(pos, v, start)) return false;
            if (!raise_mean_) {
                gain = point_quality(pos, v, nullptr, nullptr, scratch) - q0;
                if (!(gain > required_gain)) return false;
            }
            double new_sum = 0;
            for (int k = first_[v]; k < first_[v + 1]; ++k) {
                const auto [h, lv] = incident_[k];
                const double s = scaled_jacobian(corners_of(pos, h), frames_containing[lv],
                                                 scratch.fixed[k - first_[v]])
                                     .scaled;
                if ((sj[h] > 0 && s <= 0) || !(s >= lowest)) return false;
                new_sum += s;
                scratch.new_sj[k - first_[v]] = s;
            }
            if (!raise_mean_) return covers();
            gain = new_sum - old_sum;
            return gain > required_gain && covers();
        };
        const bool on_plane = is_sliding_[v] && normal.squaredNorm() > 0;
        double t = 0.25 * length;
        // One trial at the smallest step first, which must gain at all: most points that
        // cannot gain fail there already, at the cost of one trial instead of n_halvings.
        // Its gain bounds the others': where the quality is concave along the direction,
        // the gain grows at most linearly with the step, so no step shorter than `shortest`
        // gains min_gain, and none is tried.
        const double t_small = std::ldexp(t, 1 - n_halvings);
        const Vec3 x_small = start + t_small * direction;
        point_at(pos, v) = is_sliding_[v] && !on_plane ? project_(x_small).point : x_small;
        if (!passes(0)) {
            point_at(pos, v) = start;
            break;
        }
        const double shortest = min_gain / gain * t_small;
        bool accepted = false;
        for (int i = 0; i < n_halvings && !accepted && t >= shortest; ++i, t *= 0.5) {
            const Vec3 x = start + t * direction;
            point_at(pos, v) = is_sliding_[v] && !on_plane ? project_(x).point : x;
            if (!passes(min_gain)) continue;
            if (on_plane) {
                point_at(pos, v) = project_(x).point;
                if (!passes(min_gain)) continue;
            }
            accepted = true;
        }
        if (!accepted) {
            point_at(pos, v) = start;
            break;
        }
        for (int k = first_[v]; k < first_[v + 1]; ++k)
            sj[incident_[k].hex] = scratch.new_sj[k - first_[v]];
        moved = 1;
    }
    return moved;
}

bool Polisher::keeps_edges(const std::vector<double>& pos, int v, const Vec3& start) const
{
    if (min_edge_.empty()) return true;
    const Vec3 x = point_at(pos, v);
    for (int k = first_[v]; k < first_[v + 1]; ++k) {
        const auto [h, lv] = incident_[k];
        for (int j = 1; j < 4; ++j) {
            const int w = hexes_[h][hex_corner_frames[lv][j]];
            const Vec3 y = point_at(pos, w);
            const double length = (x - y).norm();
            if (length < 0.5 * (min_edge_[v] + min_edge_[w]) && length < (start - y).norm())
                return false;
        }
    }
    return true;
}

std::array<Vec3, 8> Polisher::corners_of(const std::vector<double>& pos, int h) const
{
    std::array<Vec3, 8> p;
    for (int j = 0; j < 8; ++j) p[j] = Eigen::Map<const Vec3>(&pos[3 * hexes_[h][j]]);
    return p;
}

}  // namespace skelhex::detail
