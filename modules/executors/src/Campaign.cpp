#include "tfservo/executors/Campaign.h"

#include <tfservo/campaign/CampaignReport.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/experiment/SignalStop.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

#include "posix.h"

namespace tfservo::executors
{
namespace
{
/// The first changes planChanges found, as a phrase.
std::string changeList(const std::vector<std::string>& changes)
{
	std::string list;
	for (std::size_t k = 0; k < changes.size() && k < 10; ++k) list += (k ? "; " : "") + changes[k];
	if (changes.size() > 10) list += "; " + std::to_string(changes.size() - 10) + " more";
	return list;
}
}  // namespace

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
			throw config::ConfigError(
				"--resume", "", "", store.planRecordFile().string(),
				"the plan this folder was started with, but " + changeList(changes) +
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

std::vector<std::optional<campaign::RunSummary>> keptRecords(
	const campaign::CampaignPlan& plan, const CampaignOptions& options)
{
	std::vector<std::optional<campaign::RunSummary>> kept(plan.runs.size());
	if (!options.resume) return kept;
	const campaign::RunStore store(options.out_dir, warnOfRecord);
	if (plan.run_outputs == campaign::RunOutputs::Summary)
	{
		kept = store.loggedRecords(plan);
		for (auto& r : kept)
			if (r && !isFinal(r->status)) r.reset();
		return kept;
	}
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
		if (plan.runs[i].config) kept[i] = store.completedRecord(plan.runs[i]);
	return kept;
}

std::vector<std::size_t> resumeRecords(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, Progress& progress,
	std::vector<campaign::RunSummary>& records)
{
	records.assign(plan.runs.size(), {});
	const auto kept = keptRecords(plan, options);
	std::vector<std::size_t> todo;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		records[i].name = plan.runs[i].name;
		if (!kept[i])
		{
			todo.push_back(i);
			continue;
		}
		records[i] = *kept[i];
		progress.finished(plan.runs[i].name, records[i], true);
	}
	return todo;
}

ExecutorOutcome runCampaign(
	Executor& executor, const campaign::CampaignPlan& plan, const CampaignOptions& options,
	const experiment::SignalStop& stop, mrpt::system::COutputLogger& log, const std::string& lock_option)
{
	executor.check(plan);
	std::optional<experiment::OutputLock> lock;
	if (executor.writesAlone()) lock.emplace(options.out_dir, lock_option);
	startCampaignFolder(plan, options);
	ExecutorOutcome outcome = executor.run(plan, options, stop, log);
	if (outcome.result)
	{
		campaign::writeCampaignReports(plan, *outcome.result, options.out_dir);
		// A signal while the tables are written stops nothing more, but the
		// campaign was still interrupted.
		outcome.result->interrupted = stop.requested();
		outcome.exit_code = outcome.result->interrupted ? 130 : 0;
	}
	return outcome;
}

campaign::CampaignResult runCampaign(const campaign::CampaignPlan& plan, const CampaignOptions& options)
{
	const experiment::SignalStop stop;
	return runCampaign(plan, options, stop);
}

campaign::CampaignResult runCampaign(
	const campaign::CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop)
{
	mrpt::system::COutputLogger log("tfservo-campaign");
	return *runCampaign(*makeExecutor("local"), plan, options, stop, log).result;
}

FolderReports writeFolderReports(const std::string& out_dir, mrpt::system::COutputLogger& log)
{
	namespace fs = std::filesystem;
	const campaign::RunStore store(fs::absolute(out_dir));
	const auto recorded = store.readPlanRecord();
	if (!recorded)
		throw config::ConfigError(
			"--report-only", "", "", out_dir,
			"a campaign folder: one that holds the .tfservo-plan.json tfservo-campaign writes when a campaign starts");
	const std::string record_file = store.planRecordFile().string();
	const auto file = recorded->find("file");
	const auto overrides = recorded->find("overrides");
	if (file == recorded->end() || !file->is_string() || overrides == recorded->end() || !overrides->is_array())
		throw config::ConfigError(record_file, "", "file", "", "the plan record tfservo-campaign writes");
	const std::string campaign_file = campaign::pathFromJson(file->get<std::string>());
	if (!fs::is_regular_file(campaign_file))
		throw config::ConfigError(
			record_file, "", "file", campaign_file, "the campaign file this folder was started with (not found)");
	std::vector<std::string> sets;
	for (const auto& o : *overrides)
		if (o.is_string()) sets.push_back(o.get<std::string>());
	const auto started = std::chrono::steady_clock::now();
	FolderReports written{campaign::CampaignPlan::load(campaign_file, sets), {}};
	const campaign::CampaignPlan& plan = written.plan;
	const auto planned = std::chrono::steady_clock::now();
	if (const auto changes = campaign::planChanges(*recorded, plan); !changes.empty())
		throw config::ConfigError(
			record_file, "", "", campaign_file,
			"the plan this folder was started with, but " + changeList(changes) +
				" (its records are not the runs planned now: run the campaign again with --resume-changed)");
	campaign::CampaignResult& result = written.result;
	result.records = store.records(plan);
	result.wall_time_s = std::nan("");
	const auto read = std::chrono::steady_clock::now();
	campaign::writeCampaignReports(plan, result, store.dir().string());
	const auto seconds = [](auto from, auto to) { return std::chrono::duration<double>(to - from).count(); };
	log.logFmt(
		mrpt::system::LVL_INFO,
		"%s: planned in %.2f s, %zu records read and checked in %.2f s, reports written in %.2f s:%s; %s/report.html",
		plan.name.c_str(), seconds(started, planned), result.records.size(), seconds(planned, read),
		seconds(read, std::chrono::steady_clock::now()),
		campaign::countsText(campaign::countStatuses(result.records)).c_str(), store.dir().string().c_str());
	return written;
}

}  // namespace tfservo::executors
