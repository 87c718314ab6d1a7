// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cost of the heavy stages against the size of their input, on shapes made
// here from formulas: tubular structure of stars with more and more arms, gridding and
// projection at growing level, untangling of jittered grids, quality evaluation of grids.
// Projection and quality run with 1 and with 2 threads. Every family reports its fitted
// complexity (BigO) against the N it sets.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "skelhex/core/parallel.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/project_to_surface.h"
#include "skelhex/stages/refine_structure.h"
#include "skelhex/stages/smooth_interior.h"
#include "skelhex/stages/untangle.h"

namespace {

using namespace skelhex;

// --- shapes -----------------------------------------------------------------------------

/// n unit directions spread evenly over the sphere (Fibonacci lattice).
std::vector<Vec3> fibonacci_directions(int n)
{
    std::vector<Vec3> directions;
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1 - 2 * (i + 0.5) / n;
        const double r = std::sqrt(1 - z * z);
        directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    return directions;
}

/// Appends a chain of nodes from node `from` along dir, spaced one radius, the first clear of
/// the junction sphere, as the skeleton stage leaves them.
void add_arm(Skeleton& s, int from, const Vec3& dir, double length, double radius)
{
    int previous = from;
    for (double t = 1.5 * radius; t <= length + 1e-9; t += radius) {
        s.points.push_back(s.points[from] + t * dir);
        s.radii.push_back(radius);
        const int id = static_cast<int>(s.points.size()) - 1;
        s.edges.push_back({previous, id});
        previous = id;
    }
}

/// A junction of radius 1 at the origin with n_arms arms of length 6.
Skeleton star(int n_arms)
{
    Skeleton s{{Vec3::Zero()}, {1.0}, {}};
    for (const Vec3& d : fibonacci_directions(n_arms)) add_arm(s, 0, d, 6, 1);
    return s;
}

/// The capsule's skeleton: the segment from (-half_length, 0, 0) to (half_length, 0, 0).
Skeleton capsule_skeleton(double half_length, double radius)
{
    Skeleton s{{Vec3(-half_length, 0, 0)}, {radius}, {}};
    add_arm(s, 0, Vec3::UnitX(), 2 * half_length, radius);
    return s;
}

/// The closed surface of a capsule along x: a cylinder of the given radius between
/// x = -half_length and x = half_length, with hemispherical caps. The profile runs from pole
/// to pole; each profile point becomes a ring of n_around points.
TriMesh capsule_surface(double half_length, double radius, int n_around, int n_cap, int n_side)
{
    std::vector<std::array<double, 2>> rings;  // (x, ring radius), poles excluded
    for (int i = 1; i <= n_cap; ++i) {
        const double a = std::numbers::pi / 2 * i / n_cap;
        rings.push_back({-half_length - radius * std::cos(a), radius * std::sin(a)});
    }
    for (int i = 1; i < n_side; ++i) rings.push_back({-half_length + 2 * half_length * i / n_side, radius});
    for (int i = n_cap; i >= 1; --i) {
        const double a = std::numbers::pi / 2 * i / n_cap;
        rings.push_back({half_length + radius * std::cos(a), radius * std::sin(a)});
    }
    TriMesh m;
    m.points.emplace_back(-half_length - radius, 0, 0);
    for (const auto& [x, r] : rings) {
        for (int j = 0; j < n_around; ++j) {
            const double phi = 2 * std::numbers::pi * j / n_around;
            m.points.emplace_back(x, r * std::cos(phi), r * std::sin(phi));
        }
    }
    m.points.emplace_back(half_length + radius, 0, 0);
    const int n_rings = static_cast<int>(rings.size());
    const int last_pole = static_cast<int>(m.points.size()) - 1;
    auto at = [&](int ring, int j) { return 1 + ring * n_around + (j % n_around); };
    // Wound so that the normals point outward (x grows along the profile, phi turns about +x).
    for (int j = 0; j < n_around; ++j) {
        m.triangles.push_back({0, at(0, j + 1), at(0, j)});
        for (int ring = 0; ring + 1 < n_rings; ++ring) {
            m.triangles.push_back({at(ring, j), at(ring, j + 1), at(ring + 1, j + 1)});
            m.triangles.push_back({at(ring, j), at(ring + 1, j + 1), at(ring + 1, j)});
        }
        m.triangles.push_back({last_pole, at(n_rings - 1, j), at(n_rings - 1, j + 1)});
    }
    return m;
}

/// n^3 unit cubes.
HexMesh hex_grid(int n)
{
    HexMesh mesh;
    auto id = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) mesh.points.emplace_back(i, j, k);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                      id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                      id(i, j + 1, k + 1)});
    return mesh;
}

