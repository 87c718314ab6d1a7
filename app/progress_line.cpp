// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress_line.h"

#include <algorithm>
#include <utility>

namespace skelhex::cli {
namespace {

const std::string erase_line = "\r\x1b[K";

}  // namespace

std::string progress_text(const std::string& stage,
                          std::int64_t done,
                          std::int64_t total,
                          double seconds)
{
    std::string count;
    if (total > 0) {
        const std::int64_t percent = std::clamp<std::int64_t>(100 * done / total, 0, 100);
        count = std::to_string(percent) + " %";
    } else {
        count = "step " + std::to_string(done);
    }
    return "skelhex: " + stage + ": " + count + " (" +
           std::to_string(static_cast<std::int64_t>(seconds)) + " s)";
}

ProgressLine::ProgressLine(Settings settings,
                           std::function<double()> now,
                           std::function<void(const std::string&)> write)
    : settings_(settings), now_(std::move(now)), write_(std::move(write)), stage_start_(now_())
{}

void ProgressLine::update(const std::string& stage, std::int64_t done, std::int64_t total)
{
    if (!settings_.enabled) return;
    const double t = now_();
    if (t - stage_start_ < settings_.delay) return;
    if (shown_ && t - last_draw_ < settings_.interval) return;
    write_(erase_line + progress_text(stage, done, total, t - stage_start_));
    last_draw_ = t;
    shown_ = true;
}

void ProgressLine::stage_done()
{
    if (shown_) write_(erase_line);
    shown_ = false;
    stage_start_ = now_();
}

}  // namespace skelhex::cli
