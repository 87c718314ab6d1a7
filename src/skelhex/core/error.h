// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>
#include <string>

namespace skelhex {

/// Bad, damaged or unsupported input data (a surface, a skeleton, an option value).
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A file cannot be opened, read or written.
struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A solver found no solution (an inconsistent subdivision system, say).
struct SolverError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// An internal invariant does not hold (SKH_ASSERT): a defect of skelhex that some input
/// reached. Thrown rather than aborting, so that a command still ends with a message and an
/// exit code, and leaves no partial output.
struct InternalError : std::logic_error {
    using std::logic_error::logic_error;
};

}  // namespace skelhex
