// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/pipeline.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "skelhex/core/memory.h"
#include "skelhex/core/timer.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/mesh/skeleton_radius.h"
#include "skelhex/mesh/skeleton_scale.h"
#include "skelhex/mesh/surface_distance.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/quality/describe_hex_mesh.h"
#include "skelhex/quality/hex_quality.h"
#include "skelhex/stages/branch_levels.h"
#include "skelhex/stages/hex_origins.h"
#include "skelhex/stages/mend_under_layers.h"
#include "skelhex/stages/refine_fitted.h"
#include "skelhex/stages/refine_structure.h"
#include "skelhex/stages/smooth_interior.h"
#include "skelhex/stages/split_along_arcs.h"

namespace skelhex {
namespace {

class StageClock {
public:
    StageClock(PipelineResult& result,
               const std::function<void(const StageReport&)>& on_stage,
               const StageProgress& on_progress)
        : result_(result), on_stage_(on_stage), on_progress_(on_progress)
    {}

    /// What a stage tells of its progress, passed on under its name.
    Progress progress(const std::string& stage) const
    {
        if (!on_progress_) return {};
        return [this, stage](std::int64_t done, std::int64_t total) {
            on_progress_(stage, done, total);
        };
    }

    /// The stage that ends now, timed since the last one unless its `seconds` are known.
    void done(const std::string& name, const std::string& summary, std::optional<double> seconds = std::nullopt)
    {
        StageReport report{name, seconds.value_or(timer_.seconds()),
                           static_cast<double>(peak_rss_bytes()) / (1 << 20), summary};
        result_.stages.push_back(report);
        if (on_stage_) on_stage_(report);
        timer_ = Timer();
    }

private:
    PipelineResult& result_;
    const std::function<void(const StageReport&)>& on_stage_;
    const StageProgress& on_progress_;
    Timer timer_;
};

void report(StageClock* clock, const std::string& name, const std::string& summary)
{
    if (clock) clock->done(name, summary);
}

Progress progress_of(const StageClock* clock, const std::string& stage)
{
    return clock ? clock->progress(stage) : Progress();
}

template <class... T>
std::string cat(const T&... parts)
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    (s << ... << parts);
    return s.str();
}

std::vector<std::array<int, 4>> boundary_corners(const HexMesh& mesh)
{
    std::vector<std::array<int, 4>> corners;
    for (const BoundaryQuad& quad : build_topology(mesh).boundary) corners.push_back(quad.corners);
    return corners;
}

/// The untangling and the optimisation of `start`, whose points flagged `on_surface` stay on
/// the surface and those flagged locked where they are, into r.untangled and r.optimized.
void untangle_and_optimise(const HexMesh& start,
                           const std::vector<bool>& untangle_locked,
                           const std::vector<bool>& optimise_locked,
                           const std::vector<bool>& on_surface,
                           const TriMesh& surface,
                           const SurfaceIndex& index,
                           const PipelineOptions& options,
                           PipelineResult& r,
                           StageClock* clock)
{
    SurfaceAttraction attraction;
    attraction.on_surface = on_surface;
    attraction.closest_on_surface = [&index](const Vec3& p) {
        const auto foot = index.closest_point(p);
        return UntangleSurfacePoint{foot.point, index.triangle_normal(foot.triangle)};
    };
    attraction.coverage_samples = surface.points;
    for (const auto& t : surface.triangles)
        attraction.coverage_samples.push_back(
            (surface.points[t[0]] + surface.points[t[1]] + surface.points[t[2]]) / 3);
    UntangleOptions untangling = options.untangle;
    untangling.progress = progress_of(clock, "untangling");
    r.untangled =
        untangle(start, untangle_locked, mean_edge_lengths(start), attraction, untangling);
    const UntangleStats& us = r.untangled.stats;
    report(clock, "untangling",
           cat(us.n_inverted_before, " -> ", us.n_inverted_after, " inverted, min SJ ",
               us.min_sj_after, ", ", us.n_released_points, " surface points released (up to ",
               us.max_surface_distance_rel, " h off)"));

    RaiseWorstOptions optimisation = options.raise_worst;
    optimisation.progress = progress_of(clock, "optimisation");
    r.optimized = raise_worst(r.untangled.mesh, optimise_locked, attraction, optimisation);
    const RaiseWorstStats& rs = r.optimized.stats;
    report(
        clock, "optimisation",
        cat("min SJ ", rs.min_sj_before, " -> ", rs.min_sj_after, ", mean SJ ", rs.mean_sj_before,
            " -> ", rs.mean_sj_after, ", ", rs.n_rounds_kept, " rounds kept"));
}

/// The pillow's options: with boundary layers, room for them and the next one, layer_room
/// times over, but at most max_layer_room of the local radius.
PillowOptions pillow_options(const HexMesh& smoothed, const Skeleton& skeleton, const PipelineOptions& options)
{
    PillowOptions pillowing = options.pillow;
    const BoundaryLayerOptions& layers = options.layers;
    if (layers.count <= 0) return pillowing;
    const std::vector<double> radius = skeleton_radius_at_boundary(smoothed, skeleton);
    pillowing.min_thickness.resize(radius.size());
    for (size_t v = 0; v < radius.size(); ++v)
        pillowing.min_thickness[v] =
            std::min(options.layer_room * layers_depth(first_layer_at(layers, radius[v]), layers.growth, layers.count + 1),
                     options.max_layer_room * radius[v]);
    return pillowing;
}

/// The stages from the projection of the gridded structure to the optimisation, into r.
void mesh_from_projection(const TubularStructure& gridded,
                          const Skeleton& skeleton,
                          const TriMesh& surface,
                          const SurfaceIndex& index,
                          const PipelineOptions& options,
                          const ProjectionOptions& projection,
                          PipelineResult& r,
                          StageClock* clock)
{
    r.projected =
        project_to_surface(gridded.mesh, gridded.point_origin, surface, index, projection);
    const ProjectionStats& pj = r.projected.stats;
    report(
        clock, "projection",
        cat(pj.n_boundary_points, " boundary points, ", pj.n_closest_fallbacks,
            " by closest point, ", pj.n_folded_quads, " folded quads -> ", pj.n_folded_quads_left));

    std::vector<int> point_cap(r.projected.mesh.points.size(), no_index);
    if (!options.open_ends.empty()) {
        const std::vector<std::array<int, 4>> boundary = boundary_corners(gridded.mesh);
        FlattenedCaps flat = flatten_caps(r.projected.mesh, boundary, structure_cap_quads(gridded.mesh, boundary, options.open_ends),
                                          options.open_ends);
        r.projected.mesh = std::move(flat.mesh);
        point_cap = std::move(flat.point_cap);
        r.flattened_caps = flat.stats;
        const FlattenedCaps::Stats& fc = r.flattened_caps;
        report(clock, "flat caps",
               cat(fc.n_caps, " caps, ", fc.n_cap_points, " points (", fc.n_rim_points, " on the loops) moved up to ",
                   fc.max_move, " radii into their planes"));
    }

    r.smoothed = smooth_interior(r.projected.mesh, r.projected.is_boundary);
    report(clock, "interior smoothing", cat(r.smoothed.points.size(), " points"));

    std::vector<bool> on_surface = r.projected.is_boundary;
    if (options.use_pillow) {
        r.pillowed = pillow(r.smoothed, pillow_options(r.smoothed, skeleton, options));
        on_surface.assign(r.pillowed.mesh.points.size(), false);
        for (int copy : r.pillowed.point_copy) {
            if (copy != no_index) on_surface[copy] = true;
        }
        report(clock, "pillowing", cat(r.pillowed.layer_owner.size(), " hexes added"));
    } else {
        r.pillowed = {r.smoothed, {}, std::vector<int>(r.smoothed.points.size(), no_index)};
    }

    // The caps stay as flatten_caps put them: in their planes, the rims on the loops.
    std::vector<bool> cap_locked(r.pillowed.mesh.points.size(), false);
    for (std::size_t v = 0; v < point_cap.size(); ++v) {
        const int held = options.use_pillow ? r.pillowed.point_copy[v] : static_cast<int>(v);
        if (point_cap[v] != no_index && held != no_index) cap_locked[held] = true;
    }
    untangle_and_optimise(r.pillowed.mesh, cap_locked, cap_locked, on_surface, surface,
                          index, options, r, clock);
}


/// The coarse structure gridded at `level`: with resolution scaling, its cones' templates and
/// levels; a contact-surface junction comes already refined once (level 1) and stays uniform.
GradedStructure grid(const TubularStructure& coarse, const std::vector<Cone>& cones, int level, bool scaled)
{
    if (scaled && coarse.level == 0) return grade_structure(coarse, cones, level);
    return {refine_structure(coarse, std::max(0, level - coarse.level)), {}, {}};
}

/// With an edge length asked, each branch gridded at its own level (choose_branch_size), the
/// fitted mesh refined by the factor chosen with it; nothing when grade_structure does not
/// make the levels asked (a junction the levels did not see), or the structure is not coarse.
std::optional<std::pair<GradedStructure, SizeChoice>> grid_by_branches(const TubularStructure& coarse,
                                                                       const GradedStructure& plain,
                                                                       const PipelineOptions& options)
{
    if (!(options.size.edge_length > 0) || !options.resolution_scaling || coarse.level != 0) return std::nullopt;
    BranchSizeOptions sizing;
    sizing.reference_fitted_hexes = static_cast<double>(plain.structure.mesh.hexes.size());
    const BranchSize branch = choose_branch_size(coarse, options.size.edge_length, sizing);
    GradedStructure graded = grade_structure(coarse, branch.levels.cones, branch.levels.max_level);
    if (graded.coarse_levels != branch.levels.levels) return std::nullopt;
    const ArcLayers layers = find_arc_layers(graded.structure);
    const SplitCounts counts = split_counts(layers, std::vector<int>(layers.layers.size(), 1));
    SizeChoice choice;
    choice.target_hexes = options.size.hexes;
    choice.level = branch.levels.max_level;
    choice.refinement = branch.refinement;
    choice.layer_splits.assign(layers.layers.size(), 1);
    choice.n_layers = static_cast<int>(layers.layers.size());
    choice.fitted_hexes = counts.n_hexes + (options.use_pillow ? counts.n_boundary_quads : 0);
    const std::int64_t cube = static_cast<std::int64_t>(branch.refinement) * branch.refinement * branch.refinement;
    choice.predicted_hexes = choice.fitted_hexes * cube;
    choice.cost = branch.cost;
    choice.branch_levels = true;
    choice.min_branch_level = *std::min_element(branch.levels.levels.begin(), branch.levels.levels.end());
    return std::pair{std::move(graded), std::move(choice)};
}

int n_inverted(const HexMesh& mesh)
{
    const std::vector<double> sj = scaled_jacobians(mesh);
    return static_cast<int>(std::count_if(sj.begin(), sj.end(), [](double q) { return q <= 0; }));
}

/// The stages from the preparation of r.input_skeleton to the optimisation, into r, with the
/// retries from the projection.
void mesh_from_skeleton(const TriMesh& surface,
                        const SurfaceIndex& index,
                        const PipelineOptions& options,
                        PipelineResult& r,
                        StageClock* clock)
{
    r.prepared = prepare_skeleton_for_open_ends(r.input_skeleton, index, options.skeleton, options.open_ends,
                                                options.open_end_fit);
    const PrepareSkeletonStats& ps = r.prepared.stats;
    report(clock, "skeleton",
           cat(ps.n_nodes_before, " -> ", ps.n_nodes_after, " nodes, ", ps.n_nodes_moved_inside,
               " moved inside, ", ps.n_junctions_merged, " junctions merged, ", ps.n_twigs_removed,
               " twigs removed, ", ps.n_tips_blunted, " tips blunted"));
    if (!options.open_ends.empty()) {
        r.fitted_ends = fit_open_ends(r.prepared.skeleton, options.open_ends, options.open_end_fit);
        r.prepared.skeleton = r.fitted_ends.skeleton;
        const FittedOpenEnds::Stats& fs = r.fitted_ends.stats;
        report(clock, "open ends",
               cat(fs.n_met, " of ", fs.n_ends, " open ends met by a leaf, ", fs.n_nodes_removed,
                   " nodes between them and their caps removed"));
    }

    r.coarse = build_tubular_structure(r.prepared.skeleton, options.structure, r.fitted_ends.flat_ends);
    const TubularStructureStats& ts = r.coarse.stats;
    report(clock, "tubular structure",
           cat(r.coarse.mesh.hexes.size(), " hexes (", ts.n_junctions,
               " junctions: ", ts.n_junctions - ts.n_fallback_junctions, " blocks, ",
               ts.n_refined_blocks, " refined, ", ts.n_fallback_junctions,
               " on the contact-surface fallback, ", ts.n_uncontained_junctions, " uncontained)"));

    if (options.resolution_scaling && r.coarse.level == 0)
        r.cones = detect_cones(r.coarse, r.prepared.skeleton, options.cones);
    GradedStructure graded = grid(r.coarse, r.cones, options.level, options.resolution_scaling);
    auto n_hexes = static_cast<std::int64_t>(graded.structure.mesh.hexes.size());
    auto by_branches = options.size.hexes > 0 ? grid_by_branches(r.coarse, graded, options) : std::nullopt;
    if (by_branches) {
        graded = std::move(by_branches->first);
        r.size = std::move(by_branches->second);
        n_hexes = std::max(static_cast<std::int64_t>(graded.structure.mesh.hexes.size()), r.size.predicted_hexes);
    } else if (options.size.hexes > 0) {
        // Sections of 4 cells (level 2), of 6 (level 1, every hex split 3 x 3 x 3), or for fewer
        // hexes than the default's, of 2 and 1 (levels 1 and 0), each with its layers split and a
        // refinement; the one whose count and cells come nearer wins.
        std::optional<SizeChoice> best;
        ArcLayers best_layers;
        double reference = 0;  // the fitted count at options.level, layers unsplit
        for (const auto& [level, factor] : {std::pair{options.level, 1}, std::pair{options.level - 1, 3},
                                            std::pair{options.level - 1, 1}, std::pair{options.level - 2, 1}}) {
            if (level < 0) continue;
            // Coarser sections only for counts the default's gridding cannot come down to: at
            // a count near the default's, 2 x 2 sections with more layers follow the surface
            // far less closely (BLOCK --hexes 4032: min SJ .20, Hausdorff 4.7 %, against the
            // default's 3776 hexes, .76 and 1.6 %).
            if (level < options.level && options.size.hexes * ChooseSizeOptions{}.count_tolerance >= reference)
                continue;
            GradedStructure candidate =
                level == options.level && factor == 1 ? graded : grid(r.coarse, r.cones, level, options.resolution_scaling);
            if (factor > 1) candidate.structure = subdivide_structure(candidate.structure, factor);
            ArcLayers layers = find_arc_layers(candidate.structure);
            if (level == options.level && factor == 1) {
                const SplitCounts plain = split_counts(layers, std::vector<int>(layers.layers.size(), 1));
                reference = static_cast<double>(plain.n_hexes + (options.use_pillow ? plain.n_boundary_quads : 0));
            }
            SizeChoice choice = choose_size(layers, options.size.hexes,
                                            {.pillow = options.use_pillow, .reference_fitted_hexes = reference});
            choice.level = level;
            choice.section_factor = factor;
            if (best && !(choice.cost < best->cost)) continue;
            best = std::move(choice);
            best_layers = std::move(layers);
            graded = std::move(candidate);
        }
        r.size = std::move(*best);
        graded.structure = split_along_arcs(graded.structure, best_layers, r.size.layer_splits);
        n_hexes = std::max(static_cast<std::int64_t>(graded.structure.mesh.hexes.size()), r.size.predicted_hexes);
    }
    r.grading = graded.stats;
    r.gridded = std::move(graded.structure);
    const GradingStats& gs = r.grading;
    report(clock, "gridding",
           cat("level ", r.gridded.level, ": ", r.gridded.mesh.hexes.size(), " hexes, cones ",
               gs.n_cones_1x1_to_2x2, " 1x1->2x2, ", gs.n_cones_2x2_to_4x4, " 2x2->4x4, ",
               gs.n_cones_finer, " finer, ", gs.n_cones_dropped, " dropped"));
    if (options.size.hexes > 0) {
        const SizeChoice& sc = r.size;
        if (sc.branch_levels)
            report(clock, "size",
                   cat("levels ", sc.min_branch_level, " to ", sc.level, " by branch, ", sc.fitted_hexes,
                       " hexes fitted, refined by ", sc.refinement, ": ", sc.predicted_hexes, " hexes"));
        else
        report(clock, "size",
               cat("level ", sc.level, ", hexes split ", sc.section_factor, " per direction, ",
                   sc.n_layers_split, " of ", sc.n_layers, " layers split along the arcs (up to ",
                   sc.max_layer_splits, ", cells ", sc.aspect, " times as long as wide): ",
                   sc.fitted_hexes, " hexes fitted, refined by ", sc.refinement, ": ",
                   sc.predicted_hexes, " hexes for ", sc.target_hexes));
    }
    if (options.max_hexes > 0 && n_hexes > options.max_hexes)
        throw TooManyHexes(n_hexes, options.max_hexes, r.gridded.level);

    // A count's fit gridded otherwise than the default's gets size_fit_rounds of optimisation
    // when it is the final mesh. Not one that is refined: the rounds move its boundary within
    // the surface band, and the refinement then folds more hexes (CACTUS at 1 000 000 hexes,
    // its fit refined by 7: min SJ .66 instead of .77; DINOPET's branch levels refined: .37
    // instead of .54).
    PipelineOptions fit_options = options;
    const bool regridded = options.size.hexes > 0 && r.size.refinement == 1 &&
                           (r.size.branch_levels || r.size.section_factor != 1 || r.size.n_layers_split > 0 ||
                            r.size.level != options.level);
    if (regridded) fit_options.raise_worst.rounds = std::max(options.raise_worst.rounds, options.size_fit_rounds);
    mesh_from_projection(r.gridded, r.prepared.skeleton, surface, index, fit_options, options.projection, r, clock);
    // Over a small feature a few boundary quads can stay folded, and whether the untangling
    // then frees every hex turns on the last bits of the projection (ARMADILLO left one
    // inverted hex after a change of tie-breaking between equally close triangles, and none
    // with any longer unfolding). Where no quad is left folded, more unfolding changes nothing.
    ProjectionOptions projection = options.projection;
    int before = n_inverted(r.optimized.mesh);
    while (r.n_retries < options.max_retries && r.projected.stats.n_folded_quads_left > 0 &&
           before > 0) {
        ++r.n_retries;
        projection.unfold_iterations = 4 * std::max(projection.unfold_iterations, 1);
        PipelineResult again;
        mesh_from_projection(r.gridded, r.prepared.skeleton, surface, index, fit_options, projection, again, nullptr);
        const int after = n_inverted(again.optimized.mesh);
        const bool better =
            after < before || (after == before &&
                               again.optimized.stats.min_sj_after > r.optimized.stats.min_sj_after);
        report(clock, "retry",
               cat(projection.unfold_iterations, " unfolding iterations: ", before, " -> ", after,
                   " inverted, min SJ ", again.optimized.stats.min_sj_after,
                   better ? ", kept" : ", not kept"));
        if (!better) continue;
        before = after;
        r.projected = std::move(again.projected);
        r.smoothed = std::move(again.smoothed);
        r.pillowed = std::move(again.pillowed);
        r.untangled = std::move(again.untangled);
        r.optimized = std::move(again.optimized);
    }
}

/// The Hausdorff distance between the boundary of a mesh and the surface, over the vertices of
/// both (the boundary quads' centres among them), relative to the surface's diagonal: it does
/// not depend on the sampling of the final report.
double boundary_distance(const HexMesh& mesh, const TriMesh& surface, const SurfaceIndex& index)
{
    const TriMesh boundary = boundary_triangles(mesh, build_topology(mesh).boundary);
    const SurfaceDistance d = surface_distance(boundary, surface, index, {.n_samples = 0});
    return d.diagonal > 0 ? d.hausdorff / d.diagonal : 0;
}

/// The flow's path can zigzag at a thin bend (DINOPET's elbows), and the mesh then misses the
/// surface. Smoothed paths mend that there but shrink rings and move cones elsewhere (rockerarm,
/// SANTA), so a mesh from an extracted skeleton is made again from smoothed paths only when it
/// misses the surface by more than options.extraction_retry_distance; the better is kept: fewer
/// inverted hexes, then nearer the surface.
/// `cleaned` is the extraction's graph before its last steps (ExtractedSkeleton::cleaned).
void retry_with_smoothed_paths(const TriMesh& surface,
                               const SurfaceIndex& index,
                               const PipelineOptions& options,
                               const Skeleton& cleaned,
                               PipelineResult& r,
                               StageClock& clock)
{
    if (!(options.extraction_retry_distance > 0)) return;
    const double distance = boundary_distance(r.optimized.mesh, surface, index);
    if (!(distance > options.extraction_retry_distance)) return;
    PipelineOptions smoothed = options;
    smoothed.extraction.path_smoothing_rounds = options.extraction_retry_smoothing;
    PipelineResult again;
    again.input_skeleton = refine_extracted_skeleton(cleaned, index, smoothed.extraction);
    again.skeleton_was_extracted = true;
    again.skeleton_smoothing_rounds = smoothed.extraction.path_smoothing_rounds;
    mesh_from_skeleton(surface, index, smoothed, again, nullptr);
    const double distance_again = boundary_distance(again.optimized.mesh, surface, index);
    const int before = n_inverted(r.optimized.mesh);
    const int after = n_inverted(again.optimized.mesh);
    const bool better = after < before || (after == before && distance_again < distance);
    clock.done("skeleton retry",
               cat(again.skeleton_smoothing_rounds, " rounds of path smoothing: ", 100 * distance,
                   " -> ", 100 * distance_again, " % of the diagonal off the surface, ", before,
                   " -> ", after, " inverted", better ? ", kept" : ", not kept"));
    if (!better) return;
    again.stages = std::move(r.stages);
    r = std::move(again);
}

/// The fields of the final mesh; every hex's origin is carried from the gridded structure
/// through the pillow layer (projection, smoothing, untangling and optimisation keep the hexes)
/// and, when `refined`, through refine_fitted.
HexMeshFields final_fields(const PipelineResult& r, bool refined)
{
    std::vector<HexOrigin> origin = pillowed_origins(structure_origins(r.gridded), r.pillowed);
    if (refined) origin = refined_origins(origin, r.refined);
    if (!r.layered.layer.empty()) origin = layered_origins(origin, r.layered);
    return describe_hex_mesh(r.mesh(), std::move(origin));
}

double hausdorff_of(const QualityReport& report)
{
    return report.distance ? report.distance->hausdorff : 0;
}

/// The refinement of `fitted` by `factor` per direction, mended and measured, into r.
void refine_and_mend(const HexMesh& fitted,
                     int factor,
                     const TriMesh& surface,
                     const SurfaceIndex& index,
                     const PipelineOptions& options,
                     PipelineResult& r,
                     StageClock* clock)
{
    r.refined = refine_fitted(fitted, index, prime_factors(factor), {.progress = progress_of(clock, "refinement")});
    const RefinedMesh::Stats& fs = r.refined.stats;
    report(clock, "refinement",
           cat(fs.n_levels, " splits (", fs.factor, " per direction): ", r.refined.mesh.hexes.size(),
               " hexes, ", fs.n_moved_points, " boundary points moved onto the surface (up to ",
               fs.max_move_rel, " h, ", fs.n_short_moves, " stopped short), ", fs.n_inverted,
               " inverted, ", fs.n_damaged, " below the fitted minimum SJ"));
    std::vector<int> point_cap(r.refined.is_free.size(), no_index);
    if (!options.open_ends.empty()) {
        // The new cap points went onto the surface's patch, within the loop's own flatness of
        // the plane: back into it, and held.
        const std::vector<std::array<int, 4>> boundary = boundary_corners(r.refined.mesh);
        point_cap = cap_points(r.refined.mesh.points.size(), boundary,
                               cap_quads(r.refined.mesh, boundary, options.open_ends));
        r.refined.mesh = onto_cap_planes(std::move(r.refined.mesh), point_cap, options.open_ends);
    }
    const RefinedMesh& f = r.refined;
    std::vector<bool> held(f.is_free.size()), locked(f.is_free.size());
    for (size_t v = 0; v < f.is_free.size(); ++v) {
        locked[v] = !f.is_free[v] || point_cap[v] != no_index;
        held[v] = locked[v] || f.stopped_short[v];
    }
    untangle_and_optimise(f.mesh, held, locked, f.on_surface, surface, index, options, r, clock);
}

/// While the final mesh is farther from the surface than options.max_distance, the fitted mesh
/// refined by a larger factor: the one that a distance proportional to the edge length would
/// need, at least one more and at most twice the last, at most what max_hexes allows. A mesh is kept when it is nearer
/// and no less valid; the search stops when a refinement gains less than 10 %.
void reach_max_distance(const HexMesh& fitted,
                        const TriMesh& surface,
                        const SurfaceIndex& index,
                        const PipelineOptions& options,
                        PipelineResult& r,
                        StageClock& clock)
{
    FidelityStats& fs = r.fidelity;
    fs.target = options.max_distance;
    fs.first_distance = hausdorff_of(r.quality);
    fs.factor = r.refined.stats.factor;
    fs.reached = !(fs.target > 0) || fs.first_distance <= fs.target;
    const double n_fitted = static_cast<double>(fitted.hexes.size());
    const int max_factor = options.max_hexes > 0
                               ? static_cast<int>(std::floor(std::cbrt(static_cast<double>(options.max_hexes) / n_fitted) + 1e-9))
                               : 64;
    int factor = fs.factor;
    while (!fs.reached && fs.n_attempts < 4) {
        const double distance = hausdorff_of(r.quality);
        const int wanted = static_cast<int>(std::ceil(factor * distance / fs.target - 1e-9));
        int next = std::clamp(wanted, factor + 1, 2 * factor);
        if (next > max_factor) {
            if (factor + 1 > max_factor) {
                fs.limited_by_max_hexes = true;
                break;
            }
            next = max_factor;
        }
        ++fs.n_attempts;
        factor = next;
        PipelineResult again;
        refine_and_mend(fitted, factor, surface, index, options, again, nullptr);
        again.quality = evaluate_quality(again.optimized.mesh, surface, index, options.report_distance);
        const double after = hausdorff_of(again.quality);
        const bool better = after < distance && n_inverted(again.optimized.mesh) <= n_inverted(r.optimized.mesh);
        clock.done("fidelity", cat("refined by ", factor, ": ", again.optimized.mesh.hexes.size(), " hexes, Hausdorff ",
                                   distance, " -> ", after, " (target ", fs.target, ")",
                                   better ? ", kept" : ", not kept"));
        if (better) {
            r.refined = std::move(again.refined);
            r.untangled = std::move(again.untangled);
            r.optimized = std::move(again.optimized);
            r.quality = std::move(again.quality);
            fs.factor = factor;
        }
        fs.reached = hausdorff_of(r.quality) <= fs.target;
        // A distance that refinement barely lowers comes from the shape of the fit, not from
        // its size (a feature the structure misses): finer meshes would only cost more.
        if (!(after < 0.9 * distance)) break;
    }
}

/// The mesh fitted at the default's gridding, for a size target's check.
PipelineResult default_fit(const TriMesh& surface, const SurfaceIndex& index, const PipelineOptions& fitting,
                           const PipelineResult& r)
{
    PipelineOptions plain_options = fitting;
    plain_options.size = {};
    PipelineResult plain;
    plain.input_skeleton = r.input_skeleton;
    plain.skeleton_was_extracted = r.skeleton_was_extracted;
    plain.skeleton_smoothing_rounds = r.skeleton_smoothing_rounds;
    mesh_from_skeleton(surface, index, plain_options, plain, nullptr);
    return plain;
}

/// Whether `sized` is worse than the default's fit `plain`: min SJ below 0.9 of it, more
/// inverted hexes, or farther from the surface than distance_factor times it; said on the clock.
bool worse_than_default(const PipelineResult& sized, const PipelineResult& plain, double distance_factor,
                        const std::string& what, const TriMesh& surface, const SurfaceIndex& index,
                        StageClock& clock)
{
    const double sized_min = sized.optimized.stats.min_sj_after, plain_min = plain.optimized.stats.min_sj_after;
    const double sized_distance = boundary_distance(sized.optimized.mesh, surface, index);
    const double plain_distance = boundary_distance(plain.optimized.mesh, surface, index);
    const bool worse = sized_min < 0.9 * plain_min || n_inverted(sized.optimized.mesh) > n_inverted(plain.optimized.mesh) ||
                       sized_distance > distance_factor * plain_distance;
    clock.done("size check", cat(what, ": min SJ ", sized_min, ", ", 100 * sized_distance, " % off; at the default: ",
                                 plain_min, ", ", 100 * plain_distance, " %", worse ? ": the default's kept" : ""));
    return worse;
}

/// r made from the default's fit `plain` instead, refined by the factor nearest the count
/// asked, which it then misses.
void adopt_default_fit(PipelineResult plain, PipelineResult& r)
{
    SizeChoice choice = r.size;
    const auto fitted = static_cast<std::int64_t>(plain.optimized.mesh.hexes.size());
    choice.refinement = std::max(1, static_cast<int>(std::lround(std::cbrt(choice.target_hexes / static_cast<double>(fitted)))));
    choice.level = plain.gridded.level;
    choice.section_factor = 1;
    choice.layer_splits.clear();
    choice.n_layers_split = 0;
    choice.max_layer_splits = 1;
    choice.fitted_hexes = fitted;
    choice.predicted_hexes = fitted * choice.refinement * choice.refinement * choice.refinement;
    choice.fell_back = true;
    choice.branch_levels = false;
    plain.stages = std::move(r.stages);
    r = std::move(plain);
    r.size = std::move(choice);
}

/// The boundary layers on the final mesh, measured, and its quality again, into r.
void add_layers(const TriMesh& surface,
                const SurfaceIndex& index,
                const PipelineOptions& options,
                PipelineResult& r,
                StageClock& clock)
{
    const std::vector<double>& radii = r.prepared.skeleton.radii;
    if (const auto why = layers_too_deep(options.layers, *std::max_element(radii.begin(), radii.end())))
        throw InputError(*why);
    const HexMesh& final_mesh = r.optimized.mesh;
    r.layered = add_boundary_layers(final_mesh, skeleton_radius_at_boundary(final_mesh, r.prepared.skeleton), options.layers);
    const BoundaryLayers::Stats& ls = r.layered.stats;
    clock.done("boundary layers", cat(options.layers.count, " layers over ", ls.n_wall_points, " wall points: ",
                                      r.layered.layer.size(), " hexes added, min SJ ", ls.min_sj, ", ",
                                      ls.n_inverted, " inverted"));
    if (ls.n_inverted > 0) {
        MendedLayers mended = mend_under_layers(r.layered, {.untangle = options.untangle, .raise_worst = options.raise_worst});
        const MendedLayers::Stats& ms = mended.stats;
        clock.done("mending", cat("under the layers: ", ms.n_inverted_before, " -> ", ms.n_inverted_after,
                                  " inverted, min SJ ", ms.min_sj_after, ", ", ms.n_layer_points_freed,
                                  " layer points freed"));
        r.layered.mesh = std::move(mended.mesh);
    }
    r.layer_thickness = measure_boundary_layers(r.layered.mesh, final_mesh.hexes.size(), r.layered.layer, r.layered.asked);
    r.quality = evaluate_quality(r.mesh(), surface, index, options.report_distance);
    clock.done("quality", cat("min SJ ", r.quality.min_sj, ", mean SJ ", r.quality.mean_sj));
}

/// A fit at a gridding finer along the arcs or across than the default's projects more rays
/// across small features and can fold quads that the untangler frees only by releasing the
/// boundary (ARMADILLO at 1.8 times the default count: min SJ .07, Hausdorff 9 %). So that mesh
/// is compared with the default's fit, and when it is worse, the default's is kept and refined
/// by the factor nearest the count asked, which then misses it.
void fall_back_to_default_fit(const TriMesh& surface,
                              const SurfaceIndex& index,
                              const PipelineOptions& fitting,
                              PipelineResult& r,
                              StageClock& clock)
{
    PipelineResult plain = default_fit(surface, index, fitting, r);
    if (worse_than_default(r, plain, 1.1, "fitted at the size chosen", surface, index, clock))
        adopt_default_fit(std::move(plain), r);
}

/// Branch levels fit thin branches on coarser sections than the default's, which the
/// refinement then brings back onto the surface: so the refined mesh is what is compared with
/// the default's fit (no worse in minimum SJ by more than 10 %, nor farther), and when it is
/// worse the default's fit is refined instead. Returns the fitted mesh kept.
HexMesh check_branch_levels(const TriMesh& surface, const SurfaceIndex& index, const PipelineOptions& fitting,
                            const PipelineOptions& options, HexMesh fitted, PipelineResult& r, StageClock& clock)
{
    PipelineResult plain = default_fit(surface, index, fitting, r);
    if (!worse_than_default(r, plain, 1.0, "by branch, refined", surface, index, clock)) return fitted;
    fitted = plain.optimized.mesh;
    adopt_default_fit(std::move(plain), r);
    if (r.size.refinement > 1) refine_and_mend(fitted, r.size.refinement, surface, index, options, r, &clock);
    return fitted;
}

}  // namespace

