#pragma once
/// What every campaign executor and report shares about one run: how it
/// ended (RunRecord), the campaign's outcome (CampaignResult), and the
/// contract of a run's folder DIR/<run>/: its summary.json reads back into
/// a record, a run that never reached the loop still gets one, and a folder
/// already complete for the same configuration is reused by --resume.
/// Every executor (the local process pool of LocalExecutor.h, a batch
/// scheduler's later) reads and writes the folders this way.

#include <tfservo/apps/CampaignPlan.h>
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

/// The summary.json of a run that could not complete (a bad configuration,
/// a crash): its folder is created and says why.
void writeErrorSummary(
	const std::filesystem::path& dir, const std::string& name, const std::string& error);

/// The record of `run` (which has a configuration) when its folder `dir`
/// already holds a final summary for the same effective configuration (the
/// same configHash of its effective.ini) and every file the run records
/// (trace.csv, the rawlog, its images folder, the figures' script, as its
/// [output] says), so that --resume need not run it again; nullopt
/// otherwise.
std::optional<RunRecord> completedRecord(const PlannedRun& run, const std::filesystem::path& dir);

/// Hash of an effective configuration (FNV-1a, 64 bits, hex).
std::string configHash(const std::string& effective_ini);

}  // namespace tfservo::apps
