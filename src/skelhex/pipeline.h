// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skelhex/core/error.h"
#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/hex_mesh_fields.h"
#include "skelhex/mesh/open_ends.h"
#include "skelhex/mesh/skeleton.h"
#include "skelhex/mesh/tri_mesh.h"
#include "skelhex/quality/quality_report.h"
#include "skelhex/stages/add_boundary_layers.h"
#include "skelhex/stages/build_tubular_structure.h"
#include "skelhex/stages/cap_groups.h"
#include "skelhex/stages/choose_size.h"
#include "skelhex/stages/detect_cones.h"
#include "skelhex/stages/extract_skeleton.h"
#include "skelhex/stages/fit_open_ends.h"
#include "skelhex/stages/flatten_caps.h"
#include "skelhex/stages/grade_structure.h"
#include "skelhex/stages/measure_boundary_layers.h"
#include "skelhex/stages/pillow.h"
#include "skelhex/stages/prepare_skeleton.h"
#include "skelhex/stages/project_to_surface.h"
#include "skelhex/stages/raise_worst.h"
#include "skelhex/stages/refine_fitted.h"
#include "skelhex/stages/untangle.h"

namespace skelhex {

/// One options struct per stage; the defaults are the one-click method.
struct PipelineOptions {
    ExtractSkeletonOptions extraction;
    PrepareSkeletonOptions skeleton;
    TubularStructureOptions structure;
    int level = 2;  ///< uniform 2x2x2 splits of the coarse structure
    /// Levels above this one refine the mesh fitted at it (refine_fitted), which keeps its
    /// quality and fit; gridding finer and projecting from scratch folds quads over small
    /// features that the untangler then frees only by releasing the boundary from the surface.
    int fitted_level = 2;
    /// A size instead of `level`: a hex count, or a mean edge length (the count that fills the
    /// surface's volume with cubes of that edge); 0 for none. The structure is gridded at
    /// fitted_level, its layers along the arcs split so that the cells stay near cubic, and
    /// the fitted mesh refined by the integer factor that reaches the count (choose_size). With an
    /// edge length (and resolution scaling), each branch is gridded at its own level instead and
    /// the refinement chosen with it (choose_branch_size).
    struct SizeTarget {
        double hexes = 0;
        double edge_length = 0;
        bool is_set() const { return hexes > 0 || edge_length > 0; }
    } size;
    /// Resolution scaling (paper Sec. 5): cones on tapering terminal branches, which are then
    /// split less; `level` is kept where the shape is thickest.
    bool resolution_scaling = true;
    ConeDetectionOptions cones;
    ProjectionOptions projection;
    bool use_pillow = true;  ///< add the padding layer before optimisation
    PillowOptions pillow;
    UntangleOptions untangle;
    RaiseWorstOptions raise_worst;  ///< rounds = 0 leaves the untangled mesh as it is
    /// The fit of a size target gridded otherwise than the default (layers split along the
    /// arcs, other sections, levels or branch levels), when it is not refined, is optimised for
    /// up to this many rounds: its junctions keep more poor hexes than the default's fit, whose
    /// 3 rounds spare its fit to the surface (more rounds there raise DINOPET's minimum SJ .55
    /// -> .60 for a Hausdorff distance 1.97 -> 2.17 %).
    int size_fit_rounds = 10;
    /// A mesh left with inverted hexes, whose projection left boundary quads folded, is made
    /// again from the projection, at most this many times, each with 4 times the unfolding
    /// iterations of the one before; the best is kept.
    int max_retries = 2;
    /// A mesh from an extracted skeleton whose boundary lies farther from the surface than this
    /// fraction of its diagonal (the largest distance over the vertices of both) is made again
    /// from the skeleton extracted with `extraction_retry_smoothing` rounds of path smoothing;
    /// the better is kept: fewer inverted hexes, then nearer. 0 turns it off. The value is the
    /// Hausdorff distance the project aims at (README, results): the retry costs a second
    /// meshing and is paid only by a mesh that misses that aim, not tuned to a model (of the
    /// shared models' extractions, only DINOPET's first mesh, 6.7 % off, misses it).
    double extraction_retry_distance = 0.03;
    int extraction_retry_smoothing = 2;
    /// The final report's distance to the surface. 20 000 random samples a side, besides every
    /// vertex of both: on the 17 shared models, against hexcheck's 200 000, the mean is within
    /// 2.1 % and the Hausdorff distance within 5.4 % (with 50 000: 2.2 % and 4.7 %), at half the
    /// time of 50 000.
    SurfaceDistanceOptions report_distance{.n_samples = 20000};
    /// A given skeleton whose size disagrees with the surface's (measure_skeleton_scale: its
    /// extent or its radii off by more than max_scale_factor) is refused before any work.
    bool check_scale = true;
    /// A structure with more hexes than this after gridding is refused before the projection
    /// (TooManyHexes); 0: no limit.
    std::int64_t max_hexes = 5'000'000;
    /// A fidelity target, in the surface's units (0: none): when the final report's Hausdorff
    /// distance is above it, the fitted mesh is refined by larger factors, each kept when it is
    /// nearer, until the distance is within it or the next factor would exceed max_hexes.
    double max_distance = 0;
    /// Graded boundary layers on the final mesh (count 0: none); a thickness relative to the
    /// radius is of the prepared skeleton's radius at the closest point (skeleton_radius_at).
    BoundaryLayerOptions layers;
    /// With layers, the pillow layer is made at least this many times as thick as the layers
    /// and one more (its remainder at least the next layer's thickness), so that the
    /// optimised mesh has room for them.
    double layer_room = 1.25;
    double max_layer_room = 0.5;  ///< of the local radius: deeper, the pillow crosses the axis
    /// Inlets and outlets of the surface (find_open_ends), which must have been filled by
    /// planar patches (SurfaceRepairOptions::fill_flat): each leaf that meets one ends in a
    /// flat cap in its plane, the rim on its loop, held through the later stages, its boundary
    /// quads a group of their own (cap_0, ... in the order of the ends). Empty: every leaf is
    /// capped inside the surface.
    std::vector<OpenEnd> open_ends;
    FitOpenEndsOptions open_end_fit;
};

/// What the fidelity target (PipelineOptions::max_distance) made the pipeline do.
struct FidelityStats {
    double target = 0;           ///< the largest Hausdorff distance asked, absolute; 0: none
    double first_distance = 0;   ///< of the mesh at the chosen size
    int n_attempts = 0;          ///< refinements tried for it
    int factor = 1;              ///< refinement of the fitted mesh kept, per direction
    bool reached = true;
    bool limited_by_max_hexes = false;  ///< the next factor would have exceeded max_hexes
};

/// The gridded structure has more hexes than PipelineOptions::max_hexes.
struct TooManyHexes : InputError {
    TooManyHexes(std::int64_t n_hexes, std::int64_t limit, int level);
    std::int64_t n_hexes;
    std::int64_t limit;
    int level;  ///< of the gridded structure
};

/// What a stage did: for the progress line, the report and --stats.
struct StageReport {
    std::string name;
    double seconds = 0;
    double peak_rss_mb = 0;  ///< of the process, after the stage
    std::string summary;     ///< counts, one line
};

/// Every intermediate of the pipeline, so that callers can write or check any of them.
struct PipelineResult {
    Skeleton input_skeleton;  ///< as given, or as extracted
    bool skeleton_was_extracted = false;
    int skeleton_smoothing_rounds = 0;  ///< of the extracted paths (2 when the retry was kept)
    PreparedSkeleton prepared;  ///< with its leaves set back from the open ends (fit_open_ends)
    FittedOpenEnds fitted_ends;
    TubularStructure coarse;
    std::vector<Cone> cones;  ///< detected on the coarse structure (resolution scaling)
    GradingStats grading;
    TubularStructure gridded;  ///< with its layers split along the arcs for a size target
    SizeChoice size;           ///< for a size target (refinement 1 and no splits otherwise)
    ProjectedMesh projected;  ///< with its caps flattened, when there are open ends
    FlattenedCaps::Stats flattened_caps;
    HexMesh smoothed;
    PillowResult pillowed;
    UntangleResult untangled;
    RaiseWorstResult optimized;  ///< of the refined mesh, when refined
    /// The optimised fitted mesh refined, when level > fitted_level or a size target asks
    RefinedMesh refined;
    FidelityStats fidelity;
    BoundaryLayers layered;  ///< the final mesh with its boundary layers, when asked
    std::vector<LayerThickness> layer_thickness;  ///< measured on it, per layer
    int n_retries = 0;      ///< times the projection and what follows it were run again
    /// Of the final mesh: each hex's scaled Jacobian, skeleton part and level, the boundary
    /// points, the boundary quads and their groups (what the writers add to the mesh).
    HexMeshFields fields;
    std::vector<CapStats> caps;  ///< the flat caps of the final mesh, in their groups' order
    QualityReport quality;  ///< of mesh(), the final mesh
    std::vector<StageReport> stages;

