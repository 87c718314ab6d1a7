// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/debug_io.h"

#include <locale>
#include <nlohmann/json.hpp>
#include <sstream>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/io/report_io.h"
#include "skelhex/io/skeleton_io.h"

namespace skelhex {
namespace {

std::vector<CellField> label_fields(const std::vector<HexLabel>& labels)
{
    std::vector<CellField> fields{{"block", {}}, {"arc", {}}, {"slab", {}}, {"sector", {}}, {"level", {}}};
    for (const HexLabel& l : labels) {
        fields[0].values.push_back(l.block);
        fields[1].values.push_back(l.arc);
        fields[2].values.push_back(l.slab);
        fields[3].values.push_back(l.sector);
        fields[4].values.push_back(l.level);
    }
    return fields;
}

}  // namespace

void write_pipeline_dump(const std::filesystem::path& dir, const PipelineResult& r)
{
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) throw IoError(dir.string() + ": cannot create folder (" + error.message() + ")");
    write_skeleton(dir / "0_input_skeleton.skel", r.input_skeleton);
    write_skeleton(dir / "0_input_skeleton.obj", r.input_skeleton);
    write_skeleton(dir / "1_prepared_skeleton.skel", r.prepared.skeleton);
    write_skeleton(dir / "1_prepared_skeleton.obj", r.prepared.skeleton);
    write_hex_mesh(dir / "2_coarse_structure.vtk", r.coarse.mesh, label_fields(r.coarse.labels));
    const auto gridded_labels = label_fields(r.gridded.labels);
    write_hex_mesh(dir / "3_gridded.vtk", r.gridded.mesh, gridded_labels);
    write_hex_mesh(dir / "4_projected.vtk", r.projected.mesh, gridded_labels);
    write_hex_mesh(dir / "5_smoothed.vtk", r.smoothed, gridded_labels);
    write_hex_mesh(dir / "6_pillowed.vtk", r.pillowed.mesh);
    write_hex_mesh(dir / "7_untangled.vtk", r.untangled.mesh);
    write_hex_mesh(dir / "8_final.vtk", r.mesh(), r.fields);
}

