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

/// When the extraction stops short of a candidate end: the flow ends a branch much shorter than
/// its radius inside its parent's tube, and the clean-up drops it as a twig (the VMTK case's
/// outlet of radius 1.3, 3.5 from the bifurcation, is 1.5 times the radius of the trunk's
/// nearest node from it, straight ahead). A loop is reached by a branch from the node nearest
/// its centre when it lies beyond that node's sphere (by more than `min_beyond` times its
/// radius: a hole in a tube's wall, filled flat, is on the sphere, the leaf of a matched end
/// touches its cap), within `max_reach` loop radii, ahead of it (the direction to the centre
/// within acos(min_facing) of the loop's normal), the node's radius and the loop's within the
/// extracted rule's factor. The new leaf is `leaf_depth` loop radii behind the centre, where the flow's
/// leaves at flat ends lie (.85 to .93 on the VMTK case).
struct ReachOpenEndsRule {
    double min_beyond = 1.25;
    double max_reach = 2.5;
    double min_facing = 0.9;
    double leaf_depth = 0;
};

struct ChooseOpenEndsOptions {
    SurfaceRepairOptions repair;  ///< its fill_flat is the stage's own
    OpenEndRule rule;             ///< when a loop ends a branch of a given skeleton
    /// and of an extracted one, whose leaf at a flat end lies where its sphere touches the cap,
    /// about a radius behind the centre (the VMTK case's .85 to .93 loop radii, the open Y's
    /// trunk of the tests 1.005).
    OpenEndRule extracted_rule{.max_centre_distance = 1.5};
    CandidateEndRule candidate;   ///< which loops an extraction tries as ends
    ReachOpenEndsRule reach;      ///< which candidates an extraction stopped short of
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
        int n_reached = 0;      ///< candidates reached by a branch added to the extracted skeleton
    } stats;
};

/// Repairs `input` keeping open the holes that end a branch (leaf_ended_by). With a skeleton,
/// of that skeleton. Without one, the skeleton is extracted from the surface closed with the
/// candidate ends (may_be_open_end) filled flat, a branch added out to each candidate it stops
/// short of (ReachOpenEndsRule), and each candidate is matched to a leaf of it by the same
/// rule; when one is left unmatched it is a defect: the surface is repaired again
/// with it faired and the skeleton extracted again from that surface, whose leaves the ends
/// are then matched to (a kept candidate that none of them ends stays filled flat, with no
/// cap). A surface without candidates is repaired as any, and nothing is
/// extracted. Throws InputError as repair_surface and extract_skeleton do.
ChosenOpenEnds choose_open_ends(const TriMesh& input,
                                const std::optional<Skeleton>& skeleton,
                                const ChooseOpenEndsOptions& options = {});

}  // namespace skelhex
