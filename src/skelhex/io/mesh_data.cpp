// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/mesh_data.h"

namespace skelhex::detail {

const DataArray* MeshData::first_integers(const std::vector<DataArray>& arrays)
{
    for (const DataArray& array : arrays) {
        if (!array.is_real) return &array;
    }
    return nullptr;
}

MeshData mesh_data(const std::vector<CellField>& fields)
{
    MeshData data;
    for (const CellField& field : fields)
        data.cells.push_back({field.name, false, field.values, {}});
    return data;
}

MeshData mesh_data(const HexMeshFields& fields)
{
    MeshData data;
    if (!fields.scaled_jacobian.empty()) {
        data.cells.push_back({"scaled_jacobian", true, {}, fields.scaled_jacobian});
    }
    if (!fields.origin.empty()) {
        DataArray part{"part", false, {}, {}}, index{"part_index", false, {}, {}},
            level{"level", false, {}, {}};
        for (const HexOrigin& o : fields.origin) {
            part.integers.push_back(static_cast<int>(o.part));
            index.integers.push_back(o.index);
            level.integers.push_back(o.level);
        }
        data.cells.push_back(std::move(part));
        data.cells.push_back(std::move(index));
        data.cells.push_back(std::move(level));
    }
    if (!fields.on_boundary.empty()) {
        DataArray on{"on_boundary", false, {}, {}};
        for (const bool b : fields.on_boundary) on.integers.push_back(b ? 1 : 0);
        data.points.push_back(std::move(on));
    }
    data.boundary = fields.boundary;
    data.group_names = fields.group_names;
    data.origin = fields.origin;
    return data;
}

}  // namespace skelhex::detail
