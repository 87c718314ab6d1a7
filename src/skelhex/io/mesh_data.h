// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/mesh/hex_mesh_fields.h"

namespace skelhex::detail {

/// A named array of cell or point data: integers or reals, one value per hex or point.
struct DataArray {
    std::string name;
    bool is_real = false;
    std::vector<int> integers;
    std::vector<double> reals;

    std::size_t size() const { return is_real ? reals.size() : integers.size(); }
};

/// What a writer writes besides the points and hexes, in one shape for every format.
struct MeshData {
    std::vector<DataArray> cells;
    std::vector<DataArray> points;
    std::vector<BoundaryFace> boundary;
    std::vector<std::string> group_names;
    std::vector<HexOrigin> origin;  ///< per hex, or empty
    bool binary = false;            ///< the binary layout of the format

    /// The first integer array of `arrays`, or nullptr: MEDIT's references.
    static const DataArray* first_integers(const std::vector<DataArray>& arrays);
};

/// Integer cell arrays, one per field (the intermediates of --dump).
MeshData mesh_data(const std::vector<CellField>& fields);

/// The fields of a final mesh: cell arrays scaled_jacobian, part, part_index and level, the
/// point array on_boundary, the boundary quads and their groups.
MeshData mesh_data(const HexMeshFields& fields);

}  // namespace skelhex::detail
