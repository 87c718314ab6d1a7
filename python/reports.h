// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pybind11/pybind11.h>

#include "skelhex/pipeline.h"
#include "skelhex/quality/quality_report.h"

/// Reports as Python dicts, made from the JSON documents of the command line so that the keys
/// and values are the same.
namespace skelhex::python {

namespace py = pybind11;

/// The report of `skelhex quality --json`, with its most quoted figures also at the top level:
/// min_sj and mean_sj (the scaled Jacobian's min and mean).
py::dict quality_dict(const QualityReport& report);

/// The document of `skelhex mesh --stats`.
py::dict stats_dict(const PipelineResult& result);

}  // namespace skelhex::python
