// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/build_junction_block.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "skelhex/core/assert.h"
#include "skelhex/core/assignment.h"
#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/sphere_containment.h"

namespace skelhex {
namespace {

using Mat3 = Eigen::Matrix3d;

// A block of unit size: grid points in [-1, 1]^3 mapped onto the unit ball.
struct UnitBlock {
    std::array<int, 3> cells;
    HexMesh mesh;
    std::vector<std::array<int, 4>> quads;  // boundary, wound outward
    std::vector<Vec3> quad_directions;      // unit, from the centre through the quad
    std::vector<bool> is_boundary;          // per point
};

Vec3 cube_to_ball(const Vec3& x)
{
    const double norm = x.norm();
    return norm == 0 ? x : Vec3(x * (x.cwiseAbs().maxCoeff() / norm));
}

UnitBlock unit_block(const std::array<int, 3>& cells)
{
    UnitBlock block{cells, {}, {}, {}, {}};
    const auto [a, b, c] = cells;
    auto id = [&](int i, int j, int k) { return i + (a + 1) * (j + (b + 1) * k); };
    for (int k = 0; k <= c; ++k) {
        for (int j = 0; j <= b; ++j) {
            for (int i = 0; i <= a; ++i) {
                block.mesh.points.push_back(cube_to_ball(
                    Vec3(2.0 * i / a - 1, 2.0 * j / b - 1, 2.0 * k / c - 1)));
            }
        }
    }
    for (int k = 0; k < c; ++k) {
        for (int j = 0; j < b; ++j) {
            for (int i = 0; i < a; ++i) {
                block.mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
                                            id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1),
                                            id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
            }
        }
    }
    block.is_boundary.assign(block.mesh.points.size(), false);
    for (const BoundaryQuad& quad : build_topology(block.mesh).boundary) {
        block.quads.push_back(quad.corners);
        Vec3 sum = Vec3::Zero();
        for (int v : quad.corners) {
            sum += block.mesh.points[v];
            block.is_boundary[v] = true;
        }
        block.quad_directions.push_back(sum.normalized());
    }
    return block;
}

struct Fit {
    Mat3 rotation = Mat3::Identity();
    std::vector<int> quad_of_arc;
    double cost = std::numeric_limits<double>::infinity();
};

std::vector<int> assign(const UnitBlock& block, const Mat3& rotation, const std::vector<Vec3>& dirs)
{
    std::vector<std::vector<double>> cost(dirs.size(), std::vector<double>(block.quads.size()));
    for (size_t i = 0; i < dirs.size(); ++i) {
        for (size_t q = 0; q < block.quads.size(); ++q) {
            cost[i][q] = 1 - dirs[i].dot(rotation * block.quad_directions[q]);
        }
    }
    return min_cost_assignment(cost);
}

// The rotation that best maps the assigned quad directions onto the arc directions.
Mat3 procrustes(const UnitBlock& block, const std::vector<int>& quad_of_arc, const std::vector<Vec3>& dirs)
{
    Mat3 m = Mat3::Zero();
    for (size_t i = 0; i < dirs.size(); ++i) m += dirs[i] * block.quad_directions[quad_of_arc[i]].transpose();
    const Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 d = Mat3::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    return svd.matrixU() * d * svd.matrixV().transpose();
}

double assignment_cost(const UnitBlock& block,
                       const Mat3& rotation,
                       const std::vector<int>& quad_of_arc,
                       const std::vector<Vec3>& dirs)
{
    double cost = 0;
    for (size_t i = 0; i < dirs.size(); ++i) cost += 1 - dirs[i].dot(rotation * block.quad_directions[quad_of_arc[i]]);
    return cost;
}

// Alternates assignment and Procrustes from several starting frames; keeps the cheapest.
Fit fit_block(const UnitBlock& block, const std::vector<Vec3>& dirs)
{
    std::vector<Mat3> starts{Mat3::Identity()};
    for (size_t a = 0; a < dirs.size(); ++a) {
        for (size_t b = 0; b < dirs.size(); ++b) {
            const Vec3 e2 = dirs[b] - dirs[b].dot(dirs[a]) * dirs[a];
            if (a == b || e2.norm() < 1e-6) continue;
            Mat3 frame;
            frame.col(0) = dirs[a];
            frame.col(1) = e2.normalized();
            frame.col(2) = dirs[a].cross(frame.col(1));
            starts.push_back(frame);
        }
    }
    Fit best;
    for (const Mat3& start : starts) {
        Fit fit{start, assign(block, start, dirs), 0};
        for (int iteration = 0; iteration < 20; ++iteration) {
            fit.rotation = procrustes(block, fit.quad_of_arc, dirs);
            std::vector<int> next = assign(block, fit.rotation, dirs);
            if (next == fit.quad_of_arc) break;
            fit.quad_of_arc = std::move(next);
        }
        fit.cost = assignment_cost(block, fit.rotation, fit.quad_of_arc, dirs);
        if (fit.cost < best.cost - 1e-12) best = fit;
    }
    return best;
}

double max_angle_deg(const UnitBlock& block, const Fit& fit, const std::vector<Vec3>& dirs)
{
    double worst = 0;
    for (size_t i = 0; i < dirs.size(); ++i) {
        const double c = std::clamp(dirs[i].dot(fit.rotation * block.quad_directions[fit.quad_of_arc[i]]), -1.0, 1.0);
        worst = std::max(worst, std::acos(c) * 180 / std::numbers::pi);
    }
    return worst;
}

double min_scaled_jacobian(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes)
{
    double result = 1;
    for (const auto& hex : hexes) {
        std::array<Vec3, 8> p;
        for (int i = 0; i < 8; ++i) p[i] = points[hex[i]];
        result = std::min(result, scaled_jacobian(p).scaled);
    }
    return result;
}

}  // namespace