TooManyHexes::TooManyHexes(std::int64_t n_hexes_, std::int64_t limit_, int level_)
    : InputError(cat("the mesh would have ", n_hexes_, " hexes after gridding (level ", level_,
                     "), more than the limit of ", limit_)),
      n_hexes(n_hexes_),
      limit(limit_),
      level(level_)
{}

namespace {

/// run_pipeline from the skeleton given, or else the one extracted beforehand, or else extracted here.
PipelineResult run_from(const TriMesh& surface,
                        const std::optional<Skeleton>& skeleton,
                        const ExtractedSkeleton* extracted_before,
                        const PipelineOptions& options,
                        const std::function<void(const StageReport&)>& on_stage,
                        const StageProgress& on_progress)
{
    if (options.layers.relative_to_radius) {
        if (const auto why = layers_too_deep(options.layers, 0)) throw InputError(*why);
    }
    PipelineResult r;
    StageClock clock(r, on_stage, on_progress);
    const SurfaceIndex index(surface);
    clock.done("surface index", cat(surface.triangles.size(), " triangles"));

    Skeleton cleaned;  // of the extraction, for its retry
    if (skeleton) {
        if (options.check_scale) {
            const auto mismatch = scale_mismatch(measure_skeleton_scale(*skeleton, index),
                                                 !options.skeleton.recompute_radii);
            if (mismatch) throw InputError(*mismatch);
        }
        r.input_skeleton = *skeleton;
    } else {
        ExtractedSkeleton extracted = extracted_before ? *extracted_before : extract_skeleton(surface, index, options.extraction);
        r.input_skeleton = std::move(extracted.skeleton);
        cleaned = std::move(extracted.cleaned);
        r.skeleton_was_extracted = true;
        clock.done("skeleton extraction",
                   cat(r.input_skeleton.points.size(), " nodes, ", skeleton_cycles(r.input_skeleton), " cycles",
                       extracted_before ? " (extracted beforehand)" : ""),
                   extracted_before ? std::optional(extracted.stats.seconds) : std::nullopt);
    }

    PipelineOptions fitting = options;
    fitting.level = std::min(options.level, options.fitted_level);
    if (options.size.is_set()) {
        fitting.level = options.fitted_level;
        if (!(fitting.size.hexes > 0))
            fitting.size.hexes = hexes_for_edge_length(enclosed_volume(surface), options.size.edge_length);
    }
    mesh_from_skeleton(surface, index, fitting, r, &clock);
    if (r.skeleton_was_extracted)
        retry_with_smoothed_paths(surface, index, fitting, cleaned, r, clock);
    // A fit finer than the default's is checked against it (coarser ones are asked to be worse).
    const bool by_branches = options.size.is_set() && r.size.branch_levels;
    if (options.size.is_set() && !by_branches &&
        (r.size.section_factor != 1 || (r.size.level == fitting.level && r.size.n_layers_split > 0)))
        fall_back_to_default_fit(surface, index, fitting, r, clock);
    // Levels above the fitted one, or a size target, refine the fitted mesh.
    const int factor = options.size.is_set() ? r.size.refinement
                                             : 1 << std::max(0, options.level - fitting.level);
    HexMesh fitted = r.optimized.mesh;
    if (factor > 1) refine_and_mend(fitted, factor, surface, index, options, r, &clock);
    if (by_branches) fitted = check_branch_levels(surface, index, fitting, options, std::move(fitted), r, clock);
    r.quality = evaluate_quality(r.optimized.mesh, surface, index, options.report_distance);
    clock.done("quality", cat("min SJ ", r.quality.min_sj, ", mean SJ ", r.quality.mean_sj));
    reach_max_distance(fitted, surface, index, options, r, clock);
    if (options.layers.count > 0) add_layers(surface, index, options, r, clock);
    CapGroups groups = assign_cap_groups(r.mesh(), final_fields(r, r.refined.stats.factor > 1), options.open_ends);
    r.fields = std::move(groups.fields);
    r.caps = std::move(groups.caps);
    return r;
}

}  // namespace

PipelineResult run_pipeline(const TriMesh& surface,
                            const std::optional<Skeleton>& skeleton,
                            const PipelineOptions& options,
                            const std::function<void(const StageReport&)>& on_stage,
                            const StageProgress& on_progress)
{
    return run_from(surface, skeleton, nullptr, options, on_stage, on_progress);
}

PipelineResult run_pipeline(const TriMesh& surface,
                            const ExtractedSkeleton& extracted,
                            const PipelineOptions& options,
                            const std::function<void(const StageReport&)>& on_stage,
                            const StageProgress& on_progress)
{
    return run_from(surface, std::nullopt, &extracted, options, on_stage, on_progress);
}

}  // namespace skelhex
