// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "vessel_tree.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <random>
#include <vector>

namespace skelhex::test {
namespace {

struct Branch {
    Vec3 start, end;
    double radius;
    int parent;    ///< index of the branch this one leaves from; -1 for the trunk
    int end_node;  ///< skeleton node at `end`
};

struct Tip {
    int branch;  ///< the branch whose end grows further
    int depth;
};

double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    // Sampled: exact enough for clearance, and simple.
    double best = std::numeric_limits<double>::infinity();
    constexpr int n = 16;
    for (int i = 0; i <= n; ++i) {
        const Vec3 p = p0 + (p1 - p0) * (static_cast<double>(i) / n);
        const Vec3 d = q1 - q0;
        const double t = std::clamp((p - q0).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
        best = std::min(best, (p - (q0 + t * d)).norm());
    }
    return best;
}

Vec3 any_perpendicular(const Vec3& t)
{
    const Vec3 a = t.cwiseAbs();
    const int axis = a.x() <= a.y() && a.x() <= a.z() ? 0 : (a.y() <= a.z() ? 1 : 2);
    return t.cross(Vec3::Unit(axis)).normalized();
}

class Grower {
public:
    explicit Grower(const VesselTreeOptions& options) : options_(options), random_(options.seed) {}

    Skeleton grow()
    {
        const int wanted = std::uniform_int_distribution<int>(options_.min_leaves, options_.max_leaves)(random_);
        const double r0 = options_.trunk_radius;
        skeleton_.points.push_back(Vec3::Zero());
        skeleton_.radii.push_back(r0);
        add_branch(-1, 0, Vec3::Zero(), Vec3::UnitZ(), 8 * r0, r0);
        std::deque<Tip> tips{{0, 0}};
        int n_leaves = 1;
        while (!tips.empty() && n_leaves < wanted) {
            const Tip tip = tips.front();
            tips.pop_front();
            const int n_children = uniform() < options_.trifurcation_rate ? 3 : 2;
            const std::vector<int> children = branch(tip.branch, n_children);
            if (children.empty()) continue;  // stays a leaf
            n_leaves += static_cast<int>(children.size()) - 1;
            for (int c : children) tips.push_back({c, tip.depth + 1});
        }
        return skeleton_;
    }

private:
    double uniform() { return std::uniform_real_distribution<double>(0, 1)(random_); }
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(random_); }

    /// Murray's law: the children's radii, their cubes summing to the parent's.
    std::vector<double> child_radii(double r, int n)
    {
        std::vector<double> shares(n);
        for (double& s : shares) s = uniform(0.5, 1.0);
        double sum = 0;
        for (double s : shares) sum += s;
        std::vector<double> radii;
        for (double s : shares) radii.push_back(r * std::cbrt(s / sum));
        return radii;
    }

    /// Children of the branch's end, or none when no direction keeps clear of the tree.
    std::vector<int> branch(int parent, int n_children)
    {
        const Branch p = branches_[parent];
        const Vec3 axis = (p.end - p.start).normalized();
        const std::vector<double> radii = child_radii(p.radius, n_children);
        for (int attempt = 0; attempt < 8; ++attempt) {
            const Vec3 u = any_perpendicular(axis);
            const Vec3 v = axis.cross(u);
            const double phase = uniform(0, 2 * std::numbers::pi);
            std::vector<Branch> planned;
            for (int k = 0; k < n_children; ++k) {
                const double angle = uniform(options_.min_angle_deg, options_.max_angle_deg) * std::numbers::pi / 180;
                const double around = phase + 2 * std::numbers::pi * k / n_children + uniform(-0.3, 0.3);
                const Vec3 dir = std::cos(angle) * axis + std::sin(angle) * (std::cos(around) * u + std::sin(around) * v);
                const bool close = uniform() < options_.close_rate;
                const double length = close ? uniform(0.5, 0.95) * p.radius : uniform(5, 10) * radii[k];
                planned.push_back({p.end, p.end + length * dir, radii[k], parent, -1});
            }
            if (!std::all_of(planned.begin(), planned.end(), [&](const Branch& b) { return is_clear(b); })) continue;
            std::vector<int> children;
            for (const Branch& b : planned) {
                children.push_back(add_branch(parent, p.end_node, b.start, (b.end - b.start).normalized(),
                                              (b.end - b.start).norm(), b.radius));
            }
            return children;
        }
        return {};
    }

    /// Whether a planned branch keeps clear of every branch it is not next to in the tree.
    bool is_clear(const Branch& b) const
    {
        for (int i = 0; i < static_cast<int>(branches_.size()); ++i) {
            if (is_near_in_tree(b.parent, i)) continue;
            const Branch& o = branches_[i];
            if (segment_distance(b.start, b.end, o.start, o.end) < 1.5 * (b.radius + o.radius)) return false;
        }
        return true;
    }

    /// Branch i is within three steps of `parent` (itself, its parent and grandparent, their
    /// other children): those meet the new branch or stand beside it at a branch point.
    bool is_near_in_tree(int parent, int i) const
    {
        for (int a = parent, steps = 0; a >= 0 && steps < 3; a = branches_[a].parent, ++steps) {
            if (i == a || branches_[i].parent == a) return true;
        }
        return false;
    }

    int add_branch(int parent, int start_node, const Vec3& start, const Vec3& dir, double length, double radius)
    {
        const int n_steps = std::max(1, static_cast<int>(std::ceil(length / (options_.node_spacing * radius))));
        int previous = start_node;
        for (int s = 1; s <= n_steps; ++s) {
            skeleton_.points.push_back(start + (length * s / n_steps) * dir);
            skeleton_.radii.push_back(radius);
            const int node = static_cast<int>(skeleton_.points.size()) - 1;
            skeleton_.edges.push_back({previous, node});
            previous = node;
        }
        branches_.push_back({start, start + length * dir, radius, parent, previous});
        return static_cast<int>(branches_.size()) - 1;
    }

    VesselTreeOptions options_;
    std::mt19937_64 random_;
    Skeleton skeleton_;
    std::vector<Branch> branches_;
};

}  // namespace

Skeleton vessel_tree(const VesselTreeOptions& options) { return Grower(options).grow(); }

}  // namespace skelhex::test
