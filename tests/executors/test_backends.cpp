/// The executors behind one interface: the registry that --backend chooses
/// from, the workers backend against the local one, and a second cluster
/// engine written for the tests (local_array_engine.cpp: its submitter
/// alone) that goes through the same cluster core as Slurm and gives the
/// local backend's tables, a cancelled task's runs resumed alone.

#include <tfservo/config/ConfigError.h>
#include <tfservo/executors/ClusterExecutor.h>
#include <tfservo/executors/Executor.h>
#include <tfservo/executors/SlurmExecutor.h>
#include <tfservo/experiment/Program.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>

#include "campaign_runner.h"

using namespace tfservo;
using test::campaignFile;
using test::fs::path;

using test::lines;
using test::pairedBody;
using test::results;

namespace
{
/// A command's exit code and its stdout and stderr, from an argument vector.
experiment::ProgramResult run(const std::vector<std::string>& argv) { return experiment::runProgram(argv); }

std::vector<std::string> campaignCommand(const path& file, const path& out, std::vector<std::string> extra)
{
	std::vector<std::string> argv = {TFSERVO_CAMPAIGN_EXE, file.string(), "--out", out.string(), "--quiet"};
	argv.insert(argv.end(), extra.begin(), extra.end());
	return argv;
}

std::vector<std::string> localArray(const path& file, const path& out, std::vector<std::string> extra)
{
	auto argv = campaignCommand(file, out, {"--backend", "local-array"});
	argv.front() = TFSERVO_LOCAL_ARRAY_EXE;
	argv.insert(argv.end(), extra.begin(), extra.end());
	return argv;
}

std::string expectedMessage(const std::function<void()>& make)
{
	try
	{
		make();
	}
	catch (const config::ConfigError& e)
	{
		return e.what();
	}
	return "accepted";
}

nlohmann::json planJson(const path& out, const std::string& backend)
{
	return nlohmann::json::parse(test::readFile(out / backend / "plan.json"));
}
}  // namespace

TEST(Backends, TheRegistryNamesEachBackendAndItsOptions)
{
	EXPECT_EQ(executors::executorNames(), "local|workers|slurm");
	for (const auto& entry : executors::executorRegistry())
		EXPECT_EQ(executors::makeExecutor(entry.name)->name(), entry.name);
	EXPECT_EQ(
		expectedMessage([] { executors::makeExecutor("pbs"); }),
		"--backend: 'pbs': expected one of local|workers|slurm");
	// An option of another backend names the backends that take it.
	EXPECT_EQ(
		expectedMessage([] {
			executors::makeExecutor("local", {{"wait", {"true"}}});
		}),
		"--wait: expected with --backend slurm only (here --backend local)");
	EXPECT_EQ(
		expectedMessage([] {
			executors::makeExecutor("workers", {{"slurm-partition", {"short"}}});
		}),
		"--slurm-partition: expected with --backend slurm only (here --backend workers)");
	EXPECT_EQ(
		expectedMessage([] {
			executors::makeExecutor("slurm", {{"slurm-array-size", {"0"}}});
		}),
		"--slurm-array-size: '0': expected a number of tasks >= 1");
	EXPECT_EQ(
		expectedMessage([] {
			executors::makeExecutor("slurm", {{"wait", {"yes"}}});
		}),
		"--wait: 'yes': expected a switch: true or false");
	EXPECT_EQ(
		expectedMessage([] {
			executors::makeExecutor("slurm", {{"slurm-partition", {"a", "b"}}});
		}),
		"--slurm-partition: 'a b': expected one P, given once");
	// A second registration of a name is a programming error.
	EXPECT_THROW(executors::registerExecutor(executors::slurmExecutorEntry()), std::logic_error);
}

TEST(Backends, WorkersRunASummaryCampaignAsLocalDoesAndRefuseRunFolders)
{
	const path summary = campaignFile("workers_summary", pairedBody("summary"));
	const path local = test::scratch("out_workers_local"), workers = test::scratch("out_workers");
	ASSERT_EQ(run(campaignCommand(summary, local, {"-j", "2"})).exit_code, 0);
	const auto r = run(campaignCommand(summary, workers, {"-j", "2", "--backend", "workers"}));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_EQ(results(workers / "campaign.csv"), results(local / "campaign.csv"));
	EXPECT_EQ(lines(workers / "runs.jsonl").size(), 8u);

	// Run folders are not the workers': refused before anything is written.
	const path full = campaignFile("workers_full", pairedBody("full"));
	const path refused = test::scratch("out_workers_refused");
	const auto no = run(campaignCommand(full, refused, {"--backend", "workers"}));
	EXPECT_EQ(no.exit_code, 2);
	EXPECT_EQ(std::count(no.output.begin(), no.output.end(), '\n'), 1) << no.output;
	EXPECT_NE(
		no.output.find("tfservo-campaign: --backend: 'workers': expected a campaign with run_outputs = summary"),
		std::string::npos)
		<< no.output;
	EXPECT_FALSE(test::fs::exists(refused));

	// A backend's option with another backend: exit 2, nothing written.
	const auto other = run(campaignCommand(summary, refused, {"--slurm-partition", "short"}));
	EXPECT_EQ(other.exit_code, 2);
	EXPECT_NE(
		other.output.find("tfservo-campaign: --slurm-partition: expected with --backend slurm only (here --backend "
						  "local)"),
		std::string::npos)
		<< other.output;
	EXPECT_FALSE(test::fs::exists(refused));
}

