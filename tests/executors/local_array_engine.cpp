/// A second cluster engine, for the tests only, written as a new engine is
/// written (docs/campaigns.md, "A cluster of another kind"): its submitter
/// alone, over the cluster core that Slurm's goes through. Its "array" runs
/// each task as a process of this machine, one after another, with the
/// task's index in LOCAL_ARRAY_TASK_ID, then the collect job; a task named
/// by --local-array-skip-task is not run, as a cancelled task of a real
/// cluster. main() is tfservo-campaign with this one more backend.

#include <tfservo/cli/App.h>
#include <tfservo/cli/CampaignApp.h>
#include <tfservo/executors/ClusterExecutor.h>
#include <tfservo/experiment/Program.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>

namespace
{
using namespace tfservo::executors;

class LocalArrayEngine : public ClusterEngine
{
   public:
	explicit LocalArrayEngine(std::set<int> skipped) : skipped_(std::move(skipped)) {}

	std::string title() const override { return "local array"; }
	TaskVariables taskVariables() const override
	{
		return {"LOCAL_ARRAY_TASK_ID", "LOCAL_ARRAY_JOB_ID", "LOCAL_ARRAY_JOB_ID"};
	}
	void check() const override {}
	void writeJobs(const tfservo::campaign::CampaignPlan&, const Submission&, const ClusterCommands& commands) override
	{
		commands_ = commands;
	}

	SubmittedJobs submit(const Submission& s) override
	{
		const std::string job = std::to_string(getpid()) + "-" + std::to_string(s.number);
		const std::filesystem::path logs = std::filesystem::path(s.dir) / "logs";
		std::vector<std::string> task = commands_.task;
		task.insert(task.end(), {"-j", "2"});
		setenv("LOCAL_ARRAY_JOB_ID", job.c_str(), 1);
		for (int t = 0; t < s.array_size; ++t)
		{
			if (skipped_.count(t)) continue;
			setenv("LOCAL_ARRAY_TASK_ID", std::to_string(t).c_str(), 1);
			tfservo::experiment::runProgram(
				task, s.dir, (logs / ("task-" + job + "_" + std::to_string(t) + ".log")).string());
		}
		unsetenv("LOCAL_ARRAY_TASK_ID");
		unsetenv("LOCAL_ARRAY_JOB_ID");
		collect_code_ =
			tfservo::experiment::runProgram(commands_.collect, s.dir, (logs / ("collect-" + job + "c.log")).string())
				.exit_code;
		collect_job_ = job + "c";
		return {job, collect_job_};
	}

	std::vector<std::string> queued(const std::vector<std::string>&) const override { return {}; }

	JobState jobState(const std::string& id) const override
	{
		JobState state;
		if (id != collect_job_) return state;
		state.state = collect_code_ == 0 ? "COMPLETED" : "FAILED";
		state.ended = state.ran = true;
		state.exit_code = collect_code_;
		return state;
	}

   private:
	std::set<int> skipped_;
	ClusterCommands commands_;
	std::string collect_job_;
	int collect_code_ = -1;
};
}  // namespace

int main(int argc, char** argv)
{
	registerExecutor(clusterExecutorEntry(
		"local-array", "a job array of processes on this machine (tests only)",
		{{"local-array-skip-task", "T", "an array task not run, as if cancelled", true}},
		[](const ExecutorSettings& settings) {
			std::set<int> skipped;
			for (const auto& t : settingValues(settings, "local-array-skip-task")) skipped.insert(std::atoi(t.c_str()));
			return std::unique_ptr<ClusterEngine>(std::make_unique<LocalArrayEngine>(skipped));
		}));
	return tfservo::cli::runApp<tfservo::cli::CampaignApp>("tfservo-campaign", argc, argv);
}