    /// The final mesh: the optimised one, with its boundary layers when asked.
    const HexMesh& mesh() const { return layered.layer.empty() ? optimized.mesh : layered.mesh; }
};

/// Told, during a long stage, the name of the stage that runs and how far it has come (Progress).
using StageProgress =
    std::function<void(const std::string& stage, std::int64_t done, std::int64_t total)>;

/// Runs the whole method on a repaired (closed, manifold, outward) surface and, when given, a
/// checked skeleton; without a skeleton one is extracted. Throws InputError for a skeleton of
/// another scale (check_scale) and TooManyHexes (max_hexes). `on_stage` is called after every
/// stage (progress), `on_progress` within the long ones (the untangling, the optimisation and
/// the refinement) of the mesh kept; neither changes the result. The only code that knows the
/// order of the stages.
PipelineResult run_pipeline(const TriMesh& surface,
                            const std::optional<Skeleton>& skeleton,
                            const PipelineOptions& options = {},
                            const std::function<void(const StageReport&)>& on_stage = {},
                            const StageProgress& on_progress = {});

/// The same without a skeleton, from the one extracted from `surface` beforehand with
/// options.extraction (as choose_open_ends extracts it to decide the open ends): the result is
/// the one run_pipeline(surface, std::nullopt, options) gives, without extracting again.
PipelineResult run_pipeline(const TriMesh& surface,
                            const ExtractedSkeleton& extracted,
                            const PipelineOptions& options = {},
                            const std::function<void(const StageReport&)>& on_stage = {},
                            const StageProgress& on_progress = {});

}  // namespace skelhex