TEST(Backends, ASecondClusterEngineGivesTheLocalTables)
{
	for (const std::string outputs : {"summary", "full"})
	{
		SCOPED_TRACE(outputs);
		const path file = campaignFile("array_" + outputs, pairedBody(outputs));
		const path local = test::scratch("out_array_local_" + outputs), out = test::scratch("out_array_" + outputs);
		ASSERT_EQ(run(campaignCommand(file, local, {"-j", "2"})).exit_code, 0);
		const auto r = run(localArray(file, out, {"--local-array-array-size", "3", "--wait"}));
		ASSERT_EQ(r.exit_code, 0) << r.output;
		EXPECT_EQ(results(out / "campaign.csv"), results(local / "campaign.csv"));
		// Through the core: its record, one log per task, and each task's
		// slice (task t of 3: the runs k with k % 3 == t).
		const auto plan = planJson(out, "local-array");
		EXPECT_EQ(plan["todo"].size(), 8u);
		EXPECT_EQ(plan["array_size"], 3);
		const std::string job = plan["array_job"];
		for (int t = 0; t < 3; ++t)
		{
			const std::string log =
				test::readFile(out / "local-array" / "logs" / ("task-" + job + "_" + std::to_string(t) + ".log"));
			const std::string runs = t < 2 ? "3 runs" : "2 runs";
			EXPECT_NE(
				log.find("submission 1, task " + std::to_string(t) + " of 3 (local array job " + job),
				std::string::npos)
				<< log;
			EXPECT_NE(log.find("): " + runs + ", 2 at a time"), std::string::npos) << log;
		}
		if (outputs == "summary")
		{
			const auto merged = lines(out / "runs.jsonl");
			ASSERT_EQ(merged.size(), 8u);
			EXPECT_EQ(
				test::fs::directory_iterator(out / "local-array" / "runs")->path().filename().string().rfind(job, 0),
				0u);
		}
		// --report-only reads the same records again.
		ASSERT_EQ(run({TFSERVO_LOCAL_ARRAY_EXE, "--report-only", out.string()}).exit_code, 0);
		EXPECT_EQ(results(out / "campaign.csv"), results(local / "campaign.csv"));
	}
}

TEST(Backends, ACancelledTasksRunsAreResumedAloneThroughTheCore)
{
	const path file = campaignFile("array_cancelled", pairedBody("summary"));
	const path local = test::scratch("out_cancelled_local"), out = test::scratch("out_cancelled");
	ASSERT_EQ(run(campaignCommand(file, local, {"-j", "2"})).exit_code, 0);
	// Task 1 of 3 (runs 1, 4, 7) does not run: the collect job's code is 1.
	const auto first =
		run(localArray(file, out, {"--local-array-array-size", "3", "--local-array-skip-task", "1", "--wait"}));
	EXPECT_EQ(first.exit_code, 1) << first.output;
	std::map<std::string, int> counts;
	for (const auto& [name, cells] : results(out / "campaign.csv")) ++counts[cells.at(3)];
	EXPECT_EQ(counts["not_run"], 3);
	const std::string collect = test::readFile(
		out / "local-array" / "logs" /
		("collect-" + planJson(out, "local-array")["array_job"].get<std::string>() + "c.log"));
	EXPECT_NE(collect.find("3 runs not run or interrupted"), std::string::npos) << collect;
	EXPECT_NE(collect.find("--backend local-array --resume` submits them"), std::string::npos) << collect;

	const auto resumed = run(localArray(file, out, {"--resume", "--wait"}));
	ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
	const auto plan = planJson(out, "local-array");
	EXPECT_EQ(plan["submission"], 2);
	EXPECT_EQ(plan["todo"], nlohmann::json::array({1, 4, 7}));
	EXPECT_EQ(plan["array_size"], 1);
	EXPECT_EQ(results(out / "campaign.csv"), results(local / "campaign.csv"));
	EXPECT_EQ(lines(out / "runs.jsonl").size(), 8u);
}
