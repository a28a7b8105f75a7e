#include "tfservo/executors/SlurmExecutor.h"

#include <tfservo/campaign/CampaignReport.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>
#include <tfservo/core/version.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/executors/LocalExecutor.h>
#include <tfservo/executors/Progress.h>
#include <tfservo/executors/WorkerPool.h>
#include <tfservo/experiment/SignalStop.h>
#include <tfservo/record/JsonLines.h>
#include <tfservo/record/atomic_file.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "posix.h"

namespace tfservo::executors
{
namespace fs = std::filesystem;
using campaign::CampaignPlan;
using campaign::CampaignResult;
using campaign::PlannedRun;
using campaign::RunOutputs;
using campaign::RunStore;
using experiment::RunSummary;
using nlohmann::ordered_json;

namespace
{
std::string trimmed(std::string s)
{
	while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
	return s;
}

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

/// A word Slurm takes as a job name.
std::string jobName(const std::string& name)
{
	std::string s = "tfservo-";
	for (const char c : name)
		s += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
	return s;
}

fs::path slurmDir(const std::string& out_dir) { return fs::absolute(out_dir).lexically_normal() / "slurm"; }

/// DIR/slurm/plan.json, read back; its campaign planned again.
struct LoadedSubmission
{
	CampaignPlan plan;
	SlurmSubmission submission;
};

LoadedSubmission loadSubmission(const std::string& out_dir)
{
	const fs::path file = slurmDir(out_dir) / "plan.json";
	std::ifstream in(file);
	if (!in)
		throw config::ConfigError(
			file.string(), "", "", "", "the plan of a campaign submitted with --backend slurm (not found)");
	const auto json = nlohmann::json::parse(in, nullptr, false);
	if (!json.is_object() || !json.contains("campaign") || !json.contains("todo"))
		throw config::ConfigError(file.string(), "", "", "", "a plan.json written by tfservo-campaign");
	LoadedSubmission s;
	s.plan = CampaignPlan::load(
		campaign::pathFromJson(json["campaign"].get<std::string>()), json["set"].get<std::vector<std::string>>());
	if (json.value("plan", std::string()) != campaign::planHash(s.plan) ||
		json.value("runs", std::size_t{0}) != s.plan.runs.size())
		throw config::ConfigError(
			file.string(), "", "", campaign::pathFromJson(json["campaign"].get<std::string>()),
			"the campaign as it was submitted (its file or an experiment file changed since: submit it again)");
	s.submission.dir = slurmDir(out_dir).string();
	s.submission.number = json.value("submission", 1);
	s.submission.todo = json["todo"].get<std::vector<std::size_t>>();
	s.submission.array_size = json.value("array_size", 1);
	s.submission.array_job = json.value("array_job", std::string());
	s.submission.collect_job = json.value("collect_job", std::string());
	s.submission.started_at = json.value("started_at", nowSeconds());
	return s;
}

void writeSubmission(const CampaignPlan& plan, const SlurmSubmission& s)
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

/// The jobs of `ids` still pending or running.
std::vector<std::string> queuedJobs(const std::vector<std::string>& ids)
{
	std::string list;
	for (const auto& id : ids)
		if (!id.empty()) list += (list.empty() ? "" : ",") + id;
	if (list.empty()) return {};
	const ProgramResult r = runProgram({"squeue", "-h", "-j", list, "-o", "%i"});
	if (r.exit_code != 0) return {};  // ids the controller forgot: none queued
	std::vector<std::string> jobs;
	std::istringstream lines(r.output);
	for (std::string line; std::getline(lines, line);)
		if (!trimmed(line).empty()) jobs.push_back(trimmed(line));
	return jobs;
}

/// A job's state and exit code from `scontrol show job` ("" when Slurm
/// no longer knows it).
struct JobState
{
	std::string state;
	int exit_code = 0;
};

JobState jobState(const std::string& id)
{
	const ProgramResult r = runProgram({"scontrol", "show", "job", "-o", id});
	JobState s;
	if (r.exit_code != 0) return s;
	auto field = [&](const std::string& key) {
		const auto at = r.output.find(key + "=");
		if (at == std::string::npos) return std::string();
		const auto begin = at + key.size() + 1;
		return r.output.substr(begin, r.output.find_first_of(" \n", begin) - begin);
	};
	s.state = field("JobState");
	s.exit_code = std::atoi(field("ExitCode").c_str());
	return s;
}

bool ended(const std::string& state)
{
	return !state.empty() && state != "PENDING" && state != "RUNNING" && state != "CONFIGURING" &&
		   state != "COMPLETING" && state != "SUSPENDED" && state != "REQUEUED" && state != "RESIZING";
}

/// The partition and the sbatch arguments go into the job scripts as they
/// are, each on a #SBATCH line, which bash reads as a comment: a line break
/// in one would end the comment and start a command of the script.
void checkScriptLines(const SlurmOptions& slurm)
{
	auto check = [](const char* option, const std::string& value) {
		for (const unsigned char c : value)
			if (isControl(c, false))
				throw config::ConfigError(
					option, "", "", value, "one line without control characters (a #SBATCH line of the job scripts)");
	};
	check("--slurm-partition", slurm.partition);
	for (const auto& a : slurm.sbatch_args) check("--slurm-sbatch-arg", a);
}

std::string sbatchScript(
	const std::string& comment, const std::vector<std::string>& sbatch, const SlurmOptions& slurm,
	const std::string& command)
{
	std::string s = "#!/bin/bash\n" + comment;
	for (const auto& line : sbatch) s += "#SBATCH " + line + "\n";
	if (!slurm.partition.empty()) s += "#SBATCH --partition=" + slurm.partition + "\n";
	for (const auto& a : slurm.sbatch_args) s += "#SBATCH " + a + "\n";
	return s + "exec " + command + "\n";
}

/// sbatch --parsable: the job id, or std::runtime_error with sbatch's words.
std::string submit(const std::vector<std::string>& args, const std::string& dir)
{
	std::vector<std::string> argv = {"sbatch", "--parsable"};
	argv.insert(argv.end(), args.begin(), args.end());
	const ProgramResult r = runProgram(argv, dir);
	const std::string id = trimmed(r.output.substr(0, r.output.find(';')));
	if (r.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
		throw std::runtime_error(
			"sbatch " + args.back() + " failed (exit code " + std::to_string(r.exit_code) + "): " + trimmed(r.output));
	return id;
}

/// The runs the submission has finished so far, for --wait's progress.
class SubmissionProgress
{
   public:
	SubmissionProgress(const CampaignPlan& plan, const SlurmSubmission& s, const fs::path& out)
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
	const SlurmSubmission& s_;
	fs::path out_;
	std::map<std::string, std::size_t> index_;
	std::map<std::string, std::size_t> offsets_;
	std::set<std::size_t> seen_;
};

/// --wait: the progress of the runs until the collect job has ended; its
/// exit code.
int follow(
	const CampaignPlan& plan, const SlurmSubmission& s, const std::vector<RunSummary>& before,
	const CampaignOptions& options, mrpt::system::COutputLogger& log)
{
	const fs::path out = fs::absolute(options.out_dir);
	Progress progress(plan.runs.size(), options.quiet, plan.run_outputs == RunOutputs::Full);
	std::set<std::size_t> todo(s.todo.begin(), s.todo.end());
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
		if (!todo.count(i)) progress.finished(plan.runs[i].name, before[i], true);
	SubmissionProgress runs(plan, s, out);
	JobState collect;
	while (true)
	{
		runs.poll(progress);
		collect = jobState(s.collect_job);
		if (collect.state.empty() || ended(collect.state)) break;
		std::this_thread::sleep_for(std::chrono::seconds(1));
		progress.tick();
	}
	runs.poll(progress);
	progress.end();
	if (collect.state.empty())
	{
		// Slurm forgot the job (MinJobAge): the tables from here.
		log.logFmt(mrpt::system::LVL_WARN, "collect job %s unknown to Slurm: collecting here", s.collect_job.c_str());
		return collectCampaign(options.out_dir, log);
	}
	log.logFmt(
		collect.state == "COMPLETED" ? mrpt::system::LVL_INFO : mrpt::system::LVL_ERROR,
		"collect job %s: %s, exit code %d (its output: %s/logs/collect-%s.log)", s.collect_job.c_str(),
		collect.state.c_str(), collect.exit_code, s.dir.c_str(), s.collect_job.c_str());
	if (collect.state == "COMPLETED" || collect.state == "FAILED") return collect.exit_code;
	return 1;
}
}  // namespace

SlurmSubmission prepareSlurm(const CampaignPlan& plan, const CampaignOptions& options, const SlurmOptions& slurm)
{
	checkScriptLines(slurm);
	const fs::path out = fs::absolute(options.out_dir).lexically_normal();
	SlurmSubmission s;
	s.dir = slurmDir(options.out_dir).string();
	s.started_at = nowSeconds();
	const fs::path plan_file = fs::path(s.dir) / "plan.json";
	if (fs::exists(plan_file))
	{
		const auto json = nlohmann::json::parse(std::ifstream(plan_file), nullptr, false);
		if (json.is_object())
		{
			const std::string array = json.value("array_job", std::string());
			const std::string collect = json.value("collect_job", std::string());
			if (!queuedJobs({array, collect}).empty())
				throw config::ConfigError(
					plan_file.string(), "", "",
					"submission " + std::to_string(json.value("submission", 1)) + ", jobs " + array + " " + collect,
					"no job of an earlier submission still queued (wait for them, or scancel " + array + " " + collect +
						")");
			s.number = json.value("submission", 0) + 1;
			if (options.resume) s.started_at = json.value("started_at", s.started_at);
		}
	}

	const bool summary = plan.run_outputs == RunOutputs::Summary;
	const RunStore store(out);
	std::vector<std::optional<RunSummary>> logged;
	if (options.resume && summary) logged = store.loggedRecords(plan);
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const PlannedRun& run = plan.runs[i];
		bool done = false;
		if (options.resume)
			done = summary ? logged[i] && isFinal(logged[i]->status)
						   : run.config && store.completedRecord(run).has_value();
		if (!done) s.todo.push_back(i);
	}
	if (s.todo.empty()) return s;

