// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <vector>

#include "skelhex/mesh/open_ends.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/mesh/tri_mesh.h"
#include "skelhex/stages/extract_skeleton.h"

namespace skelhex {

struct ChooseOpenEndsOptions {
    SurfaceRepairOptions repair;  ///< its fill_flat is the stage's own
    OpenEndRule rule;             ///< when a loop ends a branch
    CandidateEndRule candidate;   ///< which loops an extraction tries as ends
    ExtractSkeletonOptions extraction;
};

/// The input surface repaired for meshing, with the holes that stay open.
struct ChosenOpenEnds {
    RepairedSurface surface;    ///< the open ends' holes filled flat, every other hole faired
    std::vector<OpenEnd> ends;  ///< their leaves are nodes of the skeleton given or extracted
    /// Without a skeleton, when a hole was a candidate end: the skeleton extracted from
    /// surface.mesh with options.extraction (what run_pipeline would extract from it).
    std::optional<ExtractedSkeleton> extracted;
    struct Stats {
        int n_holes = 0;        ///< of the input
        int n_candidates = 0;   ///< holes tried as ends by an extraction (may_be_open_end)
        int n_extractions = 0;  ///< 2 when a candidate ended no branch and was filled faired
    } stats;
};

/// Repairs `input` keeping open the holes that end a branch (leaf_ended_by). With a skeleton,
/// of that skeleton. Without one, the skeleton is extracted from the surface closed with the
/// candidate ends (may_be_open_end) filled flat, and each candidate is matched to a leaf of it
/// by the same rule; when one is left unmatched it is a defect: the surface is repaired again
/// with it faired and the skeleton extracted again from that surface, whose leaves the ends
/// are then matched to (a kept candidate that none of them ends stays filled flat, with no
/// cap). A surface without candidates is repaired as any, and nothing is
/// extracted. Throws InputError as repair_surface and extract_skeleton do.
ChosenOpenEnds choose_open_ends(const TriMesh& input,
                                const std::optional<Skeleton>& skeleton,
                                const ChooseOpenEndsOptions& options = {});

}  // namespace skelhex
