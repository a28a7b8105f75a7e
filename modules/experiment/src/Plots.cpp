#include "tfservo/experiment/Plots.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>
#include <tfservo/core/units.h>
#include <tfservo/experiment/ExperimentConfig.h>
#include <tfservo/experiment/Program.h>
#include <tfservo/experiment/Template.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/record/atomic_file.h>
#include <tfservo/robot/Robot.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

namespace tfservo::experiment
{
namespace fs = std::filesystem;

namespace
{
/// An executable on PATH (or the path itself when it has a '/').
std::string findExecutable(const std::string& name)
{
	if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
	const char* path = std::getenv("PATH");
	std::stringstream dirs(path ? path : "");
	for (std::string dir; std::getline(dirs, dir, ':');)
	{
		const std::string candidate = (fs::path(dir.empty() ? "." : dir) / name).string();
		if (access(candidate.c_str(), X_OK) == 0) return candidate;
	}
	return "";
}

/// gnuplot's path; PlotError when it is missing.
std::string gnuplotPath(const std::string& gnuplot)
{
	const std::string path = findExecutable(gnuplot);
	if (path.empty())
		throw PlotError(
			"gnuplot not found (looked for '" + gnuplot + "' on PATH): install it with `apt-get install gnuplot-nox`");
	return path;
}

/// A number of the figures' data: gnuplot skips a NaN point.
std::string number(double v)
{
	const std::string text = formatNumber(v, "%.10g");
	return text.empty() ? "NaN" : text;
}

/// A run figure: its file name and template (share/tfservo/gnuplot/), for
/// the point target, the line target, the corners target.
struct RunFigure
{
	const char* name;
	const char* script;
	bool point, line, corners;
};

/// In the paper's order; a new figure is one more row and its template. The
/// corners target has the point's figures, error and image of its own.
constexpr RunFigure kFigures[] = {
	{"error", "error-point.gp", true, false, false},   {"error", "error-line.gp", false, true, false},
	{"error", "error-corners.gp", false, false, true}, {"cost", "cost.gp", true, true, true},
	{"joints", "joints.gp", true, true, true},		   {"q5", "q5.gp", true, true, true},
	{"velocities", "velocities.gp", true, true, true}, {"image", "image.gp", true, false, false},
	{"image", "image-corners.gp", false, false, true}, {"camera_path", "camera_path.gp", true, true, true},
};

/// The output formats and their gnuplot terminals.
constexpr std::pair<const char*, const char*> kFormats[] = {{"png", "pngcairo"}, {"svg", "svg"}};

using Fields = std::map<std::string, std::string>;

/// The joints that figures.gp's data block has columns for in its fixed
/// layout (5-10 jl, 12-17 dq); a seventh joint's come after the others.
constexpr int kFixedJointColumns = 6;

/// The curves of the joints figure (jl, `rates` false) or the velocities
/// figure (dq): the first six joints in columns 5-10 and 12-17, a seventh
/// after the last column of the others.
std::string jointCurves(const JointUnits& units, int joints, bool corners, bool rates)
{
	std::string curves;
	for (int i = 0; i < joints; ++i)
	{
		const int extra = (corners ? 30 : 23) + 2 * (i - kFixedJointColumns);
		const int column = i < kFixedJointColumns ? (rates ? 12 : 5) + i : extra + (rates ? 1 : 0);
		const std::string unit = units.isPrismatic(i) ? " (m/s)" : " (rad/s)";
		curves += (i ? ", " : "") + std::string("$trace using 1:") + std::to_string(column) +
				  " with lines lw 2 title " +
				  gnuplotString((rates ? "dq" : "q") + std::to_string(i + 1) + (rates ? unit : ""));
	}
	return curves;
}

/// The joints figure's activation thresholds +-(1 - 2 rho) of eq. (15),
/// after a comma; nothing where they do not act.
std::string thresholdCurves(const control::ControllerParamsCommon& p)
{
	if (p.secondary.joint != control::JointCost::Thresholds) return "";
	const std::string t = number(1 - 2 * p.secondary.rho);
	return ", " + t + " with lines dt 2 lc 'black' title 'activation thresholds', -" + t +
		   " with lines dt 2 lc 'black' notitle";
}

/// The gnuplot template `name` filled in, without its final newline.
std::string figureText(const std::string& name, const Fields& fields)
{
	std::string text = Template("gnuplot template", "gnuplot", name).fill(fields);
	if (!text.empty() && text.back() == '\n') text.pop_back();
	return text;
}
}  // namespace

std::string gnuplotString(const std::string& text)
{
	const std::string shown = printable(text);
	// Quotes doubled inside '...' do not hold in gnuplot 5.4 (a string that
	// begins with two quotes, or holds four in a row, does not parse): each
	// run of quotes is a string of its own in double quotes, where a quote is
	// no substitution, and the parts are concatenated ('it'."'".'s').
	std::string expression;
	for (std::size_t i = 0; i < shown.size();)
	{
		const bool quotes = shown[i] == '\'';
		const std::size_t end = quotes ? shown.find_first_not_of('\'', i) : shown.find('\'', i);
		const std::size_t n = std::min(end, shown.size()) - i;
		const std::string mark = quotes ? "\"" : "'";
		expression += (expression.empty() ? "" : ".") + mark + shown.substr(i, n) + mark;
		i += n;
	}
	return expression.empty() ? "''" : expression;
}

std::string inlineData(const std::vector<std::pair<std::string, std::string>>& data)
{
	std::string s = "# tfservo figures: `gnuplot figures.gp` in this folder redraws them.\n";
	for (const auto& [name, rows] : data) s += "$" + name + " << EOD\n" + rows + "EOD\n";
	return s;
}

std::vector<std::string> drawFigures(
	const std::string& dir, const std::string& head, const std::vector<Figure>& figures, const std::string& gnuplot)
{
	const std::string gnuplot_path = gnuplotPath(gnuplot);
	std::string script = head;
	const Template page("gnuplot template", "gnuplot", "page.gp");
	for (const auto& f : figures)
		for (const auto& [ext, terminal] : kFormats)
			script += page.fill(
				{{"FIGURE", f.commands},
				 {"TERMINAL", terminal},
				 {"OUTPUT", gnuplotString(f.name + "." + ext)},
				 {"HEIGHT", std::to_string(f.height_px)}});

	const fs::path plots(dir);
	if (fs::is_symlink(plots)) throw PlotError(plots.string() + ": a symlink, expected the figures' own folder");
	fs::create_directories(plots);
	try
	{
		record::writeFileAtomically((plots / "figures.gp").string(), script);
	}
	catch (const std::runtime_error& e)
	{
		// The figures only: the run's own files are complete.
		throw PlotError(e.what());
	}
	const std::string log = (plots / "gnuplot.log").string();
	// In the figures' folder, which a relative `dir` no longer names.
	ProgramResult gnuplot_run;
	try
	{
		gnuplot_run = runProgram({gnuplot_path, "figures.gp"}, plots.string(), log);
	}
	catch (const std::runtime_error& e)
	{
		throw PlotError(e.what());
	}
	if (gnuplot_run.exit_code != 0)
		throw PlotError(
			"gnuplot failed on " + (plots / "figures.gp").string() +
			(gnuplot_run.output.empty() ? ", see " + log : ": " + gnuplot_run.output));

	std::vector<std::string> files;
	for (const auto& f : figures)
		for (const auto& format : kFormats) files.push_back((plots / (f.name + "." + format.first)).string());
	return files;
}

const std::vector<std::string>& figureNames(bool line_target)
{
	static const auto names = [](bool line) {
		std::vector<std::string> v;
		for (const auto& f : kFigures)
			if (line ? f.line : f.point) v.push_back(f.name);
		return v;
	};
	static const std::vector<std::string> point = names(false), line = names(true);
	return line_target ? line : point;
}

std::vector<std::string> plotRun(const std::string& run_dir, const std::string& gnuplot)
{
	const fs::path dir = fs::absolute(run_dir);
	if (!fs::exists(dir / "effective.ini") || !fs::exists(dir / "trace.csv"))
		throw config::ConfigError(run_dir, "", "", "", "a tfservo run folder (with effective.ini and trace.csv)");
	const ExperimentConfig c = ExperimentConfig::load((dir / "effective.ini").string());
	const record::TraceReader trace((dir / "trace.csv").string());
	const bool line = c.target.type == vision::TargetType::Line;
	const bool corners = c.target.type == vision::TargetType::Corners;
	const auto& K = c.camera.intrinsics;

	gnuplotPath(gnuplot);  // missing: say so before reading the whole trace

	// The columns of share/tfservo/gnuplot/figures.gp: 1 frame, 2-3 error,
	// 4 h_s, 5-10 jl, 11 q5 (deg), 12-17 dq, 18-19 image point (px), 20-22
	// camera centre in the base frame (mm, from the robot model at the
	// row's q); for corners 23 err_px (the largest corner error) and 24-29
	// the other corners (px); then, for a 7-joint arm, jl7 and dq7.
	const auto frame = trace.column("frame");
	std::vector<std::vector<double>> s, sd;
	for (int i = 1; i <= (corners ? 8 : 0); ++i)
	{
		s.push_back(trace.column("s" + std::to_string(i)));
		sd.push_back(trace.column("sd" + std::to_string(i)));
	}
	const auto err_px = trace.column("err_px");
	const auto s1 = trace.column("s1"), s2 = trace.column("s2");
	const auto sd1 = trace.column("sd1"), sd2 = trace.column("sd2");
	const auto h = trace.column("h_s");
	const auto q5 = trace.column("q5");
	const int joints = c.robot.joints();
	std::vector<std::vector<double>> jl, dq, q;
	for (int i = 1; i <= joints; ++i)
	{
		jl.push_back(trace.column("jl" + std::to_string(i)));
		dq.push_back(trace.column("dq" + std::to_string(i)));
		q.push_back(trace.column("q" + std::to_string(i)));
	}
	const std::unique_ptr<robot::Robot> robot = robot::makeRobot(c.robot);
	std::string data;
	for (std::size_t k = 0; k < trace.rows(); ++k)
	{
		const double e1 = (s1[k] - sd1[k]) * K.fx;
		const double e2 = line ? std::remainder(s2[k] - sd2[k], 2 * M_PI) * 180 / M_PI : (s2[k] - sd2[k]) * K.fy;
		std::string row = number(frame[k]) + " " + number(e1) + " " + number(e2) + " " + number(h[k]);
		for (int i = 0; i < kFixedJointColumns; ++i) row += " " + number(jl[i][k]);
		row += " " + number(q5[k] * 180 / M_PI);
		for (int i = 0; i < kFixedJointColumns; ++i) row += " " + number(dq[i][k]);
		row += " " + number(K.cx + K.fx * s1[k]) + " " + number(K.cy + K.fy * s2[k]);
		JointVectorX qk(joints);
		for (int i = 0; i < joints; ++i) qk[i] = q[static_cast<std::size_t>(i)][k];
		robot->setJointPositions(qk);
		const Eigen::Vector3d camera =
			1000 * robot->kinematics(c.controller.secondary.singularity_measure, false).fMc.translation();
		for (int i = 0; i < 3; ++i) row += " " + number(camera[i]);
		if (corners)
		{
			row += " " + number(err_px[k]);
			for (int p = 1; p < 4; ++p)
				row += " " + number(K.cx + K.fx * s[2 * p][k]) + " " + number(K.cy + K.fy * s[2 * p + 1][k]);
		}
		for (int i = kFixedJointColumns; i < joints; ++i) row += " " + number(jl[i][k]) + " " + number(dq[i][k]);
		data += row + "\n";
	}

	// The pixel coordinate c + f s of a column's first row.
	auto first = [](double c, double f, const std::vector<double>& s) {
		return number(s.empty() ? NAN : c + f * s.front());
	};
	Fields fields = {
		{"DATA", "$trace"},
		{"ROWS", data},
		{"TITLE", gnuplotString(c.experiment.name)},
		{"THRESHOLD_CURVES", thresholdCurves(c.controller)},
		{"WIDTH", std::to_string(K.width)},
		{"HEIGHT", std::to_string(K.height)},
		{"U0", first(K.cx, K.fx, s1)},
		{"V0", first(K.cy, K.fy, s2)},
		{"UD", first(K.cx, K.fx, sd1)},
		{"VD", first(K.cy, K.fy, sd2)},
		{"LAST", std::to_string(trace.rows() == 0 ? 0 : trace.rows() - 1)},
		{"JOINT_CURVES", jointCurves(c.robot.units, joints, corners, false)},
		{"VELOCITY_CURVES", jointCurves(c.robot.units, joints, corners, true)},
	};
	// Corners: corner i's initial and desired pixels.
	for (int p = 0; p < static_cast<int>(s.size()) / 2; ++p)
	{
		const std::string i = std::to_string(p + 1);
		fields["U0_" + i] = first(K.cx, K.fx, s[2 * p]);
		fields["V0_" + i] = first(K.cy, K.fy, s[2 * p + 1]);
		fields["UD_" + i] = first(K.cx, K.fx, sd[2 * p]);
		fields["VD_" + i] = first(K.cy, K.fy, sd[2 * p + 1]);
	}
	std::vector<Figure> figures;
	for (const auto& f : kFigures)
		if (line ? f.line : corners ? f.corners : f.point) figures.push_back({f.name, figureText(f.script, fields)});
	return drawFigures(
		(dir / "plots").string(), Template("gnuplot template", "gnuplot", "figures.gp").fill(fields), figures, gnuplot);
}

}  // namespace tfservo::experiment
