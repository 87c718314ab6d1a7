// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "arrays.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "skelhex/core/error.h"

namespace skelhex::python {
namespace {

using FloatArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& a)
{
    std::string text = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) text += (i ? ", " : "") + std::to_string(a.shape(i));
    return text + (a.ndim() == 1 ? ",)" : ")");
}

/// `object` as an array whose dtype kind is one of `kinds` ('f' float, 'i' and 'u' integers).
py::array typed_array(const py::handle& object, const std::string& what, const std::string& kinds)
{
    const py::array a = py::array::ensure(object);
    if (!a) throw InputError(what + ": not convertible to a NumPy array");
    const char kind = a.dtype().kind();
    // An empty list becomes a float array: let its shape speak instead.
    if (kinds.find(kind) == std::string::npos && a.size() > 0) {
        throw InputError(what + ": expected " + (kinds.find('f') == std::string::npos ? "integers" : "numbers") +
                         ", got dtype " + py::str(a.dtype()).cast<std::string>());
    }
    return a;
}

void check_shape(const py::array& a, const std::string& what, py::ssize_t columns)
{
    const bool ok = columns == 0 ? a.ndim() == 1 : a.ndim() == 2 && a.shape(1) == columns;
    if (ok) return;
    const std::string expected = columns == 0 ? "an array of N values" : "an N x " + std::to_string(columns) + " array";
    throw InputError(what + ": expected " + expected + ", got shape " + shape_text(a));
}

FloatArray float_array(const py::handle& object, const std::string& what, py::ssize_t columns)
{
    const py::array a = typed_array(object, what, "fiu");
    check_shape(a, what, columns);
    return FloatArray::ensure(a);
}

std::vector<Vec3> points_of(const py::handle& object, const std::string& what)
{
    const FloatArray a = float_array(object, what, 3);
    const auto v = a.unchecked<2>();
    std::vector<Vec3> points(static_cast<std::size_t>(a.shape(0)));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        points[i] = Vec3(v(i, 0), v(i, 1), v(i, 2));
        if (!points[i].allFinite()) throw InputError(what + ": row " + std::to_string(i) + " is not finite");
    }
    return points;
}

std::vector<double> values_of(const py::handle& object, const std::string& what, std::size_t n)
{
    const FloatArray a = float_array(object, what, 0);
    if (static_cast<std::size_t>(a.shape(0)) != n) {
        throw InputError(what + ": " + std::to_string(a.shape(0)) + " values for " + std::to_string(n) + " points");
    }
    return std::vector<double>(a.data(), a.data() + a.shape(0));
}

template <std::size_t K>
std::vector<std::array<int, K>> indices_of(const py::handle& object, const std::string& what, std::size_t n_points)
{
    const py::array raw = typed_array(object, what, "iu");
    check_shape(raw, what, K);
    const IndexArray a = IndexArray::ensure(raw);
    const auto v = a.template unchecked<2>();
    std::vector<std::array<int, K>> rows(static_cast<std::size_t>(a.shape(0)));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        for (std::size_t k = 0; k < K; ++k) {
            const std::int64_t index = v(i, static_cast<py::ssize_t>(k));
            if (index < 0 || index >= static_cast<std::int64_t>(n_points)) {
                throw InputError(what + ": row " + std::to_string(i) + " refers to point " + std::to_string(index) +
                                 ", which does not exist (" + std::to_string(n_points) + " points)");
            }
            rows[i][k] = static_cast<int>(index);
        }
    }
    return rows;
}

template <std::size_t K>
py::array indices_array(const std::vector<std::array<int, K>>& rows)
{
    py::array_t<std::int64_t> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(K)});
    auto v = a.template mutable_unchecked<2>();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        for (std::size_t k = 0; k < K; ++k) v(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = rows[i][k];
    }
    return a;
}

}  // namespace

TriMesh tri_mesh_from_arrays(const py::handle& points, const py::handle& triangles)
{
    TriMesh mesh;
    mesh.points = points_of(points, "surface points");
    mesh.triangles = indices_of<3>(triangles, "surface triangles", mesh.points.size());
    return mesh;
}

Skeleton skeleton_from_arrays(const py::handle& points, const py::handle& radii, const py::handle& edges)
{
    Skeleton skeleton;
    skeleton.points = points_of(points, "skeleton points");
    skeleton.radii = values_of(radii, "skeleton radii", skeleton.points.size());
    skeleton.edges = indices_of<2>(edges, "skeleton edges", skeleton.points.size());
    return skeleton;
}

HexMesh hex_mesh_from_arrays(const py::handle& points, const py::handle& hexes)
{
    HexMesh mesh;
    mesh.points = points_of(points, "mesh points");
    mesh.hexes = indices_of<8>(hexes, "mesh hexes", mesh.points.size());
    return mesh;
}

py::array points_array(const std::vector<Vec3>& points)
{
    py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(i), k) = points[i][k];
    }
    return a;
}

py::array values_array(const std::vector<double>& values)
{
    return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::array triangles_array(const std::vector<std::array<int, 3>>& triangles) { return indices_array(triangles); }
py::array edges_array(const std::vector<std::array<int, 2>>& edges) { return indices_array(edges); }
py::array hexes_array(const std::vector<std::array<int, 8>>& hexes) { return indices_array(hexes); }
py::array quads_array(const std::vector<std::array<int, 4>>& quads) { return indices_array(quads); }

py::array ids_array(const std::vector<int>& ids)
{
    py::array_t<std::int64_t> a(static_cast<py::ssize_t>(ids.size()));
    auto v = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < ids.size(); ++i) v(static_cast<py::ssize_t>(i)) = ids[i];
    return a;
}

}  // namespace skelhex::python
