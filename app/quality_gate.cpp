// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_gate.h"

#include <algorithm>
#include <locale>
#include <sstream>

#include "skelhex/io/report_io.h"
#include "skelhex/quality/hex_quality.h"

namespace skelhex::cli {
namespace {

std::string general_text(double x)
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(4);
    s << x;
    return s.str();
}

}  // namespace

std::optional<double> QualityGate::max_hausdorff(const QualityReport& report) const
{
    if (!report.distance) return std::nullopt;
    return max_distance.absolute(report.distance->diagonal);
}

std::string hexes_at_or_below_text(const HexMesh& mesh, double min_sj)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    const auto n = std::count_if(sj.begin(), sj.end(), [&](double q) { return !(q > min_sj); });
    return std::to_string(n) + (n == 1 ? " hex has" : " hexes have") + " scaled Jacobian <= " +
           fixed_text(min_sj, 3);
}

std::vector<std::string> gate_failures(const QualityReport& report,
                                       const HexMesh& mesh,
                                       const QualityGate& gate)
{
    std::vector<std::string> failures;
    if (!report.is_conforming()) failures.push_back("it is not conforming");
    if (!report.boundary.is_closed_manifold())
        failures.push_back("its boundary is not a closed manifold");
    if (!(report.min_sj > gate.min_sj)) failures.push_back(hexes_at_or_below_text(mesh, gate.min_sj));
    const std::optional<double> max_hausdorff = gate.max_hausdorff(report);
    if (max_hausdorff && !(report.distance->hausdorff <= *max_hausdorff)) {
        const SurfaceDistance& d = *report.distance;
        const double percent = d.diagonal > 0 ? 100 * d.hausdorff / d.diagonal : 0;
        failures.push_back("its Hausdorff distance to the surface, " + general_text(d.hausdorff) +
                           " (" + fixed_text(percent, 2) +
                           " % of the bounding-box diagonal), is above --max-distance " +
                           gate.max_distance_text);
    }
    return failures;
}

}  // namespace skelhex::cli
