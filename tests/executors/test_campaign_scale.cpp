/// Campaigns at scale, as a user runs them: a [random.NAME] with swept keys
/// gives every grid point the same starts, each run's configuration the one
/// a whole load gives; summary-only runs (workers, runs.jsonl, no folder)
/// record exactly what the fork-per-run executor's summary.json files say;
/// --resume reuses the lines of runs.jsonl and redoes a torn last line; a
/// campaign killed with SIGKILL resumes with every run once; a crash of a
/// worker or of a run's process is that run's error and the rest goes on;
/// SIGTERM stops the workers; the Slurm slices, run by hand here, and
/// --collect give the local tables (tests/cluster runs them under Slurm).

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/executors/SlurmExecutor.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "campaign_runner.h"

using namespace tfservo;
using test::campaignFile;
using test::quote;
using test::runCampaignCommand;
using test::fs::path;

using test::base;
using test::lines;
using test::pairedBody;
using test::results;

TEST(CampaignScale, PairedStartsAreTheSameAtEveryGridPoint)
{
	const path file = campaignFile(
		"paired", "[random.m]\nbase = " + base("table1_thresholds") +
					  "\ncount = 5\nseed = 2\nset = [features.source=projection]\n"
					  "controller.secondary = none thresholds\ncontroller.rho = 0.1 0.7\n");
	const auto plan = campaign::CampaignPlan::load(file.string());
	ASSERT_EQ(plan.runs.size(), 20u);
	// The plain section of the same seed draws the same starts.
	const path plain = campaignFile(
		"plain", "[random.m]\nbase = " + base("table1_thresholds") +
					 "\ncount = 5\nseed = 2\nset = [features.source=projection]\n");
	const auto reference = campaign::CampaignPlan::load(plain.string());
	std::set<std::string> points;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const auto& run = plan.runs[i];
		const auto& ref = reference.runs[static_cast<std::size_t>(run.start)];
		EXPECT_EQ(run.start, static_cast<int>(i % 5));
		EXPECT_EQ(run.overrides[run.overrides.size() - 2], ref.overrides[ref.overrides.size() - 2]) << run.name;
		EXPECT_EQ(run.groupLabel(), "random.m " + run.point);
		points.insert(run.point);
		// Each configuration, and each error, is a whole load's.
		try
		{
			const auto whole = experiment::ExperimentConfig::load(run.ini, run.overrides);
			ASSERT_TRUE(run.config) << run.name << ": " << run.config_error;
			EXPECT_EQ(run.config->effectiveIni(), whole.effectiveIni()) << run.name;
			// The plan's hash, of the sections written again, is the whole text's.
			EXPECT_EQ(campaign::runConfigHash(run), campaign::configHash(whole.effectiveIni())) << run.name;
		}
		catch (const config::ConfigError& e)
		{
			EXPECT_FALSE(run.config) << run.name;
			EXPECT_EQ(run.config_error, e.what());
			EXPECT_NE(run.config_error.find("rho = '0.7'"), std::string::npos) << run.config_error;
		}
	}
	EXPECT_EQ(plan.runs[0].name, "m-001-001");
	EXPECT_EQ(plan.runs[19].name, "m-004-005");
	EXPECT_EQ(points.size(), 4u);
	EXPECT_TRUE(points.count("controller.rho=0.1 controller.secondary=thresholds")) << *points.begin();
}

