// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "skelhex/stages/contact_surface.h"

namespace skelhex {
namespace {

// Empty when the quads tile the sphere (closed manifold, Euler characteristic 2, every contact
// edge in exactly two quads with opposite orientation, every vertex link one cycle) and every
// quad contains its direction.
std::string problems(const ContactSurface& surface, const std::vector<Vec3>& dirs)
{
    std::ostringstream why;
    if (surface.quads.size() != dirs.size()) why << surface.quads.size() << " quads for " << dirs.size() << "; ";
    std::map<std::pair<int, int>, int> directed;
    std::map<int, std::map<int, int>> link;  // vertex -> link edge from -> to
    std::set<int> used;
    for (const auto& q : surface.quads) {
        for (int k = 0; k < 4; ++k) {
            ++directed[{q[k], q[(k + 1) % 4]}];
            used.insert(q[k]);
            if (!link[q[k]].emplace(q[(k + 3) % 4], q[(k + 1) % 4]).second) why << "link of " << q[k] << " branches; ";
        }
    }
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1) {
            why << "edge " << edge.first << "-" << edge.second << " not shared by two quads; ";
        }
    }
    for (const auto& [v, next] : link) {
        int steps = 0;
        int at = next.begin()->first;
        do {
            const auto it = next.find(at);
            if (it == next.end()) break;
            at = it->second;
            ++steps;
        } while (at != next.begin()->first && steps <= static_cast<int>(next.size()));
        if (steps != static_cast<int>(next.size())) why << "link of " << v << " not one cycle; ";
    }
    const int euler = static_cast<int>(used.size()) - static_cast<int>(directed.size()) / 2 +
                      static_cast<int>(surface.quads.size());
    if (euler != 2) why << "Euler characteristic " << euler << "; ";
    if (used.size() != surface.corners.size()) why << "unused corners; ";
    for (const Vec3& c : surface.corners) {
        if (std::abs(c.norm() - 1) > 1e-9) why << "corner off the sphere; ";
    }
    for (size_t i = 0; i < dirs.size() && i < surface.quads.size(); ++i) {
        const auto& q = surface.quads[i];
        for (int k = 0; k < 4; ++k) {
            const double g = surface.corners[q[k]].cross(surface.corners[q[(k + 1) % 4]]).dot(dirs[i]);
            if (!(g > 0)) why << "direction " << i << " outside side " << k << " (" << g << "); ";
        }
    }
    if (why.str().empty() && !(surface.containment > 0)) why << "containment " << surface.containment << "; ";
    return why.str();
}

std::vector<Vec3> normalized(std::vector<Vec3> dirs)
{
    for (Vec3& d : dirs) d.normalize();
    return dirs;
}

std::vector<Vec3> around(int n, double elevation_deg)
{
    const double e = elevation_deg * std::numbers::pi / 180;
    std::vector<Vec3> dirs;
    for (int k = 0; k < n; ++k) {
        const double phi = 2 * std::numbers::pi * k / n;
        dirs.emplace_back(std::cos(e) * std::cos(phi), std::cos(e) * std::sin(phi), std::sin(e));
    }
    return dirs;
}

std::vector<Vec3> fibonacci(int n)
{
    std::vector<Vec3> dirs;
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k) {
        const double z = 1 - (2 * k + 1.0) / n, r = std::sqrt(1 - z * z);
        dirs.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
    }
    return dirs;
}

// Uniform on the sphere, or on the upper half (z > 0.1) when one_hemisphere is set.
std::vector<Vec3> random_directions(int n, std::mt19937_64& random, double min_separation_deg, bool one_hemisphere)
{
    std::normal_distribution<double> gauss;
    std::vector<Vec3> dirs;
    const double min_cos = std::cos(min_separation_deg * std::numbers::pi / 180);
    while (static_cast<int>(dirs.size()) < n) {
        Vec3 d = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
        if (one_hemisphere) d = Vec3(d.x(), d.y(), std::abs(d.z()) + 0.1).normalized();
        bool ok = true;
        for (const Vec3& e : dirs) ok = ok && d.dot(e) < min_cos;
        if (ok) dirs.push_back(d);
    }
    return dirs;
}

TEST(ContactSurface, named_junctions_are_tiled_and_contained)
{
    std::vector<Vec3> octopus = around(8, -35);
    octopus.emplace_back(0, 0, 1);
    std::vector<Vec3> stool = around(3, -40);
    stool.emplace_back(0, 0, 1);
    const std::map<std::string, std::vector<Vec3>> cases = {
        {"cube axes", {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()}},
        {"tetrahedron", normalized({Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)})},
        {"planar cross", {Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitX(), -Vec3::UnitY()}},
        {"T", {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY()}},
        {"tripod", around(3, -50)},
        {"tripod with trunk", stool},
        {"octopus of 9", octopus},
        {"ring of 8", around(8, 0)},
        {"Fibonacci 12", fibonacci(12)},
        {"hemisphere cone of 6", around(6, 50)},
    };
    for (const auto& [name, dirs] : cases) {
        const ContactSurface surface = build_contact_surface(dirs);
        EXPECT_EQ(problems(surface, dirs), "") << name;
    }
}

TEST(ContactSurface, planar_junctions_become_oranges)
{
    EXPECT_TRUE(build_contact_surface(around(8, 0)).is_orange);
    EXPECT_TRUE(build_contact_surface({Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY()}).is_orange);
    EXPECT_FALSE(build_contact_surface(fibonacci(12)).is_orange);
}

TEST(ContactSurface, is_deterministic)
{
    const std::vector<Vec3> dirs = fibonacci(9);
    const ContactSurface a = build_contact_surface(dirs), b = build_contact_surface(dirs);
    EXPECT_EQ(a.quads, b.quads);
    EXPECT_EQ(a.corners, b.corners);
}

// Measures the failure rate over seeded random junctions (below 1 %; docs/design.md).
TEST(ContactSurface, random_junctions_of_4_to_16_arms_are_tiled_and_contained)
{
    std::mt19937_64 random(4316);
    int trials = 0, failures = 0;
    std::string first;
    for (int n = 4; n <= 16; ++n) {
        for (int trial = 0; trial < 60; ++trial) {
            // A third of the sets in one hemisphere, where the hull has a back face.
            const std::vector<Vec3> dirs = random_directions(n, random, 20, trial % 3 == 2 && n <= 12);
            const std::string why = problems(build_contact_surface(dirs), dirs);
            ++trials;
            if (!why.empty()) {
                if (failures == 0) first = std::to_string(n) + " arms, trial " + std::to_string(trial) + ": " + why;
                ++failures;
            }
        }
    }
    std::cout << "contact surface failures: " << failures << " / " << trials << "\n";
    EXPECT_LE(failures, trials / 100) << "first: " << first;
}

}  // namespace
}  // namespace skelhex
