#pragma once
/// The cluster core: a campaign as a job array of any batch system, with
/// tfservo-campaign on every node and DIR on a filesystem that every node
/// sees (docs/campaigns.md). The core does what every cluster shares: the
/// runs to do (all, or with --resume those without a final record), their
/// slices (task t of n runs the runs to do k with k % n == t), the
/// submission record, an array task's entry (tfservo-campaign
/// --cluster-task DIR), the collect (--collect DIR) and --wait's progress.
/// A ClusterEngine is the batch system's own part: its job scripts, its
/// submit, queue and job-state commands (SlurmExecutor.h is Slurm's).
///
/// DIR/<backend>/ holds:
///   plan.json  the campaign file and its --set overrides, a hash of the
///              planned runs, this submission's runs to do (plan indices)
///              and the array's size, the job ids;
///   runs/      summary-only campaigns: each task's runs.jsonl lines,
///              <array job id>_<task>.jsonl (full campaigns write the run
///              folders DIR/<run>/ as the local executor does);
///   logs/      the tasks' and the collect job's console output;
/// and whatever job scripts the engine writes.

#include <tfservo/executors/Executor.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tfservo::executors
{
/// The default array: a task per this many runs to do ...
constexpr int kRunsPerTask = 500;
/// ... and at most this many tasks (Slurm's default MaxArraySize is 1001).
constexpr int kMaxTasks = 1000;

/// The environment variables in which the batch system tells an array task
/// who it is.
struct TaskVariables
{
	std::string task;  ///< its index in the array, 0-based (SLURM_ARRAY_TASK_ID)
	std::string array_job;	///< its array job's id (SLURM_ARRAY_JOB_ID)
	std::string job;  ///< its own job's id, for its log (SLURM_JOB_ID)
};

/// What the jobs run, as argument vectors: the absolute tfservo-campaign,
/// then its words. The engine adds `-j` and the task's cores to `task`.
struct ClusterCommands
{
	std::vector<std::string> task;	///< tfservo-campaign --cluster-task DIR
	std::vector<std::string> collect;  ///< tfservo-campaign --collect DIR
};

struct SubmittedJobs
{
	std::string array_job, collect_job;
};

/// A job as the batch system tells it.
struct JobState
{
	std::string state;	///< its word (COMPLETED, RUNNING, ...); "" once the system forgot the job
	bool ended = false;
	/// It ran its command to the end, so that exit_code is the command's.
	bool ran = false;
	int exit_code = 0;
};

/// A batch system's own part. Its options (partition, extra directives) are
/// its constructor's; a value that cannot go into a job script is refused
/// there (config::ConfigError), before anything is written.
class ClusterEngine
{
   public:
	virtual ~ClusterEngine() = default;
	/// Its name in messages ("Slurm").
	virtual std::string title() const = 0;
	virtual TaskVariables taskVariables() const = 0;
	/// Before anything is written: config::ConfigError when the system
	/// takes no job (its controller does not answer).
	virtual void check() const = 0;
	/// Writes into s.dir the jobs submit() submits: an array of s.array_size
	/// tasks, each running `commands.task`, and a collect job running
	/// `commands.collect` once every task has ended, however it ended.
	/// Every word is written as a word of its format (shellWord), whatever
	/// it holds.
	virtual void writeJobs(
		const campaign::CampaignPlan& plan, const Submission& s, const ClusterCommands& commands) = 0;
	/// Submits them: the two jobs' ids, or std::runtime_error with the
	/// system's words (nothing left queued).
	virtual SubmittedJobs submit(const Submission& s) = 0;
	/// Those of `ids` still pending or running.
	virtual std::vector<std::string> queued(const std::vector<std::string>& ids) const = 0;
	virtual JobState jobState(const std::string& id) const = 0;
};

struct ClusterOptions
{
	/// Array tasks; 0: one per kRunsPerTask runs to do, at most kMaxTasks.
	int array_size = 0;
	bool wait = false;	///< follow the jobs until the collect job has ended
};

/// Writes DIR/<backend>/ (plan.json, the engine's jobs, runs/, logs/) for
/// the runs without a final record (all of them without resume; with
/// resume those that DIR's records lack), and clears what they replace.
/// Throws config::ConfigError, before it writes, when an earlier
/// submission's jobs are still queued. An empty todo writes nothing.
Submission prepareSubmission(
	const std::string& backend, ClusterEngine& engine, const campaign::CampaignPlan& plan,
	const CampaignOptions& options, const ClusterOptions& cluster);

/// The registry's entry of a cluster backend: the engine's options, then
/// the core's (--NAME-array-size N, --wait); its executor: the core over
/// the engine `make_engine` makes of the settings (given its options only).
ExecutorEntry clusterExecutorEntry(
	std::string name, std::string doc, std::vector<ExecutorOption> engine_options,
	std::function<std::unique_ptr<ClusterEngine>(const ExecutorSettings&)> make_engine);

/// tfservo-campaign --cluster-task DIR (or --slurm-task DIR): the array
/// task the engine's variable names runs its slice of the submission in DIR
/// with options.jobs processes or workers (options.before_run before each
/// run; options.out_dir is DIR). 0 when done, 130 when stopped by a signal
/// (a cancelled task).
int runClusterTask(const CampaignOptions& options, mrpt::system::COutputLogger& log);

/// tfservo-campaign --collect DIR: the records of whatever runs have
/// ended (slices finished or not), DIR/runs.jsonl rewritten in plan order
/// (summary-only), campaign.csv and report.md, runs without a record as
/// not_run. Can be rerun. 0 when every run has a final record, 1
/// otherwise (runs not run, or interrupted by a cancelled task).
int collectCampaign(const std::string& out_dir, mrpt::system::COutputLogger& log);

}  // namespace tfservo::executors
