#include "tfservo/cli/RunApp.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/paths.h>
#include <tfservo/core/text.h>
#include <tfservo/core/units.h>
#include <tfservo/core/version.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/viz/LiveView.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "CommandLine.h"

namespace tfservo::cli
{
using experiment::ExperimentConfig;
using experiment::RunSummary;

RunApp::RunApp() : mrpt::system::COutputLogger("tfservo-run") {}

void RunApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd(
		"Run one tfservo visual-servoing experiment described by an MRPT INI "
		"file; records trace.csv, summary.json, effective.ini and an MRPT "
		"rawlog. Exit code 0: the run completed (whatever its status); 1: it "
		"failed (summary.json says why, status error); 2: bad input (nothing "
		"created).",
		' ', kVersion);
	TCLAP::UnlabeledValueArg<std::string> ini(
		"experiment",
		"experiment INI file (a relative path not found here is looked up in the shipped ini/ folder, e.g. "
		"paper/table1_thresholds.ini)",
		false, "", "EXPERIMENT.ini", cmd);
	TCLAP::ValueArg<std::string> out(
		"o", "out",
		"output folder (default ./out/<experiment name>); it may hold an earlier run: the files a run writes "
		"(effective.ini, trace.csv, "
		"summary.json, <name>.rawlog, <name>_Images/, <name>.3Dscene, plots/) are removed first, symlinks included "
		"(never followed), any other file "
		"is kept; one run or campaign writes into a folder at a time (a second one exits with code 2)",
		false, "", "DIR", cmd);
	TCLAP::MultiArg<std::string> set(
		"s", "set", "override one key, e.g. --set controller.lambda=0.3", false, "section.key=value", cmd);
	TCLAP::SwitchArg no_images("", "no-images", "record no camera images (output.images = none)", cmd);
	TCLAP::SwitchArg gui(
		"", "gui",
		"watch the run live: a 3D window with the gantry's workspace, the camera and its path, the target, and the "
		"camera image with its overlay; closing it or ESC stops the run (status interrupted)",
		cmd);
	TCLAP::ValueArg<double> gui_speed(
		"", "gui-speed", "with --gui: X times real time (default 1; 0 = as fast as it draws)", false, 1.0, "X", cmd);
	TCLAP::SwitchArg quiet("q", "quiet", "print errors only", cmd);
	TCLAP::SwitchArg print_config(
		"", "print-config",
		"print the effective configuration (every key, defaults included) and "
		"exit without running",
		cmd);
	TCLAP::SwitchArg list_keys(
		"", "list-keys",
		"print every section and key of an experiment file with its default, unit, accepted values and meaning, and "
		"exit",
		cmd);
	TCLAP::SwitchArg markdown("", "markdown", "with --list-keys: as the Markdown tables of docs/experiments.md", cmd);
	TCLAP::ValueArg<std::string> verbosity(
		"v", "verbosity", "DEBUG | INFO | WARN | ERROR (default INFO)", false, "INFO", "LEVEL", cmd);
	parseCommandLine(cmd, argc, argv);
	if (list_keys.getValue())
	{
		std::cout << (markdown.getValue() ? ExperimentConfig::keyTablesMarkdown() : ExperimentConfig::keyList());
		throw ExitRequest{0};
	}
	if (ini.getValue().empty())
		throw config::ConfigError("command line", "", "", "", "an EXPERIMENT.ini argument (or --list-keys)");

	using mrpt::system::VerbosityLevel;
	static const std::pair<const char*, VerbosityLevel> levels[] = {
		{"DEBUG", mrpt::system::LVL_DEBUG},
		{"INFO", mrpt::system::LVL_INFO},
		{"WARN", mrpt::system::LVL_WARN},
		{"ERROR", mrpt::system::LVL_ERROR}};
	bool level_found = false;
	for (const auto& [name, level] : levels)
		if (verbosity.getValue() == name)
		{
			setMinLoggingLevel(level);
			level_found = true;
		}
	if (!level_found)
		throw config::ConfigError("--verbosity", "", "", verbosity.getValue(), "DEBUG | INFO | WARN | ERROR");
	if (quiet.getValue()) setMinLoggingLevel(mrpt::system::LVL_ERROR);

	if (gui_speed.getValue() < 0 || !std::isfinite(gui_speed.getValue()))
		throw config::ConfigError(
			"--gui-speed", "", "", formatDouble(gui_speed.getValue()), "a speed >= 0 (0 = as fast as possible)");
	gui_ = gui.getValue();
	// Before anything is written: without a display the window never comes.
	if (gui_)
		if (const std::string problem = viz::LiveView::displayProblem(); !problem.empty())
			throw config::ConfigError("--gui", "", "", "", "a display (" + problem + ")");
	gui_speed_ = gui_speed.getValue();