TEST(CampaignScale, StartsThatDrawTheTargetArePlannedAsAWholeLoad)
{
	// A start in view draws the target's pose too: a third override of its own.
	const path file = campaignFile(
		"inview", "[random.m]\nbase = " + std::string(TFSERVO_SOURCE_DIR) +
					  "/ini/strategies/corners_classic_thresholds.ini" +
					  "\ncount = 4\nseed = 3\nstarts = near_limits\ntarget_in_view_margin_px = 40\n"
					  "set = [features.source=projection]\ncontroller.secondary = none thresholds\n");
	const auto plan = campaign::CampaignPlan::load(file.string());
	ASSERT_EQ(plan.runs.size(), 8u);
	std::set<std::string> poses;
	for (const auto& run : plan.runs)
	{
		ASSERT_TRUE(run.config) << run.name << ": " << run.config_error;
		ASSERT_GE(run.overrides.size(), 3u);
		EXPECT_EQ(run.overrides.end()[-2].rfind("target.pose=", 0), 0u) << run.name;
		poses.insert(run.overrides.end()[-2]);
		const auto whole = experiment::ExperimentConfig::load(run.ini, run.overrides);
		EXPECT_EQ(run.config->effectiveIni(), whole.effectiveIni()) << run.name;
		EXPECT_EQ(campaign::runConfigHash(run), campaign::configHash(whole.effectiveIni())) << run.name;
	}
	EXPECT_EQ(poses.size(), 4u) << "a pose per start, the same for both methods";
}

TEST(CampaignScale, SetOverridesTheCampaignFile)
{
	const path file = campaignFile("set", pairedBody("full"));
	const auto plan = campaign::CampaignPlan::load(file.string(), {"random.m.count=2", "campaign.run_outputs=summary"});
	EXPECT_EQ(plan.runs.size(), 4u);
	EXPECT_EQ(plan.run_outputs, campaign::RunOutputs::Summary);
	// random.* sets the key in every [random.NAME] section.
	const path two = campaignFile(
		"set_all", pairedBody("summary") + "[random.n]\nbase = " + test::paperIni("table1_thresholds") +
					   "\ncount = 3\nset = [features.source=projection]\n");
	EXPECT_EQ(campaign::CampaignPlan::load(two.string()).runs.size(), 11u);
	EXPECT_EQ(campaign::CampaignPlan::load(two.string(), {"random.*.count=2"}).runs.size(), 6u);
	for (const auto& [set, expected] : std::vector<std::pair<std::string, std::string>>{
			 {"nosuch.count=2", "--set: 'nosuch.count=2': expected SECTION.KEY=VALUE with SECTION one of the sections"},
			 {"campaign.run_outputs=fast", "[campaign] run_outputs = 'fast': expected one of full | summary"},
			 {"random.m.cont=2", "did you mean 'count'"}})
	{
		const auto r = runCampaignCommand(file, test::scratch("out_set"), "--set " + set);
		EXPECT_EQ(r.exit_code, 2) << set;
		EXPECT_NE(r.err.find(expected), std::string::npos) << set << "\n" << r.err;
	}
}

TEST(CampaignScale, SummaryRunsRecordWhatFullRunsDo)
{
	const path full = test::scratch("out_full8"), summary = test::scratch("out_summary8");
	ASSERT_EQ(runCampaignCommand(campaignFile("full8", pairedBody("full")), full, "-j 2 --quiet").exit_code, 0);
	// --out relative to the working folder, as typed by hand (before, the
	// campaign's figures failed: gnuplot's log was that path from plots/).
	const auto r = test::shell(
		"cd " + quote(summary.parent_path().string()) + " && " + TFSERVO_CAMPAIGN_EXE + " " +
		quote(campaignFile("summary8", pairedBody("summary")).string()) + " --out " +
		quote(summary.filename().string()) + " -j 2");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(results(summary / "campaign.csv"), results(full / "campaign.csv"));
	// No folder per run: the tables, the log, the figures, the folder's
	// lock file (one writer at a time) and its plan record only.
	std::set<std::string> entries;
	for (const auto& e : test::fs::directory_iterator(summary)) entries.insert(e.path().filename());
	EXPECT_EQ(
		entries,
		(std::set<std::string>{
			".tfservo-plan.json", ".tfservo.lock", "campaign.csv", "plots", "report.html", "report.md", "runs.jsonl"}));
	const auto log = lines(summary / "runs.jsonl");
	ASSERT_EQ(log.size(), 8u);
	for (const auto& line : log)
	{
		const auto j = nlohmann::json::parse(line);
		const std::string name = j["name"];
		const auto s = nlohmann::json::parse(test::readFile(full / name / "summary.json"));
		for (const char* key : {"status", "frames", "final_err_px", "min_limit_margin", "joints_at_limit", "q_init"})
			EXPECT_EQ(j[key], s[key]) << name << " " << key;
		EXPECT_EQ(j["group"].get<std::string>().rfind("random.m controller.secondary=", 0), 0u);
		EXPECT_FALSE(j.contains("task_scale_min"));	 // soft limits: no task scale
		EXPECT_EQ(j["error"], "");
		EXPECT_EQ(j["config"].get<std::string>().size(), 16u);
	}
	const std::string report = test::readFile(summary / "report.md");
	EXPECT_NE(report.find("| random.m controller.secondary=none | 4 | 4 |"), std::string::npos) << report;
	EXPECT_NE(report.find("## Paired comparisons"), std::string::npos);
	EXPECT_EQ(report.find("## Runs"), std::string::npos) << "summary-only: the runs are campaign.csv's rows";
	for (const char* figure : {"success_rate", "frames_ecdf", "limit_margin"})
	{
		EXPECT_GT(test::fs::file_size(summary / "plots" / (std::string(figure) + ".png")), 1000u) << figure;
		EXPECT_TRUE(test::fs::exists(summary / "plots" / (std::string(figure) + ".svg"))) << figure;
	}
}

