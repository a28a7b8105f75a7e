#include "tfservo/executors/Campaign.h"

#include <tfservo/campaign/CampaignReport.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/executors/LocalExecutor.h>
#include <tfservo/executors/WorkerPool.h>
#include <tfservo/experiment/SignalStop.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>

namespace tfservo::executors
{
void startCampaignFolder(const campaign::CampaignPlan& plan, const CampaignOptions& options)
{
	namespace fs = std::filesystem;
	const campaign::RunStore store(options.out_dir);
	const auto recorded = options.resume ? store.readPlanRecord() : std::nullopt;
	if (recorded)
	{
		const auto changes = campaign::planChanges(*recorded, plan);
		if (!changes.empty() && !options.resume_changed)
		{
			std::string list;
			for (std::size_t k = 0; k < changes.size() && k < 10; ++k) list += (k ? "; " : "") + changes[k];
			if (changes.size() > 10) list += "; " + std::to_string(changes.size() - 10) + " more";
			throw config::ConfigError(
				"--resume", "", "", store.planRecordFile().string(),
				"the plan this folder was started with, but " + list +
					" (--resume-changed redoes the changed runs and drops the others)");
		}
		// The folders of runs no longer planned, by the names recorded.
		std::set<std::string> planned;
		for (const auto& run : plan.runs) planned.insert(run.name);
		if (const auto runs = recorded->find("runs"); runs != recorded->end() && runs->is_object())
			for (const auto& [name, hash] : runs->items())
				if (!planned.count(name) && experiment::isValidName(name) &&
					fs::is_regular_file(store.dir() / name / "summary.json"))
					fs::remove_all(store.dir() / name);
	}
	fs::create_directories(store.dir());
	store.writePlanRecord(plan);
}

campaign::CampaignResult runCampaign(const campaign::CampaignPlan& plan, const CampaignOptions& options)
{
	startCampaignFolder(plan, options);
	const experiment::SignalStop stop;
	campaign::CampaignResult result = plan.run_outputs == campaign::RunOutputs::Summary
										  ? runLocalSummary(plan, options, stop)
										  : runLocal(plan, options, stop);
	campaign::writeCampaignReports(plan, result, options.out_dir);
	// A signal while the tables are written stops nothing more, but the
	// campaign was still interrupted.
	result.interrupted = stop.requested();
	return result;
}

}  // namespace tfservo::executors
