#pragma once
/// The reports of a campaign, from its plan, its records and the run
/// folders: campaign.csv (one row per run) and report.md (the runs, the
/// joint positions in the layout of the paper's Tables 1 and 2, then the
/// runs against the published results of the plan's [reference.RUN]
/// sections). Whichever executor ran the campaign, the reports are the same.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>

#include <string>
#include <vector>

namespace tfservo::campaign
{
// Until the report rewrite lands: CampaignReport.cpp names the joints of the
// paper's published results, the gantry's, as core named them.
using robot::kGantryUnits;
inline constexpr int kJoints = robot::kGantryJoints;

/// Writes out_dir/campaign.csv, out_dir/report.md and out_dir/report.html
/// (HtmlReport.h), each through a temporary file and a rename. A result
/// whose wall time is NaN is a campaign's records read back (--report-only).
void writeCampaignReports(const CampaignPlan& plan, const CampaignResult& result, const std::string& out_dir);

/// The overrides that distinguish a run, as the reports show them: all but
/// its experiment.name (its own name is its folder).
std::vector<std::string> visibleOverrides(const PlannedRun& run);

/// The groups' names in the figures and report.html's runs table: each
/// label (CampaignStatistics' groups) without its section kind, without the
/// keys every group of its section shares, then without the start of the
/// section names that all share.
std::vector<std::string> groupNames(const std::vector<std::string>& labels);

}  // namespace tfservo::campaign
