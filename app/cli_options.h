// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "skelhex/pipeline.h"

namespace skelhex::cli {

/// `skelhex quality MESH [--surface S] [--json FILE]`
struct QualityCommand {
    std::string mesh;
    std::string surface;
    std::string json;
    std::string output;  ///< the mesh again, with its per-hex scaled Jacobian and boundary
    bool ascii = false;
    bool binary = false;
    int n_samples = 200000;
    std::optional<double> min_sj;
    int threads = 0;  ///< 0: hardware concurrency
};

/// `skelhex check SURFACE [SKELETON] [-o REPAIRED]`
struct CheckCommand {
    std::string surface;
    std::string skeleton;
    std::string repaired;
};

/// A largest distance: absolute (in the surface's units), or relative to the surface's
/// bounding-box diagonal ("5%").
struct DistanceLimit {
    double value = 0;
    bool is_relative = false;  ///< value is a percentage of the diagonal

    double absolute(double diagonal) const { return is_relative ? value / 100 * diagonal : value; }
};

/// "0.3" or "5%" (a finite number >= 0, then optionally %), or nothing.
std::optional<DistanceLimit> parse_distance_limit(const std::string& text);

/// `skelhex mesh SURFACE [SKELETON] -o OUT` or `skelhex mesh --from-skeleton SKELETON -o OUT`
struct MeshCommand {
    std::string surface;
    std::string skeleton;
    std::string from_skeleton;  ///< a skeleton whose tubes make the surface
    std::string surface_out;    ///< where to write that surface
    bool open_ends = false;     ///< that surface cut flat at the leaves, meshed with flat caps
    std::string output;
    std::string boundary_out;  ///< the boundary quads with their group ids
    bool ascii = false;        ///< every format as text, .vtu included
    bool binary = false;       ///< .msh 4.1 binary too
    int level = 2;
    std::int64_t hexes = 0;  ///< target hex count instead of the level (0: none)
    std::string size;        ///< target mean edge length instead of the level: "0.02" or "0.5%"
    bool no_pillow = false;
    bool no_resolution_scaling = false;
    bool recompute_radii = false;
    std::string stats;
    std::string dump;
    std::optional<double> min_sj;
    std::string max_distance = "5%";  ///< Hausdorff distance above which the exit code is 4
    std::int64_t max_hexes = PipelineOptions{}.max_hexes;
    int threads = 0;  ///< 0: hardware concurrency
    int n_samples = PipelineOptions{}.report_distance.n_samples;
    int layers = 0;                   ///< graded boundary layers
    std::string first_layer = "2%";   ///< absolute, or relative to the local radius with %
    double layer_growth = BoundaryLayerOptions{}.growth;

    /// The layers asked; first_layer must be a valid thickness.
    BoundaryLayerOptions layer_options() const;
};

/// `skelhex skeleton SURFACE [SKELETON] -o OUT.{skel,obj}`
struct SkeletonCommand {
    std::string surface;
    std::string skeleton;
    std::string output;
    bool recompute_radii = false;
    bool no_resample = false;
};

/// Everything the command line says.
struct CommandLine {
    bool quiet = false;
    bool verbose = false;
    QualityCommand quality;
    CheckCommand check;
    MeshCommand mesh;
    SkeletonCommand skeleton;
    CLI::App* mesh_app = nullptr;
    CLI::App* skeleton_app = nullptr;
    CLI::App* quality_app = nullptr;
    CLI::App* check_app = nullptr;
};

/// Declares every option of skelhex on `app`; the values land in `line`.
void declare_options(CLI::App& app, CommandLine& line);

}  // namespace skelhex::cli
