#include <tfservo/apps/CampaignApp.h>
#include <tfservo/apps/OutputFolder.h>
#include <tfservo/apps/cli.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/config/paths.h>

#include <filesystem>
#include <thread>

namespace tfservo::apps
{
CampaignApp::CampaignApp() : mrpt::system::COutputLogger("tfservo-campaign") {}

void CampaignApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd(
		"Run a campaign of tfservo experiments (listed files, sweeps, random "
		"starts) in parallel; writes one folder per run, campaign.csv and "
		"report.md with the paper's tables.",
		' ', version());
	TCLAP::UnlabeledValueArg<std::string> ini(
		"campaign", "campaign INI file (a relative path not found here is looked up in the shipped ini/ folder, e.g. campaigns/paper.ini)", true, "", "CAMPAIGN.ini", cmd);
	TCLAP::ValueArg<std::string> out(
		"o", "out", "output folder (default ./out/<campaign name>)", false, "", "DIR", cmd);
	TCLAP::ValueArg<int> jobs(
		"j", "jobs", "runs at a time (default: the number of cores)", false,
		static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), "N", cmd);
	TCLAP::SwitchArg resume(
		"r", "resume",
		"skip the runs already complete for the same effective configuration", cmd);
	TCLAP::SwitchArg quiet("q", "quiet", "no progress output", cmd);
	parseCommandLine(cmd, argc, argv);

	if (jobs.getValue() < 1)
		throw config::ConfigError(
			"-j", "", "", std::to_string(jobs.getValue()), "a number of runs >= 1");
	plan_ = CampaignPlan::load(config::resolveIniFile(ini.getValue()).string());
	options_.out_dir = out.isSet() ? out.getValue()
								   : (std::filesystem::path("out") / plan_->name).string();
	checkOutputFolder(options_.out_dir, "--out");
	options_.jobs = jobs.getValue();
	options_.resume = resume.getValue();
	options_.quiet = quiet.getValue();
	if (quiet.getValue()) setMinLoggingLevel(mrpt::system::LVL_ERROR);
}

int CampaignApp::run()
{
	logFmt(
		mrpt::system::LVL_INFO, "%s: %zu runs, %d at a time, into %s/",
		plan_->name.c_str(), plan_->runs.size(), options_.jobs, options_.out_dir.c_str());
	const CampaignResult result = runCampaign(*plan_, options_);
	std::string summary;
	for (const auto& [status, n] : byName(countStatuses(result.records)))
		summary += " " + status + " " + std::to_string(n);
	logFmt(
		mrpt::system::LVL_INFO, "done:%s; tables in %s/campaign.csv and %s/report.md",
		summary.c_str(), options_.out_dir.c_str(), options_.out_dir.c_str());
	return result.interrupted ? 130 : 0;
}

}  // namespace tfservo::apps
