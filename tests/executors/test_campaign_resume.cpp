/// --resume that checks what it reuses, and campaigns of bounded size: a
/// changed plan is refused unless --resume-changed, which keeps exactly the
/// runs still planned; records that are no result (impossible values, an
/// unknown status, a cut trace.csv) are redone with a warning; after a
/// crash, a stop or a run that never started, every run is once in
/// runs.jsonl; grids too large, -j too large, names and --out too long and
/// huge values are refused or bounded with a clear message.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/executors/Campaign.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <set>
#include <thread>

#include "campaign_runner.h"

using namespace tfservo;
using test::base;
using test::campaignFile;
using test::lines;
using test::pairedBody;
using test::results;
using test::runCampaignCommand;
using test::fs::path;

namespace
{
/// The names of runs.jsonl's lines, each once, or a failure naming a repeat.
std::set<std::string> loggedNames(const path& log)
{
	std::set<std::string> names;
	for (const auto& line : lines(log))
	{
		const auto j = nlohmann::json::parse(line, nullptr, false);
		EXPECT_TRUE(j.is_object()) << line;
		if (!j.is_object()) continue;
		EXPECT_TRUE(names.insert(j["name"].get<std::string>()).second) << "twice: " << j["name"];
	}
	return names;
}

std::set<std::string> planNames(const path& file, const std::vector<std::string>& set = {})
{
	std::set<std::string> names;
	for (const auto& run : campaign::CampaignPlan::load(file.string(), set).runs) names.insert(run.name);
	return names;
}

std::size_t count(const std::string& text, const std::string& word)
{
	std::size_t n = 0;
	for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
	return n;
}
}  // namespace

TEST(CampaignResume, AChangedPlanIsRefusedUnlessAsked)
{
	const path file = campaignFile("changed", pairedBody("summary"));
	const path out = test::scratch("out_changed");
	ASSERT_EQ(runCampaignCommand(file, out, "-j 2 --quiet").exit_code, 0);
	const std::string log = test::readFile(out / "runs.jsonl");
	for (const auto& [set, change] : std::vector<std::pair<std::string, std::string>>{
			 {"--set random.m.count=3", "[random.m] 8 -> 6 runs"},
			 {"--set random.m.count=5", "[random.m] 8 -> 10 runs"},
			 {"--set 'random.m.set=[features.source=projection controller.lambda=0.4]'",
			  "[random.m] 8 runs with another configuration"}})
	{
		const auto r = runCampaignCommand(file, out, "--resume --quiet " + set);
		EXPECT_EQ(r.exit_code, 2) << set;
		EXPECT_NE(r.err.find(change), std::string::npos) << set << "\n" << r.err;
		EXPECT_NE(r.err.find("--resume-changed"), std::string::npos) << r.err;
		EXPECT_EQ(test::readFile(out / "runs.jsonl"), log) << "refused, yet written: " << set;
	}
	// Asked for: the 6 runs still planned, each once, the 2 dropped.
	const auto r = runCampaignCommand(file, out, "--resume-changed --set random.m.count=3");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_NE(r.err.find("reused 6"), std::string::npos) << r.err;
	EXPECT_EQ(loggedNames(out / "runs.jsonl"), planNames(file, {"random.m.count=3"}));
	EXPECT_EQ(results(out / "campaign.csv").size(), 6u);
	// The plan recorded is now the changed one: --resume alone accepts it.
	EXPECT_EQ(runCampaignCommand(file, out, "--resume --quiet --set random.m.count=3").exit_code, 0);

	// Full outputs: the folders of runs no longer planned go too.
	const path full = campaignFile("changedfull", pairedBody("full", "features.source=projection output.rawlog=false"));
	const path full_out = test::scratch("out_changedfull");
	ASSERT_EQ(runCampaignCommand(full, full_out, "-j 2 --quiet").exit_code, 0);
	ASSERT_TRUE(test::fs::exists(full_out / "m-002-004" / "summary.json"));
	ASSERT_EQ(runCampaignCommand(full, full_out, "--resume --quiet --set random.m.count=3").exit_code, 2);
	ASSERT_TRUE(test::fs::exists(full_out / "m-002-004")) << "refused, yet removed";
	ASSERT_EQ(runCampaignCommand(full, full_out, "--resume-changed --quiet --set random.m.count=3").exit_code, 0);
	EXPECT_FALSE(test::fs::exists(full_out / "m-001-004"));
	EXPECT_FALSE(test::fs::exists(full_out / "m-002-004"));
	EXPECT_EQ(results(full_out / "campaign.csv").size(), 6u);
}

