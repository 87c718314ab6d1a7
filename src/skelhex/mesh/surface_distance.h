// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

#include "skelhex/mesh/tri_mesh.h"

namespace skelhex {

class SurfaceIndex;

/// Two-sided sampled distance between two triangle surfaces, as Metro measures it.
struct SurfaceDistance {
    double mean_a_to_b = 0;  ///< mean over area-uniform samples of a
    double mean_b_to_a = 0;
    double max_a_to_b = 0;   ///< max over the samples and all vertices of a
    double max_b_to_a = 0;
    double hausdorff = 0;    ///< max of the two maxima
    double diagonal = 0;     ///< bounding-box diagonal of b, the reference
};

/// Options of surface_distance.
struct SurfaceDistanceOptions {
    int n_samples = 200000;  ///< area-uniform samples on each side, besides all vertices
    std::uint64_t seed = 0;  ///< seed of the sampling: results are reproducible
};

/// Measures how far surface a (a hex boundary, say) is from the reference surface b.
SurfaceDistance surface_distance(const TriMesh& a,
                                 const TriMesh& b,
                                 const SurfaceDistanceOptions& options = {});

/// The same with an index of b already built (SurfaceIndex(b)), which is then not rebuilt.
SurfaceDistance surface_distance(const TriMesh& a,
                                 const TriMesh& b,
                                 const SurfaceIndex& index_b,
                                 const SurfaceDistanceOptions& options = {});

}  // namespace skelhex