std::vector<bool> boundary_points(const HexMesh& mesh)
{
    std::vector<bool> is_boundary(mesh.points.size(), false);
    for (const BoundaryQuad& quad : build_topology(mesh).boundary)
        for (int v : quad.corners) is_boundary[v] = true;
    return is_boundary;
}

/// The grid with its interior points moved by a seeded uniform offset in [-amount, amount]^3.
HexMesh interior_jittered_grid(int n, double amount, std::uint64_t seed)
{
    HexMesh mesh = hex_grid(n);
    const std::vector<bool> is_boundary = boundary_points(mesh);
    std::mt19937_64 random(seed);
    auto offset = [&] { return (static_cast<double>(random() >> 11) * 0x1.0p-53 * 2 - 1) * amount; };
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        const Vec3 shift(offset(), offset(), offset());
        if (!is_boundary[v]) mesh.points[v] += shift;
    }
    return mesh;
}

// --- benchmarks ---------------------------------------------------------------------------

void BM_TubularStructure(benchmark::State& state)
{
    const Skeleton skeleton = star(static_cast<int>(state.range(0)));
    TubularStructure structure;
    for (auto _ : state) {
        structure = build_tubular_structure(skeleton);
        benchmark::DoNotOptimize(structure);
    }
    state.SetComplexityN(state.range(0));
    state.counters["hexes"] = static_cast<double>(structure.mesh.hexes.size());
    state.counters["fallbacks"] = structure.stats.n_fallback_junctions;
}
BENCHMARK(BM_TubularStructure)
    ->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Arg(12)->Arg(16)->Arg(24)
    ->Unit(benchmark::kMillisecond)->Complexity();

void BM_Gridding(benchmark::State& state)
{
    const TubularStructure coarse = build_tubular_structure(star(6));
    TubularStructure gridded;
    for (auto _ : state) {
        gridded = refine_structure(coarse, static_cast<int>(state.range(0)));
        benchmark::DoNotOptimize(gridded);
    }
    state.SetComplexityN(static_cast<benchmark::IterationCount>(gridded.mesh.hexes.size()));
    state.counters["hexes"] = static_cast<double>(gridded.mesh.hexes.size());
}
BENCHMARK(BM_Gridding)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Complexity();

// A capsule of 32K triangles, its skeleton's structure gridded at level range(0).
void BM_Projection(benchmark::State& state, int n_threads)
{
    const double half_length = 4, radius = 1;
    const TriMesh surface = capsule_surface(half_length, radius, 128, 32, 64);
    const SurfaceIndex index(surface);
    const TubularStructure gridded = refine_structure(
        build_tubular_structure(capsule_skeleton(half_length, radius)), static_cast<int>(state.range(0)));
    set_thread_count(n_threads);
    ProjectedMesh projected;
    for (auto _ : state) {
        projected = project_to_surface(gridded.mesh, gridded.point_origin, surface, index);
        benchmark::DoNotOptimize(projected);
    }
    set_thread_count(0);
    state.SetComplexityN(projected.stats.n_boundary_points);
    state.counters["boundary_points"] = projected.stats.n_boundary_points;
    state.counters["surface_triangles"] = static_cast<double>(surface.triangles.size());
}
BENCHMARK_CAPTURE(BM_Projection, 1_thread, 1)
    ->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity();
BENCHMARK_CAPTURE(BM_Projection, 2_threads, 2)
    ->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity();

