#include "tfservo/cli/CampaignApp.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/paths.h>
#include <tfservo/core/version.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/executors/ClusterExecutor.h>
#include <tfservo/experiment/OutputFolder.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "CommandLine.h"

namespace tfservo::cli
{
namespace
{
/// Every backend's own options on the command line, each once (--wait is
/// every cluster's), from the executors' registry.
class BackendOptions
{
   public:
	explicit BackendOptions(TCLAP::CmdLine& cmd)
	{
		for (const auto& entry : executors::executorRegistry())
			for (const auto& option : entry.options)
			{
				if (values_.count(option.name)) continue;
				const std::string doc = option.doc + " (with " + executors::backendsTaking(option.name) + ")";
				if (option.value.empty())
				{
					auto* a = own(std::make_unique<TCLAP::SwitchArg>("", option.name, doc, cmd));
					values_[option.name] = [a] { return a->getValue() ? Values{"true"} : Values{}; };
				}
				else if (option.repeated)
				{
					auto* a = own(
						std::make_unique<TCLAP::MultiArg<std::string>>("", option.name, doc, false, option.value, cmd));
					values_[option.name] = [a] { return a->getValue(); };
				}
				else
				{
					auto* a = own(std::make_unique<TCLAP::ValueArg<std::string>>(
						"", option.name, doc, false, "", option.value, cmd));
					values_[option.name] = [a] { return a->isSet() ? Values{a->getValue()} : Values{}; };
				}
			}
	}

	/// The options given.
	executors::ExecutorSettings given() const
	{
		executors::ExecutorSettings settings;
		for (const auto& [name, values] : values_)
			if (auto v = values(); !v.empty()) settings[name] = std::move(v);
		return settings;
	}

   private:
	using Values = std::vector<std::string>;

	template <class Arg>
	Arg* own(std::unique_ptr<Arg> arg)
	{
		Arg* raw = arg.get();
		args_.push_back(std::move(arg));
		return raw;
	}

	std::vector<std::unique_ptr<TCLAP::Arg>> args_;
	std::map<std::string, std::function<Values()>> values_;
};
}  // namespace

CampaignApp::CampaignApp() : mrpt::system::COutputLogger("tfservo-campaign") {}

void CampaignApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd(
		"Run a campaign of tfservo experiments (listed files, sweeps, random "
		"starts) in parallel, on this machine or as a cluster's job array; writes "
		"one folder per run (or one runs.jsonl line per run with run_outputs = "
		"summary), campaign.csv, report.md with the statistics per group "
		"and the paper's tables, and report.html (the same, with every run in "
		"a table to sort and filter).",
		' ', kVersion);
	TCLAP::UnlabeledValueArg<std::string> ini(
		"campaign",
		"campaign INI file (a relative path not found here is looked up in the shipped ini/ folder, e.g. "
		"campaigns/paper.ini)",
		false, "", "CAMPAIGN.ini", cmd);
	TCLAP::ValueArg<std::string> out(
		"o", "out", "output folder (default ./out/<campaign name>)", false, "", "DIR", cmd);
	TCLAP::ValueArg<int> jobs(
		"j", "jobs", "runs at a time (default: the number of cores)", false,
		static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), "N", cmd);
	TCLAP::SwitchArg resume("r", "resume", "skip the runs already complete for the same effective configuration", cmd);
	TCLAP::SwitchArg resume_changed(
		"", "resume-changed",
		"--resume a campaign whose file changed since it started: redo the changed runs, drop the records of runs no "
		"longer planned (--resume alone refuses)",
		cmd);
	TCLAP::SwitchArg quiet("q", "quiet", "no progress output", cmd);
	TCLAP::MultiArg<std::string> set(
		"s", "set", "override a key of the campaign file, e.g. --set random.starts.count=10000", false,
		"SECTION.KEY=VALUE", cmd);
	std::string backends;
	for (const auto& entry : executors::executorRegistry())
		backends += (backends.empty() ? "" : " | ") + entry.name + " (" + entry.doc + ")";
	TCLAP::ValueArg<std::string> backend(
		"", "backend", backends + "; default local", false, "local", executors::executorNames(), cmd);
	const BackendOptions backend_options(cmd);
	// The modes that work on a campaign folder DIR instead of a file.
	struct FolderMode
	{
		Mode mode;
		const char* option;
		const char* doc;
	};
	const FolderMode folder_modes[] = {
		{Mode::Collect, "collect", "merge the records of a cluster campaign's finished runs in DIR into its tables"},
		{Mode::ReportOnly, "report-only",
		 "write campaign.csv, report.md and report.html of the campaign folder DIR again from its records (a "
		 "campaign run here, collected from a cluster, or run by tfservo.run_planned)"},
		{Mode::ClusterTask, "cluster-task",
		 "run this array task's runs of the cluster submission in DIR (the job array's script does; the task's "
		 "index from its batch system, SLURM_ARRAY_TASK_ID for Slurm)"},
		{Mode::ClusterTask, "slurm-task", "--cluster-task DIR, as earlier job scripts say it"}};
	std::vector<std::unique_ptr<TCLAP::ValueArg<std::string>>> folder_args;
	for (const FolderMode& m : folder_modes)
		folder_args.push_back(
			std::make_unique<TCLAP::ValueArg<std::string>>("", m.option, m.doc, false, "", "DIR", cmd));
	parseCommandLine(cmd, argc, argv);

	if (jobs.getValue() < 1)
		throw config::ConfigError("-j", "", "", std::to_string(jobs.getValue()), "a number of runs >= 1");
	// More processes than this only share the cores, at the memory of each.
	const int max_jobs = 4 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
	options_.jobs = std::min(jobs.getValue(), max_jobs);
	if (jobs.getValue() > max_jobs)
		std::fprintf(
			stderr, "tfservo-campaign: warning: -j %d: at most 4 runs per core at a time, -j %d\n", jobs.getValue(),
			max_jobs);
	options_.quiet = quiet.getValue();
	if (quiet.getValue()) setMinLoggingLevel(mrpt::system::LVL_ERROR);
	const auto given = [](const auto& arg) { return arg->isSet(); };
	if (const auto set_mode = std::find_if(folder_args.begin(), folder_args.end(), given);
		set_mode != folder_args.end())
	{
		if (ini.isSet() || std::count_if(folder_args.begin(), folder_args.end(), given) != 1)
			throw config::ConfigError(
				"command line", "", "", "",
				"--collect DIR, --cluster-task DIR or --report-only DIR alone, without a campaign file");
		mode_ = folder_modes[set_mode - folder_args.begin()].mode;
		options_.out_dir = (*set_mode)->getValue();
		return;
	}
	if (!ini.isSet())
		throw config::ConfigError("command line", "", "", "", "a CAMPAIGN.ini argument (or --collect DIR)");
	executor_ = executors::makeExecutor(backend.getValue(), backend_options.given());

	plan_ = campaign::CampaignPlan::load(config::resolveIniFile(ini.getValue()).string(), set.getValue());
	for (const std::string& w : plan_->warningLines())
		std::fprintf(stderr, "tfservo-campaign: warning: %s\n", w.c_str());
	options_.out_dir = out.isSet() ? out.getValue() : plan_->defaultOutDir();
	experiment::checkOutputFolder(options_.out_dir, "--out");
	checkRunPaths();
	options_.resume = resume.getValue() || resume_changed.getValue();
	options_.resume_changed = resume_changed.getValue();
}

