// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pybind11/pybind11.h>

#include "skelhex/mesh/surface_distance.h"
#include "skelhex/pipeline.h"

/// Keyword arguments to options. An unknown keyword or a value of the wrong type raises
/// TypeError, a value out of range InputError, as the command line's options would fail.
namespace skelhex::python {

namespace py = pybind11;

struct MeshSettings {
    PipelineOptions pipeline;
    int threads = 0;  ///< 0: one per core
};

/// mesh(): level (0..5), resolution_scaling, pillow, recompute_radii, samples (> 0), threads
/// (>= 0), layers (0..50), first_layer (absolute, or "2%" of the local radius), layer_growth
/// (0.5..4).
MeshSettings mesh_settings(const py::kwargs& kwargs);

struct QualitySettings {
    SurfaceDistanceOptions distance{.n_samples = 200000};  ///< as `skelhex quality`
    int threads = 0;
};

/// quality(): samples (> 0), threads (>= 0).
QualitySettings quality_settings(const py::kwargs& kwargs);

}  // namespace skelhex::python
