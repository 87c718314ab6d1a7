// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/prepare_skeleton.h"

#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>

#include "skelhex/core/error.h"
#include "skelhex/mesh/skeleton_check.h"
#include "skelhex/mesh/surface_index.h"
#include "skelhex/stages/clean_skeleton.h"
#include "skelhex/stages/move_nodes_inside.h"
#include "skelhex/stages/resample_skeleton.h"

namespace skelhex {

namespace {

constexpr int max_recentre_rounds = 3;

int count_leaves(const Skeleton& skeleton)
{
    const std::vector<int> valence = skeleton_valences(skeleton);
    return static_cast<int>(std::count(valence.begin(), valence.end(), 1));
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from)
{
    to.insert(to.end(), from.begin(), from.end());
}

std::string node_text(const Skeleton& s, std::size_t v)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << "skeleton node " << v << " at (" << s.points[v].x() << ", " << s.points[v].y() << ", "
        << s.points[v].z() << ")";
    return out.str();
}

/// What the tubular structure needs of the prepared skeleton. A skeleton far from its surface
/// (nodes folded back outside, radii of another scale) can end the preparation without it:
/// an InputError naming the cause rather than a wrong structure.
void check_prepared(const Skeleton& s, const SurfaceIndex& surface, int n_cycles)
{
    const int n_pieces = skeleton_components(s);
    if (n_pieces != 1) {
        throw InputError("the skeleton fell into " + std::to_string(n_pieces) +
                         " pieces while nodes outside the surface were moved inside or dropped");
    }
    const int n_cycles_after = skeleton_cycles(s);
    if (n_cycles_after != n_cycles) {
        throw InputError("the skeleton's " + std::to_string(n_cycles) + " cycles became " +
                         std::to_string(n_cycles_after) +
                         " while nodes outside the surface were moved inside or dropped");
    }
    for (std::size_t v = 0; v < s.points.size(); ++v) {
        if (!surface.contains(s.points[v])) {
            throw InputError(node_text(s, v) +
                             " is still outside the surface after the skeleton's clean-up: "
                             "is the skeleton that of this surface?");
        }
        if (!(std::isfinite(s.radii[v]) && s.radii[v] > 0)) {
            throw InputError(node_text(s, v) + " has no positive radius after the clean-up " +
                             "(it lies on the surface)");
        }
    }
}

}  // namespace

PreparedSkeleton prepare_skeleton(const Skeleton& skeleton,
                                  const SurfaceIndex& surface,
                                  const PrepareSkeletonOptions& options,
                                  const std::function<bool(const Vec3&)>& keeps_leaf)
{
    PreparedSkeleton result;
    PrepareSkeletonStats& stats = result.stats;
    CheckedSkeleton checked = check_skeleton(skeleton);
    append(result.warnings, checked.warnings);
    Skeleton s = std::move(checked.skeleton);
    stats.n_nodes_before = static_cast<int>(s.points.size());
    stats.n_leaves_before = count_leaves(s);
    stats.n_cycles = skeleton_cycles(s);

    // 1. Radii: the file's where valid, else the distance to the surface.
    for (size_t v = 0; v < s.points.size(); ++v) {
        if (options.recompute_radii || !(std::isfinite(s.radii[v]) && s.radii[v] > 0)) {
            s.radii[v] = surface.distance(s.points[v]);
            ++stats.n_radii_estimated;
        }
    }

    // 2. Nodes outside the surface, or inside but off-centre, go to a medial point (and get its
    // radius).
    MovedInside moved = move_nodes_inside(s, surface, options.recentre_factor);
    s = std::move(moved.skeleton);
    stats.n_nodes_moved_inside = moved.n_moved;
    stats.n_nodes_dropped = moved.n_dropped;
    stats.n_nodes_recentred = moved.n_recentred;
    append(result.warnings, moved.warnings);
    // A re-centred node may find an even better centre from where it is now: a few more rounds
    // (every node is inside by now, so these only re-centre).
    for (int round = 0; round < max_recentre_rounds && moved.n_recentred > 0; ++round) {
        moved = move_nodes_inside(s, surface, options.recentre_factor);
        s = std::move(moved.skeleton);
        stats.n_nodes_recentred += moved.n_recentred;
    }

    // 3. Clean-up: pointed tips, merges and twigs to a common fixed point, then crowded samples.
    if (options.clean) {
        const CleanedSkeleton blunted = blunt_tips(s, options.tip_factor);
        s = blunted.skeleton;
        stats.n_tips_blunted = blunted.n_changes;
        while (true) {
            const CleanedSkeleton merged = merge_close_junctions(s, options.merge_factor);
            const CleanedSkeleton pruned = remove_twigs(merged.skeleton, options.twig_factor, keeps_leaf);
            s = pruned.skeleton;
            stats.n_junctions_merged += merged.n_changes;
            stats.n_merges_refused = merged.n_refused;
            stats.n_twigs_removed += pruned.n_changes;
            if (merged.n_changes == 0 && pruned.n_changes == 0) break;
        }
        // Clearance now too (for thin arms at a fat junction it reaches past the crowd), to a
        // common fixed point so that the clean-up alone is idempotent.
        while (true) {
            const CleanedSkeleton cleared =
                clear_crowded_samples(s, options.crowd_first_factor, options.crowd_next_factor);
            const CleanedSkeleton clear =
                enforce_junction_clearance(cleared.skeleton, options.clearance);
            s = clear.skeleton;
            stats.n_samples_cleared += cleared.n_changes;
            stats.n_clearance_removed += clear.n_changes;
            if (cleared.n_changes == 0 && clear.n_changes == 0) break;
        }
        // A merged junction sits at a midpoint, which a bent shape may leave outside.
        MovedInside merged_moved = move_nodes_inside(s, surface);
        s = std::move(merged_moved.skeleton);
        stats.n_nodes_moved_inside += merged_moved.n_moved;
        stats.n_nodes_dropped += merged_moved.n_dropped;
        append(result.warnings, merged_moved.warnings);
    }

    // 4. The paper's resampling; new samples on a bent arc may fall outside.
    if (options.resample) {
        s = resample_skeleton(s);
        MovedInside samples = move_nodes_inside(s, surface);
        s = std::move(samples.skeleton);
        stats.n_samples_moved_inside = samples.n_moved;
        stats.n_samples_dropped = samples.n_dropped;
        for (const std::string& warning : samples.warnings) {
            result.warnings.push_back("after resampling: " + warning);
        }
    }

    // 5. Junction clearance of the new samples, which the tubular structure needs.
    if (options.clean) {
        const CleanedSkeleton cleared = enforce_junction_clearance(s, options.clearance);
        s = cleared.skeleton;
        stats.n_clearance_removed += cleared.n_changes;
    }

    check_prepared(s, surface, stats.n_cycles);
    stats.n_nodes_after = static_cast<int>(s.points.size());
    stats.n_leaves_after = count_leaves(s);
    result.skeleton = std::move(s);
    return result;
}

}  // namespace skelhex
