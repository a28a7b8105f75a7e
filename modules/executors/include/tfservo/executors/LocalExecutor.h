#pragma once
/// The local executor of a campaign: a pool of processes on this machine.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>
#include <tfservo/executors/CampaignOptions.h>
#include <tfservo/executors/Executor.h>
#include <tfservo/executors/Progress.h>
#include <tfservo/experiment/SignalStop.h>

namespace tfservo::executors
{
/// Runs plan.runs[i] for each i of `todo`, in that order, options.jobs at a
/// time, each forked into its own process, into options.out_dir/<run>/
/// (emptied first) and records[i] (a run whose configuration is bad gets its
/// error summary, without a process); `progress` is told of each. Once
/// `stop` is requested the runs under way are sent SIGTERM (they end as
/// interrupted) and the runs of `todo` not started get status not_run.
void runProcesses(
	const campaign::CampaignPlan& plan, const std::vector<std::size_t>& todo, const CampaignOptions& options,
	const experiment::SignalStop& stop, Progress& progress, std::vector<campaign::RunSummary>& records);

/// runProcesses of every run of the plan into options.out_dir/<run>/: `jobs`
/// runs at a time, each forked into its own process (a crash is status error
/// and the others go on), progress on stderr unless quiet. With resume, a run whose folder is
/// complete for the same configuration (RunStore::completedRecord) is not
/// run again; every other run starts from an empty folder. Once `stop` is
/// requested the runs under way are sent SIGTERM (they end as interrupted)
/// and no other starts (not_run). Writes the run folders only, no table.
campaign::CampaignResult runLocal(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop);

/// plan.runs[index] alone, as the local backend runs it (tfservo.run_planned:
/// a scheduler of the user's runs the plan): full outputs, its folder
/// options.out_dir/<run>/ from a forked process (runProcesses); summary-only, a
/// worker forked for it appends its line to options.out_dir/runs.jsonl
/// (runWorkers). Its record; no table, no resume.
campaign::RunSummary runPlanned(
	const campaign::CampaignPlan& plan, std::size_t index, const CampaignOptions& options,
	const experiment::SignalStop& stop);

/// The registry's "local": runLocal, or for a summary-only campaign the
/// workers (runLocalSummary), as tfservo-campaign has always run them.
ExecutorEntry localExecutorEntry();
/// The registry's "workers": runLocalSummary; a campaign with run folders
/// (run_outputs = full) is refused before anything is written.
ExecutorEntry workersExecutorEntry();

}  // namespace tfservo::executors
