// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/tri_mesh.h"
#include "skelhex/stages/choose_open_ends.h"

/// The inputs of the module's functions, each given as a path or as arrays, read, checked and
/// repaired as the command line does, with what was noticed on the way.
namespace skelhex::python {

namespace py = pybind11;

template <class T>
struct Loaded {
    T value;
    std::vector<std::string> warnings;  ///< "PATH: ..." lines, as the command line logs them
};

/// A str, bytes or os.PathLike object.
bool is_path(const py::handle& object);

/// The file system path of a str, bytes or os.PathLike object.
std::string path_text(const py::handle& object);

/// A surface from a path or a (points, triangles) pair; with `repair`, closed, manifold and
/// outward as skelhex needs it (as `skelhex mesh` repairs it).
Loaded<TriMesh> load_surface(const py::handle& surface, bool repair);

/// A surface as read from a path or a (points, triangles) pair, and what names it in messages:
/// its path, or "surface".
struct InputSurface {
    Loaded<TriMesh> read;
    std::string source;
};
InputSurface read_input_surface(const py::handle& surface);

/// The surface repaired for `skelhex mesh`, as it repairs it: the holes that end a branch of
/// `skeleton` (given, or else extracted with `extraction`) kept open, filled flat, the others
/// faired (choose_open_ends). Runs without the GIL.
Loaded<ChosenOpenEnds> open_surface(InputSurface input,
                                    const std::optional<Skeleton>& skeleton,
                                    const ExtractSkeletonOptions& extraction);

/// A skeleton from a path or a (points, radii, edges) triple, checked (one connected graph).
Loaded<Skeleton> load_checked_skeleton(const py::handle& skeleton);

/// A skeleton read from a path, as it is in the file.
Loaded<Skeleton> read_skeleton_file(const py::handle& path);

/// A hex mesh from a path or a (points, hexes) pair.
HexMesh load_hex_mesh(const py::handle& mesh);

/// Issues every line as a Python UserWarning.
void warn(const std::vector<std::string>& lines);

}  // namespace skelhex::python
