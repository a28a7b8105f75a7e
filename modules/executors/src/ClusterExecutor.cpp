#include "tfservo/executors/ClusterExecutor.h"

#include <tfservo/campaign/CampaignReport.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>
#include <tfservo/core/version.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/executors/LocalExecutor.h>
#include <tfservo/executors/Progress.h>
#include <tfservo/executors/WorkerPool.h>
#include <tfservo/record/JsonLines.h>
#include <tfservo/record/atomic_file.h>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace tfservo::executors
{
namespace fs = std::filesystem;
using campaign::CampaignPlan;
using campaign::CampaignResult;
using campaign::RunOutputs;
using campaign::RunStore;
using experiment::RunSummary;
using nlohmann::ordered_json;

namespace
{
std::string selfExecutable()
{
	std::error_code ec;
	const fs::path self = fs::read_symlink("/proc/self/exe", ec);
	return ec ? std::string("tfservo-campaign") : self.string();
}

double nowSeconds()
{
	return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

fs::path campaignDir(const std::string& out_dir) { return fs::absolute(out_dir).lexically_normal(); }

/// A submission read back: its backend (its folder's name), the record,
/// the campaign planned again.
struct LoadedSubmission
{
	std::string backend;
	CampaignPlan plan;
	Submission submission;
};

/// The submission of DIR: its cluster folder's plan.json, the newest when a
/// campaign went to more than one backend.
LoadedSubmission loadSubmission(const std::string& out_dir)
{
	const fs::path out = campaignDir(out_dir);
	const auto folders = RunStore(out).submissionFolders();
	if (folders.empty())
		throw config::ConfigError(
			out.string(), "", "", "",
			"a campaign folder submitted to a cluster (--backend slurm: DIR/slurm/plan.json; none found)");
	const fs::path folder = *std::max_element(folders.begin(), folders.end(), [](const fs::path& a, const fs::path& b) {
		return fs::last_write_time(a / "plan.json") < fs::last_write_time(b / "plan.json");
	});
	const fs::path file = folder / "plan.json";
	std::ifstream in(file);
	const auto json = nlohmann::json::parse(in, nullptr, false);
	if (!json.is_object() || !json.contains("campaign") || !json.contains("todo"))
		throw config::ConfigError(file.string(), "", "", "", "a plan.json written by tfservo-campaign");
	LoadedSubmission s;
	s.backend = folder.filename().string();
	s.plan = CampaignPlan::load(
		campaign::pathFromJson(json["campaign"].get<std::string>()), json["set"].get<std::vector<std::string>>());
	if (json.value("plan", std::string()) != campaign::planHash(s.plan) ||
		json.value("runs", std::size_t{0}) != s.plan.runs.size())
		throw config::ConfigError(
			file.string(), "", "", campaign::pathFromJson(json["campaign"].get<std::string>()),
			"the campaign as it was submitted (its file or an experiment file changed since: submit it again)");
	s.submission.dir = folder.string();
	s.submission.number = json.value("submission", 1);
	s.submission.todo = json["todo"].get<std::vector<std::size_t>>();
	s.submission.array_size = json.value("array_size", 1);
	s.submission.array_job = json.value("array_job", std::string());
	s.submission.collect_job = json.value("collect_job", std::string());
	s.submission.started_at = json.value("started_at", nowSeconds());
	return s;
}

void writeSubmission(const CampaignPlan& plan, const Submission& s)
{
	ordered_json o;
	o["tfservo"] = kVersion;
	o["campaign"] = campaign::pathToJson(fs::absolute(plan.file).lexically_normal().string());
	o["set"] = plan.overrides;
	o["runs"] = plan.runs.size();
	o["plan"] = campaign::planHash(plan);
	o["started_at"] = s.started_at;
	o["submission"] = s.number;
	o["array_size"] = s.array_size;
	o["array_job"] = s.array_job;
	o["collect_job"] = s.collect_job;
	o["todo"] = s.todo;
	record::writeFileAtomically((fs::path(s.dir) / "plan.json").string(), o.dump(1) + "\n");
}

/// The runs the submission has finished so far, for --wait's progress.
class SubmissionProgress
{
   public:
	SubmissionProgress(const CampaignPlan& plan, const Submission& s, const fs::path& out)
		: plan_(plan), s_(s), out_(out)
	{
		for (std::size_t i = 0; i < plan.runs.size(); ++i) index_[plan.runs[i].name] = i;
	}

	/// Reports each run that ended since the last call.
	void poll(Progress& progress)
	{
		if (plan_.run_outputs == RunOutputs::Summary)
		{
			std::error_code ec;
			for (const auto& e : fs::directory_iterator(fs::path(s_.dir) / "runs", ec))
			{
				if (e.path().filename().string().rfind(s_.array_job + "_", 0) != 0) continue;
				std::ifstream in(e.path(), std::ios::binary);
				auto& offset = offsets_[e.path().string()];
				in.seekg(static_cast<std::streamoff>(offset));
				std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
				const auto end = text.rfind('\n');
				if (end == std::string::npos) continue;
				offset += end + 1;
				std::istringstream lines(text.substr(0, end + 1));
				for (std::string line; std::getline(lines, line);)
				{
					const auto json = nlohmann::json::parse(line, nullptr, false);
					if (!json.is_object()) continue;
					const auto it = index_.find(json.value("name", std::string()));
					if (it == index_.end() || !seen_.insert(it->second).second) continue;
					progress.finished(it->first, campaign::recordFromRunsLine(line));
				}
			}
			return;
		}
		for (const std::size_t i : s_.todo)
			if (!seen_.count(i) && fs::exists(out_ / plan_.runs[i].name / "summary.json"))
			{
				seen_.insert(i);
				progress.finished(
					plan_.runs[i].name, experiment::readSummary(out_ / plan_.runs[i].name / "summary.json"));
			}
	}

   private:
	const CampaignPlan& plan_;
	const Submission& s_;
	fs::path out_;
	std::map<std::string, std::size_t> index_;
	std::map<std::string, std::size_t> offsets_;
	std::set<std::size_t> seen_;
};

class ClusterExecutor : public Executor
{
   public:
	ClusterExecutor(std::string name, std::unique_ptr<ClusterEngine> engine, ClusterOptions cluster)
		: name_(std::move(name)), engine_(std::move(engine)), cluster_(cluster)
	{}

	std::string name() const override { return name_; }
	void check(const CampaignPlan&) const override { engine_->check(); }
	bool writesAlone() const override { return false; }

	ExecutorOutcome run(
		const CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop,
		mrpt::system::COutputLogger& log) override
	{
		ExecutorOutcome outcome;
		Submission& s = outcome.submission.emplace(prepareSubmission(name_, *engine_, plan, options, cluster_));
		if (s.todo.empty())
		{
			log.logFmt(mrpt::system::LVL_INFO, "every run has a final record: nothing to submit");
			outcome.exit_code = collectCampaign(options.out_dir, log);
			return outcome;
		}
		const SubmittedJobs jobs = engine_->submit(s);
		s.array_job = jobs.array_job;
		s.collect_job = jobs.collect_job;
		writeSubmission(plan, s);
		log.logFmt(
			mrpt::system::LVL_INFO,
			"submitted array job %s (%d array tasks, %zu runs) and collect job %s (after the array); "
			"tables in %s/campaign.csv and report.md when it ends",
			s.array_job.c_str(), s.array_size, s.todo.size(), s.collect_job.c_str(), options.out_dir.c_str());
		if (cluster_.wait) outcome.exit_code = follow(plan, s, options, stop, log);
		return outcome;
	}

   private:
	/// --wait: the progress of the runs until the collect job has ended; its
	/// exit code (130 when a stop ended the following).
	int follow(
		const CampaignPlan& plan, const Submission& s, const CampaignOptions& options,
		const experiment::SignalStop& stop, mrpt::system::COutputLogger& log) const
	{
		const fs::path out = fs::absolute(options.out_dir);
		// The records the submission started from.
		const std::vector<RunSummary> before =
			options.resume ? RunStore(out).records(plan) : std::vector<RunSummary>(plan.runs.size());
		Progress progress(plan.runs.size(), options.quiet, plan.run_outputs == RunOutputs::Full, options.on_finished);
		const std::set<std::size_t> todo(s.todo.begin(), s.todo.end());
		for (std::size_t i = 0; i < plan.runs.size(); ++i)
			if (!todo.count(i)) progress.finished(plan.runs[i].name, before[i], true);
		SubmissionProgress runs(plan, s, out);
		JobState collect;
		while (!stop.requested())
		{
			runs.poll(progress);
			collect = engine_->jobState(s.collect_job);
			if (collect.state.empty() || collect.ended) break;
			std::this_thread::sleep_for(std::chrono::seconds(1));
			progress.tick();
		}
		runs.poll(progress);
		progress.end();
		if (stop.requested())
		{
			log.logFmt(
				mrpt::system::LVL_WARN, "no longer following: jobs %s and %s go on (tfservo-campaign --collect %s)",
				s.array_job.c_str(), s.collect_job.c_str(), shellWord(out.string()).c_str());
			return 130;
		}
		if (collect.state.empty())
		{
			// The system forgot the job (Slurm's MinJobAge): the tables from here.
			log.logFmt(
				mrpt::system::LVL_WARN, "collect job %s unknown to %s: collecting here", s.collect_job.c_str(),
				engine_->title().c_str());
			return collectCampaign(options.out_dir, log);
		}
		log.logFmt(
			collect.ran && collect.exit_code == 0 ? mrpt::system::LVL_INFO : mrpt::system::LVL_ERROR,
			"collect job %s: %s, exit code %d (its output: %s/logs/collect-%s.log)", s.collect_job.c_str(),
			collect.state.c_str(), collect.exit_code, s.dir.c_str(), s.collect_job.c_str());
		return collect.ran ? collect.exit_code : 1;
	}

	std::string name_;
	std::unique_ptr<ClusterEngine> engine_;
	ClusterOptions cluster_;
};

/// A whole number in [1, INT_MAX] as an option gives it.
int taskCount(const std::string& option, const std::string& text)
{
	char* end = nullptr;
	errno = 0;
	const long n = std::strtol(text.c_str(), &end, 10);
	if (text.empty() || *end != '\0' || errno != 0 || n < 1 || n > INT_MAX)
		throw config::ConfigError(option, "", "", text, "a number of tasks >= 1");
	return static_cast<int>(n);
}

std::string environment(const std::string& name, const char* absent)
{
	const char* v = std::getenv(name.c_str());
	return v ? v : absent;
}

std::string hostName()
{
	char name[256] = {};
	return gethostname(name, sizeof(name) - 1) == 0 ? name : "?";
}
}  // namespace

Submission prepareSubmission(
	const std::string& backend, ClusterEngine& engine, const CampaignPlan& plan, const CampaignOptions& options,
	const ClusterOptions& cluster)
{
	const fs::path out = campaignDir(options.out_dir);
	Submission s;
	s.dir = (out / backend).string();
	s.started_at = nowSeconds();
	const fs::path plan_file = fs::path(s.dir) / "plan.json";
	if (fs::exists(plan_file))
	{
		const auto json = nlohmann::json::parse(std::ifstream(plan_file), nullptr, false);
		if (json.is_object())
		{
			const std::string array = json.value("array_job", std::string());
			const std::string collect = json.value("collect_job", std::string());
			std::vector<std::string> ids;
			for (const auto& id : {array, collect})
				if (!id.empty()) ids.push_back(id);
			if (!ids.empty() && !engine.queued(ids).empty())
				throw config::ConfigError(
					plan_file.string(), "", "",
					"submission " + std::to_string(json.value("submission", 1)) + ", jobs " + array + " " + collect,
					"no job of an earlier submission still queued (wait for them, or cancel " + array + " " + collect +
						")");
			s.number = json.value("submission", 0) + 1;
			if (options.resume) s.started_at = json.value("started_at", s.started_at);
		}
	}

	const bool summary = plan.run_outputs == RunOutputs::Summary;
	const auto kept = keptRecords(plan, options);
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
		if (!kept[i]) s.todo.push_back(i);
	if (s.todo.empty()) return s;

	// What the submission replaces: the runs to do start from nothing, and
	// without resume so does the log, every cluster's task files included.
	if (summary && !options.resume)
	{
		fs::remove(out / "runs.jsonl");
		for (const auto& folder : RunStore(out).submissionFolders()) fs::remove_all(folder / "runs");
	}
	if (!summary)
		for (const std::size_t i : s.todo) fs::remove_all(out / plan.runs[i].name);
	fs::create_directories(fs::path(s.dir) / "runs");
	fs::create_directories(fs::path(s.dir) / "logs");

	const int todo = static_cast<int>(s.todo.size());
	s.array_size = cluster.array_size > 0 ? std::min(cluster.array_size, todo)
										  : std::clamp((todo + kRunsPerTask - 1) / kRunsPerTask, 1, kMaxTasks);
	writeSubmission(plan, s);
	const std::string exe = options.campaign_command.empty() ? selfExecutable() : options.campaign_command;
	engine.writeJobs(plan, s, {{exe, "--cluster-task", out.string()}, {exe, "--collect", out.string()}});
	return s;
}

ExecutorEntry clusterExecutorEntry(
	std::string name, std::string doc, std::vector<ExecutorOption> engine_options,
	std::function<std::unique_ptr<ClusterEngine>(const ExecutorSettings&)> make_engine)
{
	ExecutorEntry entry;
	entry.name = name;
	entry.doc = std::move(doc);
	entry.options = engine_options;
	const std::string array_option = name + "-array-size";
	entry.options.push_back(
		{array_option, "N",
		 "array tasks (default: one per " + std::to_string(kRunsPerTask) + " runs, at most " +
			 std::to_string(kMaxTasks) + ")"});
	entry.options.push_back({"wait", "", "follow the jobs until the collect job ends and exit with its code"});
	entry.engine = [make_engine] { return make_engine({}); };
	entry.make = [name, array_option, engine_options, make_engine](const ExecutorSettings& settings) {
		ClusterOptions cluster;
		if (settings.count(array_option))
			cluster.array_size = taskCount("--" + array_option, settingValue(settings, array_option));
		cluster.wait = settingSwitch(settings, "wait");
		ExecutorSettings own;
		for (const auto& option : engine_options)
			if (const auto it = settings.find(option.name); it != settings.end()) own.insert(*it);
		return std::unique_ptr<Executor>(std::make_unique<ClusterExecutor>(name, make_engine(own), cluster));
	};
	return entry;
}

int runClusterTask(const CampaignOptions& task_options, mrpt::system::COutputLogger& log)
{
	const LoadedSubmission loaded = loadSubmission(task_options.out_dir);
	const CampaignPlan& plan = loaded.plan;
	const Submission& s = loaded.submission;
	const auto& entry = findExecutor(loaded.backend);
	if (!entry.engine)
		throw config::ConfigError(
			s.dir, "", "", loaded.backend, "the folder of a cluster backend's submission (not a cluster backend)");
	const std::unique_ptr<ClusterEngine> engine = entry.engine();
	const TaskVariables variables = engine->taskVariables();
	const char* index = std::getenv(variables.task.c_str());
	char* end = nullptr;
	const long task = index ? std::strtol(index, &end, 10) : -1;
	if (!index || *end != '\0' || task < 0)
		throw config::ConfigError(
			variables.task, "", "", index ? index : "", "the task index " + engine->title() + " gives an array task");
	if (task >= s.array_size)
		throw config::ConfigError(
			(fs::path(s.dir) / "plan.json").string(), "", "", "task " + std::to_string(task),
			"an array task in [0, " + std::to_string(s.array_size - 1) + "]");
	std::vector<std::size_t> slice;
	for (std::size_t k = static_cast<std::size_t>(task); k < s.todo.size(); k += static_cast<std::size_t>(s.array_size))
		slice.push_back(s.todo[k]);
	log.logFmt(
		mrpt::system::LVL_INFO, "%s, submission %d, task %ld of %d (%s job %s, node %s): %zu runs, %d at a time",
		plan.name.c_str(), s.number, task, s.array_size, engine->title().c_str(),
		environment(variables.job, "?").c_str(), hostName().c_str(), slice.size(), task_options.jobs);

	const experiment::SignalStop stop;
	CampaignOptions options = task_options;
	options.out_dir = fs::absolute(task_options.out_dir).string();
	std::vector<RunSummary> records(plan.runs.size());
	if (plan.run_outputs == RunOutputs::Summary)
	{
		const std::string name = environment(variables.array_job, "manual") + "_" + std::to_string(task) + ".jsonl";
		Progress progress(slice.size(), false, false);
		record::JsonLinesWriter runs((fs::path(s.dir) / "runs" / name).string(), false);
		runWorkers(plan, slice, options, stop, runs, progress, records);
		progress.end();
		runs.close();
	}
	else
	{
		Progress progress(slice.size(), options.quiet, true);
		runProcesses(plan, slice, options, stop, progress, records);
		progress.end();
	}
	std::vector<RunSummary> mine;
	for (const std::size_t i : slice) mine.push_back(records[i]);
	log.logFmt(
		mrpt::system::LVL_INFO, "task %ld done:%s", task, campaign::countsText(campaign::countStatuses(mine)).c_str());
	return stop.requested() ? 130 : 0;
}

int collectCampaign(const std::string& out_dir, mrpt::system::COutputLogger& log)
{
	const LoadedSubmission loaded = loadSubmission(out_dir);
	const CampaignPlan& plan = loaded.plan;
	const fs::path out = fs::absolute(out_dir);
	const RunStore store(out);
	std::vector<std::string> lines;
	const std::vector<RunSummary> records = store.records(plan, &lines);
	if (plan.run_outputs == RunOutputs::Summary)
	{
		std::string merged;
		for (const auto& line : lines)
			if (!line.empty()) merged += line + "\n";
		record::writeFileAtomically((out / "runs.jsonl").string(), merged);
	}
	CampaignResult result;
	result.records = records;
	result.wall_time_s = nowSeconds() - loaded.submission.started_at;
	campaign::writeCampaignReports(plan, result, out.string());

	const auto counts = campaign::countStatuses(records);
	log.logFmt(
		mrpt::system::LVL_INFO, "collected %s:%s; tables in %s/campaign.csv and report.md", plan.name.c_str(),
		campaign::countsText(counts).c_str(), out.string().c_str());
	int missing = 0;
	for (const auto& [status, n] : counts)
		if (status == RunStatus::NotRun || status == RunStatus::Interrupted) missing += n;
	if (missing == 0) return 0;
	std::string command = "tfservo-campaign " + shellWord(plan.file);
	for (const auto& o : plan.overrides) command += " --set " + shellWord(o);
	log.logFmt(
		mrpt::system::LVL_WARN, "%d runs not run or interrupted: `%s --out %s --backend %s --resume` submits them",
		missing, command.c_str(), shellWord(out.string()).c_str(), loaded.backend.c_str());
	return 1;
}

}  // namespace tfservo::executors
