// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The output must not depend on the number of threads: the parallel stages run
// with 1, 2 and 3 threads on the example of the README and give the same bits.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/parallel.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/extract_skeleton.h"
#include "skelhex/stages/move_nodes_inside.h"
#include "skelhex/stages/project_to_surface.h"

namespace skelhex {
namespace {

const std::vector<int> thread_counts = {1, 2, 3};

// Bit-identical, not merely equal: 0.0 and -0.0 differ, a NaN equals itself.
bool same_bits(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

int n_points_differing(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    if (a.size() != b.size()) return -1;
    int n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        n += !(same_bits(a[i].x(), b[i].x()) && same_bits(a[i].y(), b[i].y()) &&
               same_bits(a[i].z(), b[i].z()));
    }
    return n;
}

void expect_same_quality(const QualityReport& a, const QualityReport& b, const std::string& what)
{
    EXPECT_TRUE(same_bits(a.min_sj, b.min_sj)) << what;
    EXPECT_TRUE(same_bits(a.mean_sj, b.mean_sj)) << what;
    EXPECT_TRUE(same_bits(a.max_sj, b.max_sj)) << what;
    EXPECT_EQ(a.worst_hex, b.worst_hex) << what;
    EXPECT_EQ(a.n_inverted, b.n_inverted) << what;
    EXPECT_EQ(a.n_degenerate, b.n_degenerate) << what;
    EXPECT_EQ(a.sj_histogram, b.sj_histogram) << what;
    ASSERT_EQ(a.distance.has_value(), b.distance.has_value()) << what;
    if (a.distance) {
        EXPECT_TRUE(same_bits(a.distance->mean_a_to_b, b.distance->mean_a_to_b)) << what;
        EXPECT_TRUE(same_bits(a.distance->mean_b_to_a, b.distance->mean_b_to_a)) << what;
        EXPECT_TRUE(same_bits(a.distance->hausdorff, b.distance->hausdorff)) << what;
    }
}

class Threads : public ::testing::Test {
protected:
    void TearDown() override { set_thread_count(0); }
};

TEST_F(Threads, thread_count_follows_the_setting)
{
    set_thread_count(3);
    EXPECT_EQ(thread_count(), 3);
    set_thread_count(0);
    EXPECT_GE(thread_count(), 1);
}

TEST_F(Threads, parallel_for_visits_every_index_once)
{
    for (int n_threads : thread_counts) {
        set_thread_count(n_threads);
        std::vector<int> visits(10007, 0);
        parallel_for(visits.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) ++visits[i];
        });
        EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), 10007) << n_threads << " threads";
    }
}

TEST_F(Threads, whole_pipeline_projection_and_quality_do_not_depend_on_the_thread_count)
{
    const test::Example example = test::bent_tube();
    set_thread_count(1);
    const PipelineResult reference = run_pipeline(example.surface, example.skeleton);
    ASSERT_GT(reference.projected.stats.n_boundary_points, 0);
    const QualityReport reference_projected_quality = evaluate_quality(reference.projected.mesh);
    const SurfaceIndex index(example.surface);

    for (int n_threads : thread_counts) {
        set_thread_count(n_threads);
        const std::string what = std::to_string(n_threads) + " threads";

        const ProjectedMesh projected = project_to_surface(
            reference.gridded.mesh, reference.gridded.point_origin, example.surface, index);
        EXPECT_EQ(n_points_differing(projected.mesh.points, reference.projected.mesh.points), 0) << what;
        EXPECT_EQ(projected.stats.n_closest_fallbacks, reference.projected.stats.n_closest_fallbacks) << what;

        expect_same_quality(evaluate_quality(reference.mesh(), example.surface, PipelineOptions{}.report_distance),
                            reference.quality, what);
        expect_same_quality(evaluate_quality(reference.projected.mesh), reference_projected_quality, what);

        if (n_threads == 1) continue;
        const PipelineResult run = run_pipeline(example.surface, example.skeleton);
        EXPECT_EQ(n_points_differing(run.projected.mesh.points, reference.projected.mesh.points), 0) << what;
        EXPECT_EQ(n_points_differing(run.mesh().points, reference.mesh().points), 0) << what;
        expect_same_quality(run.quality, reference.quality, what);
    }
}

TEST_F(Threads, skeleton_extraction_and_moving_nodes_inside_do_not_depend_on_the_thread_count)
{
    const test::Example example = test::bent_tube();
    const SurfaceIndex index(example.surface);
    // Every other node pushed off the axis by 1.2 radii, out of the tube: each is moved back in.
    Skeleton off_axis = example.skeleton;
    for (std::size_t v = 1; v < off_axis.points.size(); v += 2)
        off_axis.points[v].y() += 1.2 * off_axis.radii[v];

    set_thread_count(1);
    const ExtractedSkeleton extracted = extract_skeleton(example.surface);
    const MovedInside moved = move_nodes_inside(off_axis, index);
    ASSERT_GE(moved.n_moved, 10);
    for (int n_threads : {2, 3}) {
        set_thread_count(n_threads);
        const std::string what = std::to_string(n_threads) + " threads";
        if (n_threads == 3) {  // the flow is the slow part: once is enough
            const ExtractedSkeleton e = extract_skeleton(example.surface);
            EXPECT_EQ(n_points_differing(e.skeleton.points, extracted.skeleton.points), 0) << what;
            EXPECT_EQ(e.skeleton.edges, extracted.skeleton.edges) << what;
        }
        const MovedInside m = move_nodes_inside(off_axis, index);
        EXPECT_EQ(n_points_differing(m.skeleton.points, moved.skeleton.points), 0) << what;
        EXPECT_EQ(m.skeleton.radii, moved.skeleton.radii) << what;
        EXPECT_EQ(m.n_moved, moved.n_moved) << what;
    }
}

}  // namespace
}  // namespace skelhex