TEST(CampaignScale, ANumericGridKeyGetsASuccessFigureAgainstItsLevels)
{
	// Latency swept in two sections: one figure against it, a curve per
	// method (the sections' shared "lag" dropped from the legend), each
	// point the rate counted by hand from runs.jsonl.
	const std::string common = "\ncount = 6\nseed = 3\nset = [features.source=projection]\n";
	const path file = campaignFile(
		"sweep_figure", "run_outputs = summary\n\n[random.lag]\nbase = " + base("table1_thresholds") + common +
							"controller.secondary = none thresholds\nexperiment.latency_frames = 0 2 4\n" +
							"\n[random.lag_sns]\nbase = " + base("table1_thresholds") + common +
							"controller.limits = sns\nexperiment.latency_frames = 0 2 4\n");
	const path out = test::scratch("out_sweep_figure");
	ASSERT_EQ(runCampaignCommand(file, out, "-j 2 --quiet").exit_code, 0);
	std::map<std::string, std::pair<int, int>> solved;	// group: solved, finished
	for (const auto& line : lines(out / "runs.jsonl"))
	{
		const auto j = nlohmann::json::parse(line);
		auto& [ok, n] = solved[j["group"].get<std::string>()];
		++n;
		ok += j["status"] == "converged" && j["min_limit_margin"].get<double>() > 0;
	}
	ASSERT_EQ(solved.size(), 9u);
	const std::string script = test::readFile(out / "plots" / "figures.gp");
	EXPECT_GT(test::fs::file_size(out / "plots" / "success_vs_experiment_latency_frames.png"), 1000u);
	EXPECT_TRUE(test::fs::exists(out / "plots" / "frames_ecdf_experiment_latency_frames.png"));
	for (const char* title : {"'secondary=none'", "'secondary=thresholds'", "'sns limits=sns'"})
		EXPECT_NE(script.find("title " + std::string(title)), std::string::npos) << title << "\n" << script;
	// The groups' figure: each group by its short name (the sections' shared
	// "lag" dropped, and lag_sns's one limits value) as the label of its
	// tic, the axis zoomed to the intervals it shows.
	const auto rate_at = script.find("$rate << EOD\n");
	ASSERT_NE(rate_at, std::string::npos);
	std::istringstream rate_rows(script.substr(rate_at + 13, script.find("EOD", rate_at + 13) - rate_at - 13));
	double lowest = 1, highest = 0;
	for (std::string row; std::getline(rate_rows, row);)
	{
		std::istringstream cells(row);
		int k;
		double rate, low, high;
		cells >> k >> rate >> low >> high;
		lowest = std::min(lowest, low);
		highest = std::max(highest, high);
	}
	const auto title_at = script.find("set title 'Success rate per group");
	ASSERT_NE(title_at, std::string::npos);
	const auto tics_at = script.find("set ytics scale 0 (", title_at);
	ASSERT_NE(tics_at, std::string::npos);
	const std::string tics = script.substr(tics_at, script.find('\n', tics_at) - tics_at);
	std::vector<std::string> names;
	static const std::regex tic("('[^']*') ([0-9]+)");
	for (std::sregex_iterator m(tics.begin(), tics.end(), tic), end; m != end; ++m)
	{
		EXPECT_EQ((*m)[2].str(), std::to_string(names.size()));
		names.push_back((*m)[1].str());
	}
	ASSERT_EQ(names.size(), 9u);
	EXPECT_EQ(names[0], "'secondary=none experiment.latency_frames=0'");
	EXPECT_EQ(names[8], "'sns experiment.latency_frames=4'");
	double x_low, x_high;
	ASSERT_EQ(
		std::sscanf(script.c_str() + script.find("set xrange [", title_at), "set xrange [%lf:%lf]", &x_low, &x_high),
		2);
	EXPECT_LE(x_low, lowest);
	EXPECT_GE(x_high, highest);
	EXPECT_LE(x_high - x_low, 1.1 * (highest - lowest) + 0.02 + 1e-12);
	// One row per group, its name on the axis (no name cut: a margin for the longest).
	EXPECT_NE(script.find("set yrange [9 - 0.5:-0.5]", title_at), std::string::npos);
	std::size_t longest = 0;
	for (const auto& name : names) longest = std::max(longest, name.size() - 2);  // without the quotes
	EXPECT_NE(script.find("set lmargin " + std::to_string(longest + 2) + "\n", title_at), std::string::npos);
	const std::vector<std::string> methods = {
		"random.lag controller.secondary=none", "random.lag controller.secondary=thresholds",
		"random.lag_sns controller.limits=sns"};
	for (std::size_t m = 0; m < methods.size(); ++m)
	{
		// The method's block: one row per level, x then the rate.
		const std::string head = "$experiment_latency_frames_" + std::to_string(m) + " << EOD\n";
		const auto at = script.find(head);
		ASSERT_NE(at, std::string::npos) << head;
		std::istringstream rows(script.substr(at + head.size()));
		for (const int d : {0, 2, 4})
		{
			double x, rate;
			rows >> x >> rate;
			rows.ignore(1000, '\n');
			const std::string label = methods[m] + " experiment.latency_frames=" + std::to_string(d);
			ASSERT_TRUE(solved.count(label)) << label;
			EXPECT_EQ(x, d);
			EXPECT_DOUBLE_EQ(rate, static_cast<double>(solved[label].first) / solved[label].second) << label;
		}
	}
}

