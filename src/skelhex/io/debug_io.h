// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>

#include "skelhex/pipeline.h"
#include "skelhex/stages/choose_open_ends.h"

namespace skelhex {

/// Writes every intermediate of a pipeline run into dir (created if needed): the input and
/// prepared skeletons (.skel and polyline .obj) and each hex stage as .vtk, with the hex labels
/// (block, arc, slab, sector, level) as cell data, for ParaView.
void write_pipeline_dump(const std::filesystem::path& dir, const PipelineResult& result);

/// Counts, quality, distance and seconds and peak memory per stage, as JSON (for --stats); with
/// `holes`, what choose_open_ends made of the surface's holes, under open_ends.
std::string pipeline_stats_json(const PipelineResult& result, const ChosenOpenEnds::Stats* holes = nullptr);

/// The boundary layers' thicknesses measured on the final mesh, a line per layer (nothing
/// without layers): median, min and max, absolute and over the thickness asked.
std::string boundary_layers_text(const PipelineResult& result);

}  // namespace skelhex
