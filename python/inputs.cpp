// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "inputs.h"

#include <utility>

#include "arrays.h"
#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/skeleton_check.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/stages/choose_open_ends.h"

namespace skelhex::python {
namespace {

// Errors of checks that do not know the file get its name in front, as on the command line.
template <class F>
auto about(const std::string& source, F&& f)
{
    try {
        return f();
    } catch (const InputError& e) {
        const std::string what = e.what();
        if (what.rfind(source, 0) == 0) throw;
        throw InputError(source + ": " + what);
    }
}

std::vector<std::string> prefixed(const std::string& source, const std::vector<std::string>& lines,
                                  const std::string& kind = "")
{
    std::vector<std::string> out;
    for (const std::string& line : lines) out.push_back(source + ": " + kind + line);
    return out;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& lines)
{
    to.insert(to.end(), lines.begin(), lines.end());
}

/// The n parts of a tuple or list argument, or TypeError.
py::sequence parts(const py::handle& object, std::size_t n, const std::string& what, const std::string& expected)
{
    const bool sequence = py::isinstance<py::tuple>(object) || py::isinstance<py::list>(object);
    if (!sequence || py::len(object) != n) {
        throw py::type_error(what + ": expected a path or " + expected + ", got " +
                             py::str(py::type::of(object).attr("__name__")).cast<std::string>() +
                             (sequence ? " of length " + std::to_string(py::len(object)) : ""));
    }
    return py::reinterpret_borrow<py::sequence>(object);
}

}  // namespace

bool is_path(const py::handle& object)
{
    return py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object) || py::hasattr(object, "__fspath__");
}

std::string path_text(const py::handle& object)
{
    return py::module_::import("os").attr("fsdecode")(object).cast<std::string>();
}

InputSurface read_input_surface(const py::handle& surface)
{
    InputSurface input{.read = {}, .source = "surface"};
    if (is_path(surface)) {
        input.source = path_text(surface);
        TriMeshRead read = read_tri_mesh(input.source);
        input.read.value = std::move(read.mesh);
        input.read.warnings = prefixed(input.source, read.warnings);
    } else {
        const py::sequence arrays = parts(surface, 2, "surface", "a (points, triangles) pair");
        input.read.value = tri_mesh_from_arrays(arrays[0], arrays[1]);
    }
    return input;
}

Loaded<TriMesh> load_surface(const py::handle& surface, bool repair)
{
    auto [loaded, source] = read_input_surface(surface);
    if (!repair) return loaded;
    RepairedSurface repaired = about(source, [&] { return repair_surface(loaded.value); });
    loaded.value = std::move(repaired.mesh);
    append(loaded.warnings, prefixed(source, repaired.repairs, "repaired: "));
    return loaded;
}

Loaded<ChosenOpenEnds> open_surface(InputSurface input, const std::optional<Skeleton>& skeleton,
                                    const ExtractSkeletonOptions& extraction)
{
    ChooseOpenEndsOptions options;
    options.extraction = extraction;
    Loaded<ChosenOpenEnds> loaded{.value = {}, .warnings = std::move(input.read.warnings)};
    {
        const py::gil_scoped_release unlocked;
        loaded.value = about(input.source, [&] { return choose_open_ends(input.read.value, skeleton, options); });
    }
    append(loaded.warnings, prefixed(input.source, loaded.value.surface.repairs, "repaired: "));
    return loaded;
}

Loaded<Skeleton> read_skeleton_file(const py::handle& path)
{
    const std::string source = path_text(path);
    SkeletonRead read = read_skeleton(source);
    return {std::move(read.skeleton), prefixed(source, read.warnings)};
}

Loaded<Skeleton> load_checked_skeleton(const py::handle& skeleton)
{
    Loaded<Skeleton> loaded;
    std::string source = "skeleton";
    if (is_path(skeleton)) {
        loaded = read_skeleton_file(skeleton);
        source = path_text(skeleton);
    } else {
        const py::sequence arrays = parts(skeleton, 3, "skeleton", "a (points, radii, edges) triple");
        loaded.value = skeleton_from_arrays(arrays[0], arrays[1], arrays[2]);
    }
    CheckedSkeleton checked = about(source, [&] { return check_skeleton(loaded.value); });
    loaded.value = std::move(checked.skeleton);
    append(loaded.warnings, prefixed(source, checked.warnings));
    return loaded;
}

HexMesh load_hex_mesh(const py::handle& mesh)
{
    if (is_path(mesh)) return read_hex_mesh(path_text(mesh));
    const py::sequence arrays = parts(mesh, 2, "mesh", "a (points, hexes) pair");
    return hex_mesh_from_arrays(arrays[0], arrays[1]);
}

void warn(const std::vector<std::string>& lines)
{
    for (const std::string& line : lines) {
        if (PyErr_WarnEx(PyExc_UserWarning, line.c_str(), 1) != 0) throw py::error_already_set();
    }
}

}  // namespace skelhex::python
