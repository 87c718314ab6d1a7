// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/boundary_coverage.h"

#include <vector>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/mesh/hex_topology.h"

namespace skelhex {
namespace {

/// One unit cube hex, its points as xyz.
struct Cube {
    HexMesh mesh = test::hex_grid(1, 1, 1);
    std::vector<BoundaryQuad> boundary = build_topology(mesh).boundary;
    std::vector<double> pos;

    Cube()
    {
        for (const Vec3& p : mesh.points) pos.insert(pos.end(), {p.x(), p.y(), p.z()});
    }

    int point_at(const Vec3& x) const
    {
        for (size_t v = 0; v < mesh.points.size(); ++v) {
            if ((mesh.points[v] - x).norm() < 1e-12) return static_cast<int>(v);
        }
        return no_index;
    }

    void move(int v, const Vec3& by)
    {
        for (int i = 0; i < 3; ++i) pos[3 * v + i] += by[i];
    }
};

TEST(BoundaryCoverage, a_sample_may_not_end_farther_than_its_start_distance)
{
    // A sample above the top face: pulling a top corner up brings the face nearer, pushing it
    // down takes the face away from the sample.
    Cube cube;
    const int top = cube.point_at(Vec3(1, 1, 1));
    const int bottom = cube.point_at(Vec3(1, 1, 0));
    ASSERT_NE(top, no_index);
    ASSERT_NE(bottom, no_index);
    const BoundaryCoverage coverage(cube.boundary, cube.pos, {Vec3(0.75, 0.75, 1.2)}, 0.0);
    EXPECT_TRUE(coverage.holds_at(cube.pos, top));

    Cube up = cube;
    up.move(top, Vec3(0, 0, 0.1));
    EXPECT_TRUE(coverage.holds_at(up.pos, top));

    Cube down = cube;
    down.move(top, Vec3(0, 0, -0.5));
    EXPECT_FALSE(coverage.holds_at(down.pos, top));
    // Only the quads at the point asked about count: the bottom corner's hold none that moved
    // the sample's face.
    EXPECT_TRUE(coverage.holds_at(down.pos, bottom));
}

TEST(BoundaryCoverage, a_sample_on_the_boundary_may_move_off_it_by_the_tolerance)
{
    // A sample on the top face's centre: the face may leave it by up to the tolerance.
    Cube cube;
    const int top = cube.point_at(Vec3(1, 1, 1));
    const BoundaryCoverage coverage(cube.boundary, cube.pos, {Vec3(0.5, 0.5, 1)}, 0.1);
    // Moving one corner down by d moves the face's centre down by d / 4.
    Cube near = cube;
    near.move(top, Vec3(0, 0, -0.3));
    EXPECT_TRUE(coverage.holds_at(near.pos, top));
    Cube far = cube;
    far.move(top, Vec3(0, 0, -0.6));
    EXPECT_FALSE(coverage.holds_at(far.pos, top));
}

TEST(BoundaryCoverage, guards_nothing_when_empty)
{
    Cube cube;
    cube.move(0, Vec3(5, 5, 5));
    EXPECT_TRUE(BoundaryCoverage().holds_at(cube.pos, 0));
    const BoundaryCoverage no_samples(cube.boundary, Cube().pos, {}, 0.0);
    EXPECT_TRUE(no_samples.holds_at(cube.pos, 0));
}

}  // namespace
}  // namespace skelhex
