#include <tfservo/apps/OutputFolder.h>
#include <tfservo/apps/Plots.h>
#include <tfservo/apps/RunApp.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/config/paths.h>

#include <csignal>
#include <iostream>
#include <filesystem>

namespace tfservo::apps
{
namespace
{
std::atomic<bool> g_stop_requested{false};

void requestStop(int) { g_stop_requested = true; }
}  // namespace

RunApp::RunApp() : mrpt::system::COutputLogger("tfservo-run") {}

void RunApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd(
		"Run one tfservo visual-servoing experiment described by an MRPT INI "
		"file; records trace.csv, summary.json, effective.ini and an MRPT "
		"rawlog. Exit code 0: the run completed (whatever its status); 1: it "
		"failed (summary.json says why, status error); 2: bad input (nothing "
		"created).",
		' ', version());
	TCLAP::UnlabeledValueArg<std::string> ini(
		"experiment", "experiment INI file (a relative path not found here is looked up in the shipped ini/ folder, e.g. paper/table1_thresholds.ini)", false, "", "EXPERIMENT.ini", cmd);
	TCLAP::ValueArg<std::string> out(
		"o", "out",
		"output folder (default ./out/<experiment name>); it may hold an earlier run: the files a run writes (effective.ini, trace.csv, "
		"summary.json, <name>.rawlog, <name>_Images/, plots/) are removed first, symlinks included (never followed), any other file "
		"is kept",
		false, "", "DIR", cmd);
	TCLAP::MultiArg<std::string> set(
		"s", "set", "override one key, e.g. --set controller.lambda=0.3", false,
		"section.key=value", cmd);
	TCLAP::SwitchArg no_images(
		"", "no-images", "record no camera images (output.images = none)", cmd);
	TCLAP::SwitchArg quiet("q", "quiet", "print errors only", cmd);
	TCLAP::SwitchArg print_config(
		"", "print-config",
		"print the effective configuration (every key, defaults included) and "
		"exit without running",
		cmd);
	TCLAP::SwitchArg list_keys(
		"", "list-keys",
		"print every section and key of an experiment file with its default, unit, accepted values and meaning, and exit",
		cmd);
	TCLAP::SwitchArg markdown("", "markdown", "with --list-keys: as the Markdown tables of docs/experiments.md", cmd);
	TCLAP::ValueArg<std::string> verbosity(
		"v", "verbosity", "DEBUG | INFO | WARN | ERROR (default INFO)", false,
		"INFO", "LEVEL", cmd);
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
		throw config::ConfigError(
			"--verbosity", "", "", verbosity.getValue(), "DEBUG | INFO | WARN | ERROR");
	if (quiet.getValue()) setMinLoggingLevel(mrpt::system::LVL_ERROR);

	std::vector<std::string> overrides = set.getValue();
	if (no_images.getValue()) overrides.push_back("output.images=none");
	config_ = ExperimentConfig::load(config::resolveIniFile(ini.getValue()).string(), overrides);
	if (print_config.getValue())
	{
		std::cout << config_->effectiveIni();
		throw ExitRequest{0};
	}
	out_dir_ = out.isSet() ? out.getValue()
						   : (std::filesystem::path("out") / config_->experiment.name)
								 .string();
	checkOutputFolder(out_dir_, "--out");
}

int RunApp::run()
{
	// SIGINT/SIGTERM end the run after the current frame, with status
	// interrupted and a complete summary; frames already recorded are on disk.
	std::signal(SIGINT, requestStop);
	std::signal(SIGTERM, requestStop);
	const ExperimentConfig& c = *config_;
	logFmt(
		mrpt::system::LVL_INFO, "%s: %s, features from %s, secondary task %s",
		c.experiment.name.c_str(), c.experiment.description.c_str(),
		vision::toString(c.features.source),
		control::toString(c.controller.secondary.joint));

	Experiment experiment(c);
	const RunSummary s = experiment.run(out_dir_, &g_stop_requested, *this);

	const Vector6d q = toDisplayUnits(s.q_final);
	logFmt(
		mrpt::system::LVL_INFO,
		"%s after %d frames (%.1f s simulated, %.2f s wall), final error %.3f px",
		toString(s.status), s.frames, (s.frames - 1) * c.experiment.frame_period_s,
		s.wall_time_s, s.final_err_px);
	logFmt(
		mrpt::system::LVL_INFO,
		"final q = [%.0f %.0f %.0f mm, %.0f %.0f %.0f deg]", q[0], q[1], q[2],
		q[3], q[4], q[5]);
	logFmt(
		mrpt::system::LVL_INFO, "outputs in %s/: effective.ini%s%s summary.json",
		out_dir_.c_str(), c.output.csv ? " trace.csv" : "",
		c.output.rawlog ? (" " + c.experiment.name + ".rawlog").c_str() : "");
	if (c.output.plots)
	{
		// The run is recorded whatever happens here: a missing gnuplot only
		// costs the figures.
		try
		{
			const auto files = plotRun(out_dir_);
			logFmt(
				mrpt::system::LVL_INFO, "%zu figures in %s/plots/", files.size(),
				out_dir_.c_str());
		}
		catch (const PlotError& e)
		{
			logFmt(mrpt::system::LVL_WARN, "no figures: %s", e.what());
		}
	}
	return 0;
}

}  // namespace tfservo::apps
