#pragma once
/// The Slurm executor of a campaign: the plan runs as a Slurm job array,
/// through Slurm itself (sbatch, squeue, scontrol; no accounting database,
/// so no sacct), with tfservo-campaign on every node and DIR on a
/// filesystem that every node sees (docs/campaigns.md).
///
/// DIR/slurm/ holds:
///   plan.json        the campaign file and its --set overrides, a hash of
///                    the planned runs, this submission's runs to do (plan
///                    indices) and the array's size, the job ids;
///   campaign.sbatch  the job array: task t runs the runs to do of index
///                    k with k % array_size == t, by
///                    `tfservo-campaign --slurm-task DIR` with the task's CPUs;
///   collect.sbatch   the collect job, after the whole array (afterany):
///                    `tfservo-campaign --collect DIR`;
///   runs/            summary-only campaigns: each task's runs.jsonl lines,
///                    <array job id>_<task>.jsonl (full campaigns write the
///                    run folders DIR/<run>/ as the local executor does);
///   logs/            the tasks' and the collect job's console output.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/executors/CampaignOptions.h>

#include <mrpt/system/COutputLogger.h>

#include <string>
#include <vector>

namespace tfservo::executors
{
struct SlurmOptions
{
	std::string partition;	///< #SBATCH --partition; empty: the cluster's default
	/// Array tasks; 0: one per kRunsPerTask runs to do, at most kMaxTasks.
	int array_size = 0;
	std::vector<std::string> sbatch_args;  ///< more #SBATCH lines of both jobs
	bool wait = false;	///< follow the jobs until the collect job has ended
};

/// The default array: a task per this many runs ...
constexpr int kRunsPerTask = 500;
/// ... and at most this many tasks (Slurm's default MaxArraySize is 1001).
constexpr int kMaxTasks = 1000;

/// What a submission is to run, as DIR/slurm/plan.json holds it.
struct SlurmSubmission
{
	std::string dir;  ///< DIR/slurm, absolute
	int number = 1;	 ///< 1, then one more per --resume
	std::vector<std::size_t> todo;	///< plan indices
	int array_size = 1;
	std::string array_job, collect_job;	 ///< ids, once submitted
	double started_at = 0;	///< the first submission's time, s since the epoch
};

/// Writes DIR/slurm/ (plan.json, the two scripts, runs/, logs/) for the
/// runs without a final record (all of them without resume; with resume
/// those that DIR's records lack), and clears what they replace. Throws
/// config::ConfigError, before it writes, when an earlier submission is still
/// in the queue or the partition or an sbatch argument holds a control
/// character (a line break would start a command of the job scripts); every
/// path of the scripts is quoted for sh. An empty todo writes nothing.
SlurmSubmission prepareSlurm(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, const SlurmOptions& slurm);

/// tfservo-campaign --backend slurm: config::ConfigError, nothing written,
/// when Slurm's controller does not answer (sinfo fails); then prepareSlurm,
/// sbatch of the array and of the collect job, their ids printed; with
/// wait, the progress of the runs until the collect job ends, and its exit
/// code. Nothing to do (every run recorded): the tables are written at once
/// (collect).
int runSlurm(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, const SlurmOptions& slurm,
	mrpt::system::COutputLogger& log);

/// tfservo-campaign --slurm-task DIR: array task `task` (SLURM_ARRAY_TASK_ID)
/// runs its slice of DIR/slurm/plan.json with options.jobs processes or
/// workers (options.before_run before each run; options.out_dir is DIR).
/// 0 when done, 130 when stopped by a signal (scancel).
int runSlurmTask(const CampaignOptions& options, int task, mrpt::system::COutputLogger& log);

/// tfservo-campaign --collect DIR: the records of whatever runs have
/// ended (slices finished or not), DIR/runs.jsonl rewritten in plan order
/// (summary-only), campaign.csv and report.md, runs without a record as
/// not_run. Can be rerun. 0 when every run has a final record, 1
/// otherwise (runs not run, or interrupted by a cancelled task).
int collectCampaign(const std::string& out_dir, mrpt::system::COutputLogger& log);

}  // namespace tfservo::executors
