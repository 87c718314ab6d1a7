// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <map>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include <unistd.h>

#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/surface_repair.h"

namespace skelhex::test {

Example bent_tube()
{
    const std::filesystem::path dir = std::filesystem::path(SKELHEX_SOURCE_DIR) / "examples";
    return {repair_surface(read_tri_mesh(dir / "bent_tube.obj").mesh).mesh,
            read_skeleton(dir / "bent_tube.skel").skeleton};
}

HexMesh hex_grid(int nx, int ny, int nz)
{
    HexMesh mesh;
    auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    for (int k = 0; k <= nz; ++k) {
        for (int j = 0; j <= ny; ++j) {
            for (int i = 0; i <= nx; ++i) mesh.points.emplace_back(i, j, k);
        }
    }
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
                                      id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1),
                                      id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
            }
        }
    }
    return mesh;
}

HexMesh hex_ring(int n_around)
{
    // Section: 3 x 3 points at radii 2, 2.5, 3 and heights 0, 0.5, 1.
    HexMesh mesh;
    auto id = [&](int a, int r, int z) { return (a % n_around) * 9 + r * 3 + z; };
    for (int a = 0; a < n_around; ++a) {
        const double phi = 2 * std::numbers::pi * a / n_around;
        for (int r = 0; r < 3; ++r) {
            for (int z = 0; z < 3; ++z) {
                const double radius = 2 + 0.5 * r;
                mesh.points.emplace_back(radius * std::cos(phi), radius * std::sin(phi), 0.5 * z);
            }
        }
    }
    for (int a = 0; a < n_around; ++a) {
        for (int r = 0; r < 2; ++r) {
            for (int z = 0; z < 2; ++z) {
                // radial (x), angular (y), vertical (z): right-handed.
                mesh.hexes.push_back({id(a, r, z), id(a, r + 1, z), id(a + 1, r + 1, z),
                                      id(a + 1, r, z), id(a, r, z + 1), id(a, r + 1, z + 1),
                                      id(a + 1, r + 1, z + 1), id(a + 1, r, z + 1)});
            }
        }
    }
    return mesh;
}

HexMesh jittered(const HexMesh& mesh, double amount, std::uint64_t seed)
{
    std::mt19937_64 random(seed);
    auto uniform = [&] {
        return (static_cast<double>(random() >> 11) * 0x1.0p-53 * 2 - 1) * amount;
    };
    HexMesh result = mesh;
    for (Vec3& p : result.points) p += Vec3(uniform(), uniform(), uniform());
    return result;
}

