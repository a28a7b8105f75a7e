#pragma once
/// The figures of a run, drawn with gnuplot (Debian gnuplot-nox) from the
/// run folder's trace.csv and effective.ini, as PNG and SVG in
/// RUN_DIR/plots/, like the paper's figures:
///   error       (a) feature error vs frame: point (P - Pd) in px;
///                   line rho - rho* in px and theta - theta* in deg
///   cost        (b) secondary cost h_s vs frame
///   joints      (c) (q - q_end) / (q_max - q_end) vs frame, activation
///                   thresholds at +-(1 - 2 rho)
///   q5          (d) q5 in deg vs frame, the singularity at 90 deg
///   velocities  (e) joint velocities (m/s, rad/s) vs frame
///   image       (f) point only: the point's path in the image, initial and
///                   desired positions marked
/// plots/figures.gp, with the data inline, redraws them all.

#include <stdexcept>
#include <string>
#include <vector>

namespace tfservo::apps
{
/// gnuplot is missing or failed, or its script could not be written.
class PlotError : public std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/// Draws the figures; returns the files written. Throws config::ConfigError
/// for a folder that is not a run (no effective.ini / trace.csv), PlotError
/// when gnuplot cannot be run or plots/figures.gp cannot be written (a
/// symlink for plots/ included).
std::vector<std::string> plotRun(
	const std::string& run_dir, const std::string& gnuplot = "gnuplot");

/// The figure names, in the paper's order.
const std::vector<std::string>& figureNames(bool line_target);

}  // namespace tfservo::apps
