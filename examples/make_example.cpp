// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// Generates the example of the README: a bent capsule (a tube along a 120 degree arc of a
// circle, closed by two half-spheres) as a triangle surface and its curve-skeleton, both made
// here from formulas.
//
//   skelhex_make_example OUTPUT_DIR   writes bent_tube.obj and bent_tube.skel

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"

namespace {

using skelhex::Vec3;

constexpr double bend_radius = 2.0;
constexpr double tube_radius = 0.5;
constexpr double arc_angle = 2 * std::numbers::pi / 3;

Vec3 axis_point(double t)
{
    const double phi = arc_angle * t;
    return bend_radius * Vec3(std::cos(phi), 0, std::sin(phi));
}

// Point of the capsule: t in [0, 1] along the arc; the half-spheres are t < 0 and t > 1 in the
// sense that `lift` in [-1, 1] (sine of the polar angle) moves along the end tangents.
Vec3 capsule_point(double t, double theta, double lift)
{
    const double end = t <= 0 ? 0.0 : 1.0;
    const double phi = arc_angle * end;
    const Vec3 radial(std::cos(phi), 0, std::sin(phi));
    const Vec3 tangent(-std::sin(phi), 0, std::cos(phi));
    if (lift == 0) {
        const double along = arc_angle * t;
        const Vec3 r(std::cos(along), 0, std::sin(along));
        return axis_point(t) + tube_radius * (std::cos(theta) * r + std::sin(theta) * Vec3::UnitY());
    }
    const double ring = std::sqrt(1 - lift * lift);
    return axis_point(end) + tube_radius * (ring * (std::cos(theta) * radial + std::sin(theta) * Vec3::UnitY()) +
                                            lift * tangent);
}

skelhex::TriMesh surface(int n_around, int n_along, int n_cap)
{
    // Rings from the tip of the start half-sphere to the tip of the end one; the tips are
    // single points.
    struct Ring {
        double t, lift;
    };
    std::vector<Ring> rings;
    for (int k = n_cap - 1; k > 0; --k) rings.push_back({0, -std::sin(0.5 * std::numbers::pi * k / n_cap)});
    for (int i = 0; i <= n_along; ++i) rings.push_back({double(i) / n_along, 0});
    for (int k = 1; k < n_cap; ++k) rings.push_back({1, std::sin(0.5 * std::numbers::pi * k / n_cap)});

    skelhex::TriMesh mesh;
    for (const Ring& ring : rings) {
        for (int j = 0; j < n_around; ++j) {
            mesh.points.push_back(capsule_point(ring.t, 2 * std::numbers::pi * j / n_around, ring.lift));
        }
    }
    const int n_rings = static_cast<int>(rings.size());
    auto id = [&](int i, int j) { return i * n_around + (j % n_around); };
    for (int i = 0; i + 1 < n_rings; ++i) {
        for (int j = 0; j < n_around; ++j) {
            mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
            mesh.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
        }
    }
    const int first_tip = static_cast<int>(mesh.points.size());
    mesh.points.push_back(capsule_point(0, 0, -1));
    mesh.points.push_back(capsule_point(1, 0, 1));
    for (int j = 0; j < n_around; ++j) {
        mesh.triangles.push_back({first_tip, id(0, j + 1), id(0, j)});
        mesh.triangles.push_back({first_tip + 1, id(n_rings - 1, j), id(n_rings - 1, j + 1)});
    }
    return mesh;
}

skelhex::Skeleton skeleton(int n_nodes)
{
    skelhex::Skeleton s;
    for (int i = 0; i < n_nodes; ++i) {
        s.points.push_back(axis_point(double(i) / (n_nodes - 1)));
        s.radii.push_back(tube_radius);
        if (i > 0) s.edges.push_back({i - 1, i});
    }
    return s;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: skelhex_make_example OUTPUT_DIR\n");
        return 1;
    }
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    skelhex::write_tri_mesh(dir / "bent_tube.obj", surface(48, 64, 12));
    skelhex::write_skeleton(dir / "bent_tube.skel", skeleton(41));
    return 0;
}