TEST(CampaignScale, EveryShippedCampaignPlansAndPairsItsMethods)
{
	// Two starts a section: every shipped file plans without an error and
	// without a warning (a key set where it has no effect); in the
	// robustness files, whose sections differ by their grids alone, every
	// section on a base draws the same starts.
	for (const auto& entry : test::fs::directory_iterator(path(TFSERVO_SOURCE_DIR) / "ini" / "campaigns"))
	{
		const bool random = test::readFile(entry.path()).find("\n[random.") != std::string::npos;
		const auto plan = campaign::CampaignPlan::load(
			entry.path().string(), random ? std::vector<std::string>{"random.*.count=2"} : std::vector<std::string>{});
		for (const auto& [warning, runs] : plan.warnings)
			ADD_FAILURE() << entry.path() << ": " << warning << " (" << runs << " runs)";
		const bool paired = entry.path().filename().string().rfind("robustness", 0) == 0;
		std::map<std::string, std::set<std::string>> starts;  // base: its q_init overrides
		for (const auto& run : plan.runs)
		{
			EXPECT_TRUE(run.config.has_value()) << entry.path() << " " << run.name << ": " << run.config_error;
			if (!paired || run.start < 0) continue;
			for (const auto& o : run.overrides)
				if (o.rfind("robot.q_init=", 0) == 0) starts[run.ini + " " + std::to_string(run.start)].insert(o);
		}
		for (const auto& [start, q] : starts) EXPECT_EQ(q.size(), 1u) << entry.path() << " " << start;
		if (paired)
		{
			EXPECT_FALSE(starts.empty()) << entry.path();
		}
	}
}

