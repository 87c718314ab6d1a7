// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "skelhex/mesh/hex_mesh.h"

namespace skelhex {

struct SmoothInteriorOptions {
    /// Up to this many free points the system is factorised (sparse Cholesky), exactly; above
    /// it, where the factor's fill grows much faster than the mesh (a 32^3 grid took 6 s of CPU,
    /// a 48^3 one 108 s), it is solved by conjugate gradients with a diagonal preconditioner,
    /// started from the current positions (the 48^3 grid: 0.5 s).
    int max_direct_unknowns = 16000;
    double tolerance = 1e-9;    ///< iterative solve: residual relative to the right-hand side
    int max_iterations = 2000;  ///< iterative solve: at most this many iterations
};

/// Interior smoothing, paper Sec. 6: the positions of the free points minimise
/// sum over hex edges (i, j) of |v_i - v_j|^2 with the fixed points held in place, from the
/// normal equations (a sparse Laplacian system).
/// Throws SolverError when a group of free points touches no fixed point.
HexMesh smooth_interior(const HexMesh& mesh,
                        const std::vector<bool>& is_fixed,
                        const SmoothInteriorOptions& options = {});

}  // namespace skelhex
