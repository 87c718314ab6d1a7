// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module skelhex: the pipeline, the readers and writers and the quality report on
// NumPy arrays. Errors are the library's, with the command line's one-line messages.
#include <pybind11/pybind11.h>

#include <optional>

#include "arrays.h"
#include "inputs.h"
#include "options.h"
#include "reports.h"
#include "skelhex/core/error.h"
#include "skelhex/core/parallel.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/pipeline.h"
#include "skelhex/quality/quality_report.h"

namespace skelhex::python {
namespace {

struct MeshResult {
    py::array points;  ///< N x 3 float64
    py::array hexes;   ///< M x 8 int64, VTK corner order
    py::dict quality;  ///< quality_dict
    py::list stages;   ///< {name, seconds, peak_rss_mb, summary} per stage, in order
    py::dict stats;    ///< the whole --stats document
    py::array boundary;         ///< K x 4 int64, the boundary quads, outward
    py::array boundary_groups;  ///< K int64, each quad's index into group_names
    py::list group_names;       ///< "wall", then "cap_0", "cap_1", ... for the open ends
    py::list caps;              ///< stats["caps"]: name, quads, area, centre, normal of each cap
};

/// The boundary quads of the final mesh and their groups, into `out`.
void add_boundary_groups(const HexMeshFields& fields, MeshResult& out)
{
    std::vector<std::array<int, 4>> quads;
    std::vector<int> groups;
    for (const BoundaryFace& face : fields.boundary) {
        quads.push_back(face.corners);
        groups.push_back(face.group);
    }
    out.boundary = quads_array(quads);
    out.boundary_groups = ids_array(groups);
    for (const std::string& name : fields.group_names) out.group_names.append(name);
}

MeshResult mesh(const py::object& surface, const py::object& skeleton, const py::kwargs& kwargs)
{
    MeshSettings settings = mesh_settings(kwargs);
    InputSurface input = read_input_surface(surface);
    std::optional<Skeleton> given_skeleton;
    if (!skeleton.is_none()) {
        const Loaded<Skeleton> loaded = load_checked_skeleton(skeleton);
        warn(loaded.warnings);
        given_skeleton = loaded.value;
    }
    set_thread_count(settings.threads);
    // Which holes stay open depends on the skeleton's leaves, given or extracted.
    Loaded<ChosenOpenEnds> chosen = open_surface(std::move(input), given_skeleton, settings.pipeline.extraction);
    warn(chosen.warnings);
    settings.pipeline.open_ends = std::move(chosen.value.ends);
    const PipelineResult result = [&] {
        const py::gil_scoped_release unlocked;
        const TriMesh& repaired = chosen.value.surface.mesh;
        if (chosen.value.extracted) return run_pipeline(repaired, *chosen.value.extracted, settings.pipeline);
        return run_pipeline(repaired, given_skeleton, settings.pipeline);
    }();
    for (const std::string& line : result.prepared.warnings) warn({"skeleton: " + line});
    const py::dict stats = stats_dict(result);
    MeshResult out;
    out.points = points_array(result.mesh().points);
    out.hexes = hexes_array(result.mesh().hexes);
    out.quality = quality_dict(result.quality);
    out.stages = stats["stages"];
    out.stats = stats;
    out.caps = stats["caps"];
    add_boundary_groups(result.fields, out);
    return out;
}

py::dict quality(const py::object& mesh, const py::object& surface, const py::kwargs& kwargs)
{
    const QualitySettings settings = quality_settings(kwargs);
    const HexMesh hexes = load_hex_mesh(mesh);
    std::optional<Loaded<TriMesh>> reference;
    if (!surface.is_none()) {
        reference = load_surface(surface, true);
        warn(reference->warnings);
    }
    const QualityReport report = [&] {
        const py::gil_scoped_release unlocked;
        set_thread_count(settings.threads);
        return reference ? evaluate_quality(hexes, reference->value, settings.distance) : evaluate_quality(hexes);
    }();
    return quality_dict(report);
}

py::tuple read_surface(const py::object& path, bool repair)
{
    if (!is_path(path)) throw py::type_error("read_surface: expected a path");
    const Loaded<TriMesh> loaded = load_surface(path, repair);
    warn(loaded.warnings);
    return py::make_tuple(points_array(loaded.value.points), triangles_array(loaded.value.triangles));
}

py::tuple read_skeleton_arrays(const py::object& path)
{
    if (!is_path(path)) throw py::type_error("read_skeleton: expected a path");
    const Loaded<Skeleton> loaded = read_skeleton_file(path);
    warn(loaded.warnings);
    const Skeleton& s = loaded.value;
    return py::make_tuple(points_array(s.points), values_array(s.radii), edges_array(s.edges));
}

void write_mesh(const py::object& path, const py::handle& points, const py::handle& hexes)
{
    if (!is_path(path)) throw py::type_error("write_mesh: expected a path");
    write_hex_mesh(path_text(path), hex_mesh_from_arrays(points, hexes));
}

}  // namespace
}  // namespace skelhex::python

