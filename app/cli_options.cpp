// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_options.h"

#include <cmath>
#include <limits>
#include <locale>
#include <sstream>

namespace skelhex::cli {

std::optional<DistanceLimit> parse_distance_limit(const std::string& text)
{
    DistanceLimit limit;
    std::string number = text;
    if (!number.empty() && number.back() == '%') {
        limit.is_relative = true;
        number.pop_back();
    }
    std::istringstream in(number);
    in.imbue(std::locale::classic());
    if (!(in >> limit.value) || !(in >> std::ws).eof()) return std::nullopt;
    if (!std::isfinite(limit.value) || limit.value < 0) return std::nullopt;
    return limit;
}

BoundaryLayerOptions MeshCommand::layer_options() const
{
    const DistanceLimit first = parse_distance_limit(first_layer).value_or(DistanceLimit{});
    return {.count = layers,
            .first_thickness = first.is_relative ? first.value / 100 : first.value,
            .relative_to_radius = first.is_relative,
            .growth = layer_growth};
}

namespace {

// CLI11's own PositiveNumber and NonNegativeNumber print the largest double in full.
CLI::Range count_range(int lowest) { return CLI::Range(lowest, std::numeric_limits<int>::max()); }

const CLI::Validator distance_limit(
    [](std::string& text) {
        return parse_distance_limit(text)
                   ? std::string()
                   : "'" + text + "' is not a distance: give a number >= 0, or a percentage of the "
                                  "bounding-box diagonal such as 5%";
    },
    "DISTANCE[%]");

const CLI::Validator edge_length(
    [](std::string& text) {
        const auto size = parse_distance_limit(text);
        return size && size->value > 0
                   ? std::string()
                   : "'" + text + "' is not a size: give a length > 0, or a percentage of the "
                                  "bounding-box diagonal such as 0.5%";
    },
    "LENGTH[%]");

const CLI::Validator layer_thickness(
    [](std::string& text) {
        const auto size = parse_distance_limit(text);
        return size && size->value > 0
                   ? std::string()
                   : "'" + text + "' is not a thickness: give a length > 0, or a percentage of the "
                                  "local radius such as 2%";
    },
    "THICKNESS[%]");

}  // namespace

void declare_options(CLI::App& app, CommandLine& line)
{
    app.description(
        "skelhex: structured all-hexahedral meshes of tubular shapes from their curve-skeleton.");
    app.set_version_flag("--version", std::string("skelhex ") + SKELHEX_VERSION);
    app.add_flag("-q,--quiet", line.quiet, "No progress or warnings on stderr, errors only (the summary on stdout stays)");
    app.add_flag("-v,--verbose", line.verbose, "Print details of every stage");
    app.require_subcommand(1);
    app.fallthrough();  // -q and -v after the subcommand too

    CLI::App* mesh = app.add_subcommand("mesh", "Mesh a surface with hexahedra (skeleton optional: extracted when absent)");
    mesh->add_option("SURFACE", line.mesh.surface, "Closed triangle surface (.obj, .off, .ply, .stl, .vtp, .vtk)");
    mesh->add_option("SKELETON", line.mesh.skeleton, "Curve-skeleton (.skel, .cg, .cgr, polyline .obj, .swc, VMTK centerline .vtp)");
    mesh->add_option("--from-skeleton", line.mesh.from_skeleton,
                     "Mesh the tubes of this skeleton's radii instead of a surface (no SURFACE then)");
    mesh->add_option("--surface-out", line.mesh.surface_out,
                     "With --from-skeleton: write the tube surface (.obj, .off, .ply, .stl)");
    mesh->add_flag("--open-ends", line.mesh.open_ends,
                   "With --from-skeleton: cut the tubes flat at every leaf and end the mesh there in flat caps "
                   "(boundary groups cap_0, ...), as the open ends of a surface");
    mesh->callback([&command = line.mesh] {
        if (command.from_skeleton.empty() && command.surface.empty()) {
            throw CLI::RequiredError("SURFACE (or --from-skeleton SKELETON)");
        }
        if (!command.from_skeleton.empty() && !command.surface.empty()) {
            throw CLI::ValidationError("--from-skeleton", "takes the place of SURFACE and SKELETON: give none of them");
        }
        if (!command.surface_out.empty() && command.from_skeleton.empty()) {
            throw CLI::ValidationError("--surface-out", "needs --from-skeleton");
        }
        if (const auto why = layers_too_deep(command.layer_options(), 0); why && command.layer_options().relative_to_radius) {
            throw CLI::ValidationError("--layers", *why);
        }
        if (command.open_ends && command.from_skeleton.empty()) {
            throw CLI::ValidationError("--open-ends", "needs --from-skeleton (a surface's open ends are kept open without it)");
        }
    });
    mesh->add_option("-o,--output", line.mesh.output,
                     "Hex mesh to write (.mesh, .vtk, .vtu, .msh, .inp)")
        ->required();
    mesh->add_option("--boundary-out", line.mesh.boundary_out,
                     "Write the boundary quads with their group ids (.obj, .vtk)");
    CLI::Option* ascii =
        mesh->add_flag("--ascii", line.mesh.ascii, "Write .vtu as ASCII (binary by default)");
    mesh->add_flag("--binary", line.mesh.binary, "Write .msh as Gmsh 4.1 binary (ASCII by default)")
        ->excludes(ascii);
    CLI::Option* level = mesh->add_option("-l,--level", line.mesh.level, "Uniform 2x2x2 splits of the coarse structure")
        ->check(CLI::Range(0, 5))
        ->capture_default_str();
    CLI::Option* hexes = mesh->add_option("--hexes", line.mesh.hexes, "Target hex count instead of --level (the result within 20 %, unless the finer fit it needs is worse than the default level's)")
        ->check(CLI::Range(std::int64_t{1}, std::numeric_limits<std::int64_t>::max()))
        ->excludes(level);
    mesh->add_option("--size", line.mesh.size,
                     "Target mean edge length instead of --level: absolute, or relative to the bounding-box diagonal with %")
        ->check(edge_length)
        ->excludes(level)
        ->excludes(hexes);
    mesh->add_flag("--no-pillow", line.mesh.no_pillow, "Skip the padding layer");
    mesh->add_flag("--no-resolution-scaling", line.mesh.no_resolution_scaling,
                   "Split every part of the structure alike: no cones on tapering limbs (paper Sec. 5)");
    mesh->add_flag("--recompute-radii", line.mesh.recompute_radii, "Estimate every skeleton radius from the surface");
    mesh->add_option("--stats", line.mesh.stats, "Write counts, quality and time per stage as JSON");
    mesh->add_option("--dump", line.mesh.dump, "Write every intermediate (skeletons, structures, meshes) to this folder");
    mesh->add_option("--min-sj", line.mesh.min_sj, "Exit with code 4 when some hex has scaled Jacobian <= this value (default 0)")
        ->check(CLI::Range(-1.0, 1.0));
    mesh->add_option("--max-distance", line.mesh.max_distance,
                     "Refine a mesh farther from the surface than this (Hausdorff distance: absolute, or relative to the bounding-box diagonal with %); exit with code 4 when no refinement within --max-hexes reaches it")
        ->check(distance_limit)
        ->capture_default_str();
    mesh->add_option("--max-hexes", line.mesh.max_hexes,
                     "Stop with code 2 when gridding or the size asked gives more hexes than this; no refinement for --max-distance beyond it")
        ->check(CLI::Range(std::int64_t{1}, std::numeric_limits<std::int64_t>::max()))
        ->capture_default_str();
    mesh->add_option("--samples", line.mesh.n_samples, "Surface samples per side for the reported distance")
        ->check(count_range(1))
        ->capture_default_str();
    mesh->add_option("--threads", line.mesh.threads, "Threads of the parallel loops (default 0: one per core); the mesh does not depend on it")
        ->check(count_range(0));
    CLI::Option* layers = mesh->add_option("--layers", line.mesh.layers,
                     "Graded layers of hexes along the whole boundary (default 0: none)")
        ->check(CLI::Range(0, 50));
    mesh->add_option("--first-layer", line.mesh.first_layer,
                     "Thickness of the layer at the wall: absolute, or relative to the local radius of the skeleton with %")
        ->check(layer_thickness)
        ->needs(layers)
        ->capture_default_str();
    mesh->add_option("--layer-growth", line.mesh.layer_growth,
                     "Thickness of each layer over that of the layer outside it")
        ->check(CLI::Range(0.5, 4.0))
        ->needs(layers)
        ->capture_default_str();
    line.mesh_app = mesh;

    CLI::App* skeleton = app.add_subcommand("skeleton", "Write the cleaned and resampled (or extracted) skeleton");
    skeleton->add_option("SURFACE", line.skeleton.surface, "Closed triangle surface")->required();
    skeleton->add_option("SKELETON", line.skeleton.skeleton, "Curve-skeleton; extracted from the surface when absent");
    skeleton->add_option("-o,--output", line.skeleton.output, "Skeleton to write (.skel or polyline .obj)")->required();
    skeleton->add_flag("--recompute-radii", line.skeleton.recompute_radii, "Estimate every radius from the surface");
    skeleton->add_flag("--no-resample", line.skeleton.no_resample, "Keep the cleaned skeleton's sampling");
    line.skeleton_app = skeleton;

    CLI::App* quality = app.add_subcommand("quality", "Measure a hex mesh: scaled Jacobian, conformity, boundary, distance");
    quality->add_option("MESH", line.quality.mesh, "Hex mesh (.mesh, .vtk, .vtu, .msh, .inp)")
        ->required();
    quality->add_option(
        "-o,--output", line.quality.output,
        "Write the mesh with its scaled Jacobian per hex and its boundary (any hex mesh format)");
    CLI::Option* quality_ascii =
        quality->add_flag("--ascii", line.quality.ascii, "Write -o .vtu as ASCII (binary by default)");
    quality->add_flag("--binary", line.quality.binary, "Write -o .msh as Gmsh 4.1 binary")
        ->excludes(quality_ascii);
    quality->add_option("--surface", line.quality.surface, "Reference surface for the two-sided distance");
    quality->add_option("--json", line.quality.json, "Write the report as JSON to this file");
    quality->add_option("--samples", line.quality.n_samples, "Surface samples per side for the distance")
        ->check(count_range(1))
        ->capture_default_str();
    quality->add_option("--min-sj", line.quality.min_sj,
                        "Exit with code 4 when some hex has scaled Jacobian <= this value")
        ->check(CLI::Range(-1.0, 1.0));
    quality->add_option("--threads", line.quality.threads, "Threads of the parallel loops (default 0: one per core); the report does not depend on it")
        ->check(count_range(0));
    line.quality_app = quality;

    CLI::App* check = app.add_subcommand("check", "Validate (and repair) a surface and a skeleton");
    check->add_option("SURFACE", line.check.surface, "Closed triangle surface (.obj, .off, .ply, .stl, .vtp, .vtk)")
        ->required();
    check->add_option("SKELETON", line.check.skeleton, "Curve-skeleton (.skel, .cg, .cgr, polyline .obj, .swc, .vtp)");
    check->add_option("-o,--output", line.check.repaired, "Write the repaired surface to this file");
    line.check_app = check;
}

}  // namespace skelhex::cli
