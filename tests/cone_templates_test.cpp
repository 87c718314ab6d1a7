// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/cone_templates.h"

namespace skelhex {
namespace {

using Corners = std::array<Vec3, 8>;

// A frustum of square sections along z: bottom side `bottom` at z0, top side `top` at z1,
// the top shifted sideways by `shear`.
Corners frustum(double bottom, double top, double z0 = 0, double z1 = 1, const Vec3& shear = Vec3::Zero())
{
    const double b = bottom / 2, t = top / 2;
    return {{Vec3(-b, -b, z0), Vec3(b, -b, z0), Vec3(b, b, z0), Vec3(-b, b, z0),
             Vec3(-t, -t, z1) + shear, Vec3(t, -t, z1) + shear, Vec3(t, t, z1) + shear, Vec3(-t, t, z1) + shear}};
}

Corners unit_cube() { return frustum(1, 1); }

// The hex split n x n in its section (and once along its height), as a regular grid would be.
HexMesh regular_split(const Corners& corners, int n)
{
    HexMesh mesh;
    auto id = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) mesh.points.push_back(trilinear(corners, Vec3(double(i) / n, double(j) / n, k)));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            mesh.hexes.push_back({id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0),
                                  id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1)});
    return mesh;
}

HexMesh as_mesh(const ConeTemplate& t) { return {t.points, t.hexes}; }

// Appends `part`, merging its points with equal (to 1e-9) points already there.
class MeshAssembly {
public:
    void add(const HexMesh& part, const Vec3& offset = Vec3::Zero())
    {
        std::vector<int> ids;
        for (const Vec3& p : part.points) ids.push_back(point(p + offset));
        for (const auto& hex : part.hexes) {
            std::array<int, 8> h;
            for (int c = 0; c < 8; ++c) h[c] = ids[hex[c]];
            mesh_.hexes.push_back(h);
        }
    }
    const HexMesh& mesh() const { return mesh_; }

private:
    int point(const Vec3& p)
    {
        const std::array<long long, 3> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
        const auto [it, inserted] = ids_.try_emplace(key, static_cast<int>(mesh_.points.size()));
        if (inserted) mesh_.points.push_back(p);
        return it->second;
    }
    HexMesh mesh_;
    std::map<std::array<long long, 3>, int> ids_;
};

// Conforming, one component, closed manifold boundary of genus 0, every hex positive.
std::string problems(const HexMesh& mesh)
{
    const QualityReport r = evaluate_quality(mesh);
    std::ostringstream why;
    if (!r.is_conforming()) why << "not conforming; ";
    if (!r.boundary.is_closed_manifold()) why << "boundary not closed manifold; ";
    if (r.boundary.genus != 0) why << "genus " << r.boundary.genus << "; ";
    if (r.n_components != 1) why << r.n_components << " components; ";
    if (r.n_inverted > 0) why << r.n_inverted << " inverted (min SJ " << r.min_sj << "); ";
    return why.str();
}

std::string hexcheck_problems(const HexMesh& mesh)
{
    if (!test::hexcheck()) return "";
    const auto path = test::temp_dir() / "cones.mesh";
    write_hex_mesh(path, mesh);
    const auto result =
        test::run_command("/usr/bin/python3 '" + test::hexcheck()->string() + "' '" + path.string() + "' -q 2>&1");
    return result.exit_code == 0 ? "" : "hexcheck exit " + std::to_string(result.exit_code) + ": " + result.output;
}

// Boundary quads of the mesh whose four corners lie on the plane z = z.
int quads_on_plane(const HexMesh& mesh, double z)
{
    const HexTopology topology = build_topology(mesh);
    int n = 0;
    for (const BoundaryQuad& q : topology.boundary) {
        bool on = true;
        for (int id : q.corners) on = on && std::abs(mesh.points[id].z() - z) < 1e-9;
        n += on;
    }
    return n;
}

