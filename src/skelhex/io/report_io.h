// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>

#include "skelhex/quality/quality_report.h"

namespace skelhex {

/// The report as a JSON document (keys named after QualityReport's fields).
std::string quality_report_json(const QualityReport& report);

/// The report as a short human-readable summary, a few lines. The last says "valid" for a
/// valid mesh (QualityReport::is_valid) whose Hausdorff distance to the surface, when measured,
/// is at most `max_hausdorff` (in the surface's units) when given; else why not.
std::string quality_report_text(const QualityReport& report,
                                const std::optional<double>& max_hausdorff = std::nullopt);

/// x with `digits` digits after the point, whatever the global locale.
std::string fixed_text(double x, int digits);

}  // namespace skelhex
