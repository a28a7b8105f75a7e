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

}  // namespace tfservo::executors
