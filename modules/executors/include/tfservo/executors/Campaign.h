#pragma once
/// A campaign: many experiment runs from one INI file, each in its own
/// folder (or a line of runs.jsonl), with a summary table and a report.
/// Three parts: the plan (campaign/CampaignPlan.h, pure: the list of runs),
/// an executor (Executor.h: a process pool or workers on this machine, or
/// a cluster's job array) and the reports (campaign/CampaignReport.h); the
/// records (experiment/RunSummary.h) pass between them.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>
#include <tfservo/executors/CampaignOptions.h>
#include <tfservo/executors/Executor.h>
#include <tfservo/executors/Progress.h>
#include <tfservo/experiment/SignalStop.h>

#include <mrpt/system/COutputLogger.h>

#include <optional>
#include <string>
#include <vector>

namespace tfservo::executors
{
/// Before any run: records the plan in options.out_dir (RunStore's plan
/// record). With resume, a plan that differs from the one recorded there is
/// refused (config::ConfigError naming what changed: exit 2, nothing
/// written) unless resume_changed, which drops the run folders of runs no
/// longer planned.
void startCampaignFolder(const campaign::CampaignPlan& plan, const CampaignOptions& options);

/// What --resume keeps of options.out_dir's records, for each planned run:
/// its record with a final status for the same configuration (a complete
/// run folder, RunStore::completedRecord, or a runs.jsonl line,
/// RunStore::loggedRecords), nullopt for a run to do. Every run is to do
/// without resume. A record found unusable is warned of on stderr.
std::vector<std::optional<campaign::RunSummary>> keptRecords(
	const campaign::CampaignPlan& plan, const CampaignOptions& options);

/// A local campaign's start: `records` (one per planned run, named), those
/// keptRecords keeps filled in and told to `progress` as kept; the indices
/// of the runs to do, in plan order.
std::vector<std::size_t> resumeRecords(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, Progress& progress,
	std::vector<campaign::RunSummary>& records);

/// Any executor's campaign: executor.check(plan) (nothing written before
/// it), the folder's lock if executor.writesAlone() (experiment::OutputLock:
/// a second writer is refused, naming `lock_option`), startCampaignFolder,
/// executor.run; when the runs ran here, campaign.csv, report.md and
/// report.html from their records, and the exit code 130 if a signal
/// stopped it.
ExecutorOutcome runCampaign(
	Executor& executor, const campaign::CampaignPlan& plan, const CampaignOptions& options,
	const experiment::SignalStop& stop, mrpt::system::COutputLogger& log, const std::string& lock_option = "--out");

/// The local backend's campaign (the process pool, or the workers for a
/// summary-only campaign), its tables written. A SIGINT/SIGTERM stops the
/// campaign (result.interrupted): running runs end as interrupted, the
/// tables are still written.
campaign::CampaignResult runCampaign(const campaign::CampaignPlan& plan, const CampaignOptions& options);
/// The same, stopped by the caller's `stop`, which may have been asked
/// already (a SIGINT while the plan was drawn): then no run starts, each
/// run not recorded yet is not_run, and the tables are written.
campaign::CampaignResult runCampaign(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop);

/// A campaign folder's reports written again: its plan, drawn again from
/// the campaign file and overrides its plan record names, and its records.
struct FolderReports
{
	campaign::CampaignPlan plan;
	campaign::CampaignResult result;
};

/// tfservo-campaign --report-only (and tfservo.write_reports): writes
/// campaign.csv, report.md and report.html again from the records in the
/// campaign folder out_dir (run here, by any executor, or by a scheduler of
/// the user's through tfservo.run_planned). A folder without a plan
/// record, or whose campaign no longer plans the same runs, is refused
/// (config::ConfigError). Logs what it did, and how long it took.
FolderReports writeFolderReports(const std::string& out_dir, mrpt::system::COutputLogger& log);

}  // namespace tfservo::executors
