// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <tuple>
#include <utility>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "log.h"
#include "progress_line.h"
#include "quality_gate.h"
#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/core/timer.h"
#include "skelhex/io/atomic_file.h"
#include "skelhex/io/debug_io.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/io/report_io.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/open_ends.h"
#include "skelhex/mesh/skeleton_check.h"
#include "skelhex/mesh/skeleton_scale.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/mesh/tube_surface.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/describe_hex_mesh.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/choose_open_ends.h"
#include "skelhex/stages/fit_open_ends.h"
#include "skelhex/stages/move_nodes_inside.h"

namespace skelhex::cli {
namespace {

// Errors of stages that do not know the file get its name in front.
template <class F>
auto about_file(const std::string& path, F&& f)
{
    try {
        return f();
    } catch (const TooManyHexes&) {
        throw;
    } catch (const InputError& e) {
        const std::string what = e.what();
        if (what.rfind(path, 0) == 0) throw;
        throw InputError(path + ": " + what);
    }
}

/// The progress of the long stages, on stderr when it is a terminal and not with -q.
ProgressLine terminal_progress_line()
{
    const Timer clock;
    return ProgressLine({.enabled = verbosity() != Verbosity::quiet && isatty(STDERR_FILENO) != 0},
                        [clock] { return clock.seconds(); },
                        [](const std::string& text) {
                            std::fputs(text.c_str(), stderr);
                            std::fflush(stderr);
                        });
}

TriMesh read_surface(const std::string& path)
{
    TriMeshRead read = read_tri_mesh(path);
    for (const auto& warning : read.warnings) log_warning(path + ": " + warning);
    return std::move(read.mesh);
}

RepairedSurface load_surface(const std::string& path, const TriMesh& input)
{
    Timer timer;
    RepairedSurface surface = about_file(path, [&] { return repair_surface(input); });
    for (const auto& repair : surface.repairs) log_warning(path + ": repaired: " + repair);
    log_info("surface " + path + ": " + std::to_string(surface.mesh.points.size()) + " points, " +
             std::to_string(surface.mesh.triangles.size()) + " triangles (" +
             std::to_string(timer.seconds()) + " s)");
    return surface;
}

RepairedSurface load_surface(const std::string& path)
{
    return load_surface(path, read_surface(path));
}

/// The holes of `input` that end a branch of `skeleton` (given, or else extracted) filled flat,
/// the others as any hole, and those ends: the open ends of the mesh.
ChosenOpenEnds with_open_ends(const std::string& path, const TriMesh& input, const std::optional<Skeleton>& skeleton,
                              const ExtractSkeletonOptions& extraction, bool log_repairs)
{
    Timer timer;
    ChooseOpenEndsOptions options;
    options.extraction = extraction;
    ChosenOpenEnds chosen = about_file(path, [&] { return choose_open_ends(input, skeleton, options); });
    const RepairedSurface& surface = chosen.surface;
    if (log_repairs) {
        for (const auto& repair : surface.repairs) log_warning(path + ": repaired: " + repair);
    }
    std::string leaves;
    for (const OpenEnd& end : chosen.ends) leaves += (leaves.empty() ? "" : ", ") + std::to_string(end.leaf);
    const std::string n_holes = std::to_string(surface.holes.size());
    std::string holes;
    if (surface.holes.empty()) {
        // a closed surface: nothing to say of holes
    } else if (!skeleton && chosen.stats.n_candidates == 0) {
        holes = ", " + n_holes + " holes filled, none large and round enough to be an open end";
    } else {
        holes = ", " + std::to_string(chosen.ends.size()) + " of " + n_holes + " holes end " +
                (skeleton ? "a skeleton branch" : "a branch of the extracted skeleton") + " and stay open as flat caps" +
                (chosen.ends.empty() ? "" : " (leaves " + leaves + ")");
    }
    const std::string tried = chosen.stats.n_extractions > 1 ? "; the holes that ended none filled and the skeleton extracted again" : "";
    log_info("surface " + path + ": " + std::to_string(surface.mesh.points.size()) + " points, " +
             std::to_string(surface.mesh.triangles.size()) + " triangles" + holes + tried + " (" +
             fixed_text(timer.seconds(), 2) + " s)");
    return chosen;
}

HexMeshWriteOptions encoding_options(bool ascii, bool binary)
{
    return {.encoding = ascii    ? MeshEncoding::ascii
                        : binary ? MeshEncoding::binary
                                 : MeshEncoding::standard};
}

CheckedSkeleton load_skeleton(const std::string& path)
{
    SkeletonRead read = read_skeleton(path);
    for (const auto& warning : read.warnings) log_warning(path + ": " + warning);
    CheckedSkeleton checked = about_file(path, [&] { return check_skeleton(read.skeleton); });
    for (const auto& warning : checked.warnings) log_warning(path + ": " + warning);
    return checked;
}

void check_surface_output(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl") {
        throw IoError(path + ": cannot write surface format '" + ext + "' (use .obj, .off, .ply or .stl)");
    }
    check_can_write(path);
}

/// The tubes of a skeleton's radii as the surface to mesh, with the skeleton they came from
/// and, with --open-ends, the ends cut open.
std::tuple<RepairedSurface, Skeleton, std::vector<OpenEnd>> surface_from_skeleton(const MeshCommand& command)
{
    Timer timer;
    const Skeleton skeleton = about_file(command.from_skeleton, [&] {
        return with_known_radii(load_skeleton(command.from_skeleton).skeleton);
    });
    const TriMesh tubes = about_file(command.from_skeleton, [&] {
        return tube_surface(skeleton, {.open_ends = command.open_ends});
    });
    if (command.open_ends) {
        // The cut ends are holes the repair fills; they are meant, not defects.
        ChosenOpenEnds chosen = with_open_ends(command.from_skeleton, tubes, skeleton, {}, false);
        return {std::move(chosen.surface), skeleton, std::move(chosen.ends)};
    }
    RepairedSurface surface = about_file(command.from_skeleton, [&] { return repair_surface(tubes); });
    for (const auto& repair : surface.repairs) log_warning(command.from_skeleton + ": tube surface repaired: " + repair);
    log_info("tube surface of " + command.from_skeleton + ": " + std::to_string(surface.mesh.points.size()) +
             " points, " + std::to_string(surface.mesh.triangles.size()) + " triangles (" +
             fixed_text(timer.seconds(), 2) + " s)");
    return {std::move(surface), skeleton, {}};
}

double bounding_box_diagonal(const TriMesh& surface)
{
    if (surface.points.empty()) return 0;
    Vec3 lo = surface.points[0], hi = surface.points[0];
    for (const Vec3& p : surface.points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

}  // namespace

int run_mesh(const MeshCommand& command)
{
    set_thread_count(command.threads);
    const HexMeshWriteOptions write_options = encoding_options(command.ascii, command.binary);
    check_hex_mesh_output(command.output, write_options);
    if (!command.boundary_out.empty()) check_boundary_output(command.boundary_out);
    if (!command.stats.empty()) check_can_write(command.stats);
    if (!command.surface_out.empty()) check_surface_output(command.surface_out);
    const bool from_skeleton = !command.from_skeleton.empty();
    RepairedSurface surface;
    std::optional<Skeleton> skeleton;
    std::optional<ExtractedSkeleton> extracted;
    std::optional<ChosenOpenEnds::Stats> holes;  // of the surface given
    PipelineOptions options;
    if (from_skeleton) {
        std::tie(surface, skeleton, options.open_ends) = surface_from_skeleton(command);
    } else {
        // Which holes stay open depends on the skeleton's leaves, given or extracted.
        const TriMesh input = read_surface(command.surface);
        if (!command.skeleton.empty()) skeleton = load_skeleton(command.skeleton).skeleton;
        ChosenOpenEnds chosen = with_open_ends(command.surface, input, skeleton, options.extraction, true);
        holes = chosen.stats;
        surface = std::move(chosen.surface);
        options.open_ends = std::move(chosen.ends);
        extracted = std::move(chosen.extracted);
    }
    const std::string& surface_name = from_skeleton ? command.from_skeleton : command.surface;
    options.level = command.level;
    options.use_pillow = !command.no_pillow;
    options.resolution_scaling = !command.no_resolution_scaling;
    options.skeleton.recompute_radii = command.recompute_radii;
    options.report_distance.n_samples = command.n_samples;
    options.max_hexes = command.max_hexes;
    const double diagonal = bounding_box_diagonal(surface.mesh);
    options.size.hexes = static_cast<double>(command.hexes);
    if (!command.size.empty()) options.size.edge_length = parse_distance_limit(command.size)->absolute(diagonal);
    options.max_distance = parse_distance_limit(command.max_distance)->absolute(diagonal);
    options.layers = command.layer_options();
    ProgressLine progress = terminal_progress_line();
    // Errors of the pipeline are the skeleton's when one is given, else the surface's.
    const std::string& blamed = from_skeleton ? command.from_skeleton : (skeleton ? command.skeleton : command.surface);
    const PipelineResult result = [&] {
        try {
            return about_file(blamed, [&] {
                const auto on_stage = [&](const StageReport& stage) {
                    progress.stage_done();
                    log_info(stage.name + ": " + stage.summary + " (" + fixed_text(stage.seconds, 2) + " s, " +
                             fixed_text(stage.peak_rss_mb, 0) + " MB)");
                };
                const auto on_progress = [&](const std::string& stage, std::int64_t done, std::int64_t total) {
                    progress.update(stage, done, total);
                };
                if (extracted) return run_pipeline(surface.mesh, *extracted, options, on_stage, on_progress);
                return run_pipeline(surface.mesh, skeleton, options, on_stage, on_progress);
            });
        } catch (const TooManyHexes& e) {
            progress.stage_done();
            const bool sized = options.size.is_set();
            throw InputError(surface_name + ": the mesh would have " +
                             std::to_string(e.n_hexes) +
                             (sized ? " hexes at the size asked"
                                    : " hexes after gridding (level " + std::to_string(e.level) + ")") +
                             ", more than --max-hexes " + std::to_string(e.limit) +
                             (sized ? ": ask for fewer hexes or raise --max-hexes"
                                    : ": lower --level or raise --max-hexes"));
        } catch (...) {
            progress.stage_done();
            throw;
        }
    }();
    for (const auto& warning : result.prepared.warnings) log_warning("skeleton: " + warning);
    if (!layers_within(result.layer_thickness, 0.1)) {
        std::string off;
        for (const LayerThickness& t : result.layer_thickness) {
            if (std::abs(t.ratio_median - 1) > 0.1)
                off += (off.empty() ? "" : ", ") + ("layer " + std::to_string(t.layer) + " " + fixed_text(t.ratio_median, 2));
        }
        log_warning("boundary layers: median thickness more than 10 % off the one asked (" + off +
                    " times it): the mesh has too little room under the wall there; thinner or fewer layers would fit");
    }
    write_hex_mesh(command.output, result.mesh(), result.fields, write_options);
    if (!command.boundary_out.empty()) {
        write_boundary_quads(command.boundary_out, result.mesh(), result.fields);
    }
    if (!command.surface_out.empty()) write_tri_mesh(command.surface_out, surface.mesh);
    if (!command.dump.empty()) write_pipeline_dump(command.dump, result);
    if (!command.stats.empty()) write_text_file(command.stats, pipeline_stats_json(result, holes ? &*holes : nullptr));
    const QualityGate gate{.min_sj = command.min_sj.value_or(0.0),
                           .max_distance = *parse_distance_limit(command.max_distance),
                           .max_distance_text = command.max_distance};
    std::cout << "wrote " << command.output << "\n"
              << boundary_layers_text(result) << quality_report_text(result.quality, gate.max_hausdorff(result.quality));
    for (const CapStats& cap : result.caps) {
        std::cout << cap.name << ": " << cap.n_quads << " quads, area " << fixed_text(cap.area, 4) << ", centre ("
                  << fixed_text(cap.centre.x(), 4) << ", " << fixed_text(cap.centre.y(), 4) << ", "
                  << fixed_text(cap.centre.z(), 4) << "), normal (" << fixed_text(cap.normal.x(), 4) << ", "
                  << fixed_text(cap.normal.y(), 4) << ", " << fixed_text(cap.normal.z(), 4) << ")\n";
    }
    const std::vector<std::string> failures = gate_failures(result.quality, result.mesh(), gate);
    if (failures.empty()) return exit_ok;
    std::string reason;
    for (const std::string& failure : failures) reason += (reason.empty() ? "" : "; ") + failure;
    const FidelityStats& fidelity = result.fidelity;
    if (!fidelity.reached) {
        reason += (fidelity.limited_by_max_hexes
                       ? "; no refinement within --max-hexes " + std::to_string(command.max_hexes) + " reaches it"
                       : "; no refinement tried reaches it") +
                  " (the nearest mesh, the fitted one refined " + std::to_string(fidelity.factor) +
                  " times per direction, was written)";
    }
    log_error(command.output + " was written, but " + reason);
    return exit_quality;
}

int run_skeleton(const SkeletonCommand& command)
{
    check_skeleton_output(command.output);
    // The holes that end a branch stay open ends, as `mesh` keeps them: filled faired, an
    // inlet's dome can cost the extraction a branch (the VMTK case lost one of its three).
    const TriMesh raw = read_surface(command.surface);
    std::optional<Skeleton> given;
    if (!command.skeleton.empty()) given = load_skeleton(command.skeleton).skeleton;
    ChosenOpenEnds chosen = with_open_ends(command.surface, raw, given, {}, true);
    const RepairedSurface& surface = chosen.surface;
    const SurfaceIndex index(surface.mesh);
    Skeleton input;
    if (given) {
        input = std::move(*given);
    } else {
        const ExtractedSkeleton extracted = chosen.extracted ? std::move(*chosen.extracted) : extract_skeleton(surface.mesh);
        log_info("extracted skeleton: " + std::to_string(extracted.skeleton.points.size()) + " nodes, " +
                 std::to_string(extracted.stats.n_cycles) + " cycles (" + fixed_text(extracted.stats.seconds, 2) + " s)");
        input = extracted.skeleton;
    }
    PrepareSkeletonOptions options;
    options.recompute_radii = command.recompute_radii;
    options.resample = !command.no_resample;
    PreparedSkeleton prepared = prepare_skeleton_for_open_ends(input, index, options, chosen.ends);
    for (const auto& warning : prepared.warnings) log_warning("skeleton: " + warning);
    if (!chosen.ends.empty()) {
        // Each branch that an open end ends reaches the centre of its cap, as centerlines end
        // at their inlets and outlets; `mesh` sets its leaf back behind the cap again.
        FittedOpenEnds fitted = fit_open_ends(prepared.skeleton, chosen.ends);
        for (const FlatEnd& end : fitted.flat_ends) fitted.skeleton.points[end.leaf] = end.centre;
        prepared.skeleton = std::move(fitted.skeleton);
    }
    write_skeleton(command.output, prepared.skeleton);
    const PrepareSkeletonStats& st = prepared.stats;
    std::cout << "skeleton: " << st.n_nodes_before << " -> " << st.n_nodes_after << " nodes, "
              << st.n_radii_estimated << " radii estimated, " << st.n_nodes_moved_inside
              << " nodes moved inside, " << st.n_junctions_merged << " junctions merged, "
              << st.n_twigs_removed << " twigs removed, " << st.n_tips_blunted << " tips blunted, "
              << skeleton_cycles(prepared.skeleton)
              << " cycles\nwrote " << command.output << "\n";
    return exit_ok;
}

int run_quality(const QualityCommand& command)
{
    set_thread_count(command.threads);
    if (!command.json.empty()) check_can_write(command.json);
    const HexMeshWriteOptions write_options = encoding_options(command.ascii, command.binary);
    if (!command.output.empty()) check_hex_mesh_output(command.output, write_options);
    Timer timer;
    const HexMesh mesh = read_hex_mesh(command.mesh);
    log_info("mesh " + command.mesh + ": " + std::to_string(mesh.hexes.size()) + " hexes");
    QualityReport report;
    if (command.surface.empty()) {
        report = evaluate_quality(mesh);
    } else {
        const RepairedSurface surface = load_surface(command.surface);
        report = evaluate_quality(mesh, surface.mesh, {.n_samples = command.n_samples});
    }
    std::cout << quality_report_text(report);
    if (!command.json.empty()) write_text_file(command.json, quality_report_json(report));
    if (!command.output.empty()) {
        write_hex_mesh(command.output, mesh, describe_hex_mesh(mesh), write_options);
    }
    log_info("quality measured in " + std::to_string(timer.seconds()) + " s");
    if (command.min_sj && report.min_sj <= *command.min_sj) {
        log_error(command.mesh + ": " + hexes_at_or_below_text(mesh, *command.min_sj) +
                  " (minimum " + fixed_text(report.min_sj, 4) + ")");
        return exit_quality;
    }
    return exit_ok;
}

int run_check(const CheckCommand& command)
{
    const RepairedSurface surface = load_surface(command.surface);
    const SurfaceDefects& d = surface.defects;
    std::cout << "surface: " << surface.mesh.triangles.size() << " triangles after repair; found "
              << d.n_boundary_edges << " boundary edges, " << d.n_nonmanifold_edges
              << " non-manifold edges, " << d.n_nonmanifold_vertices << " non-manifold vertices, "
              << d.n_degenerate_triangles << " degenerate triangles, " << d.n_components
              << " components" << (d.is_inward ? ", inward" : "") << "\n";
    auto write_repaired = [&] {
        if (!command.repaired.empty()) write_tri_mesh(command.repaired, surface.mesh);
    };
    if (command.skeleton.empty()) {
        write_repaired();
        return exit_ok;
    }

    const CheckedSkeleton checked = load_skeleton(command.skeleton);
    const SurfaceIndex index(surface.mesh);
    const std::vector<int> outside = nodes_outside(checked.skeleton, index);
    const Skeleton& s = checked.skeleton;
    std::cout << "skeleton: " << s.points.size() << " nodes, " << s.edges.size() << " edges, "
              << skeleton_cycles(s) << " cycles, " << checked.n_missing_radii
              << " missing radii, " << outside.size() << " nodes outside the surface";
    double farthest = 0;
    int farthest_node = no_index;
    for (const int v : outside) {
        const double off = index.distance(s.points[v]) / index.bbox_diagonal();
        if (off > farthest) farthest = off, farthest_node = v;
    }
    if (!outside.empty()) {
        std::cout << " (up to " << fixed_text(100 * farthest, 1)
                  << " % of its bounding-box diagonal"
                  << (farthest > max_node_outside ? ": too far, mesh would refuse this skeleton" : "")
                  << ")";
    }
    std::cout << "\n";
    const SkeletonScale scale = measure_skeleton_scale(s, index);
    std::cout << "size against the surface: its box is " << fixed_text(scale.extent_factor, 2)
              << " times the skeleton's spheres'";
    if (scale.radius_factor) {
        std::cout << ", the room around the nodes " << fixed_text(*scale.radius_factor, 2)
                  << " times their radii (median of " << scale.n_radii_compared << ")";
    }
    std::cout << "; mesh refuses a factor beyond " << fixed_text(max_scale_factor, 0)
              << " either way\n";
    // The same refusals as mesh's, in its order.
    if (const auto mismatch = scale_mismatch(scale))
        throw InputError(command.skeleton + ": " + *mismatch + "; mesh would refuse it");
    if (farthest > max_node_outside) {
        throw InputError(command.skeleton + ": node " + std::to_string(farthest_node) + " lies " +
                         fixed_text(100 * farthest, 1) +
                         " % of the surface's bounding-box diagonal outside it (mesh moves nodes "
                         "inside only within " +
                         fixed_text(100 * max_node_outside, 1) + " %); mesh would refuse it");
    }
    write_repaired();
    return exit_ok;
}

}  // namespace skelhex::cli
