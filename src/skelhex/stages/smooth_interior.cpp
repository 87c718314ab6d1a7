// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/smooth_interior.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cstdint>

#include "skelhex/core/error.h"

namespace skelhex {
namespace {

using Laplacian = Eigen::SparseMatrix<double>;

[[noreturn]] void no_fixed_point()
{
    throw SolverError("interior smoothing: a group of interior points touches no fixed point");
}

/// The hex edges, once each, as (lo << 32 | hi).
std::vector<std::uint64_t> edge_keys(const HexMesh& mesh)
{
    std::vector<std::uint64_t> keys;
    keys.reserve(12 * mesh.hexes.size());
    for (const auto& hex : mesh.hexes) {
        for (const auto& [a, b] : hex_edges) {
            const auto [lo, hi] = std::minmax(hex[a], hex[b]);
            keys.push_back((static_cast<std::uint64_t>(lo) << 32) | static_cast<std::uint32_t>(hi));
        }
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    return keys;
}

/// Whether every group of unknowns joined by edges has an edge to a fixed point (else the
/// system is singular). The iterative solve would not notice.
bool every_group_anchored(const Laplacian& laplacian, const std::vector<bool>& touches_fixed)
{
    const int n = static_cast<int>(laplacian.rows());
    std::vector<char> reached(n, 0);
    std::vector<int> stack;
    for (int i = 0; i < n; ++i) {
        if (!touches_fixed[i] || reached[i]) continue;
        reached[i] = 1;
        stack.push_back(i);
        while (!stack.empty()) {
            const int k = stack.back();
            stack.pop_back();
            for (Laplacian::InnerIterator it(laplacian, k); it; ++it) {
                if (!reached[it.row()]) {
                    reached[it.row()] = 1;
                    stack.push_back(static_cast<int>(it.row()));
                }
            }
        }
    }
    return std::all_of(reached.begin(), reached.end(), [](char r) { return r != 0; });
}

}  // namespace

HexMesh smooth_interior(const HexMesh& mesh,
                        const std::vector<bool>& is_fixed,
                        const SmoothInteriorOptions& options)
{
    const int n = static_cast<int>(mesh.points.size());
    std::vector<int> unknown(n, no_index);
    int n_unknowns = 0;
    for (int v = 0; v < n; ++v) {
        if (!is_fixed[v]) unknown[v] = n_unknowns++;
    }
    HexMesh result = mesh;
    if (n_unknowns == 0) return result;

    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n_unknowns, 3);
    std::vector<bool> touches_fixed(n_unknowns, false);
    for (std::uint64_t key : edge_keys(mesh)) {
        const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
        for (const auto& [i, j] : {std::pair(a, b), std::pair(b, a)}) {
            if (unknown[i] == no_index) continue;
            entries.emplace_back(unknown[i], unknown[i], 1.0);
            if (unknown[j] != no_index) {
                entries.emplace_back(unknown[i], unknown[j], -1.0);
            } else {
                rhs.row(unknown[i]) += mesh.points[j].transpose();
                touches_fixed[unknown[i]] = true;
            }
        }
    }
    Laplacian laplacian(n_unknowns, n_unknowns);
    laplacian.setFromTriplets(entries.begin(), entries.end());
    entries = {};

    if (!every_group_anchored(laplacian, touches_fixed)) no_fixed_point();
    Eigen::MatrixXd solution;
    if (n_unknowns <= options.max_direct_unknowns) {
        const Eigen::SimplicialLDLT<Laplacian> solver(laplacian);
        if (solver.info() != Eigen::Success) no_fixed_point();
        solution = solver.solve(rhs);
    } else {
        Eigen::MatrixXd start(n_unknowns, 3);
        for (int v = 0; v < n; ++v) {
            if (unknown[v] != no_index) start.row(unknown[v]) = mesh.points[v].transpose();
        }
        Eigen::ConjugateGradient<Laplacian, Eigen::Lower | Eigen::Upper,
                                 Eigen::DiagonalPreconditioner<double>>
            solver;
        solver.setTolerance(options.tolerance);
        solver.setMaxIterations(options.max_iterations);
        solver.compute(laplacian);
        if (solver.info() != Eigen::Success) no_fixed_point();
        solution = solver.solveWithGuess(rhs, start);
    }
    for (int v = 0; v < n; ++v) {
        if (unknown[v] != no_index) result.points[v] = solution.row(unknown[v]).transpose();
    }
    return result;
}

}  // namespace skelhex
