#pragma once
/// A campaign: many experiment runs from one INI file, each in its own
/// folder (or a line of runs.jsonl), with a summary table and a report.
/// Three parts: the plan (campaign/CampaignPlan.h, pure: the list of runs),
/// an executor (this module: a process pool or workers on this machine, or
/// a Slurm job array) and the reports (campaign/CampaignReport.h); the
/// records (experiment/RunSummary.h) pass between them.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>
#include <tfservo/executors/CampaignOptions.h>
#include <tfservo/experiment/SignalStop.h>

#include <mrpt/system/COutputLogger.h>

#include <string>

namespace tfservo::executors
{
/// Before any run: records the plan in options.out_dir (RunStore's plan
/// record). With resume, a plan that differs from the one recorded there is
/// refused (config::ConfigError naming what changed: exit 2, nothing
/// written) unless resume_changed, which drops the run folders of runs no
/// longer planned.
void startCampaignFolder(const campaign::CampaignPlan& plan, const CampaignOptions& options);

/// startCampaignFolder, then runs the plan on this machine (the process pool, or the workers for a
/// summary-only campaign), then writes campaign.csv and report.md. A
/// SIGINT/SIGTERM stops the campaign (result.interrupted): running runs end
/// as interrupted, the tables are still written.
campaign::CampaignResult runCampaign(const campaign::CampaignPlan& plan, const CampaignOptions& options);
/// The same, stopped by the caller's `stop`, which may have been asked
/// already (a SIGINT while the plan was drawn): then no run starts, each
/// run not recorded yet is not_run, and the tables are written.
campaign::CampaignResult runCampaign(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop);

/// tfservo-campaign --report-only: writes campaign.csv, report.md and
/// report.html again from the records in the campaign folder out_dir (local
/// or collected from Slurm), planned again from the campaign file and
/// overrides its plan record names. A folder without a plan record, or whose
/// campaign no longer plans the same runs, is refused (config::ConfigError).
/// Returns the exit code: 0.
int writeFolderReports(const std::string& out_dir, mrpt::system::COutputLogger& log);

}  // namespace tfservo::executors
