// cohbench core — the one figure style of the project.
//
// scripts/gnuplot/cohbench-style.gp defines how every figure looks (terminal, font, colours, 10^n
// labels on log axes, margins inside the frame). The scripts in the checkout `load` that file; the
// scripts cohbench writes itself (figure3.gp, figure4.gp, ...) begin with its text, compiled in at
// build time, so that they run in any folder without the checkout. Defined once either way.
#pragma once
#include <string>

namespace cohbench {

/// The text of scripts/gnuplot/cohbench-style.gp as of the build. It defines `cb_term` (use as
/// `set terminal @cb_term size W,H`), `cb_log` (format for log axes) and `cb_title(s)`.
const std::string& gnuplot_style();

}  // namespace cohbench
