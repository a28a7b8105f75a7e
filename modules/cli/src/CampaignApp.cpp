#include "tfservo/cli/CampaignApp.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/paths.h>
#include <tfservo/core/version.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/experiment/OutputFolder.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "CommandLine.h"

namespace tfservo::cli
{
CampaignApp::CampaignApp() : mrpt::system::COutputLogger("tfservo-campaign") {}

void CampaignApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd(
		"Run a campaign of tfservo experiments (listed files, sweeps, random "
		"starts) in parallel, on this machine or as a Slurm job array; writes "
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
	TCLAP::ValueArg<std::string> backend(
		"", "backend", "local (this machine, default) | slurm (a Slurm job array, then a collect job)", false, "local",
		"local|slurm", cmd);
	TCLAP::ValueArg<std::string> partition(
		"", "slurm-partition", "the Slurm partition (default: the cluster's)", false, "", "P", cmd);
	TCLAP::ValueArg<int> array_size(
		"", "slurm-array-size",
		"array tasks (default: one per " + std::to_string(executors::kRunsPerTask) + " runs, at most " +
			std::to_string(executors::kMaxTasks) + ")",
		false, 0, "N", cmd);
	TCLAP::MultiArg<std::string> sbatch_args(
		"", "slurm-sbatch-arg", "one more #SBATCH option of both jobs, e.g. --slurm-sbatch-arg=--time=1:00:00", false,
		"ARG", cmd);
	TCLAP::SwitchArg wait(
		"", "wait", "with --backend slurm: follow the jobs until the collect job ends and exit with its code", cmd);
	TCLAP::ValueArg<std::string> collect(
		"", "collect", "merge the records of a Slurm campaign's finished runs in DIR into its tables", false, "", "DIR",
		cmd);
	TCLAP::ValueArg<std::string> report_only(
		"", "report-only",
		"write campaign.csv, report.md and report.html of the campaign folder DIR again from its records (a campaign "
		"run here or collected from Slurm)",
		false, "", "DIR", cmd);
	TCLAP::ValueArg<std::string> slurm_task(
		"", "slurm-task",
		"run this Slurm array task's runs (SLURM_ARRAY_TASK_ID) of DIR/slurm/plan.json (the generated script does)",
		false, "", "DIR", cmd);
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
	if (collect.isSet() || slurm_task.isSet() || report_only.isSet())
	{
		if (ini.isSet() || collect.isSet() + slurm_task.isSet() + report_only.isSet() != 1)
			throw config::ConfigError(
				"command line", "", "", "",
				"--collect DIR, --slurm-task DIR or --report-only DIR alone, without a campaign file");
		mode_ = collect.isSet() ? Mode::Collect : slurm_task.isSet() ? Mode::SlurmTask : Mode::ReportOnly;
		options_.out_dir = collect.isSet()		? collect.getValue()
						   : slurm_task.isSet() ? slurm_task.getValue()
												: report_only.getValue();
		if (mode_ == Mode::SlurmTask)
		{
			const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
			char* end = nullptr;
			task_ = id ? static_cast<int>(std::strtol(id, &end, 10)) : -1;
			if (!id || *end != '\0' || task_ < 0)
				throw config::ConfigError(
					"SLURM_ARRAY_TASK_ID", "", "", id ? id : "", "the task index Slurm gives an array task");
		}
		return;
	}
	if (!ini.isSet())
		throw config::ConfigError("command line", "", "", "", "a CAMPAIGN.ini argument (or --collect DIR)");
	const auto b = fromString<Backend>(backend.getValue());
	if (!b) throw config::ConfigError("--backend", "", "", backend.getValue(), enumChoices<Backend>());
	backend_ = *b;
	if (backend_ == Backend::Local && (partition.isSet() || array_size.isSet() || sbatch_args.isSet() || wait.isSet()))
		throw config::ConfigError(
			"command line", "", "", "", "the --slurm-* options and --wait with --backend slurm only");
	if (array_size.isSet() && array_size.getValue() < 1)
		throw config::ConfigError(
			"--slurm-array-size", "", "", std::to_string(array_size.getValue()), "a number of tasks >= 1");
	slurm_.partition = partition.getValue();
	slurm_.array_size = array_size.getValue();
	slurm_.sbatch_args = sbatch_args.getValue();
	slurm_.wait = wait.getValue();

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
	// One writer per folder, but for the Slurm backend, whose array tasks
	// write their own files side by side and whose collect job runs while a
	// --wait submission follows it.
	if (mode_ == Mode::Collect)
	{
		const experiment::OutputLock lock(options_.out_dir, "--collect");
		return executors::collectCampaign(options_.out_dir, *this);
	}
	if (mode_ == Mode::SlurmTask) return executors::runSlurmTask(options_, task_, *this);
	if (mode_ == Mode::ReportOnly)
	{
		const experiment::OutputLock lock(options_.out_dir, "--report-only");
		return executors::writeFolderReports(options_.out_dir, *this);
	}
	if (backend_ == Backend::Slurm)
	{
		logFmt(
			mrpt::system::LVL_INFO, "%s: %zu runs (%s), to Slurm, into %s/", plan_->name.c_str(), plan_->runs.size(),
			toString(plan_->run_outputs), options_.out_dir.c_str());
		return executors::runSlurm(*plan_, options_, slurm_, *this);
	}
	const experiment::OutputLock lock(options_.out_dir, "--out");
	logFmt(
		mrpt::system::LVL_INFO, "%s: %zu runs (%s), %d at a time, into %s/", plan_->name.c_str(), plan_->runs.size(),
		toString(plan_->run_outputs), options_.jobs, options_.out_dir.c_str());
	const campaign::CampaignResult result = executors::runCampaign(*plan_, options_);
	logFmt(
		mrpt::system::LVL_INFO, "done:%s; tables in %s/campaign.csv and %s/report.md, every run in %s/report.html",
		campaign::countsText(campaign::countStatuses(result.records)).c_str(), options_.out_dir.c_str(),
		options_.out_dir.c_str(), options_.out_dir.c_str());
	return result.interrupted ? 130 : 0;
}

}  // namespace tfservo::cli