TEST(CampaignResume, ImpossibleAndGarbageRecordsAreRedoneWithAWarning)
{
	const path file = campaignFile("bad", pairedBody("summary"));
	const path out = test::scratch("out_bad");
	ASSERT_EQ(runCampaignCommand(file, out, "-j 2 --quiet").exit_code, 0);
	const auto before = results(out / "campaign.csv");
	auto log = lines(out / "runs.jsonl");
	ASSERT_EQ(log.size(), 8u);
	const std::vector<std::pair<const char*, nlohmann::json>> edits = {
		{"frames", -5}, {"min_limit_margin", -3}, {"status", "solved"}};
	std::set<std::string> edited;
	for (std::size_t k = 0; k < edits.size(); ++k)
	{
		auto j = nlohmann::json::parse(log[k]);
		j[edits[k].first] = edits[k].second;
		edited.insert(j["name"].get<std::string>());
		log[k] = j.dump();
	}
	{
		std::ofstream edit(out / "runs.jsonl", std::ios::trunc);
		for (const auto& line : log) edit << line << "\n";
		edit << "{\"name\": \"m-001-001\", garbage\n";
	}
	const auto r = runCampaignCommand(file, out, "-j 2 --resume");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_NE(r.err.find("reused 5"), std::string::npos) << r.err;
	EXPECT_EQ(count(r.err, "warning:"), 4u) << r.err;
	EXPECT_NE(r.err.find("runs.jsonl: line 9 not a run's record"), std::string::npos) << r.err;
	for (const auto& name : edited)
		EXPECT_NE(r.err.find(name + ": "), std::string::npos) << name << " not warned of\n" << r.err;
	EXPECT_NE(r.err.find("frames is no count >= 0"), std::string::npos) << r.err;
	// Redone, they record what they did the first time; the garbage goes.
	EXPECT_EQ(results(out / "campaign.csv"), before);
	EXPECT_EQ(loggedNames(out / "runs.jsonl"), planNames(file));
}

TEST(CampaignResume, ARunWhoseTraceIsCutIsRedone)
{
	const path file = campaignFile("cut", pairedBody("full", "features.source=projection output.rawlog=false"));
	const path out = test::scratch("out_cut");
	ASSERT_EQ(runCampaignCommand(file, out, "-j 2 --quiet").exit_code, 0);
	const auto before = results(out / "campaign.csv");
	const auto trace = lines(out / "m-001-001" / "trace.csv");
	ASSERT_GT(trace.size(), 20u);
	{
		std::ofstream cut(out / "m-001-001" / "trace.csv", std::ios::trunc);
		for (std::size_t k = 0; k < trace.size() / 2; ++k) cut << trace[k] << "\n";
	}
	std::ofstream(out / "m-002-003" / "trace.csv", std::ios::trunc).close();
	const auto r = runCampaignCommand(file, out, "-j 2 --resume");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(count(r.err, ", reused"), 6u) << r.err;
	EXPECT_EQ(r.err.find("m-001-001: converged, reused"), std::string::npos) << r.err;
	EXPECT_EQ(results(out / "campaign.csv"), before);
	EXPECT_EQ(lines(out / "m-001-001" / "trace.csv"), trace);
	// A row per frame after the header, in every run.
	for (const auto& name : planNames(file))
	{
		const auto summary = nlohmann::json::parse(test::readFile(out / name / "summary.json"));
		EXPECT_EQ(lines(out / name / "trace.csv").size(), summary["frames"].get<std::size_t>() + 1) << name;
	}
}

