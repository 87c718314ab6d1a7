// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/vtk_polydata.h"

namespace skelhex {
namespace {

std::array<int, 3> triangle(const VtkCells& cells, std::int64_t a, std::int64_t b, std::int64_t c)
{
    return {static_cast<int>(cells.connectivity[a]), static_cast<int>(cells.connectivity[b]),
            static_cast<int>(cells.connectivity[c])};
}

struct Counts {
    int quads = 0, polygons = 0, degenerate = 0, strips = 0;
};

void add_polygons(const VtkCells& polys, const std::vector<Vec3>& points, TriMesh& mesh, Counts& counts)
{
    for (std::size_t c = 0; c < polys.size(); ++c) {
        const std::int64_t first = polys.offsets[c];
        const std::int64_t n = polys.offsets[c + 1] - first;
        if (n < 3) {
            ++counts.degenerate;
        } else if (n == 3) {
            mesh.triangles.push_back(triangle(polys, first, first + 1, first + 2));
        } else if (n == 4) {
            ++counts.quads;
            const auto p = [&](int k) { return points[polys.connectivity[first + k]]; };
            if ((p(0) - p(2)).squaredNorm() <= (p(1) - p(3)).squaredNorm()) {
                mesh.triangles.push_back(triangle(polys, first, first + 1, first + 2));
                mesh.triangles.push_back(triangle(polys, first, first + 2, first + 3));
            } else {
                mesh.triangles.push_back(triangle(polys, first, first + 1, first + 3));
                mesh.triangles.push_back(triangle(polys, first + 1, first + 2, first + 3));
            }
        } else {
            ++counts.polygons;
            for (std::int64_t k = 1; k + 1 < n; ++k) mesh.triangles.push_back(triangle(polys, first, first + k, first + k + 1));
        }
    }
}

void add_strips(const VtkCells& strips, TriMesh& mesh, Counts& counts)
{
    for (std::size_t c = 0; c < strips.size(); ++c) {
        ++counts.strips;
        const std::int64_t first = strips.offsets[c];
        for (std::int64_t k = first; k + 2 < strips.offsets[c + 1]; ++k) {
            const bool even = (k - first) % 2 == 0;
            mesh.triangles.push_back(even ? triangle(strips, k, k + 1, k + 2) : triangle(strips, k + 1, k, k + 2));
        }
    }
}

}  // namespace

TriMeshRead parse_vtk_surface(std::string_view data, const std::string& file, bool xml)
{
    const VtkPolyData poly = xml ? parse_vtk_xml_polydata(data, file) : parse_vtk_legacy_polydata(data, file);
    if (poly.points.size() > static_cast<std::size_t>(INT32_MAX)) throw InputError(file + ": too many points");
    TriMeshRead read;
    read.mesh.points = poly.points;
    Counts counts;
    add_polygons(poly.polys, poly.points, read.mesh, counts);
    add_strips(poly.strips, read.mesh, counts);
    if (read.mesh.triangles.empty()) {
        throw InputError(file + ": no polygons" +
                         (poly.lines.size() > 0 ? " (only lines: a centerline is read as a skeleton)" : ""));
    }
    if (counts.quads > 0) read.warnings.push_back(std::to_string(counts.quads) + " quads split into triangles");
    if (counts.polygons > 0) read.warnings.push_back(std::to_string(counts.polygons) + " polygons of more than 4 sides fan-triangulated");
    if (counts.strips > 0) read.warnings.push_back(std::to_string(counts.strips) + " triangle strips split into triangles");
    if (counts.degenerate > 0) read.warnings.push_back(std::to_string(counts.degenerate) + " polygons of fewer than 3 points dropped");
    if (poly.lines.size() > 0) read.warnings.push_back(std::to_string(poly.lines.size()) + " lines ignored");
    return read;
}

}  // namespace skelhex