std::string pipeline_stats_json(const PipelineResult& r, const ChosenOpenEnds::Stats* holes)
{
    nlohmann::json j = nlohmann::json::parse(quality_report_json(r.quality));
    nlohmann::json stages = nlohmann::json::array();
    double total = 0;
    for (const StageReport& s : r.stages) {
        stages.push_back({{"name", s.name}, {"seconds", s.seconds}, {"peak_rss_mb", s.peak_rss_mb}, {"summary", s.summary}});
        total += s.seconds;
    }
    j["stages"] = stages;
    j["seconds_total"] = total;
    j["skeleton"] = {{"extracted", r.skeleton_was_extracted},
                     {"path_smoothing_rounds", r.skeleton_smoothing_rounds},
                     {"input_nodes", r.input_skeleton.points.size()},
                     {"prepared_nodes", r.prepared.skeleton.points.size()},
                     {"cycles", skeleton_cycles(r.prepared.skeleton)}};
    j["structure"] = {{"coarse_hexes", r.coarse.mesh.hexes.size()},
                      {"junctions", r.coarse.stats.n_junctions},
                      {"refined_blocks", r.coarse.stats.n_refined_blocks},
                      {"fallback_junctions", r.coarse.stats.n_fallback_junctions},
                      {"level", r.coarse.level},
                      {"uncontained_junctions", r.coarse.stats.n_uncontained_junctions},
                      {"max_twist_deg", r.coarse.stats.max_twist_deg}};
    j["resolution_scaling"] = {{"cones_detected", r.cones.size()},
                               {"cones_1x1_to_2x2", r.grading.n_cones_1x1_to_2x2},
                               {"cones_2x2_to_4x4", r.grading.n_cones_2x2_to_4x4},
                               {"cones_finer", r.grading.n_cones_finer},
                               {"cones_dropped", r.grading.n_cones_dropped},
                               {"gridded_hexes", r.gridded.mesh.hexes.size()}};
    j["size"] = {{"target_hexes", r.size.target_hexes},
                 {"refinement", r.refined.stats.factor},
                 {"aspect", r.size.aspect},
                 {"layers", r.size.n_layers},
                 {"layers_split", r.size.n_layers_split},
                 {"max_layer_splits", r.size.max_layer_splits},
                 {"fitted_hexes", r.size.fitted_hexes},
                 {"fell_back_to_default_fit", r.size.fell_back},
                 {"branch_levels", r.size.branch_levels},
                 {"levels", {r.size.branch_levels ? r.size.min_branch_level : r.size.level, r.size.level}},
                 {"predicted_hexes", r.size.predicted_hexes},
                 {"refinement_splits", r.refined.stats.n_levels},
                 {"hexes", r.mesh().hexes.size()}};
    j["fidelity"] = {{"max_distance", r.fidelity.target},
                     {"first_distance", r.fidelity.first_distance},
                     {"attempts", r.fidelity.n_attempts},
                     {"refinement", r.fidelity.factor},
                     {"reached", r.fidelity.reached},
                     {"limited_by_max_hexes", r.fidelity.limited_by_max_hexes}};
    const ProjectionStats& p = r.projected.stats;
    j["projection"] = {{"boundary_points", p.n_boundary_points},
                       {"closest_fallbacks", p.n_closest_fallbacks},
                       {"folded_quads", p.n_folded_quads},
                       {"folded_quads_left", p.n_folded_quads_left},
                       {"match_samples", p.n_match_samples}};
    const UntangleStats& u = r.untangled.stats;
    j["untangling"] = {{"inverted_before", u.n_inverted_before},
                       {"inverted_after", u.n_inverted_after},
                       {"min_sj_after", u.min_sj_after},
                       {"released_points", u.n_released_points},
                       {"max_release_distance_rel", u.max_surface_distance_rel}};
    const RaiseWorstStats& o = r.optimized.stats;
    j["optimisation"] = {{"min_sj_before", o.min_sj_before},
                         {"min_sj_after", o.min_sj_after},
                         {"mean_sj_before", o.mean_sj_before},
                         {"mean_sj_after", o.mean_sj_after},
                         {"rounds_kept", o.n_rounds_kept}};
    j["retries"] = r.n_retries;
    const BoundaryLayers::Stats& bl = r.layered.stats;
    nlohmann::json layers = nlohmann::json::array();
    for (const LayerThickness& t : r.layer_thickness) {
        layers.push_back({{"layer", t.layer}, {"hexes", t.n_hexes}, {"asked_median", t.asked_median},
                          {"median", t.median}, {"min", t.min}, {"max", t.max},
                          {"ratio_median", t.ratio_median}, {"ratio_min", t.ratio_min},
                          {"ratio_max", t.ratio_max}});
    }
    j["boundary_layers"] = {{"count", r.layer_thickness.size()},
                            {"first_layer", r.layered.options.first_thickness},
                            {"first_layer_relative_to_radius", r.layered.options.relative_to_radius},
                            {"growth", r.layered.options.growth},
                            {"hexes_added", r.layered.layer.size()},
                            {"wall_points", bl.n_wall_points},
                            {"max_offset_stretch", bl.max_stretch},
                            {"inverted_before_mending", bl.n_inverted},
                            {"min_sj_before_mending", bl.min_sj},
                            {"medians_within_10_percent", layers_within(r.layer_thickness, 0.1)},
                            {"layers", layers}};
    nlohmann::json caps = nlohmann::json::array();
    for (const CapStats& c : r.caps) {
        caps.push_back({{"name", c.name},
                        {"leaf", c.leaf},
                        {"quads", c.n_quads},
                        {"centre", {c.centre.x(), c.centre.y(), c.centre.z()}},
                        {"normal", {c.normal.x(), c.normal.y(), c.normal.z()}},
                        {"area", c.area},
                        {"max_plane_distance_rel", c.max_plane_distance}});
    }
    j["caps"] = caps;
    j["open_ends"] = {{"asked", r.fitted_ends.stats.n_ends},
                      {"met_by_a_leaf", r.fitted_ends.stats.n_met},
                      {"nodes_removed", r.fitted_ends.stats.n_nodes_removed},
                      {"max_cap_point_move_rel", r.flattened_caps.max_move}};
    if (holes) {
        j["open_ends"]["holes"] = {{"in_the_surface", holes->n_holes},
                                   {"kept_open", r.fitted_ends.stats.n_ends},
                                   {"tried_by_extraction", holes->n_candidates},
                                   {"reached_by_an_added_branch", holes->n_reached},
                                   {"extractions", holes->n_extractions}};
    }
    return j.dump(2) + "\n";
}

std::string boundary_layers_text(const PipelineResult& r)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(4);
    for (const LayerThickness& t : r.layer_thickness) {
        out << "boundary layer " << t.layer << ": thickness median " << t.median << " (asked "
            << t.asked_median << "), min " << t.min << ", max " << t.max
            << "; over the asked: median " << t.ratio_median << ", min " << t.ratio_min
            << ", max " << t.ratio_max << "\n";
    }
    return out.str();
}

}  // namespace skelhex