TEST(CampaignScale, ResumeKeepsTheLinesAndRedoesATornOne)
{
	const path file = campaignFile("torn", pairedBody("summary"));
	const path out = test::scratch("out_torn");
	ASSERT_EQ(runCampaignCommand(file, out, "-j 2 --quiet").exit_code, 0);
	const auto before = results(out / "campaign.csv");
	const auto log = lines(out / "runs.jsonl");
	ASSERT_EQ(log.size(), 8u);
	{
		std::ofstream cut(out / "runs.jsonl", std::ios::trunc);
		for (int i = 0; i < 5; ++i) cut << log[i] << "\n";
		cut << log[5].substr(0, log[5].size() / 2);	 // a kill in the middle of a line
	}
	const auto r = runCampaignCommand(file, out, "-j 2 --resume");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_NE(r.err.find("reused 5"), std::string::npos) << r.err;
	EXPECT_EQ(results(out / "campaign.csv"), before);
	const auto after = lines(out / "runs.jsonl");
	ASSERT_EQ(after.size(), 8u);
	for (int i = 0; i < 5; ++i) EXPECT_EQ(after[i], log[i]) << "line " << i << " was rewritten";
	for (const auto& line : after) EXPECT_TRUE(nlohmann::json::parse(line, nullptr, false).is_object()) << line;
	// A changed configuration is no record of a run: all done again, each
	// once, when asked for (CampaignResume tests the refusal).
	const auto changed = runCampaignCommand(
		campaignFile("torn", pairedBody("summary", "features.source=projection controller.lambda=0.4")), out,
		"--resume-changed --quiet");
	ASSERT_EQ(changed.exit_code, 0);
	EXPECT_EQ(lines(out / "runs.jsonl").size(), 8u);
}

TEST(CampaignScale, KilledCampaignResumesWithEveryRunOnce)
{
	// Image mode and a stop error no run reaches: 120 frames of ~0.5 ms each.
	const path file = campaignFile(
		"killed", pairedBody("summary", "output.images=none experiment.max_frames=120 experiment.stop_error_px=1e-9"));
	const path out = test::scratch("out_killed");
	const pid_t pid = test::startCampaign(file, out);
	ASSERT_GE(pid, 0);
	test::waitUntil(
		[&] { return lines(out / "runs.jsonl").size() >= 2; }, std::chrono::seconds(60), std::chrono::milliseconds(5));
	kill(pid, SIGKILL);
	waitpid(pid, nullptr, 0);
	const auto kept = lines(out / "runs.jsonl");
	ASSERT_GE(kept.size(), 2u);
	ASSERT_LT(kept.size(), 8u) << "the campaign ended before it was killed";

	const auto r = runCampaignCommand(file, out, "-j 2 --resume");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const auto rows = results(out / "campaign.csv");
	ASSERT_EQ(rows.size(), 8u);
	for (const auto& [name, cells] : rows) EXPECT_EQ(cells.at(3), "max_frames") << name;
	const auto after = lines(out / "runs.jsonl");
	for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(after.at(i), kept[i]);
	std::set<std::string> names;
	for (const auto& line : after) names.insert(nlohmann::json::parse(line)["name"].get<std::string>());
	EXPECT_EQ(names.size(), 8u);
}