	std::vector<std::string> overrides = set.getValue();
	if (no_images.getValue()) overrides.push_back("output.images=none");
	config_ = ExperimentConfig::load(config::resolveIniFile(ini.getValue()).string(), overrides);
	// --quiet too: a key that does nothing is the user's mistake to know of.
	for (const auto& w : config_->warnings) std::fprintf(stderr, "tfservo-run: warning: %s\n", w.text.c_str());
	if (print_config.getValue())
	{
		std::cout << config_->effectiveIni();
		throw ExitRequest{0};
	}
	out_dir_ = out.isSet() ? out.getValue() : (std::filesystem::path("out") / config_->experiment.name).string();
	experiment::checkOutputFolder(out_dir_, "--out");
}

int RunApp::run()
{
	// SIGINT/SIGTERM end the run after the current frame, with status
	// interrupted and a complete summary; frames already recorded are on
	// disk. A frame that takes too long, or a second signal, is cut short
	// (StopDeadline).
	experiment::SignalStop stop;
	const experiment::OutputLock lock(out_dir_, "--out");
	const ExperimentConfig& c = *config_;
	logFmt(
		mrpt::system::LVL_INFO, "%s: %s, features from %s, secondary task %s", c.experiment.name.c_str(),
		c.experiment.description.c_str(), vision::toString(c.features.source),
		control::strategyName(c.controller).c_str());

	std::unique_ptr<viz::LiveView> view;
	if (gui_) view = std::make_unique<viz::LiveView>(experiment::runSetup(c), gui_speed_);
	const RunSummary s = view ? runWatched(*view, stop) : experiment::Experiment(c).run(out_dir_, stop, *this);

	logFmt(
		mrpt::system::LVL_INFO, "%s after %d frames (%.1f s simulated, %.2f s wall), final error %.3f px",
		toString(s.status), s.frames, (s.frames - 1) * c.experiment.frame_period_s, s.wall_time_s, s.final_err_px);
	logFmt(mrpt::system::LVL_INFO, "final q = [%s]", c.robot.displayText(s.q_final).c_str());
	logFmt(
		mrpt::system::LVL_INFO, "outputs in %s/: effective.ini%s%s%s summary.json", out_dir_.c_str(),
		c.output.csv ? " trace.csv" : "", c.output.rawlog ? (" " + c.experiment.name + ".rawlog").c_str() : "",
		c.output.scene3d ? (" " + c.experiment.name + ".3Dscene").c_str() : "");
	if (c.output.plots)
	{
		// The run is recorded whatever happens here: a missing gnuplot only
		// costs the figures.
		try
		{
			const auto files = experiment::plotRun(out_dir_);
			logFmt(mrpt::system::LVL_INFO, "%zu figures in %s/plots/", files.size(), out_dir_.c_str());
		}
		catch (const experiment::PlotError& e)
		{
			logFmt(mrpt::system::LVL_WARN, "no figures: %s", e.what());
		}
	}
	// A run that ended in error failed once started (docs/reliability.md):
	// its outputs are complete, its summary says why, and so does the exit
	// code.
	const int code = s.status == RunStatus::Error ? 1 : 0;
	if (code) std::cerr << "tfservo-run: error: " << oneLine(s.error) << "\n";
	if (view && !view->closed())
	{
		logFmt(mrpt::system::LVL_INFO, "close the window or press ESC in it to quit");
		view->waitUntilClosed();
	}
	if (view)
	{
		// mrpt-gui 2.5 shuts its wx thread down from an exit handler while the
		// thread still pops its request queue: a double free now and then,
		// after every output was written (CI's viewer test, and 4 of 27 runs
		// of it here). Every file is closed: the process ends without the exit
		// handlers, its output lock released by the kernel.
		view.reset();
		std::cout.flush();
		std::fflush(nullptr);
		std::_Exit(code);
	}
	return code;
}

RunSummary RunApp::runWatched(viz::LiveView& view, experiment::SignalStop& stop)
{
	// Experiment::run's loop, each frame shown: the window's close or ESC
	// is one more stop request, so the next frame ends the run as SIGINT does.
	experiment::ExperimentSession session(*config_, out_dir_, &stop.flag(), *this);
	experiment::StopDeadline deadline(
		stop, [&] { session.writeInterrupted(); }, 0);
	for (bool more = true; more;)
	{
		more = session.step();
		if (!view.show(session.lastFrame())) stop.request();
	}
	deadline.answered();
	return session.finish();
}

}  // namespace tfservo::cli
