// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/quality/quality_report.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "skelhex/core/parallel.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex {
namespace {

// Bins as numpy.histogram with edges i * 0.1: [0, 0.1), ..., [0.9, 1.0], and SJ <= 0 apart.
int histogram_bin(double sj)
{
    if (sj <= 0) return 0;
    int i = 9;
    while (i > 0 && sj < i * 0.1) --i;
    return i + 1;
}

// The scaled Jacobian of every hex, in parallel; the reductions stay serial, in hex order.
std::vector<HexJacobian> hex_jacobians(const HexMesh& mesh)
{
    std::vector<HexJacobian> jacobians(mesh.hexes.size());
    parallel_for(mesh.hexes.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t h = begin; h < end; ++h) {
            std::array<Vec3, 8> p;
            for (int i = 0; i < 8; ++i) p[i] = mesh.points[mesh.hexes[h][i]];
            jacobians[h] = scaled_jacobian(p);
        }
    });
    return jacobians;
}

QualityReport quality_of(const HexMesh& mesh, const HexTopology& topology)
{
    QualityReport report;
    report.n_points = static_cast<int>(mesh.points.size());
    report.n_hexes = static_cast<int>(mesh.hexes.size());

    const std::vector<HexJacobian> jacobians = hex_jacobians(mesh);
    double sum = 0;
    report.min_sj = mesh.hexes.empty() ? 0 : 2;
    report.max_sj = mesh.hexes.empty() ? 0 : -2;
    for (size_t h = 0; h < jacobians.size(); ++h) {
        const double sj = jacobians[h].scaled;
        sum += sj;
        if (sj < report.min_sj) {
            report.min_sj = sj;
            report.worst_hex = static_cast<int>(h);
        }
        report.max_sj = std::max(report.max_sj, sj);
        report.n_inverted += sj <= 0;
        report.n_degenerate += jacobians[h].is_degenerate;
        ++report.sj_histogram[histogram_bin(sj)];
    }
    if (!mesh.hexes.empty()) report.mean_sj = sum / static_cast<double>(mesh.hexes.size());

    double edge_sum = 0;
    report.min_edge = mesh.hexes.empty() ? 0 : std::numeric_limits<double>::infinity();
    for (const auto& hex : mesh.hexes) {
        double shortest = std::numeric_limits<double>::infinity(), longest = 0;
        for (const auto& [a, b] : hex_edges) {
            const double length = (mesh.points[hex[a]] - mesh.points[hex[b]]).norm();
            shortest = std::min(shortest, length);
            longest = std::max(longest, length);
            edge_sum += length;
        }
        report.min_edge = std::min(report.min_edge, shortest);
        report.max_edge = std::max(report.max_edge, longest);
        report.max_edge_ratio = std::max(
            report.max_edge_ratio,
            shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity());
    }
    if (!mesh.hexes.empty()) report.mean_edge = edge_sum / (12.0 * mesh.hexes.size());

    report.n_components = hex_components(topology);
    report.n_interior_faces = topology.n_interior_faces;
    report.n_nonmanifold_faces = topology.n_nonmanifold_faces;
    report.n_misoriented_face_pairs = topology.n_misoriented_face_pairs;
    report.n_mismatched_face_pairs = topology.n_mismatched_face_pairs;
    report.boundary = boundary_topology(topology.boundary);
    const EdgeValences valences = edge_valences(mesh, topology.boundary);
    for (int v : valences.interior) {
        if (v != 4) ++report.irregular_interior_valence[v];
    }
    for (int v : valences.boundary) {
        if (v != 2) ++report.irregular_boundary_valence[v];
    }
    return report;
}

}  // namespace

QualityReport evaluate_quality(const HexMesh& mesh)
{
    return quality_of(mesh, build_topology(mesh));
}

QualityReport evaluate_quality(const HexMesh& mesh,
                               const TriMesh& surface,
                               const SurfaceDistanceOptions& options)
{
    return evaluate_quality(mesh, surface, SurfaceIndex(surface), options);
}

QualityReport evaluate_quality(const HexMesh& mesh,
                               const TriMesh& surface,
                               const SurfaceIndex& surface_index,
                               const SurfaceDistanceOptions& options)
{
    const HexTopology topology = build_topology(mesh);
    QualityReport report = quality_of(mesh, topology);
    report.distance = surface_distance(boundary_triangles(mesh, topology.boundary), surface,
                                       surface_index, options);
    return report;
}

}  // namespace skelhex