TEST(CampaignScale, ACrashIsItsRunsErrorAndTheCampaignGoesOn)
{
	for (const std::string outputs : {"summary", "full"})
	{
		const path reference = test::scratch("out_nocrash_" + outputs), out = test::scratch("out_crash_" + outputs);
		ASSERT_EQ(
			runCampaignCommand(campaignFile("nocrash" + outputs, pairedBody(outputs)), reference, "-j 2 --quiet")
				.exit_code,
			0);
		// The fault goes in through the executors' own hook, in the run's
		// process (a forked child, or a worker).
		executors::CampaignOptions options;
		options.out_dir = out.string();
		options.jobs = 2;
		options.quiet = true;
		options.before_run = [](const campaign::PlannedRun& run) {
			if (run.name == "m-001-002" || run.name == "m-002-001") std::abort();
		};
		const auto result = executors::runCampaign(
			campaign::CampaignPlan::load(campaignFile("crash" + outputs, pairedBody(outputs)).string()), options);
		EXPECT_FALSE(result.interrupted) << outputs;
		auto rows = results(out / "campaign.csv"), expected = results(reference / "campaign.csv");
		ASSERT_EQ(rows.size(), 8u) << outputs;
		for (const char* name : {"m-001-002", "m-002-001"})
		{
			EXPECT_EQ(rows[name].at(3), "error") << outputs << " " << name;
			EXPECT_EQ(rows[name].at(7), "crashed: Aborted") << outputs << " " << name;
			rows.erase(name);
			expected.erase(name);
		}
		EXPECT_EQ(rows, expected) << outputs << ": the other runs are as without the crashes";
	}
}

TEST(CampaignScale, SigtermStopsTheWorkers)
{
	const path file = campaignFile(
		"stopped",
		pairedBody("summary", "output.images=none experiment.max_frames=100000 experiment.stop_error_px=1e-9"));
	const path out = test::scratch("out_stopped");
	// runs.jsonl exists once the campaign handles signals and its workers start.
	const int status = test::signalledCampaign(
		file, out, [&] { return test::fs::exists(out / "runs.jsonl"); }, SIGTERM, std::chrono::milliseconds(500));
	ASSERT_TRUE(WIFEXITED(status));
	EXPECT_EQ(WEXITSTATUS(status), 130);
	std::map<std::string, int> counts;
	for (const auto& [name, cells] : results(out / "campaign.csv")) ++counts[cells.at(3)];
	EXPECT_EQ(counts["interrupted"], 2) << "one run under way per worker";
	EXPECT_EQ(counts["not_run"], 6);
	EXPECT_EQ(lines(out / "runs.jsonl").size(), 2u);
}

TEST(CampaignScale, SlurmSlicesAndCollectGiveTheLocalTables)
{
	for (const std::string outputs : {"summary", "full"})
	{
		SCOPED_TRACE(outputs);
		const path file = campaignFile("sliced_" + outputs, pairedBody(outputs));
		const path local = test::scratch("out_sliced_local_" + outputs), out = test::scratch("out_sliced_" + outputs);
		ASSERT_EQ(runCampaignCommand(file, local, "-j 2 --quiet").exit_code, 0);

		const auto plan = campaign::CampaignPlan::load(file.string());
		executors::CampaignOptions options;
		options.out_dir = out.string();
		executors::ClusterOptions cluster;
		cluster.array_size = 3;
		const auto slurm = executors::makeSlurmEngine({});
		const executors::Submission s = executors::prepareSubmission("slurm", *slurm, plan, options, cluster);
		ASSERT_EQ(s.todo.size(), 8u);
		ASSERT_EQ(s.array_size, 3);
		const std::string script = test::readFile(out / "slurm" / "campaign.sbatch");
		EXPECT_NE(script.find("#SBATCH --array=0-2\n"), std::string::npos) << script;
		EXPECT_NE(
			script.find(" --cluster-task " + out.string() + " -j \"${SLURM_CPUS_PER_TASK:-1}\""), std::string::npos)
			<< script;

		// Task 1 by --slurm-task, as the job scripts of earlier versions say it.
		auto task = [&](int t) {
			return test::shell(
				"SLURM_ARRAY_JOB_ID=77 SLURM_ARRAY_TASK_ID=" + std::to_string(t) + " " + TFSERVO_CAMPAIGN_EXE +
				(t == 1 ? " --slurm-task " : " --cluster-task ") + quote(out.string()) + " -j 2");
		};
		auto collect = [&] {
			return test::shell(std::string(TFSERVO_CAMPAIGN_EXE) + " --collect " + quote(out.string()));
		};
		ASSERT_EQ(task(0).exit_code, 0);
		// Task 0 of 3 has runs 0, 3, 6: the others are not run yet.
		const auto partial = collect();
		EXPECT_EQ(partial.exit_code, 1) << partial.err;
		const std::string said = partial.out + partial.err;
		EXPECT_NE(said.find("5 runs not run or interrupted"), std::string::npos) << said;
		EXPECT_NE(said.find("--backend slurm --resume` submits them"), std::string::npos) << said;
		ASSERT_EQ(task(2).exit_code, 0);
		ASSERT_EQ(task(1).exit_code, 0);
		const auto complete = collect();
		EXPECT_EQ(complete.exit_code, 0) << complete.err;
		EXPECT_EQ(results(out / "campaign.csv"), results(local / "campaign.csv"));
		if (outputs == "summary")
		{
			// runs.jsonl merged in plan order.
			const auto merged = lines(out / "runs.jsonl");
			ASSERT_EQ(merged.size(), 8u);
			for (std::size_t i = 0; i < merged.size(); ++i)
				EXPECT_EQ(nlohmann::json::parse(merged[i])["name"], plan.runs[i].name);
		}
		// A task of an edited campaign refuses to run.
		std::ofstream(file, std::ios::app) << "controller.rho = 0.1 0.2\n";
		const auto edited = task(0);
		EXPECT_EQ(edited.exit_code, 2);
		EXPECT_NE(edited.err.find("expected the campaign as it was submitted"), std::string::npos) << edited.err;
	}
}

