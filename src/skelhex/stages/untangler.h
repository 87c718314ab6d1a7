// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include <Eigen/Core>

#include "skelhex/core/types.h"
#include "skelhex/mesh/hex_mesh.h"
#include "skelhex/mesh/hex_topology.h"
#include "skelhex/stages/boundary_coverage.h"
#include "skelhex/stages/untangle.h"
#include "skelhex/stages/untangle_energy.h"
#include "skelhex/stages/untangle_objective.h"

/// One run of the untangler: the ε schedule, the smoothing and the polish, with a fixed set of
/// locked, attracted and sliding points.
namespace skelhex::detail {

/// How many rings of hexes around those that still need work (inverted hexes, released points)
/// may move once the rest of the mesh is optimised.
constexpr int active_rings = 3;

class Untangler {
public:
    Untangler(const HexMesh& mesh,
              const std::vector<bool>& is_locked,
              const std::vector<double>& target_size,
              const SurfaceAttraction* surface,
              const std::vector<bool>& is_sliding,
              const UntangleOptions& options)
        : mesh_(mesh),
          is_locked_(is_locked),
          target_size_(target_size),
          surface_(surface),
          is_sliding_(is_sliding),
          options_(options)
    {}

    UntangleResult run();

private:
    void refresh_surface();
    BoundaryCoverage boundary_coverage();
    /// The mesh's boundary quads, built on first use.
    const std::vector<BoundaryQuad>& boundary()
    {
        if (!have_boundary_) {
            boundary_ = build_topology(mesh_).boundary;
            have_boundary_ = true;
        }
        return boundary_;
    }
    void minimise(Objective& objective, Eigen::VectorXd& x);

    const HexMesh& mesh_;
    const std::vector<bool>& is_locked_;
    const std::vector<double>& target_size_;
    const SurfaceAttraction* surface_;
    const std::vector<bool>& is_sliding_;  ///< locked, but the polish slides them on the surface
    const UntangleOptions& options_;

    Problem problem_;
    Vec3 origin_ = Vec3::Zero();
    double scale_ = 1;
    std::vector<double> pos_;
    std::vector<int> free_points_;
    std::vector<BoundaryQuad> boundary_;
    bool have_boundary_ = false;
    UntangleStats stats_;
};

}  // namespace skelhex::detail
