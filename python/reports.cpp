// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "reports.h"

#include <string>

#include "skelhex/io/debug_io.h"
#include "skelhex/io/report_io.h"

namespace skelhex::python {
namespace {

py::dict json_dict(const std::string& json)
{
    return py::module_::import("json").attr("loads")(json).cast<py::dict>();
}

}  // namespace

py::dict quality_dict(const QualityReport& report)
{
    py::dict d = json_dict(quality_report_json(report));
    const py::dict sj = d["scaled_jacobian"];
    d["min_sj"] = sj["min"];
    d["mean_sj"] = sj["mean"];
    return d;
}

py::dict stats_dict(const PipelineResult& result) { return json_dict(pipeline_stats_json(result)); }

}  // namespace skelhex::python
