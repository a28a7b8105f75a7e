#pragma once
/// A campaign: many experiment runs from one INI file, each in its own
/// folder, with a summary table and a report. Three parts: the plan
/// (CampaignPlan.h, pure: the list of runs), an executor (LocalExecutor.h:
/// a process pool on this machine) and the reports (CampaignReport.h); the
/// records and their status (RunRecord.h, RunStatus.h) pass between them.

#include <tfservo/apps/CampaignPlan.h>
#include <tfservo/apps/CampaignReport.h>
#include <tfservo/apps/LocalExecutor.h>
#include <tfservo/apps/RunRecord.h>
#include <tfservo/apps/WorkerPool.h>

namespace tfservo::apps
{
/// Runs the plan with the local executor, then writes campaign.csv and
/// report.md. A SIGINT/SIGTERM stops the campaign (result.interrupted):
/// running runs end as interrupted, the tables are still written.
CampaignResult runCampaign(const CampaignPlan& plan, const CampaignOptions& options);

}  // namespace tfservo::apps
