#include "tfservo/executors/SlurmExecutor.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>
#include <tfservo/record/atomic_file.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "posix.h"

namespace tfservo::executors
{
namespace fs = std::filesystem;

namespace
{
std::string trimmed(std::string s)
{
	while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
	return s;
}

/// A word Slurm takes as a job name.
std::string jobName(const std::string& name)
{
	std::string s = "tfservo-";
	for (const char c : name)
		s += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
	return s;
}

/// A command line of a job script: every word as sh reads it back.
std::string commandLine(const std::vector<std::string>& argv)
{
	std::string line;
	for (const auto& word : argv) line += (line.empty() ? "" : " ") + shellWord(word);
	return line;
}

class SlurmEngine : public ClusterEngine
{
   public:
	explicit SlurmEngine(SlurmOptions slurm) : slurm_(std::move(slurm))
	{
		// The partition and the sbatch arguments go into the job scripts as
		// they are, each on a #SBATCH line, which bash reads as a comment: a
		// line break in one would end the comment and start a command.
		auto check = [](const char* option, const std::string& value) {
			for (const unsigned char c : value)
				if (isControl(c, false))
					throw config::ConfigError(
						option, "", "", value,
						"one line without control characters (a #SBATCH line of the job scripts)");
		};
		check("--slurm-partition", slurm_.partition);
		for (const auto& a : slurm_.sbatch_args) check("--slurm-sbatch-arg", a);
	}

	std::string title() const override { return "Slurm"; }
	TaskVariables taskVariables() const override
	{
		return {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_JOB_ID", "SLURM_JOB_ID"};
	}

	void check() const override
	{
		const ProgramResult ping = runProgram({"sinfo", "-h", "-o", "%P"});
		if (ping.exit_code == 0) return;
		// Its last line says why (the lines before are its retries).
		const std::string said = trimmed(ping.output);
		throw config::ConfigError(
			"--backend", "", "", "slurm",
			"a Slurm cluster that answers (sinfo exited with code " + std::to_string(ping.exit_code) + ": " +
				oneLine(said.substr(said.find_last_of('\n') + 1)) + ")");
	}

	void writeJobs(const campaign::CampaignPlan& plan, const Submission& s, const ClusterCommands& commands) override
	{
		const std::string about =
			"# Written by tfservo-campaign --backend slurm (the runs: plan.json beside this file).\n"
			"# DIR must be on a filesystem that every node sees, and tfservo-campaign installed on every node.\n";
		const std::string todo = std::to_string(s.todo.size()), tasks = std::to_string(s.array_size);
		record::writeFileAtomically(
			(fs::path(s.dir) / "campaign.sbatch").string(),
			script(
				"# tfservo campaign " + plan.name + ", submission " + std::to_string(s.number) + ": " + todo +
					" runs in " + tasks + " array tasks; task t runs the runs to do k with k % " + tasks + " == t.\n" +
					about,
				{"--job-name=" + jobName(plan.name), "--array=0-" + std::to_string(s.array_size - 1),
				 "--output=logs/task-%A_%a.log"},
				commandLine(commands.task) + " -j \"${SLURM_CPUS_PER_TASK:-1}\""));
		record::writeFileAtomically(
			(fs::path(s.dir) / "collect.sbatch").string(),
			script(
				"# tfservo campaign " + plan.name +
					": campaign.csv and report.md once the array has ended\n"
					"# (submitted with --dependency=afterany:<array job>).\n" +
					about,
				{"--job-name=" + jobName(plan.name + "-collect"), "--output=logs/collect-%j.log"},
				commandLine(commands.collect)));
	}

	SubmittedJobs submit(const Submission& s) override
	{
		SubmittedJobs jobs;
		jobs.array_job = sbatch({"campaign.sbatch"}, s.dir);
		try
		{
			jobs.collect_job = sbatch({"--dependency=afterany:" + jobs.array_job, "collect.sbatch"}, s.dir);
		}
		catch (const std::exception&)
		{
			runProgram({"scancel", jobs.array_job});
			throw;
		}
		return jobs;
	}

	std::vector<std::string> queued(const std::vector<std::string>& ids) const override
	{
		std::string list;
		for (const auto& id : ids) list += (list.empty() ? "" : ",") + id;
		const ProgramResult r = runProgram({"squeue", "-h", "-j", list, "-o", "%i"});
		if (r.exit_code != 0) return {};  // ids the controller forgot: none queued
		std::vector<std::string> jobs;
		std::istringstream lines(r.output);
		for (std::string line; std::getline(lines, line);)
			if (!trimmed(line).empty()) jobs.push_back(trimmed(line));
		return jobs;
	}

	JobState jobState(const std::string& id) const override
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
		s.ended = !s.state.empty() && s.state != "PENDING" && s.state != "RUNNING" && s.state != "CONFIGURING" &&
				  s.state != "COMPLETING" && s.state != "SUSPENDED" && s.state != "REQUEUED" && s.state != "RESIZING";
		s.ran = s.state == "COMPLETED" || s.state == "FAILED";
		return s;
	}

   private:
	std::string script(
		const std::string& comment, const std::vector<std::string>& sbatch, const std::string& command) const
	{
		std::string s = "#!/bin/bash\n" + comment;
		for (const auto& line : sbatch) s += "#SBATCH " + line + "\n";
		if (!slurm_.partition.empty()) s += "#SBATCH --partition=" + slurm_.partition + "\n";
		for (const auto& a : slurm_.sbatch_args) s += "#SBATCH " + a + "\n";
		return s + "exec " + command + "\n";
	}

	/// sbatch --parsable: the job id, or std::runtime_error with sbatch's words.
	static std::string sbatch(const std::vector<std::string>& args, const std::string& dir)
	{
		std::vector<std::string> argv = {"sbatch", "--parsable"};
		argv.insert(argv.end(), args.begin(), args.end());
		const ProgramResult r = runProgram(argv, dir);
		const std::string id = trimmed(r.output.substr(0, r.output.find(';')));
		if (r.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
			throw std::runtime_error(
				"sbatch " + args.back() + " failed (exit code " + std::to_string(r.exit_code) +
				"): " + trimmed(r.output));
		return id;
	}

	SlurmOptions slurm_;
};
}  // namespace

std::unique_ptr<ClusterEngine> makeSlurmEngine(const SlurmOptions& slurm)
{
	return std::make_unique<SlurmEngine>(slurm);
}

ExecutorEntry slurmExecutorEntry()
{
	return clusterExecutorEntry(
		"slurm", "a Slurm job array, then a collect job",
		{{"slurm-partition", "P", "the Slurm partition (default: the cluster's)"},
		 {"slurm-sbatch-arg", "ARG", "one more #SBATCH option of both jobs, e.g. --slurm-sbatch-arg=--time=1:00:00",
		  true}},
		[](const ExecutorSettings& settings) {
			SlurmOptions slurm;
			slurm.partition = settingValue(settings, "slurm-partition");
			slurm.sbatch_args = settingValues(settings, "slurm-sbatch-arg");
			return makeSlurmEngine(slurm);
		});
}

}  // namespace tfservo::executors