TriMesh subdivided_on_unit_sphere(TriMesh mesh, int levels)
{
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<int, int>, int> middle;
        auto mid = [&](int a, int b) {
            auto [it, inserted] = middle.try_emplace({std::min(a, b), std::max(a, b)}, 0);
            if (inserted) {
                mesh.points.push_back((mesh.points[a] + mesh.points[b]).normalized());
                it->second = static_cast<int>(mesh.points.size()) - 1;
            }
            return it->second;
        };
        std::vector<std::array<int, 3>> finer;
        for (const auto& t : mesh.triangles) {
            const int ab = mid(t[0], t[1]);
            const int bc = mid(t[1], t[2]);
            const int ca = mid(t[2], t[0]);
            finer.push_back({t[0], ab, ca});
            finer.push_back({t[1], bc, ab});
            finer.push_back({t[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        mesh.triangles = std::move(finer);
    }
    return mesh;
}

Example revolved(const std::function<double(double)>& radius, double length, int n_around)
{
    // Rings (z, radius) from the tip of one half-sphere to the tip of the other; the tips are points.
    std::vector<std::pair<double, double>> rings;
    const int n_cap = 16;
    const double r0 = radius(0), r1 = radius(length);
    for (int k = 1; k < n_cap; ++k) {
        const double phi = 0.5 * std::numbers::pi * k / n_cap;
        rings.push_back({-r0 * std::cos(phi), r0 * std::sin(phi)});
    }
    const int n_along = static_cast<int>(std::ceil(length / 0.02));
    for (int i = 0; i <= n_along; ++i) rings.push_back({length * i / n_along, radius(length * i / n_along)});
    for (int k = n_cap - 1; k > 0; --k) {
        const double phi = 0.5 * std::numbers::pi * k / n_cap;
        rings.push_back({length + r1 * std::cos(phi), r1 * std::sin(phi)});
    }
    Example shape;
    TriMesh& m = shape.surface;
    m.points.push_back({0, 0, -r0});
    for (const auto& [z, r] : rings) {
        for (int j = 0; j < n_around; ++j) {
            const double theta = 2 * std::numbers::pi * j / n_around;
            m.points.push_back({r * std::cos(theta), r * std::sin(theta), z});
        }
    }
    m.points.push_back({0, 0, length + r1});
    const int n_rings = static_cast<int>(rings.size()), last = static_cast<int>(m.points.size()) - 1;
    auto id = [&](int ring, int j) { return 1 + ring * n_around + j % n_around; };
    for (int j = 0; j < n_around; ++j) {
        m.triangles.push_back({0, id(0, j + 1), id(0, j)});
        m.triangles.push_back({last, id(n_rings - 1, j), id(n_rings - 1, j + 1)});
        for (int i = 0; i + 1 < n_rings; ++i) {
            m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
        }
    }
    const int n_nodes = static_cast<int>(std::ceil(length / 0.1)) + 1;
    for (int i = 0; i < n_nodes; ++i) {
        const double z = length * i / (n_nodes - 1);
        shape.skeleton.points.push_back({0, 0, z});
        shape.skeleton.radii.push_back(radius(z));
        if (i > 0) shape.skeleton.edges.push_back({i - 1, i});
    }
    return shape;
}

Example head_on_neck(double regrowth)
{
    const double base = 1, neck = 0.45, head = neck * std::sqrt(regrowth);
    auto blend = [](double from, double to, double t) {
        t = std::clamp(t, 0.0, 1.0);
        return from + (to - from) * t * t * (3 - 2 * t);
    };
    auto radius = [=](double z) {
        if (z < 3.0) return blend(base, neck, (z - 2.5) / 0.5);
        return blend(neck, head, (z - 5.0) / 0.4);
    };
    return revolved(radius, 5.4 + 2 * std::max(head, 0.5));
}

TriMesh octahedron_sphere(int levels)
{
    TriMesh m;
    m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                   {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return subdivided_on_unit_sphere(std::move(m), levels);
}

int add_graded_arm(Skeleton& s, int from, const Vec3& dir, int n_nodes,
                   const std::function<double(int)>& radius)
{
    int previous = from;
    double t = 1.5 * s.radii[from];
    for (int k = 0; k < n_nodes; ++k) {
        s.points.push_back(s.points[from] + t * dir.normalized());
        s.radii.push_back(radius(k));
        const int id = static_cast<int>(s.points.size()) - 1;
        s.edges.push_back({previous, id});
        previous = id;
        t += radius(k);
    }
    return previous;
}

std::filesystem::path temp_dir()
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "skelhex_test";
    if (info) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    const auto dir = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void missing_requirement(const std::string& what)
{
    if (std::getenv("CI")) ADD_FAILURE() << what << " (required when CI is set)";
}

std::optional<std::filesystem::path> shared_data(const std::string& relative)
{
    const std::filesystem::path path = std::filesystem::path(SKELHEX_SHARED_DATA) / relative;
    if (!std::filesystem::exists(path)) {
        missing_requirement("shared data not found: " + path.string());
        return std::nullopt;
    }
    return path;
}

CommandResult run_command(const std::string& command)
{
    CommandResult result;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return result;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

CliResult run_cli(const std::string& arguments)
{
    std::string err_path = (std::filesystem::temp_directory_path() / "skelhex_cli_XXXXXX").string();
    const int fd = mkstemp(err_path.data());
    if (fd >= 0) close(fd);
    const CommandResult run =
        run_command(quoted(std::filesystem::path(SKELHEX_CLI)) + " " + arguments + " 2>" +
                    quoted(std::filesystem::path(err_path)));
    CliResult result{run.exit_code, run.output, ""};
    std::ifstream in(err_path);
    result.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::filesystem::remove(err_path);
    return result;
}

std::vector<std::string> text_lines(const std::string& text)
{
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string quoted(const std::filesystem::path& path)
{
    // Appended, not "'" + s: GCC 12 warns falsely (-Wrestrict) on that.
    return std::string("'").append(path.string()).append("'");
}

std::optional<std::filesystem::path> hexcheck()
{
    static const std::optional<std::filesystem::path> found = []() -> std::optional<std::filesystem::path> {
        const std::filesystem::path path = SKELHEX_HEXCHECK;
        if (!std::filesystem::exists(path)) return std::nullopt;
        if (run_command("/usr/bin/python3 -c 'import numpy, scipy' 2>/dev/null").exit_code != 0) return std::nullopt;
        return path;
    }();
    if (!found) missing_requirement(std::string("hexcheck or python3-numpy/scipy not available: ") + SKELHEX_HEXCHECK);
    return found;
}

}  // namespace skelhex::test
