// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "skelhex/quality/quality_report.h"

namespace skelhex {

/// The report as a JSON document (keys named after QualityReport's fields).
std::string quality_report_json(const QualityReport& report);

/// The report as a short human-readable summary, a few lines.
std::string quality_report_text(const QualityReport& report);

/// x with `digits` digits after the point, whatever the global locale.
std::string fixed_text(double x, int digits);

}  // namespace skelhex
