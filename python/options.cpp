// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "options.h"

#include <climits>
#include <cmath>
#include <string>

#include "skelhex/core/error.h"

namespace skelhex::python {
namespace {

std::string type_name(const py::handle& value)
{
    return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

bool boolean(const py::handle& value, const std::string& name)
{
    const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
    if (!py::isinstance<py::bool_>(value) && !py::isinstance(value, numpy_bool)) {
        throw py::type_error(name + " must be a bool, got " + type_name(value));
    }
    return value.cast<bool>();
}

int integer(const py::handle& value, const std::string& name, long long low, long long high)
{
    const py::object numpy_integer = py::module_::import("numpy").attr("integer");
    const bool is_int = py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value);
    if (!is_int && !py::isinstance(value, numpy_integer)) {
        throw py::type_error(name + " must be an int, got " + type_name(value));
    }
    const py::int_ number(py::reinterpret_borrow<py::object>(value));
    const bool in_range = number >= py::int_(low) && number <= py::int_(high);
    if (!in_range) {
        const std::string range = high == INT_MAX ? "at least " + std::to_string(low)
                                                  : "in " + std::to_string(low) + ".." + std::to_string(high);
        throw InputError(name + " must be " + range + ", got " + py::repr(number).cast<std::string>());
    }
    return number.cast<int>();
}

double positive(const py::handle& value, const std::string& name)
{
    const bool is_number = (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
                            py::isinstance(value, py::module_::import("numpy").attr("number"))) &&
                           !py::isinstance<py::bool_>(value);
    if (!is_number) throw py::type_error(name + " must be a number, got " + type_name(value));
    const double number = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
    if (!(number > 0) || !std::isfinite(number)) {
        throw InputError(name + " must be a positive number, got " + py::repr(value).cast<std::string>());
    }
    return number;
}

double in_range(double number, const std::string& name, double low, double high)
{
    if (!(number >= low && number <= high)) {
        throw InputError(name + " must be in " + std::to_string(low) + ".." + std::to_string(high) + ", got " +
                         std::to_string(number));
    }
    return number;
}

/// A thickness: a number > 0 (absolute) or a string "2%" (relative to the local radius).
void first_layer(const py::handle& value, const std::string& name, BoundaryLayerOptions& layers)
{
    if (!py::isinstance<py::str>(value)) {
        layers.first_thickness = positive(value, name);
        layers.relative_to_radius = false;
        return;
    }
    std::string text = value.cast<std::string>();
    const bool relative = !text.empty() && text.back() == '%';
    if (relative) text.pop_back();
    double number = 0;
    try {
        size_t used = 0;
        number = std::stod(text, &used);
        if (used != text.size()) number = 0;
    } catch (const std::exception&) {
        number = 0;
    }
    if (!relative || !(number > 0) || !std::isfinite(number)) {
        throw InputError(name + " must be a number > 0 or a percentage of the local radius such as '2%', got '" +
                         value.cast<std::string>() + "'");
    }
    layers.first_thickness = number / 100;
    layers.relative_to_radius = true;
}

[[noreturn]] void unknown(const std::string& function, const std::string& name)
{
    throw py::type_error(function + "() got an unexpected keyword argument '" + name + "'");
}

}  // namespace

MeshSettings mesh_settings(const py::kwargs& kwargs)
{
    MeshSettings s;
    for (const auto& [key, value] : kwargs) {
        const std::string name = key.cast<std::string>();
        if (name == "level") s.pipeline.level = integer(value, name, 0, 5);
        else if (name == "hexes") s.pipeline.size.hexes = integer(value, name, 1, INT_MAX);
        else if (name == "size") s.pipeline.size.edge_length = positive(value, name);
        else if (name == "resolution_scaling") s.pipeline.resolution_scaling = boolean(value, name);
        else if (name == "pillow") s.pipeline.use_pillow = boolean(value, name);
        else if (name == "recompute_radii") s.pipeline.skeleton.recompute_radii = boolean(value, name);
        else if (name == "samples") s.pipeline.report_distance.n_samples = integer(value, name, 1, INT_MAX);
        else if (name == "threads") s.threads = integer(value, name, 0, INT_MAX);
        else if (name == "layers") s.pipeline.layers.count = integer(value, name, 0, 50);
        else if (name == "first_layer") first_layer(value, name, s.pipeline.layers);
        else if (name == "layer_growth") s.pipeline.layers.growth = in_range(positive(value, name), name, 0.5, 4);
        else unknown("mesh", name);
    }
    return s;
}

QualitySettings quality_settings(const py::kwargs& kwargs)
{
    QualitySettings s;
    for (const auto& [key, value] : kwargs) {
        const std::string name = key.cast<std::string>();
        if (name == "samples") s.distance.n_samples = integer(value, name, 1, INT_MAX);
        else if (name == "threads") s.threads = integer(value, name, 0, INT_MAX);
        else unknown("quality", name);
    }
    return s;
}

}  // namespace skelhex::python
