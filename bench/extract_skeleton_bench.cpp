// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Time of automatic skeleton extraction against surface size: generated tori of 5K to 100K
// triangles (decimated to ExtractSkeletonOptions::max_triangles before the flow), then the
// synthetic shapes of ../shared/data when they are there. Target: 3 s for 50K triangles.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/stages/extract_skeleton.h"

namespace {

using namespace skelhex;

/// A torus of ring radius 3 and tube radius 1 with about n_triangles triangles.
TriMesh torus(int n_triangles)
{
    const int n_v = std::max(3, static_cast<int>(std::lround(std::sqrt(n_triangles / 6.0))));
    const int n_u = 3 * n_v;
    TriMesh m;
    for (int i = 0; i < n_u; ++i)
        for (int j = 0; j < n_v; ++j) {
            const double u = 2 * std::numbers::pi * i / n_u, v = 2 * std::numbers::pi * j / n_v;
            m.points.push_back(Vec3((3 + std::cos(v)) * std::cos(u), (3 + std::cos(v)) * std::sin(u),
                                    std::sin(v)));
        }
    auto at = [&](int i, int j) { return (i % n_u) * n_v + (j % n_v); };
    for (int i = 0; i < n_u; ++i)
        for (int j = 0; j < n_v; ++j) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

void run(benchmark::State& state, const TriMesh& surface)
{
    ExtractSkeletonStats stats;
    for (auto _ : state) {
        ExtractedSkeleton extracted = extract_skeleton(surface);
        stats = extracted.stats;
        benchmark::DoNotOptimize(extracted);
    }
    state.SetComplexityN(static_cast<benchmark::IterationCount>(surface.triangles.size()));
    state.counters["triangles"] = static_cast<double>(surface.triangles.size());
    state.counters["used"] = stats.n_triangles_used;
    state.counters["nodes"] = stats.n_nodes;
    state.counters["cycles"] = stats.n_cycles;
    state.counters["decimation_s"] = stats.seconds_decimation;
    state.counters["flow_s"] = stats.seconds_flow;
}

void BM_ExtractTorus(benchmark::State& state)
{
    const TriMesh surface = torus(static_cast<int>(state.range(0)));
    run(state, surface);
}
BENCHMARK(BM_ExtractTorus)
    ->Arg(5000)->Arg(12000)->Arg(25000)->Arg(50000)->Arg(100000)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity();

void BM_ExtractSynthetic(benchmark::State& state, const std::string& name)
{
    const auto path = std::filesystem::path(SKELHEX_SHARED_DATA) / "synthetic" / (name + ".obj");
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("shared data not found");
        return;
    }
    const TriMesh surface = repair_surface(read_tri_mesh(path).mesh).mesh;
    run(state, surface);
}
BENCHMARK_CAPTURE(BM_ExtractSynthetic, humanoid, std::string("humanoid"))
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExtractSynthetic, star6, std::string("star6"))
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExtractSynthetic, torus, std::string("torus"))
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