TEST(CampaignResume, CrashedAndNeverStartedRunsAreOnceAfterResume)
{
	const path file = campaignFile("crashonce", pairedBody("summary"));
	const path out = test::scratch("out_crashonce");
	executors::CampaignOptions options;
	options.out_dir = out.string();
	options.jobs = 2;
	options.quiet = true;
	// A worker that ends on its own before its run (code 0) is how a stop
	// that arrives between two runs looks.
	options.before_run = [](const campaign::PlannedRun& run) {
		if (run.name == "m-001-002") std::abort();
		if (run.name == "m-002-001") _exit(0);
	};
	const auto result = executors::runCampaign(campaign::CampaignPlan::load(file.string()), options);
	std::map<std::string, std::string> status;
	for (const auto& r : result.records) status[r.name] = toString(r.status);
	EXPECT_EQ(status["m-001-002"], "error");
	EXPECT_EQ(status["m-002-001"], "not_run") << "it never started";
	const auto first = loggedNames(out / "runs.jsonl");
	EXPECT_EQ(first.size(), 7u);
	EXPECT_FALSE(first.count("m-002-001"));

	const auto r = runCampaignCommand(file, out, "-j 2 --resume");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_NE(r.err.find("reused 6"), std::string::npos) << r.err;
	EXPECT_EQ(loggedNames(out / "runs.jsonl"), planNames(file));
	for (const auto& [name, cells] : results(out / "campaign.csv")) EXPECT_EQ(cells.at(3), "converged") << name;
}

TEST(CampaignResume, StoppedRunsAreOnceAfterResume)
{
	// ~0.4 s runs: the SIGTERM 0.1 s after the first record finds the
	// workers busy. Not at once: the runs are equally long, so the two
	// workers finish theirs together and, between one record and the next
	// run's start, may both be idle (seen under the sanitizers).
	const path file = campaignFile(
		"stoponce",
		pairedBody("summary", "output.images=none experiment.max_frames=800 experiment.stop_error_px=1e-9"));
	const path out = test::scratch("out_stoponce");
	const int status = test::signalledCampaign(
		file, out, [&] { return !lines(out / "runs.jsonl").empty(); }, SIGTERM, std::chrono::milliseconds(100));
	ASSERT_TRUE(WIFEXITED(status));
	ASSERT_EQ(WEXITSTATUS(status), 130);
	ASSERT_GE(count(test::readFile(out / "runs.jsonl"), "\"interrupted\""), 1u);

	const auto r = runCampaignCommand(file, out, "-j 2 --resume --quiet");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(loggedNames(out / "runs.jsonl"), planNames(file));
	for (const auto& [name, cells] : results(out / "campaign.csv")) EXPECT_EQ(cells.at(3), "max_frames") << name;
}

TEST(CampaignSizes, RunCountsAreCheckedAndCapped)
{
	std::string values;
	for (int v = 1; v <= 100; ++v) values += " " + std::to_string(v);
	// 100^11 overflows 64 bits; 100^3 x 11 is over the default cap of 10^6.
	std::string overflow = "[sweep.big]\nbase = " + base("table1_thresholds") + "\n";
	for (char k = 'a'; k < 'a' + 11; ++k) overflow += std::string("controller.x") + k + " =" + values + "\n";
	std::string over = "[sweep.big]\nbase = " + base("table1_thresholds") + "\n";
	for (char k = 'a'; k < 'a' + 3; ++k) over += std::string("controller.x") + k + " =" + values + "\n";
	over += "controller.y = 1 2 3 4 5 6 7 8 9 10 11\n";
	for (const auto& [body, found] : std::vector<std::pair<std::string, std::string>>{
			 {overflow, "'more than 2^64 runs'"},
			 {over, "'11000000 runs'"},
			 {"max_runs = 7\n" + pairedBody("summary"), "[random.m] count = '8 runs'"}})
	{
		const path out = test::scratch("out_big");
		const auto r = runCampaignCommand(campaignFile("big", body), out);
		EXPECT_EQ(r.exit_code, 2) << r.err;
		EXPECT_NE(r.err.find(found), std::string::npos) << r.err;
		EXPECT_NE(r.err.find("[campaign] max_runs"), std::string::npos) << r.err;
		EXPECT_FALSE(test::fs::exists(out));
	}
	EXPECT_EQ(
		campaign::CampaignPlan::load(campaignFile("eight", "max_runs = 8\n" + pairedBody("summary")).string())
			.runs.size(),
		8u);
}

