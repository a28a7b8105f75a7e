#pragma once
/// What every campaign executor and report shares about one run: how it
/// ended (RunRecord), the campaign's outcome (CampaignResult), and the
/// contracts of the output folder DIR:
/// - run_outputs = full, a folder DIR/<run>/ per run: its summary.json
///   reads back into a record, a run that never reached the loop still gets
///   one, and a folder already complete for the same configuration is
///   reused by --resume;
/// - run_outputs = summary, no folder: one JSON line per finished run in
///   DIR/runs.jsonl (and, from Slurm array tasks, DIR/slurm/runs/*.jsonl),
///   the run's record and the hash of its configuration; --resume and
///   --collect read them back.
/// Every executor (the local process pool of LocalExecutor.h, the workers
/// of WorkerPool.h, the Slurm array of SlurmExecutor.h) reads and writes
/// them this way.

#include <tfservo/apps/CampaignPlan.h>
#include <tfservo/apps/Experiment.h>
#include <tfservo/apps/RunStatus.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tfservo::apps
{
/// How one run ended, as campaign.csv lists it.
struct RunRecord
{
	RunStatus status = RunStatus::Error;
	int frames = 0;
	double final_err_px = std::nan("");
	double min_limit_margin = std::nan("");
	std::vector<int> joints_at_limit;  ///< 1-based, at the end
	/// The smallest task scale of a run whose controller scales its task
	/// (limits = sns); NaN for the others, and then absent from the files.
	double task_scale_min = std::nan("");
	double wall_time_s = 0;
	std::string error;	///< why, for status error
	bool reused = false;  ///< --resume found it complete
};

/// A campaign's runs, one record per planned run in plan order.
struct CampaignResult
{
	std::vector<RunRecord> records;
	/// A SIGINT/SIGTERM stopped it: the runs under way ended as
	/// interrupted, those not started are not_run.
	bool interrupted = false;
	double wall_time_s = 0;
};

/// How a campaign is run, whatever runs it.
struct CampaignOptions
{
	std::string out_dir;
	int jobs = 1;  ///< runs at a time
	bool resume = false;
	bool quiet = false;
};

/// Runs per status.
using StatusCounts = std::map<RunStatus, int>;
StatusCounts countStatuses(const std::vector<RunRecord>& records);
/// The statuses present and their counts, in alphabetical order of the
/// status words: the order in which the report, the progress and the log
/// list them.
std::vector<std::pair<std::string, int>> byName(const StatusCounts& counts);

/// The record of a run from its summary.json (a run's, or an error
/// summary); status error when the file cannot be read.
RunRecord readRunRecord(const std::filesystem::path& summary_json);

/// The record of a run that just ended: the members of its summary.json's
/// document (summaryJson), so that a summary-only run records exactly
/// what its summary.json would hold.
RunRecord runRecordFromSummary(const RunSummary& summary, const ExperimentConfig& config);

/// The summary.json of a run that could not complete (a bad configuration,
/// a crash): its folder is created and says why.
void writeErrorSummary(
	const std::filesystem::path& dir, const std::string& name, const std::string& error);

/// The record in `run`'s folder `dir`: its summary.json, if its
/// effective.ini is the run's configuration now (the same configHash; a
/// run without a configuration has its error summary alone); nullopt
/// otherwise.
std::optional<RunRecord> folderRecord(const PlannedRun& run, const std::filesystem::path& dir);

/// folderRecord with a final status, marked reused, when the folder also
/// holds every file the run records (trace.csv, the rawlog, its images
/// folder, the figures' script, as its [output] says), so that --resume
/// need not run it again; nullopt otherwise.
std::optional<RunRecord> completedRecord(const PlannedRun& run, const std::filesystem::path& dir);

/// Hash of an effective configuration (FNV-1a, 64 bits, hex).
std::string configHash(const std::string& effective_ini);

/// The configHash of the run's effective configuration; "" for a run
/// without one (a bad configuration).
std::string runConfigHash(const PlannedRun& run);

/// A line of runs.jsonl: name, group (groupLabel), overrides, q_init (si,
/// mm_deg), status, frames, final_err_px, min_limit_margin,
/// joints_at_limit, task_scale_min (when the run has one), wall_time_s,
/// error, config (runConfigHash).
std::string runsLine(const PlannedRun& run, const RunRecord& record, const std::string& config_hash);

/// The record a runs.jsonl line holds; status error if it is unreadable.
RunRecord recordFromRunsLine(const std::string& line);

/// The JSON Lines files of a summary-only campaign in DIR: runs.jsonl,
/// then the Slurm tasks' slurm/runs/*.jsonl in name order; those present.
std::vector<std::filesystem::path> runsLogFiles(const std::filesystem::path& out_dir);

/// The record each planned run has in `files`: its last line whose config
/// hash is the run's configuration's now (a line of an edited campaign is
/// no record of it); nullopt for a run without one. Lines of other names,
/// torn or unreadable lines are skipped. With `lines`, each record's line
/// too ("" for none).
std::vector<std::optional<RunRecord>> loggedRecords(
	const CampaignPlan& plan, const std::vector<std::filesystem::path>& files,
	std::vector<std::string>* lines = nullptr);

}  // namespace tfservo::apps
