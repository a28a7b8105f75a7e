#pragma once
/// The executor of summary-only campaigns (run_outputs = summary) on this
/// machine: `jobs` worker processes, forked once, each running one run after
/// another in its own memory (no process, no folder, no file per run) and
/// sending each run's runs.jsonl line back to the campaign over a pipe; the
/// campaign appends the lines to the log as they arrive. A worker that dies
/// (a crash, a signal) leaves its current run with status error ("crashed:
/// <signal>") and is replaced; the campaign goes on.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>
#include <tfservo/executors/CampaignOptions.h>
#include <tfservo/executors/Progress.h>
#include <tfservo/experiment/SignalStop.h>
#include <tfservo/record/JsonLines.h>

#include <vector>

namespace tfservo::executors
{
/// Runs plan.runs[i] for each i of `todo`, in that order, options.jobs at a
/// time (options.before_run before each, in its worker), into records[i]
/// and a line each in `log`. Once `stop` is requested the workers are sent
/// SIGTERM: their runs end as interrupted, and the runs of `todo` not
/// started get status not_run. Returns the number of runs started.
std::size_t runWorkers(
	const campaign::CampaignPlan& plan, const std::vector<std::size_t>& todo, const CampaignOptions& options,
	const experiment::SignalStop& stop, record::JsonLinesWriter& log, Progress& progress,
	std::vector<campaign::RunSummary>& records);

/// A whole summary-only campaign on this machine: out_dir/runs.jsonl (new,
/// or with resume appended to, the runs already recorded with a final
/// status and the same configuration kept), the workers, the records.
/// Writes no table (CampaignReport.h).
campaign::CampaignResult runLocalSummary(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop);

}  // namespace tfservo::executors
