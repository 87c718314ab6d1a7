// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/mesh/skeleton_scale.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <locale>
#include <sstream>
#include <vector>

#include "skelhex/mesh/surface_index.h"

namespace skelhex {
namespace {

bool is_valid_radius(double r) { return std::isfinite(r) && r > 0; }

double median(std::vector<double> values)
{
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

/// Two units whose ratio is `factor`, small unit first, or nothing.
std::optional<std::string> units_of_ratio(double factor)
{
    struct Ratio {
        double factor;
        const char* small;
        const char* large;
    };
    constexpr std::array<Ratio, 6> ratios = {{{10, "mm", "cm"},
                                              {25.4, "mm", "inches"},
                                              {39.37, "inches", "m"},
                                              {100, "cm", "m"},
                                              {304.8, "mm", "feet"},
                                              {1000, "mm", "m"}}};
    // The nearest within a factor of 1.6: the extent of a skeleton whose nodes all lie outside
    // the surface is that of its nodes alone, some way off the ratio of the units.
    const Ratio* nearest = nullptr;
    for (const Ratio& r : ratios) {
        if (!nearest || std::abs(std::log(factor / r.factor)) <
                            std::abs(std::log(factor / nearest->factor)))
            nearest = &r;
    }
    if (std::abs(std::log(factor / nearest->factor)) > std::log(1.6)) return std::nullopt;
    return std::string(nearest->small) + " against " + nearest->large;
}

std::string number_text(double x)
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    if (x < 10) {
        s.precision(2);
        s << x;
    } else {
        s << std::fixed;
        s.precision(x < 100 ? 1 : 0);
        s << x;
    }
    return s.str();
}

/// "1000 times smaller than the surface's bounding box", for a factor away from 1.
std::string size_text(double factor, const std::string& what, const std::string& than)
{
    const double times = factor > 1 ? factor : 1 / factor;
    return what + " " + number_text(times) + " times " + (factor > 1 ? "smaller" : "larger") +
           " than " + than;
}

/// " (a skeleton in m and a surface in mm?)" when the factor is that of two units, else "".
std::string units_text(double factor)
{
    const auto units = units_of_ratio(factor > 1 ? factor : 1 / factor);
    if (!units) return "";
    const auto split = units->find(" against ");
    const std::string small = units->substr(0, split), large = units->substr(split + 9);
    // A skeleton drawn smaller has its numbers in the larger unit.
    return factor > 1 ? " (a skeleton in " + large + " and a surface in " + small + "?)"
                      : " (a skeleton in " + small + " and a surface in " + large + "?)";
}

}  // namespace

SkeletonScale measure_skeleton_scale(const Skeleton& skeleton, const SurfaceIndex& surface)
{
    SkeletonScale scale;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 hi = -lo;
    std::vector<double> depth_over_radius;
    for (std::size_t v = 0; v < skeleton.points.size(); ++v) {
        const Vec3& p = skeleton.points[v];
        const bool inside = surface.contains(p);
        const double depth = inside ? surface.distance(p) : 0;
        const double file_radius = v < skeleton.radii.size() ? skeleton.radii[v] : 0;
        const bool has_radius = is_valid_radius(file_radius);
        // A sphere no bigger than the room around its node: radii of another scale than the
        // nodes (to be estimated anew: --recompute-radii) do not stretch the extent.
        const double r = has_radius ? std::min(file_radius, depth) : depth;
        lo = lo.cwiseMin(p - Vec3::Constant(r));
        hi = hi.cwiseMax(p + Vec3::Constant(r));
        if (has_radius && inside && depth > 0) depth_over_radius.push_back(depth / file_radius);
    }
    const double skeleton_extent = skeleton.points.empty() ? 0 : (hi - lo).norm();
    scale.extent_factor = skeleton_extent > 0 ? surface.bbox_diagonal() / skeleton_extent
                                              : std::numeric_limits<double>::infinity();
    scale.n_radii_compared = static_cast<int>(depth_over_radius.size());
    if (!depth_over_radius.empty()) scale.radius_factor = median(depth_over_radius);
    return scale;
}

std::optional<std::string> scale_mismatch(const SkeletonScale& scale, bool compare_radii)
{
    auto is_off = [](double factor) {
        return !(factor <= max_scale_factor && factor >= 1 / max_scale_factor);
    };
    std::vector<std::string> reasons;
    std::string units;
    if (is_off(scale.extent_factor)) {
        if (!std::isfinite(scale.extent_factor)) return "the skeleton has no extent: its nodes coincide";
        reasons.push_back(size_text(scale.extent_factor, "the skeleton's spheres span a box",
                                    "the surface's bounding box"));
        units = units_text(scale.extent_factor);
    }
    const bool radii_off = compare_radii && scale.radius_factor && is_off(*scale.radius_factor);
    if (radii_off) {
        reasons.push_back(size_text(*scale.radius_factor, "its radii are",
                                    "the distances from its nodes to the surface (median of " +
                                        std::to_string(scale.n_radii_compared) + " nodes)"));
        if (units.empty()) units = units_text(*scale.radius_factor);
    }
    if (reasons.empty()) return std::nullopt;
    std::string text = "the skeleton and the surface disagree in size: ";
    for (std::size_t k = 0; k < reasons.size(); ++k) text += (k ? "; " : "") + reasons[k];
    text += units + "; give both in the same units and frame";
    if (radii_off && reasons.size() == 1) text += ", or --recompute-radii to ignore the radii";
    return text + " (limit: a factor of " + number_text(max_scale_factor) + ")";
}

}  // namespace skelhex
