// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/io/vtk_polydata.h"

namespace skelhex {
namespace {

constexpr std::string_view radius_array = "MaximumInscribedSphereRadius";

double box_diagonal(const std::vector<Vec3>& points)
{
    Vec3 lo = points.front(), hi = points.front();
    for (const Vec3& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

/// Gives the same node to points within `tolerance` of each other (a hash grid of that size).
class PointWelder {
public:
    explicit PointWelder(double tolerance) : tolerance_(tolerance) {}

    /// The node at `p`, new when none is near; `created` tells which.
    int node_at(const Vec3& p, Skeleton& skeleton, double radius, bool& created)
    {
        const std::array<std::int64_t, 3> cell = cell_of(p);
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find(key({cell[0] + dx, cell[1] + dy, cell[2] + dz}));
                    if (it == cells_.end()) continue;
                    for (const int v : it->second) {
                        if ((skeleton.points[v] - p).norm() <= tolerance_) {
                            created = false;
                            return v;
                        }
                    }
                }
            }
        }
        const int v = static_cast<int>(skeleton.points.size());
        skeleton.points.push_back(p);
        skeleton.radii.push_back(radius);
        cells_[key(cell)].push_back(v);
        created = true;
        return v;
    }

private:
    std::array<std::int64_t, 3> cell_of(const Vec3& p) const
    {
        const double size = tolerance_ > 0 ? tolerance_ : 1.0;
        std::array<std::int64_t, 3> cell{};
        for (int c = 0; c < 3; ++c) cell[c] = static_cast<std::int64_t>(std::clamp(std::floor(p[c] / size), -4e18, 4e18));
        return cell;
    }

    static std::uint64_t key(const std::array<std::int64_t, 3>& c)
    {
        std::uint64_t h = 1469598103934665603ull;
        for (const std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
        return h;
    }

    double tolerance_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

std::vector<double> radii_of(const VtkPolyData& poly, const std::string& file, std::vector<std::string>& warnings)
{
    const auto it = poly.point_arrays.find(std::string(radius_array));
    if (it == poly.point_arrays.end()) {
        warnings.push_back("no point array " + std::string(radius_array) + ": radii unknown");
        return std::vector<double>(poly.points.size(), 0.0);
    }
    const VtkPointArray& array = it->second;
    std::vector<double> radii(poly.points.size());
    for (std::size_t v = 0; v < radii.size(); ++v) {
        radii[v] = array.values[v * array.n_components];
        if (!std::isfinite(radii[v]) || radii[v] < 0) {
            throw InputError(file + ": point " + std::to_string(v) + " has radius " + std::to_string(radii[v]) +
                             " in " + std::string(radius_array));
        }
    }
    return radii;
}

}  // namespace

SkeletonRead parse_vtp_centerlines(std::string_view data, const std::string& file)
{
    const VtkPolyData poly = parse_vtk_xml_polydata(data, file);
    if (poly.lines.size() == 0) {
        throw InputError(file + ": no lines" + (poly.polys.size() > 0 ? " (only polygons: a surface, not a centerline)" : ""));
    }
    SkeletonRead read;
    const std::vector<double> radii = radii_of(poly, file, read.warnings);
    PointWelder welder(1e-6 * box_diagonal(poly.points));
    std::set<std::pair<int, int>> edges;
    int n_welded = 0, n_zero_length = 0, n_single = 0;
    for (std::size_t c = 0; c < poly.lines.size(); ++c) {
        const std::int64_t first = poly.lines.offsets[c], end = poly.lines.offsets[c + 1];
        if (end - first < 2) ++n_single;
        int previous = -1;
        for (std::int64_t k = first; k < end && end - first >= 2; ++k) {
            const auto id = static_cast<std::size_t>(poly.lines.connectivity[k]);
            bool created = false;
            const int v = welder.node_at(poly.points[id], read.skeleton, radii[id], created);
            if (!created) ++n_welded;
            if (previous == v) ++n_zero_length;
            if (previous >= 0 && previous != v) edges.emplace(std::min(previous, v), std::max(previous, v));
            previous = v;
        }
    }
    for (const auto& [a, b] : edges) read.skeleton.edges.push_back({a, b});
    if (read.skeleton.edges.empty()) throw InputError(file + ": no line of two distinct points");
    if (n_welded > 0) {
        read.warnings.push_back(std::to_string(poly.lines.size()) + " polylines merged into one tree: " +
                                std::to_string(n_welded) + " repeated points joined");
    }
    if (n_zero_length > 0) read.warnings.push_back(std::to_string(n_zero_length) + " zero-length segments dropped");
    if (n_single > 0) read.warnings.push_back(std::to_string(n_single) + " lines of fewer than 2 points ignored");
    return read;
}

}  // namespace skelhex
