#pragma once
/// The reports of a campaign, from its plan, its records and the run
/// folders: campaign.csv (one row per run), the figures (CampaignFigures.h),
/// report.md and report.html (the one report of Report.h in its two
/// renderings, ReportFormats.h). Whichever executor ran the campaign, the
/// reports are the same.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>

#include <string>

namespace tfservo::campaign
{
/// Writes out_dir/campaign.csv, out_dir/plots/, out_dir/report.md and
/// out_dir/report.html, each file through a temporary file and a rename. A
/// result whose wall time is NaN is a campaign's records read back
/// (--report-only).
void writeCampaignReports(const CampaignPlan& plan, const CampaignResult& result, const std::string& out_dir);

}  // namespace tfservo::campaign
