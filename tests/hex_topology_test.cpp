// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/hex_topology.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace skelhex {
namespace {

/// A 2 x 1 x 1 grid stretched along x: its hexes are 3 x 1 x 0.5 boxes.
HexMesh boxes()
{
    HexMesh mesh = test::hex_grid(2, 1, 1);
    for (Vec3& p : mesh.points) p = Vec3(3 * p.x(), p.y(), 0.5 * p.z());
    return mesh;
}

TEST(EdgeLengths, mean_and_shortest_at_every_point)
{
    const HexMesh mesh = boxes();
    const std::vector<double> mean = mean_edge_lengths(mesh);
    const std::vector<double> shortest = shortest_edge_lengths(mesh);
    ASSERT_EQ(mean.size(), mesh.points.size());
    ASSERT_EQ(shortest.size(), mesh.points.size());
    for (size_t v = 0; v < mesh.points.size(); ++v) {
        EXPECT_DOUBLE_EQ(shortest[v], 0.5) << "point " << v;
        // A point on the middle plane x = 3 has two x edges (one per hex), the others one; the
        // y and z edges are counted once per hex holding them.
        const bool middle = mesh.points[v].x() == 3;
        const double expected = middle ? (2 * 3 + 2 * 1 + 2 * 0.5) / 6 : (3 + 1 + 0.5) / 3;
        EXPECT_DOUBLE_EQ(mean[v], expected) << "point " << v;
    }
}

TEST(EdgeLengths, a_point_of_no_hex_gets_one)
{
    HexMesh mesh = boxes();
    mesh.points.emplace_back(10, 10, 10);
    EXPECT_EQ(shortest_edge_lengths(mesh).back(), 1);
    EXPECT_EQ(mean_edge_lengths(mesh).back(), 1);
}

}  // namespace
}  // namespace skelhex