PYBIND11_MODULE(skelhex, m)
{
    namespace py = pybind11;
    using namespace skelhex::python;
    m.doc() = "Boundary-conforming all-hex meshes of tubular shapes from a surface and its curve-skeleton.";
    m.attr("__version__") = SKELHEX_VERSION;

    py::register_exception<skelhex::InputError>(m, "InputError", PyExc_ValueError);
    py::register_exception<skelhex::IoError>(m, "IoError", PyExc_OSError);
    py::register_exception<skelhex::SolverError>(m, "SolverError", PyExc_RuntimeError);

    py::class_<MeshResult>(m, "MeshResult", "The mesh of skelhex.mesh() and its reports.")
        .def_readonly("points", &MeshResult::points, "N x 3 float64 array of the vertices")
        .def_readonly("hexes", &MeshResult::hexes, "M x 8 int64 array of the hexes' corners (VTK order)")
        .def_readonly("quality", &MeshResult::quality, "the quality report (skelhex quality --json), with min_sj and mean_sj on top")
        .def_readonly("stages", &MeshResult::stages, "name, seconds, peak_rss_mb and summary of every stage, in order")
        .def_readonly("stats", &MeshResult::stats, "the whole report of skelhex mesh --stats")
        .def_readonly("boundary", &MeshResult::boundary, "K x 4 int64 array of the boundary quads, outward")
        .def_readonly("boundary_groups", &MeshResult::boundary_groups,
                      "K int64 array: each boundary quad's group, an index into group_names")
        .def_readonly("group_names", &MeshResult::group_names,
                      "the boundary groups: 'wall', then 'cap_0', 'cap_1', ... for the open ends")
        .def_readonly("caps", &MeshResult::caps, "name, quads, area, centre and outward normal of each flat cap")
        .def("__repr__", [](const MeshResult& r) {
            return "<skelhex.MeshResult: " + std::to_string(py::len(r.points)) + " points, " +
                   std::to_string(py::len(r.hexes)) + " hexes, min SJ " +
                   py::str(r.quality["min_sj"]).cast<std::string>() + ">";
        });

    m.def("mesh", &mesh, py::arg("surface"), py::arg("skeleton") = py::none(),
          "mesh(surface, skeleton=None, *, level=2, hexes=None, size=None, resolution_scaling=True,\n"
          "     pillow=True, recompute_radii=False, samples=20000, threads=0, layers=0,\n"
          "     first_layer='2%', layer_growth=1.2) -> MeshResult\n\n"
          "Runs skelhex's whole pipeline, as `skelhex mesh`. surface: a path or a (points Nx3,\n"
          "triangles Mx3) pair, repaired as the command line does (holes where a branch of the\n"
          "skeleton, given or extracted, ends stay open as flat caps: groups cap_0, ... of boundary,\n"
          "listed in caps); skeleton: a path, a (points Nx3, radii N, edges Mx2) triple, or None to\n"
          "extract one. hexes (a count) or size (a mean edge\n"
          "length) choose the size instead of level. layers graded boundary layers, the first\n"
          "first_layer thick (a number: absolute; '2%': of the local radius), each next one inward\n"
          "layer_growth times thicker; stats['boundary_layers'] measures them. Raises InputError (a ValueError),\n"
          "IoError (an OSError) or SolverError (a RuntimeError); an unknown keyword raises TypeError.");
    m.def("quality", &quality, py::arg("mesh"), py::arg("surface") = py::none(),
          "quality(mesh, surface=None, *, samples=200000, threads=0) -> dict\n\n"
          "The report of `skelhex quality --json` on a hex mesh (a path or a (points, hexes) pair),\n"
          "with the distance to the surface (a path or a (points, triangles) pair) when given.");
    m.def("read_surface", &read_surface, py::arg("path"), py::arg("repair") = true,
          "read_surface(path, repair=True) -> (points Nx3 float64, triangles Mx3 int64)\n\n"
          "Reads .obj, .off, .ply or .stl; with repair, mended as `skelhex mesh` mends it.");
    m.def("read_skeleton", &read_skeleton_arrays, py::arg("path"),
          "read_skeleton(path) -> (points Nx3 float64, radii N float64, edges Mx2 int64)\n\n"
          "Reads .skel, .cg, .cgr or a polyline .obj, as it is in the file (missing radii are 0).");
    m.def("write_mesh", &write_mesh, py::arg("path"), py::arg("points"), py::arg("hexes"),
          "write_mesh(path, points, hexes)\n\n"
          "Writes a hex mesh as .mesh, .vtk, .vtu or .msh (after its extension), atomically.");
}
