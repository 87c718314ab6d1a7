// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/tri_mesh.h"

/// NumPy arrays to skelhex's meshes and back. Points are N x 3 float64 arrays, index lists
/// (triangles, edges, hexes) M x K int64 arrays. Anything NumPy can turn into such an array is
/// accepted (lists, other number types); bad data throws InputError naming the array and row.
namespace skelhex::python {

namespace py = pybind11;

TriMesh tri_mesh_from_arrays(const py::handle& points, const py::handle& triangles);
Skeleton skeleton_from_arrays(const py::handle& points, const py::handle& radii, const py::handle& edges);
HexMesh hex_mesh_from_arrays(const py::handle& points, const py::handle& hexes);

py::array points_array(const std::vector<Vec3>& points);
py::array values_array(const std::vector<double>& values);
py::array triangles_array(const std::vector<std::array<int, 3>>& triangles);
py::array edges_array(const std::vector<std::array<int, 2>>& edges);
py::array hexes_array(const std::vector<std::array<int, 8>>& hexes);
py::array quads_array(const std::vector<std::array<int, 4>>& quads);
py::array ids_array(const std::vector<int>& ids);  ///< N int64

}  // namespace skelhex::python
