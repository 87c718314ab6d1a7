// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/untangle_objective.h"

#include "skelhex/stages/untangle_quality.h"

namespace skelhex::detail {

double Objective::operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)
{
    if (progress && counter) report_progress(*progress, ++*counter);
    scatter(x);
    for (int v : problem_.points()) {
        for (int j = 0; j < 3; ++j) grad_[3 * v + j] = 0;
    }
    double min_det;
    const double energy = problem_.evaluate<true>(pos_.data(), eps, grad_.data(), min_det);
    for (size_t k = 0; k < free_points_.size(); ++k) {
        for (int j = 0; j < 3; ++j) gradient[3 * k + j] = grad_[3 * free_points_[k] + j];
    }
    ++n_evaluations;
    if (energy < best_energy) {
        best_energy = energy;
        best_x = x;
    }
    if (stop_when_valid && min_det > 0) {
        bool is_valid = true;
        if (check_sj) {
            // As costly as an evaluation: look only at every fourth valid point.
            if (++n_sj_checks % 4 != 1) return energy;
            const SjSummary s = summarise(hex_sjs(problem_.hexes, pos_));
            is_valid = s.n_inverted == 0 && s.min > min_sj_target;
        }
        if (is_valid) {
            valid_x = x;
            throw ValidPointFound{};
        }
    }
    return energy;
}

void Objective::scatter(const Eigen::VectorXd& x)
{
    for (size_t k = 0; k < free_points_.size(); ++k) {
        for (int j = 0; j < 3; ++j) pos_[3 * free_points_[k] + j] = x[3 * k + j];
    }
}

void Objective::gather(Eigen::VectorXd& x) const
{
    x.resize(3 * free_points_.size());
    for (size_t k = 0; k < free_points_.size(); ++k) {
        for (int j = 0; j < 3; ++j) x[3 * k + j] = pos_[3 * free_points_[k] + j];
    }
}

}  // namespace skelhex::detail