// The projection stage of `skelhex mesh` on CACTUS of ../shared/data (skipped without it): the
// gridded structure of a default run, projected with 1 or 2 threads.
void BM_ProjectionCactus(benchmark::State& state, int n_threads)
{
    const auto data = std::filesystem::path(SKELHEX_SHARED_DATA);
    const auto surface_path = data / "surfaces" / "cactus.obj";
    const auto skeleton_path = data / "skeletons" / "cactus.skel";
    if (!std::filesystem::exists(surface_path) || !std::filesystem::exists(skeleton_path)) {
        state.SkipWithError("shared data not found");
        return;
    }
    static const TriMesh surface = repair_surface(read_tri_mesh(surface_path).mesh).mesh;
    static const SurfaceIndex index(surface);
    static const PipelineResult run = run_pipeline(surface, read_skeleton(skeleton_path).skeleton);
    set_thread_count(n_threads);
    ProjectedMesh projected;
    for (auto _ : state) {
        projected = project_to_surface(run.gridded.mesh, run.gridded.point_origin, surface, index);
        benchmark::DoNotOptimize(projected);
    }
    set_thread_count(0);
    state.counters["boundary_points"] = projected.stats.n_boundary_points;
    state.counters["surface_triangles"] = static_cast<double>(surface.triangles.size());
}
BENCHMARK_CAPTURE(BM_ProjectionCactus, 1_thread, 1)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ProjectionCactus, 2_threads, 2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// Interior smoothing of a grid of range(0)^3 hexes, its interior jittered, boundary fixed:
// range(1) 1 factorises the Laplacian (sparse Cholesky), 0 solves it by conjugate gradients.
void BM_SmoothInterior(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const HexMesh mesh = interior_jittered_grid(n, 0.4, 9);
    const std::vector<bool> fixed = boundary_points(mesh);
    SmoothInteriorOptions options;
    options.max_direct_unknowns = state.range(1) ? std::numeric_limits<int>::max() : 0;
    for (auto _ : state) benchmark::DoNotOptimize(smooth_interior(mesh, fixed, options));
    state.SetComplexityN(static_cast<benchmark::IterationCount>(mesh.hexes.size()));
    state.counters["hexes"] = static_cast<double>(mesh.hexes.size());
}
BENCHMARK(BM_SmoothInterior)
    ->ArgsProduct({{16, 32, 48, 64}, {0, 1}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// A grid of range(0)^3 hexes, its interior jittered by 0.4 edge (some hexes inverted), boundary locked.
void BM_Untangle(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const HexMesh mesh = interior_jittered_grid(n, 0.4, 9);
    const std::vector<bool> locked = boundary_points(mesh);
    const std::vector<double> size(mesh.points.size(), 1.0);
    UntangleResult result;
    for (auto _ : state) {
        result = untangle(mesh, locked, size);
        benchmark::DoNotOptimize(result);
    }
    state.SetComplexityN(static_cast<benchmark::IterationCount>(mesh.hexes.size()));
    state.counters["hexes"] = static_cast<double>(mesh.hexes.size());
    state.counters["inverted_before"] = result.stats.n_inverted_before;
    state.counters["inverted_after"] = result.stats.n_inverted_after;
    state.counters["evaluations"] = result.stats.n_evaluations;
}
BENCHMARK(BM_Untangle)
    ->Arg(6)->Arg(10)->Arg(14)->Arg(18)->Arg(22)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity();

// evaluate_quality (no surface) of a grid of range(0)^3 hexes jittered by 0.1 edge.
void BM_Quality(benchmark::State& state, int n_threads)
{
    const HexMesh mesh = interior_jittered_grid(static_cast<int>(state.range(0)), 0.1, 3);
    set_thread_count(n_threads);
    QualityReport report;
    for (auto _ : state) {
        report = evaluate_quality(mesh);
        benchmark::DoNotOptimize(report);
    }
    set_thread_count(0);
    state.SetComplexityN(static_cast<benchmark::IterationCount>(mesh.hexes.size()));
    state.counters["hexes"] = static_cast<double>(mesh.hexes.size());
}
BENCHMARK_CAPTURE(BM_Quality, 1_thread, 1)
    ->Arg(10)->Arg(20)->Arg(30)->Arg(40)->Arg(60)->Unit(benchmark::kMillisecond)->UseRealTime()->Complexity();
BENCHMARK_CAPTURE(BM_Quality, 2_threads, 2)
    ->Arg(10)->Arg(20)->Arg(30)->Arg(40)->Arg(60)->Unit(benchmark::kMillisecond)->UseRealTime()->Complexity();

}  // namespace
