// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "skelhex/mesh/skeleton.h"

namespace skelhex {

/// A skeleton as read from a file, with what the reader noticed but could handle.
struct SkeletonRead {
    Skeleton skeleton;
    std::vector<std::string> warnings;  ///< e.g. "damaged header line ignored"
};

/// Reads a curve-skeleton; the format follows the extension (any case): Skeleton Lab .skel,
/// starlab (1-based) or CGoGN (0-based) .cg, CGoGN .cgr, polyline .obj (v + l, with radii
/// from a 4th `v` value or a `# r <radius>` line before the `v`). Node ids are renumbered
/// 0..n-1 in file order, edges are deduplicated ((a,b) == (b,a)), self-loops are kept (the
/// checker rejects them), missing radii are 0. Throws IoError for an unknown extension or a
/// file that cannot be opened, InputError when it is empty, binary, truncated or malformed
/// (the message names file and line). Values are not judged: NaN or negative radii pass.
SkeletonRead read_skeleton(const std::filesystem::path& path);

/// Reads a skeleton held in memory as read_skeleton reads the file `name`: the format follows
/// its extension and the messages name it. Throws IoError for an unknown extension, InputError.
SkeletonRead parse_skeleton(std::string_view text, const std::filesystem::path& name);

/// Writes a skeleton as .skel (Skeleton Lab) or polyline .obj (`# r` radius lines, `v`, `l`),
/// atomically: a temporary file in the same folder is renamed over `path`. Doubles are written
/// in shortest round-trip form, so reading the file back gives the same values. Throws IoError
/// when the file cannot be written or the extension is unsupported, InputError when an edge
/// refers to a node that does not exist.
void write_skeleton(const std::filesystem::path& path, const Skeleton& skeleton);

/// Throws IoError, as write_skeleton would, when path has no skeleton extension it writes or no
/// file can be created there.
void check_skeleton_output(const std::filesystem::path& path);

}  // namespace skelhex