void CampaignApp::checkRunPaths() const
{
	// A run's longest path: DIR/<run>/<run>_Images/img_CAMERA_NNNNNN.png
	// (and its .tmp while written).
	constexpr std::size_t kImageName = 32;
	std::size_t longest = 0;
	for (const auto& run : plan_->runs) longest = std::max(longest, run.name.size());
	const std::size_t dir = std::filesystem::absolute(options_.out_dir).lexically_normal().string().size();
	const std::size_t path = dir + 1 + longest + 1 + longest + 8 + kImageName;
	if (path >= PATH_MAX)
		throw config::ConfigError(
			"--out", "", "", options_.out_dir,
			"a folder whose runs' paths fit in " + std::to_string(PATH_MAX) + " bytes: at most " +
				std::to_string(PATH_MAX - 1 - (path - dir)) + " bytes as an absolute path for runs named up to " +
				std::to_string(longest) + " bytes (it has " + std::to_string(dir) + ")");
}

int CampaignApp::run()
{
	// One writer per folder (runCampaign takes the lock when its executor
	// writes alone), but for a cluster, whose array tasks write their own
	// files side by side and whose collect job runs while a --wait
	// submission follows it.
	if (mode_ == Mode::Collect)
	{
		const experiment::OutputLock lock(options_.out_dir, "--collect");
		return executors::collectCampaign(options_.out_dir, *this);
	}
	if (mode_ == Mode::ClusterTask) return executors::runClusterTask(options_, *this);
	if (mode_ == Mode::ReportOnly)
	{
		const experiment::OutputLock lock(options_.out_dir, "--report-only");
		executors::writeFolderReports(options_.out_dir, *this);
		return 0;
	}
	const experiment::SignalStop stop;
	const std::string how =
		executor_->writesAlone() ? std::to_string(options_.jobs) + " at a time" : "to " + executor_->name();
	logFmt(
		mrpt::system::LVL_INFO, "%s: %zu runs (%s), %s, into %s/", plan_->name.c_str(), plan_->runs.size(),
		toString(plan_->run_outputs), how.c_str(), options_.out_dir.c_str());
	const executors::ExecutorOutcome outcome = executors::runCampaign(*executor_, *plan_, options_, stop, *this);
	if (outcome.result)
		logFmt(
			mrpt::system::LVL_INFO, "done:%s; tables in %s/campaign.csv and %s/report.md, every run in %s/report.html",
			campaign::countsText(campaign::countStatuses(outcome.result->records)).c_str(), options_.out_dir.c_str(),
			options_.out_dir.c_str(), options_.out_dir.c_str());
	return outcome.exit_code;
}

}  // namespace tfservo::cli
