// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace skelhex::cli {

/// One line of stderr that shows how far a long stage has come, overwritten in place: shown only
/// once the stage has run `delay` seconds, redrawn at most every `interval` seconds, erased
/// before anything else is written. The clock and the output are given, so that the logic runs
/// without a terminal.
class ProgressLine {
public:
    struct Settings {
        bool enabled = false;   ///< stderr is a terminal and not -q
        double delay = 2;       ///< seconds into a stage before the line shows
        double interval = 0.2;  ///< seconds between two redraws
    };

    ProgressLine(Settings settings,
                 std::function<double()> now,
                 std::function<void(const std::string&)> write);

    /// `stage` has done `done` steps of `total` (0: unknown).
    void update(const std::string& stage, std::int64_t done, std::int64_t total);

    /// A stage has ended: the line is erased if shown, and the next stage's clock starts.
    void stage_done();

private:
    Settings settings_;
    std::function<double()> now_;
    std::function<void(const std::string&)> write_;
    double stage_start_;
    double last_draw_ = -1;
    bool shown_ = false;
};

/// The text of the line: "skelhex: untangling: 42 % (12 s)", or a count when the total is not
/// known: "skelhex: untangling: step 1234 (12 s)".
std::string progress_text(const std::string& stage,
                          std::int64_t done,
                          std::int64_t total,
                          double seconds);

}  // namespace skelhex::cli
