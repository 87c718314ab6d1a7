// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/report_io.h"

#include <nlohmann/json.hpp>
#include <sstream>


namespace skelhex {
namespace {

nlohmann::json valence_json(const std::map<int, int>& histogram)
{
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [valence, count] : histogram) j[std::to_string(valence)] = count;
    return j;
}

std::string general(double x)
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(4);
    s << x;
    return s.str();
}

}  // namespace

std::string quality_report_json(const QualityReport& r)
{
    nlohmann::json j;
    j["points"] = r.n_points;
    j["hexes"] = r.n_hexes;
    nlohmann::json histogram = nlohmann::json::object();
    histogram["<=0"] = r.sj_histogram[0];
    for (int i = 1; i <= 10; ++i) {
        histogram[fixed_text(0.1 * (i - 1), 1) + "-" + fixed_text(0.1 * i, 1)] = r.sj_histogram[i];
    }
    j["scaled_jacobian"] = {{"min", r.min_sj},
                            {"mean", r.mean_sj},
                            {"max", r.max_sj},
                            {"inverted", r.n_inverted},
                            {"degenerate", r.n_degenerate},
                            {"worst_hex", r.worst_hex},
                            {"histogram", histogram}};
    j["edges"] = {{"min", r.min_edge},
                  {"mean", r.mean_edge},
                  {"max", r.max_edge},
                  {"max_edge_ratio", r.max_edge_ratio}};
    const BoundaryTopology& b = r.boundary;
    j["topology"] = {{"conforming", r.is_conforming()},
                     {"components", r.n_components},
                     {"interior_faces", r.n_interior_faces},
                     {"nonmanifold_faces", r.n_nonmanifold_faces},
                     {"misoriented_face_pairs", r.n_misoriented_face_pairs},
                     {"mismatched_face_pairs", r.n_mismatched_face_pairs},
                     {"irregular_interior_valence", valence_json(r.irregular_interior_valence)},
                     {"irregular_boundary_valence", valence_json(r.irregular_boundary_valence)},
                     {"boundary",
                      {{"closed_manifold", b.is_closed_manifold()},
                       {"quads", b.n_quads},
                       {"vertices", b.n_vertices},
                       {"edges", b.n_edges},
                       {"open_edges", b.n_open_edges},
                       {"nonmanifold_edges", b.n_nonmanifold_edges},
                       {"misoriented_edges", b.n_misoriented_edges},
                       {"nonmanifold_vertices", b.n_nonmanifold_vertices},
                       {"components", b.n_components},
                       {"euler", b.euler},
                       {"genus", b.genus}}}};
    if (r.distance) {
        const SurfaceDistance& d = *r.distance;
        const double diag = d.diagonal > 0 ? d.diagonal : 1;
        j["distance"] = {{"mean_hex_to_surface", d.mean_a_to_b},
                         {"mean_surface_to_hex", d.mean_b_to_a},
                         {"max_hex_to_surface", d.max_a_to_b},
                         {"max_surface_to_hex", d.max_b_to_a},
                         {"hausdorff", d.hausdorff},
                         {"bbox_diagonal", d.diagonal},
                         {"mean_rel", std::max(d.mean_a_to_b, d.mean_b_to_a) / diag},
                         {"hausdorff_rel", d.hausdorff / diag}};
    }
    j["valid"] = r.is_valid();
    return j.dump(2) + "\n";
}

std::string quality_report_text(const QualityReport& r, const std::optional<double>& max_hausdorff)
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << "hexes " << r.n_hexes << ", points " << r.n_points << "\n";
    s << "scaled Jacobian: min " << fixed_text(r.min_sj, 4) << ", mean " << fixed_text(r.mean_sj, 4)
      << ", inverted " << r.n_inverted << "\n";
    s << "histogram: <=0 " << r.sj_histogram[0];
    for (int i = 1; i <= 10; ++i) s << " | " << fixed_text(0.1 * (i - 1), 1) << "+ " << r.sj_histogram[i];
    s << "\n";
    s << "edges: min " << general(r.min_edge) << ", mean " << general(r.mean_edge) << ", max "
      << general(r.max_edge) << "; largest edge ratio in a hex " << general(r.max_edge_ratio)
      << "\n";
    const BoundaryTopology& b = r.boundary;
    s << "conforming " << (r.is_conforming() ? "yes" : "no") << ", components " << r.n_components
      << ", boundary " << b.n_quads << " quads, "
      << (b.is_closed_manifold() ? "closed manifold" : "NOT closed manifold") << ", genus "
      << b.genus << "\n";
    if (r.distance) {
        const SurfaceDistance& d = *r.distance;
        const double diag = d.diagonal > 0 ? d.diagonal : 1;
        s << "distance to surface: mean " << general(std::max(d.mean_a_to_b, d.mean_b_to_a) / diag * 100)
          << "% of bbox diagonal, Hausdorff " << general(d.hausdorff / diag * 100) << "%\n";
    }
    const bool is_near = !(r.distance && max_hausdorff) || r.distance->hausdorff <= *max_hausdorff;
    if (!r.is_valid()) {
        s << "INVALID\n";
    } else if (!is_near) {
        s << "INVALID: too far from the surface (Hausdorff distance above "
          << general(*max_hausdorff / (r.distance->diagonal > 0 ? r.distance->diagonal : 1) * 100)
          << "% of bbox diagonal)\n";
    } else {
        s << "valid\n";
    }
    return s.str();
}

std::string fixed_text(double x, int digits)
{
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(digits);
    s << std::fixed << x;
    return s.str();
}

}  // namespace skelhex
