// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli_options.h"
#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/quality/quality_report.h"

namespace skelhex::cli {

/// What a mesh must meet for exit code 0: validity, --min-sj and --max-distance.
struct QualityGate {
    double min_sj = 0;  ///< every hex's scaled Jacobian above this
    DistanceLimit max_distance;
    std::string max_distance_text;  ///< as given, for the messages

    /// The largest Hausdorff distance allowed, in the surface's units, when the report has one.
    std::optional<double> max_hausdorff(const QualityReport& report) const;
};

/// "N hexes have scaled Jacobian <= X".
std::string hexes_at_or_below_text(const HexMesh& mesh, double min_sj);

/// Why the mesh of `report` fails the gate, one short clause each; empty when it passes.
std::vector<std::string> gate_failures(const QualityReport& report,
                                       const HexMesh& mesh,
                                       const QualityGate& gate);

}  // namespace skelhex::cli