JunctionBlock build_junction_block(const Vec3& centre,
                                   double radius,
                                   const std::vector<Vec3>& directions,
                                   const JunctionBlockOptions& options)
{
    SKH_ASSERT(!directions.empty() && radius > 0);
    constexpr std::array<std::array<int, 3>, 5> candidates = {
        {{1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {2, 2, 2}, {3, 3, 3}}};
    JunctionBlock best;
    best.containment = -std::numeric_limits<double>::infinity();
    for (const auto& cells : candidates) {
        const UnitBlock block = unit_block(cells);
        if (block.quads.size() < directions.size()) continue;
        const Fit fit = fit_block(block, directions);
        const double angle = max_angle_deg(block, fit, directions);
        const bool is_last = cells == candidates.back();
        if (angle > options.max_angle_deg && !is_last) continue;

        std::vector<Vec3> u(block.mesh.points.size());
        for (size_t v = 0; v < u.size(); ++v) u[v] = fit.rotation * block.mesh.points[v];
        std::vector<std::array<int, 4>> arc_quads;
        for (int q : fit.quad_of_arc) arc_quads.push_back(block.quads[q]);
        relax_containment(u, arc_quads, directions, quad_neighbours(static_cast<int>(u.size()), block.quads),
                          block.is_boundary,
                          {.margin = options.margin,
                           .max_iterations = options.max_iterations,
                           .patience = 100,
                           .smooth_while_uncontained = true,
                           .keep_best = false});

        JunctionBlock result;
        result.cells = cells;
        result.min_block_sj = min_scaled_jacobian(u, block.mesh.hexes);
        result.hexes = block.mesh.hexes;
        result.arc_quads = arc_quads;
        result.containment = containment(u, arc_quads, directions);
        result.max_angle_deg = angle;
        for (const Vec3& x : u) result.points.push_back(centre + radius * x);
        if (std::pair(result.is_valid(), result.containment) > std::pair(best.is_valid(), best.containment)) {
            best = std::move(result);
        }
        if (best.is_valid()) break;
    }
    return best;
}

}  // namespace skelhex
