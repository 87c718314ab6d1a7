// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>

#include "skelhex/io/skeleton_io.h"

namespace skelhex {

/// Reads an SWC tree (INCF specification): one sample a line, `id type x y z radius parent`,
/// separated by spaces or tabs, parent -1 (any negative) for a root; `#` starts a comment;
/// blank lines and columns after the seventh are ignored. Ids are any distinct non-negative
/// integers (0- or 1-based files alike), in any order. A radius of 0 means unknown (as in
/// Skeleton: the surface or the neighbours give it later). A sample at the same place as its
/// parent is merged into it (the zero-length segment is dropped, with a warning); the merged
/// node keeps the larger radius. Throws InputError naming `file` and the line.
SkeletonRead parse_swc(std::string_view text, const std::string& file);

}  // namespace skelhex