TEST(CampaignSizes, ManyGroupsAreAllInTheTableAndFortyInTheFigures)
{
	// 45 groups of one run each: the statistics table has every one; the
	// figures the first 40, and the report says so (before: one curve per
	// group, 100,000 of them in a 38 MB script).
	std::string body = "run_outputs = summary\n";
	for (int k = 1; k <= 45; ++k)
		body += "[random.g" + std::to_string(k) + "]\nbase = " + base("table1_thresholds") +
				"\ncount = 1\nset = [features.source=projection experiment.max_frames=3]\n";
	const path out = test::scratch("out_groups");
	const auto r = runCampaignCommand(campaignFile("groups", body), out, "-j 2 --quiet");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const std::string report = test::readFile(out / "report.md");
	for (int k = 1; k <= 45; ++k)
		EXPECT_NE(report.find("| random.g" + std::to_string(k) + " | 1 | 1 |"), std::string::npos) << k;
	EXPECT_NE(report.find("The first 40 of the 45 groups"), std::string::npos) << report;
	const std::string script = test::readFile(out / "plots" / "figures.gp");
	EXPECT_NE(script.find("$ecdf39 "), std::string::npos);
	EXPECT_EQ(script.find("$ecdf40 "), std::string::npos);
	EXPECT_GT(test::fs::file_size(out / "plots" / "frames_ecdf.png"), 1000u);
}

TEST(CampaignSizes, JobsAreCappedAtFourPerCore)
{
	const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
	const auto r = runCampaignCommand(
		campaignFile(
			"jobs", "run_outputs = summary\n[random.m]\nbase = " + base("table1_thresholds") +
						"\ncount = 2\nset = [features.source=projection]\n"),
		test::scratch("out_jobs"), "-j 300");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_NE(r.err.find("warning: -j 300: at most 4 runs per core"), std::string::npos) << r.err;
	// The log's lines go to stdout.
	EXPECT_NE(r.out.find(std::to_string(4 * cores) + " at a time"), std::string::npos) << r.out;
}

TEST(CampaignSizes, EveryAcceptedNameGivesValidRunNames)
{
	const std::string name(243, 'n');  // the longest NAME: NAME-001 fits in 248
	const std::string section = "[random." + name + "]\nbase = " + base("table1_thresholds") +
								"\ncount = 2\nset = [features.source=projection]\n";
	const path out = test::scratch("out_longname");
	const auto ok = runCampaignCommand(campaignFile("longname", "run_outputs = summary\n" + section), out, "--quiet");
	ASSERT_EQ(ok.exit_code, 0) << ok.err;
	for (const auto& [run, cells] : results(out / "campaign.csv"))
	{
		EXPECT_EQ(run.size(), 247u);
		EXPECT_EQ(cells.at(3), "converged") << run;
	}
	// A grid point adds "-001": those runs' names would not fit.
	const auto refused = runCampaignCommand(
		campaignFile("longgrid", section + "controller.secondary = none thresholds\n"), test::scratch("out_longgrid"));
	EXPECT_EQ(refused.exit_code, 2);
	EXPECT_NE(refused.err.find("[random.nnnn"), std::string::npos) << refused.err;
	EXPECT_NE(refused.err.find("at most 248 bytes (run 'nnn"), std::string::npos) << refused.err;
	EXPECT_NE(refused.err.find("has 251)"), std::string::npos) << refused.err;
	EXPECT_FALSE(test::fs::exists(test::scratch("out_longgrid")));
}

TEST(CampaignSizes, ATooLongOutIsRefusedBeforeAnythingIsCreated)
{
	// 4,050 bytes, under PATH_MAX, but the runs' files below would pass it.
	path out = test::fs::absolute(test::scratch("deep"));
	while (out.string().size() < 4050 - 252) out /= std::string(250, 'd');
	out /= std::string(4050 - out.string().size() - 1, 'e');
	ASSERT_EQ(out.string().size(), 4050u);
	const auto r = runCampaignCommand(campaignFile("deep", pairedBody("summary")), out, "--quiet");
	EXPECT_EQ(r.exit_code, 2) << r.err;
	EXPECT_NE(r.err.find("--out: '"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("runs' paths fit in 4096 bytes"), std::string::npos) << r.err;
	EXPECT_FALSE(test::fs::exists(test::scratch("deep")));
}

TEST(CampaignSizes, AHugeValueIsQuotedShort)
{
	const path file = test::scratch("huge.ini");
	std::ofstream(file) << "[campaign]\nname = x" << std::string(10'000'000, 'y') << "\n";
	const auto r = runCampaignCommand(file, test::scratch("out_huge"));
	EXPECT_EQ(r.exit_code, 2);
	EXPECT_LT(r.err.size(), 600u) << r.err.substr(0, 600);
	EXPECT_NE(r.err.find("[campaign] name = 'xyyy"), std::string::npos) << r.err.substr(0, 600);
	EXPECT_NE(r.err.find("yyy... (10000001 bytes)': expected a name"), std::string::npos) << r.err.substr(0, 600);
}