	// What the submission replaces: the runs to do start from nothing, and
	// without resume so does the log.
	if (summary && !options.resume)
	{
		fs::remove(out / "runs.jsonl");
		fs::remove_all(fs::path(s.dir) / "runs");
	}
	if (!summary)
		for (const std::size_t i : s.todo) fs::remove_all(out / plan.runs[i].name);
	fs::create_directories(fs::path(s.dir) / "runs");
	fs::create_directories(fs::path(s.dir) / "logs");

	const int todo = static_cast<int>(s.todo.size());
	s.array_size = slurm.array_size > 0 ? std::min(slurm.array_size, todo)
										: std::clamp((todo + kRunsPerTask - 1) / kRunsPerTask, 1, kMaxTasks);
	writeSubmission(plan, s);

	const std::string exe = shellWord(selfExecutable()), dir = shellWord(out.string());
	const std::string about =
		"# Written by tfservo-campaign --backend slurm (the runs: plan.json beside this file).\n"
		"# DIR must be on a filesystem that every node sees, and tfservo-campaign installed on every node.\n";
	record::writeFileAtomically(
		(fs::path(s.dir) / "campaign.sbatch").string(),
		sbatchScript(
			"# tfservo campaign " + plan.name + ", submission " + std::to_string(s.number) + ": " +
				std::to_string(todo) + " runs in " + std::to_string(s.array_size) +
				" array tasks; task t runs the runs to do k with k % " + std::to_string(s.array_size) + " == t.\n" +
				about,
			{"--job-name=" + jobName(plan.name), "--array=0-" + std::to_string(s.array_size - 1),
			 "--output=logs/task-%A_%a.log"},
			slurm, exe + " --slurm-task " + dir + " -j \"${SLURM_CPUS_PER_TASK:-1}\""));
	record::writeFileAtomically(
		(fs::path(s.dir) / "collect.sbatch").string(),
		sbatchScript(
			"# tfservo campaign " + plan.name +
				": campaign.csv and report.md once the array has ended\n"
				"# (submitted with --dependency=afterany:<array job>).\n" +
				about,
			{"--job-name=" + jobName(plan.name + "-collect"), "--output=logs/collect-%j.log"}, slurm,
			exe + " --collect " + dir));
	return s;
}

int runSlurm(
	const CampaignPlan& plan, const CampaignOptions& options, const SlurmOptions& slurm,
	mrpt::system::COutputLogger& log)
{
	// Before anything is written: bad options, and without its controller
	// Slurm takes no job.
	checkScriptLines(slurm);
	const ProgramResult ping = runProgram({"sinfo", "-h", "-o", "%P"});
	if (ping.exit_code != 0)
	{
		// Its last line says why (the lines before are its retries).
		const std::string said = trimmed(ping.output);
		throw config::ConfigError(
			"--backend", "", "", "slurm",
			"a Slurm cluster that answers (sinfo exited with code " + std::to_string(ping.exit_code) + ": " +
				oneLine(said.substr(said.find_last_of('\n') + 1)) + ")");
	}
	startCampaignFolder(plan, options);
	SlurmSubmission s = prepareSlurm(plan, options, slurm);
	if (s.todo.empty())
	{
		log.logFmt(mrpt::system::LVL_INFO, "every run has a final record: nothing to submit");
		return collectCampaign(options.out_dir, log);
	}
	s.array_job = submit({"campaign.sbatch"}, s.dir);
	try
	{
		s.collect_job = submit({"--dependency=afterany:" + s.array_job, "collect.sbatch"}, s.dir);
	}
	catch (const std::exception&)
	{
		runProgram({"scancel", s.array_job});
		throw;
	}
	writeSubmission(plan, s);
	log.logFmt(
		mrpt::system::LVL_INFO,
		"submitted array job %s (%d array tasks, %zu runs) and collect job %s (after the array); "
		"tables in %s/campaign.csv and report.md when it ends",
		s.array_job.c_str(), s.array_size, s.todo.size(), s.collect_job.c_str(), options.out_dir.c_str());
	if (!slurm.wait) return 0;

	// The records the submission started from, for the progress.
	const std::vector<RunSummary> before = options.resume ? RunStore(fs::absolute(options.out_dir)).records(plan)
														  : std::vector<RunSummary>(plan.runs.size());
	return follow(plan, s, before, options, log);
}

int runSlurmTask(const CampaignOptions& task_options, int task, mrpt::system::COutputLogger& log)
{
	const LoadedSubmission loaded = loadSubmission(task_options.out_dir);
	const CampaignPlan& plan = loaded.plan;
	const SlurmSubmission& s = loaded.submission;
	if (task < 0 || task >= s.array_size)
		throw config::ConfigError(
			(fs::path(s.dir) / "plan.json").string(), "", "", "task " + std::to_string(task),
			"an array task in [0, " + std::to_string(s.array_size - 1) + "]");
	std::vector<std::size_t> slice;
	for (std::size_t k = static_cast<std::size_t>(task); k < s.todo.size(); k += static_cast<std::size_t>(s.array_size))
		slice.push_back(s.todo[k]);
	auto env = [](const char* name) {
		const char* v = std::getenv(name);
		return std::string(v ? v : "?");
	};
	log.logFmt(
		mrpt::system::LVL_INFO, "%s, submission %d, task %d of %d (Slurm job %s, node %s): %zu runs, %d at a time",
		plan.name.c_str(), s.number, task, s.array_size, env("SLURM_JOB_ID").c_str(), env("SLURMD_NODENAME").c_str(),
		slice.size(), task_options.jobs);

	const experiment::SignalStop stop;
	CampaignOptions options = task_options;
	options.out_dir = fs::absolute(task_options.out_dir).string();
	std::vector<RunSummary> records(plan.runs.size());
	if (plan.run_outputs == RunOutputs::Summary)
	{
		const char* array_job = std::getenv("SLURM_ARRAY_JOB_ID");
		const std::string name = std::string(array_job ? array_job : "manual") + "_" + std::to_string(task) + ".jsonl";
		Progress progress(slice.size(), false, false);
		record::JsonLinesWriter runs((fs::path(s.dir) / "runs" / name).string(), false);
		runWorkers(plan, slice, options, stop, runs, progress, records);
		progress.end();
		runs.close();
	}
	else
	{
		CampaignPlan part = plan;
		part.runs.clear();
		for (const std::size_t i : slice) part.runs.push_back(plan.runs[i]);
		const CampaignResult r = runLocal(part, options, stop);
		for (std::size_t k = 0; k < slice.size(); ++k) records[slice[k]] = r.records[k];
	}
	std::vector<RunSummary> mine;
	for (const std::size_t i : slice) mine.push_back(records[i]);
	log.logFmt(
		mrpt::system::LVL_INFO, "task %d done:%s", task, campaign::countsText(campaign::countStatuses(mine)).c_str());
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
		mrpt::system::LVL_WARN, "%d runs not run or interrupted: `%s --out %s --backend slurm --resume` submits them",
		missing, command.c_str(), shellWord(out.string()).c_str());
	return 1;
}

}  // namespace tfservo::executors