TEST(CampaignScale, SlurmScriptsRunNoTextOfTheUsers)
{
	const path file = campaignFile("scripted", pairedBody("summary"));
	const auto plan = campaign::CampaignPlan::load(file.string());
	const path root = test::scratch("scripted");
	// A folder whose name holds what sh would read: its words reach the
	// program as they are (bash reads the script's command line).
	const path out = root / "out 'q' $(touch canary) `touch canary`\n\xff";
	executors::CampaignOptions options;
	options.out_dir = out.string();
	executors::prepareSubmission("slurm", *executors::makeSlurmEngine({}), plan, options, {});
	for (const char* script : {"campaign.sbatch", "collect.sbatch"})
	{
		SCOPED_TRACE(script);
		const std::string text = test::readFile(out / "slurm" / script);
		EXPECT_EQ(firstInvalidUtf8(text), std::string::npos);
		EXPECT_EQ(text.find('\xff'), std::string::npos) << "every line printable";
		// Its exec as a function that prints the words, in the folder
		// where the substitutions would touch (a copy: quote() takes no ').
		test::fs::copy_file(out / "slurm" / script, root / "job.sh", test::fs::copy_options::overwrite_existing);
		const auto words =
			test::shell("cd " + quote(root.string()) + " && bash -c 'exec() { printf \"%s|\" \"$@\"; }; . ./job.sh'");
		ASSERT_EQ(words.exit_code, 0) << words.err;
		const std::string mode = std::string(script) == "campaign.sbatch" ? "--cluster-task" : "--collect";
		const std::string tail = mode == "--collect" ? "|" : "|-j|1|";
		EXPECT_NE(words.out.find("|" + mode + "|" + out.string() + tail), std::string::npos) << words.out;
	}
	EXPECT_FALSE(test::fs::exists(root / "canary"));

	// A line break in a #SBATCH option would end the comment and start a
	// command: refused before anything is written.
	const path refused = test::scratch("scripted_refused");
	options.out_dir = refused.string();
	for (const auto& [partition, argument] :
		 {std::pair<std::string, std::string>{"batch\ntouch canary", ""}, {"", "--time=1:00:00\rtouch canary"}})
	{
		executors::SlurmOptions slurm;
		slurm.partition = partition;
		slurm.sbatch_args = {argument};
		try
		{
			executors::prepareSubmission("slurm", *executors::makeSlurmEngine(slurm), plan, options, {});
			ADD_FAILURE() << "accepted";
		}
		catch (const config::ConfigError& e)
		{
			EXPECT_NE(std::string(e.what()).find("expected one line without control characters"), std::string::npos)
				<< e.what();
		}
		EXPECT_FALSE(test::fs::exists(refused));
	}
}
