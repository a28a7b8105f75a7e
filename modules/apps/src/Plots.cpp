#include <sys/wait.h>
#include <tfservo/apps/ExperimentConfig.h>
#include <tfservo/apps/Plots.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/record/atomic_file.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace tfservo::apps
{
namespace fs = std::filesystem;

namespace
{
/// An executable on PATH (or the path itself when it has a '/').
std::string findExecutable(const std::string& name)
{
	if (name.find('/') != std::string::npos)
		return access(name.c_str(), X_OK) == 0 ? name : "";
	const char* path = std::getenv("PATH");
	std::stringstream dirs(path ? path : "");
	for (std::string dir; std::getline(dirs, dir, ':');)
	{
		const std::string candidate = (fs::path(dir.empty() ? "." : dir) / name).string();
		if (access(candidate.c_str(), X_OK) == 0) return candidate;
	}
	return "";
}

std::string shellQuote(const std::string& s)
{
	std::string q = "'";
	for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
	return q + "'";
}

std::string number(double v)
{
	if (!std::isfinite(v)) return "NaN";
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%.10g", v);
	return buf;
}

/// One figure: its settings and plot command, drawn on both terminals.
struct Figure
{
	std::string name, settings, plot;
};

std::string script(const std::vector<Figure>& figures, const std::string& data)
{
	std::string s =
		"# tfservo figures: `gnuplot figures.gp` in this folder redraws them.\n"
		"$trace << EOD\n" +
		data + "EOD\n";
	for (const auto& f : figures)
		for (const char* ext : {"png", "svg"})
		{
			s += std::string("reset\nset terminal ") +
				 (std::string(ext) == "png"
					  ? "pngcairo size 900,600 enhanced font 'Sans,11'"
					  : "svg size 900,600 enhanced font 'Sans,11'") +
				 "\nset output '" + f.name + "." + ext + "'\n" +
				 "set grid\nset key outside right top\n" + f.settings + "\n" +
				 f.plot + "\nunset output\n";
		}
	return s;
}
}  // namespace

const std::vector<std::string>& figureNames(bool line_target)
{
	static const std::vector<std::string> point = {"error", "cost", "joints", "q5", "velocities", "image"};
	static const std::vector<std::string> line = {"error", "cost", "joints", "q5", "velocities"};
	return line_target ? line : point;
}

std::vector<std::string> plotRun(const std::string& run_dir, const std::string& gnuplot)
{
	const fs::path dir = fs::absolute(run_dir);
	if (!fs::exists(dir / "effective.ini") || !fs::exists(dir / "trace.csv"))
		throw config::ConfigError(
			run_dir, "", "", "", "a tfservo run folder (with effective.ini and trace.csv)");
	const ExperimentConfig c = ExperimentConfig::load((dir / "effective.ini").string());
	const record::TraceReader trace((dir / "trace.csv").string());
	const bool line = c.target.type == vision::TargetType::Line;
	const auto& K = c.camera.intrinsics;
	const double rho = c.controller.secondary.rho;

	const std::string gnuplot_path = findExecutable(gnuplot);
	if (gnuplot_path.empty())
		throw PlotError(
			"gnuplot not found (looked for '" + gnuplot +
			"' on PATH): install it with `apt-get install gnuplot-nox`");

	// Columns: 1 frame, 2-3 error, 4 h_s, 5-10 jl, 11 q5 (deg), 12-17 dq,
	// 18-19 image point (px).
	const auto frame = trace.column("frame");
	const auto s1 = trace.column("s1"), s2 = trace.column("s2");
	const auto sd1 = trace.column("sd1"), sd2 = trace.column("sd2");
	const auto h = trace.column("h_s");
	const auto q5 = trace.column("q5");
	std::vector<std::vector<double>> jl, dq;
	for (int i = 1; i <= 6; ++i)
	{
		jl.push_back(trace.column("jl" + std::to_string(i)));
		dq.push_back(trace.column("dq" + std::to_string(i)));
	}
	std::string data;
	for (std::size_t k = 0; k < trace.rows(); ++k)
	{
		const double e1 = (s1[k] - sd1[k]) * K.fx;
		const double e2 = line ? std::remainder(s2[k] - sd2[k], 2 * M_PI) * 180 / M_PI
							   : (s2[k] - sd2[k]) * K.fy;
		std::string row = number(frame[k]) + " " + number(e1) + " " + number(e2) + " " + number(h[k]);
		for (int i = 0; i < 6; ++i) row += " " + number(jl[i][k]);
		row += " " + number(q5[k] * 180 / M_PI);
		for (int i = 0; i < 6; ++i) row += " " + number(dq[i][k]);
		row += " " + number(K.cx + K.fx * s1[k]) + " " + number(K.cy + K.fy * s2[k]);
		data += row + "\n";
	}

	const std::string title = c.experiment.name;
	const std::string frames = "set xlabel 'frame'\n";
	std::vector<Figure> figures;
	if (line)
		figures.push_back(
			{"error",
			 frames + "set title '" + title + ": errors rho - rho* and theta - theta*' noenhanced\n" +
				 "set ylabel 'rho - rho* (pixels)'\nset y2label 'theta - theta* (deg)'\n"
				 "set ytics nomirror\nset y2tics",
			 "plot $trace using 1:2 with lines lw 2 title 'rho - rho* (px)', "
			 "$trace using 1:3 axes x1y2 with lines lw 2 title 'theta - theta* (deg)'"});
	else
		figures.push_back(
			{"error",
			 frames + "set title '" + title + ": error (P - Pd)' noenhanced\nset ylabel 'pixels'",
			 "plot $trace using 1:2 with lines lw 2 title 'x', "
			 "$trace using 1:3 with lines lw 2 title 'y'"});
	figures.push_back(
		{"cost", frames + "set title '" + title + ": secondary cost function h_s' noenhanced\nset ylabel 'h_s'",
		 "plot $trace using 1:4 with lines lw 2 title 'h_s'"});
	std::string joints = "plot ";
	for (int i = 0; i < 6; ++i)
		joints += "$trace using 1:" + std::to_string(5 + i) + " with lines lw 2 title 'q" +
				  std::to_string(i + 1) + "', ";
	const std::string threshold = number(1 - 2 * rho);
	joints += threshold + " with lines dt 2 lc 'black' title 'activation thresholds', -" +
			  threshold + " with lines dt 2 lc 'black' notitle";
	figures.push_back(
		{"joints",
		 frames + "set title '" + title + ": distance from the joint limits' noenhanced\n" +
			 "set ylabel '(q - q_{end}) / (q_{max} - q_{end})'\nset yrange [-1.05:1.05]",
		 joints});
	figures.push_back(
		{"q5", frames + "set title '" + title + ": position of q5' noenhanced\nset ylabel 'q5 (deg)'\n"
												"set offsets 0, 0, 2, 2  # keep the 90 deg line off the border",
		 "plot $trace using 1:11 with lines lw 2 title 'q5', 90 with lines dt 2 lc 'red' "
		 "title 'singularity (90 deg)'"});
	std::string velocities = "plot ";
	for (int i = 0; i < 6; ++i)
		velocities += std::string(i ? ", " : "") + "$trace using 1:" + std::to_string(12 + i) +
					  " with lines lw 2 title 'dq" + std::to_string(i + 1) +
					  (i < 3 ? " (m/s)'" : " (rad/s)'");
	figures.push_back(
		{"velocities",
		 frames + "set title '" + title + ": joint velocities' noenhanced\nset ylabel 'm/s, rad/s'",
		 velocities});
	if (!line)
	{
		const std::string u0 = number(K.cx + K.fx * s1.front()), v0 = number(K.cy + K.fy * s2.front());
		const std::string ud = number(K.cx + K.fx * sd1.front()), vd = number(K.cy + K.fy * sd2.front());
		figures.push_back(
			{"image",
			 "set title '" + title + ": the point in the image' noenhanced\nset xlabel 'u (pixels)'\n"
									 "set ylabel 'v (pixels)'\nset xrange [0:" +
				 std::to_string(K.width) + "]\n"
										   "set yrange [" +
				 std::to_string(K.height) + ":0]\nset size ratio -1",
			 "plot $trace using 18:19 with lines lw 2 title 'path', '+' using (" + u0 + "):(" + v0 +
				 ") every ::0::0 with points pt 7 ps 2 title 'initial', '+' using (" + ud + "):(" +
				 vd + ") every ::0::0 with points pt 6 ps 3 lw 2 title 'desired'"});
	}

	const fs::path plots = dir / "plots";
	if (fs::is_symlink(plots)) throw PlotError(plots.string() + ": a symlink, expected the run's own figures folder");
	fs::create_directories(plots);
	try
	{
		record::writeFileAtomically((plots / "figures.gp").string(), script(figures, data));
	}
	catch (const std::runtime_error& e)
	{
		// The figures only: the run's own files are complete.
		throw PlotError(e.what());
	}
	const std::string log = (plots / "gnuplot.log").string();
	const std::string command = "cd " + shellQuote(plots.string()) + " && " +
								shellQuote(gnuplot_path) + " figures.gp > " +
								shellQuote(log) + " 2>&1";
	const int status = std::system(command.c_str());
	if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
		throw PlotError("gnuplot failed on " + (plots / "figures.gp").string() + ", see " + log);

	std::vector<std::string> files;
	for (const auto& f : figures)
		for (const char* ext : {".png", ".svg"}) files.push_back((plots / (f.name + ext)).string());
	return files;
}

}  // namespace tfservo::apps
