// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "skelhex/stages/build_tubular_structure.h"

namespace skelhex {

/// Gridding: splits every hex of the structure into 2 x 2 x 2 hexes, `levels` times, with the
/// new points shared between neighbours so that the result stays conforming. Labels are kept
/// (level incremented, sector = position inside the coarse hex) and point origins interpolated.
/// Coarse points keep their indices; the children of hex h are hexes 8h .. 8h + 7, child
/// a + 2b + 4c at offset (a, b, c) of the hex's parametric cube.
TubularStructure refine_structure(const TubularStructure& structure, int levels);

/// Every hex split factor x factor x factor (any factor >= 1), its points and their origins
/// trilinear in its corners, shared between neighbours; labels copied (level and sector kept).
/// The input's points keep their indices.
TubularStructure subdivide_structure(const TubularStructure& structure, int factor);

}  // namespace skelhex