TEST(ConeTemplates, each_template_on_a_cube_is_valid_with_the_expected_faces)
{
    for (int k : {1, 2, 3, 4}) {
        const ConeTemplate t = cone_template(unit_cube(), k);
        const HexMesh mesh = as_mesh(t);
        EXPECT_EQ(mesh.hexes.size(), 9u * k * k) << k;
        EXPECT_EQ(problems(mesh), "") << k;
        EXPECT_EQ(quads_on_plane(mesh, 0), k * k) << k;
        EXPECT_EQ(quads_on_plane(mesh, 1), 4 * k * k) << k;
        ASSERT_EQ(t.uvw.size(), t.points.size());
        for (size_t i = 0; i < t.points.size(); ++i) {
            EXPECT_LT((t.points[i] - (t.uvw[i] - Vec3(0.5, 0.5, 0))).norm(), 1e-12);
        }
        if (k <= 2) std::cout << "cone " << k << "x" << k << " -> " << 2 * k << "x" << 2 * k
                              << " on a cube: " << mesh.hexes.size() << " hexes, min SJ "
                              << evaluate_quality(mesh).min_sj << "\n";
    }
}

TEST(ConeTemplates, templates_on_tapered_and_sheared_frustums_are_valid)
{
    MeshAssembly all;
    int n = 0;
    for (int k : {1, 2}) {
        for (const Corners& c : {frustum(1, 2.5), frustum(2.5, 1), frustum(1, 2, 0, 0.6), frustum(1, 2, 0, 1, Vec3(0.4, -0.2, 0))}) {
            const HexMesh mesh = as_mesh(cone_template(c, k));
            const QualityReport r = evaluate_quality(mesh);
            EXPECT_EQ(problems(mesh), "") << k << " case " << n;
            std::cout << "cone " << k << " frustum case " << n % 4 << ": min SJ " << r.min_sj << "\n";
            all.add(mesh, Vec3(10.0 * ++n, 0, 0));
        }
    }
    EXPECT_EQ(hexcheck_problems(all.mesh()), "");
}

// A regular hex, the 1 -> 2 cone, the 2 -> 4 cone and a 4 x 4 split hex stacked along z; the
// section side grows by `growth` per hex.
HexMesh chain(double growth)
{
    MeshAssembly assembly;
    std::array<double, 5> side{1, growth, growth * growth, growth * growth * growth, growth * growth * growth * growth};
    assembly.add(regular_split(frustum(side[0], side[1], 0, 1), 1));
    assembly.add(as_mesh(cone_1x1_to_2x2(frustum(side[1], side[2], 1, 2))));
    assembly.add(as_mesh(cone_2x2_to_4x4(frustum(side[2], side[3], 2, 3))));
    assembly.add(regular_split(frustum(side[3], side[4], 3, 4), 4));
    return assembly.mesh();
}

TEST(ConeTemplates, chains_of_templates_between_regular_hexes_conform)
{
    MeshAssembly all;
    for (double growth : {1.0, 1.4, 2.0}) {
        const HexMesh mesh = chain(growth);
        EXPECT_EQ(mesh.hexes.size(), 1u + 9 + 36 + 16) << growth;
        EXPECT_EQ(problems(mesh), "") << "growth " << growth;
        all.add(mesh, Vec3(100 * growth, 0, 0));
    }
    EXPECT_EQ(hexcheck_problems(all.mesh()), "");
}

TEST(ConeTemplates, even_templates_side_by_side_conform)
{
    // Four 2 -> 4 cones in a 2 x 2 block, under a 8 x 8 split and over a 4 x 4 split.
    MeshAssembly assembly;
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
            const Vec3 offset(i, j, 0);
            Corners below = unit_cube(), cone = frustum(1, 1, 1, 2), above = frustum(1, 1, 2, 3);
            for (Corners* c : {&below, &cone, &above})
                for (Vec3& p : *c) p += offset;
            assembly.add(regular_split(below, 2));
            assembly.add(as_mesh(cone_2x2_to_4x4(cone)));
            assembly.add(regular_split(above, 4));
        }
    }
    EXPECT_EQ(problems(assembly.mesh()), "");
    EXPECT_EQ(hexcheck_problems(assembly.mesh()), "");
}

TEST(ConeTemplates, rejects_a_tip_without_cells)
{
    EXPECT_THROW(cone_template(unit_cube(), 0), InputError);
}

}  // namespace
}  // namespace skelhex
