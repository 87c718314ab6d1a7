// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "skelhex/core/progress.h"
#include "skelhex/stages/untangle_energy.h"

namespace skelhex::detail {

/// The L-BFGS objective over the free coordinates; remembers the best point it has seen, since
/// LBFGS++ leaves x at a trial point when its line search throws.
class Objective {
public:
    Objective(const Problem& problem, std::vector<double>& pos, const std::vector<int>& free_points)
        : problem_(problem), pos_(pos), free_points_(free_points), grad_(pos.size())
    {}

    /// Thrown by operator() at the first valid point when stop_when_valid is set.
    struct ValidPointFound {};

    double eps = 1;
    int n_evaluations = 0;
    double best_energy = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_x;
    bool stop_when_valid = false;  ///< untangling: stop at the first point that is valid
    bool check_sj = false;         ///< valid also needs every hex SJ > min_sj_target
    double min_sj_target = 0;
    int n_sj_checks = 0;
    Eigen::VectorXd valid_x;

    const Progress* progress = nullptr;  ///< told the evaluations counted in `counter`
    std::int64_t* counter = nullptr;

    double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient);

    void scatter(const Eigen::VectorXd& x);

    void gather(Eigen::VectorXd& x) const;

private:
    const Problem& problem_;
    std::vector<double>& pos_;
    const std::vector<int>& free_points_;
    std::vector<double> grad_;
};

}  // namespace skelhex::detail
