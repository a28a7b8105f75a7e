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
///   camera_path (g) the camera centre's path in the base frame, in 3D
/// (templates in share/tfservo/gnuplot/).
/// plots/figures.gp, with the data inline, redraws them all.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tfservo::experiment
{
/// gnuplot is missing or failed, or its script could not be written.
class PlotError : public std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/// One figure: its file name (NAME.png, NAME.svg) and its gnuplot commands
/// (settings, then the plot).
struct Figure
{
	std::string name, commands;
	int height_px = 600;  ///< 900 px wide; taller for a figure of many rows
};

/// `text` as a gnuplot string expression that gnuplot takes literally,
/// whatever it holds: in single quotes, where gnuplot substitutes nothing
/// (no `command` in backquotes, no @macro, no backslash escape; gnuplot 5.4,
/// by experiment), each run of quotes it holds a string of its own in double
/// quotes, concatenated ('it'."'".'s': gnuplot's doubled quotes inside '...'
/// fail at a string's start and twice in a row); control characters and
/// bytes that are not UTF-8 written as text.h's printable writes them (\n,
/// \xHH), so that the string stays on its line and the SVG it reaches is
/// valid XML. Every text of tfservo's figures (titles, labels, legends,
/// tics, file names) goes through it.
std::string gnuplotString(const std::string& text);

/// The head of a figures.gp that holds named data blocks inline
/// ($name << EOD ... EOD), so that the file redraws its figures on its own.
std::string inlineData(const std::vector<std::pair<std::string, std::string>>& data);

/// Writes DIR/figures.gp, `head` (the data) then every figure as NAME.png
/// (900x600) and NAME.svg through share/tfservo/gnuplot/page.gp, and runs
/// gnuplot on it in DIR (created), with an argument vector (no shell);
/// returns the files written. Throws
/// PlotError when gnuplot or a template cannot be found or gnuplot fails
/// (its output is in DIR/gnuplot.log). tfservo-plot's figures and a
/// campaign's are drawn through it.
std::vector<std::string> drawFigures(
	const std::string& dir, const std::string& head, const std::vector<Figure>& figures,
	const std::string& gnuplot = "gnuplot");

/// Draws the figures; returns the files written. Throws config::ConfigError
/// for a folder that is not a run (no effective.ini / trace.csv), PlotError
/// when gnuplot cannot be run or plots/figures.gp cannot be written (a
/// symlink for plots/ included).
std::vector<std::string> plotRun(const std::string& run_dir, const std::string& gnuplot = "gnuplot");

/// The figure names, in the paper's order.
const std::vector<std::string>& figureNames(bool line_target);

}  // namespace tfservo::experiment
