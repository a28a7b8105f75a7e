/// tfservo-campaign and tfservo-plot as a user runs them: a sweep runs every
/// run in parallel with a summary and a campaign.csv row each; a bad override
/// fails only its run; a campaign killed (SIGTERM or SIGKILL) and resumed
/// ends with every run present once, the finished ones not recomputed; the
/// figures are PNG files of the expected size; a missing gnuplot is a clear
/// message; a bad campaign file runs nothing.

#include <tfservo/executors/Campaign.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/test/sanitized.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <sstream>
#include <thread>

#include "campaign_runner.h"

using namespace tfservo;
using test::campaignFile;
using test::quote;
using test::runCampaignCommand;
using test::fs::path;

namespace
{
std::string base(const std::string& experiment) { return test::paperIni(experiment); }

/// campaign.csv rows by run name (name -> status).
std::map<std::string, std::string> csvStatus(const path& csv)
{
	std::map<std::string, std::string> rows;
	std::ifstream in(csv);
	std::string line;
	std::getline(in, line);
	while (std::getline(in, line))
	{
		const auto first = line.find(',');
		// name,group,overrides,status,...: overrides has no commas here.
		std::stringstream ss(line);
		std::vector<std::string> cells;
		for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
		EXPECT_FALSE(rows.count(line.substr(0, first))) << "duplicate row " << line;
		rows[cells.at(0)] = cells.at(3);
	}
	return rows;
}

/// A top-level string member of a run's summary.json.
std::string summaryString(const path& dir, const char* key)
{
	return nlohmann::json::parse(test::readFile(dir / "summary.json")).value(key, "?");
}

std::string summaryStatus(const path& dir) { return summaryString(dir, "status"); }

/// width and height from a PNG's IHDR chunk; 0 0 if not a PNG.
std::pair<int, int> pngSize(const path& file)
{
	const std::string b = test::readFile(file);
	if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {0, 0};
	auto be32 = [&](std::size_t i) {
		return (static_cast<unsigned char>(b[i]) << 24) | (static_cast<unsigned char>(b[i + 1]) << 16) |
			   (static_cast<unsigned char>(b[i + 2]) << 8) | static_cast<unsigned char>(b[i + 3]);
	};
	return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}
}  // namespace

TEST(Campaign, SweepRunsEveryRunInParallel)
{
	const path file = campaignFile(
		"sweep8",
		"set = [output.images=none output.rawlog=false experiment.max_frames=60]\n"
		"[sweep.grid]\nbase = " +
			base("table1_thresholds") +
			"\n"
			"controller.secondary = position thresholds\ncontroller.rho = 0.05 0.1 0.15 0.2\n");
	const path out = test::scratch("out_sweep8");
	const auto r = runCampaignCommand(file, out, "-j 2");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const auto rows = csvStatus(out / "campaign.csv");
	ASSERT_EQ(rows.size(), 8u);
	std::set<std::string> overrides;
	for (const auto& [name, status] : rows)
	{
		EXPECT_EQ(status, "max_frames") << name;
		EXPECT_EQ(summaryStatus(out / name), "max_frames") << name;
		const auto eff = test::readFile(out / name / "effective.ini");
		overrides.insert(eff);
	}
	EXPECT_EQ(overrides.size(), 8u) << "every grid point is a different configuration";
	EXPECT_TRUE(test::fs::exists(out / "report.md"));
	EXPECT_NE(r.err.find("[8/8]"), std::string::npos) << r.err;	 // plain progress lines
	// In parallel: a run writes effective.ini as it starts and summary.json as
	// it ends, so with -j 2 some run starts before another has ended (the
	// first two are forked together; later ones may wait for the pool's next
	// poll, so that short runs of a loaded machine overlap less: at least
	// the first pair). The runs render and detect (about 0.1 s each): a
	// projected run takes 5 ms, about a file time's granularity (a jiffy),
	// and a loaded machine could end it before the second run was forked.
	std::vector<std::pair<test::fs::file_time_type, test::fs::file_time_type>> spans;
	for (const auto& [name, status] : rows)
		spans.emplace_back(
			test::fs::last_write_time(out / name / "effective.ini"),
			test::fs::last_write_time(out / name / "summary.json"));
	int overlapping = 0;
	for (std::size_t i = 0; i < spans.size(); ++i)
		for (std::size_t j = i + 1; j < spans.size(); ++j)
			overlapping += spans[i].first < spans[j].second && spans[j].first < spans[i].second;
	EXPECT_GE(overlapping, 1) << "runs of a -j 2 campaign that overlapped in time, of 28 pairs (-j 1: 0)";
}

TEST(Campaign, BadOverrideFailsOnlyItsRun)
{
	const path file = campaignFile(
		"badrun",
		"set = [features.source=projection output.rawlog=false experiment.max_frames=30]\n"
		"[sweep.rho]\nbase = " +
			base("table1_thresholds") + "\ncontroller.rho = 0.1 0.7 0.2\n");
	const path out = test::scratch("out_badrun");
	const auto r = runCampaignCommand(file, out, "-j 2");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const auto rows = csvStatus(out / "campaign.csv");
	ASSERT_EQ(rows.size(), 3u);
	EXPECT_EQ(rows.at("rho-001"), "max_frames");
	EXPECT_EQ(rows.at("rho-002"), "error");
	EXPECT_EQ(rows.at("rho-003"), "max_frames");
	const std::string err = summaryString(out / "rho-002", "error");
	EXPECT_NE(err.find("[controller] rho = '0.7': expected a number in (0, 0.5)"), std::string::npos) << err;
}

TEST(Campaign, RandomStartsStayInsideTheLimits)
{
	const path file = campaignFile(
		"random3", "[random.starts]\nbase = " + base("table1_thresholds") +
					   "\ncount = 3\nseed = 5\nmargin = 0.1\n"
					   "set = [features.source=projection output.rawlog=false experiment.max_frames=5]\n");
	const auto plan = campaign::CampaignPlan::load(file.string());
	ASSERT_EQ(plan.runs.size(), 3u);
	std::set<double> q1s;
	for (const auto& run : plan.runs)
	{
		ASSERT_TRUE(run.config) << run.config_error;
		const robot::JointLimits& lim = run.config->robot.limits;
		const Vector6d m = lim.margin(run.config->robot.q_init);
		EXPECT_GE(m.minCoeff(), 0.1 - 1e-12);
		q1s.insert(run.config->robot.q_init[0]);
	}
	EXPECT_EQ(q1s.size(), 3u);
	// The same seed plans the same starts.
	EXPECT_EQ(
		campaign::CampaignPlan::load(file.string()).runs[2].config->robot.q_init, plan.runs[2].config->robot.q_init);
}

TEST(Campaign, AKeyThatActsInNoRunIsWarnedOfOnceWithItsRuns)
{
	// sns_ddq_max without limits = sns in every random start: one line, 3
	// runs; alpha, of the velocity cost, at every grid point: one line, 4
	// runs; rho acts in the thresholds runs: its value in the position
	// runs is no mistake of the campaign.
	const path file = campaignFile(
		"inert",
		"set = [features.source=projection output.rawlog=false output.scene3d=false experiment.max_frames=3]\n"
		"[random.starts]\nbase = " +
			base("table1_thresholds") +
			"\ncount = 3\ncontroller.sns_ddq_max = [2 2 2 90 90 90]\n"
			"[sweep.grid]\nbase = " +
			base("table1_thresholds") +
			"\ncontroller.secondary = position thresholds\ncontroller.rho = 0.2\ncontroller.alpha = 0.5 2\n");
	const path out = test::scratch("out_inert");
	const auto r = runCampaignCommand(file, out, "--quiet");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	std::vector<std::string> warnings;
	std::istringstream err(r.err);
	for (std::string line; std::getline(err, line);)
		if (line.rfind("tfservo-campaign: warning: ", 0) == 0) warnings.push_back(line);
	ASSERT_EQ(warnings.size(), 2u) << r.err;
	EXPECT_NE(
		warnings[0].find("[controller] sns_ddq_max = '[2 2 2 90 90 90]' has no effect with limits = soft (it acts "
						 "with limits = sns) (3 runs)"),
		std::string::npos)
		<< warnings[0];
	EXPECT_NE(
		warnings[1].find("(--set controller.alpha=0.5): [controller] alpha = '0.5' has no effect with secondary = "
						 "position (it acts with secondary = velocity) (4 runs)"),
		std::string::npos)
		<< warnings[1];
	EXPECT_EQ(csvStatus(out / "campaign.csv").size(), 7u);
}

class CampaignKill : public ::testing::TestWithParam<int>
{};

TEST_P(CampaignKill, ResumeEndsWithEveryRunOnceAndKeepsFinishedOnes)
{
	const int signal = GetParam();
	const path file = campaignFile(
		"kill" + std::to_string(signal),
		"set = [output.images=none experiment.max_frames=150 experiment.stop_error_px=1e-9]\n"
		"[sweep.k]\nbase = " +
			base("table1_thresholds") +
			"\n"
			"controller.rho = 0.05 0.08 0.1 0.12 0.15 0.18\n");
	const path out = test::scratch("out_kill" + std::to_string(signal));
	const pid_t pid = test::startCampaign(file, out);
	ASSERT_GE(pid, 0);
	// Kill once at least one run is complete and others are under way.
	auto complete = [&] {
		int n = 0;
		for (int i = 1; i <= 6; ++i) n += test::fs::exists(out / ("k-00" + std::to_string(i)) / "summary.json");
		return n;
	};
	test::waitUntil([&] { return complete() >= 1; }, std::chrono::seconds(60), std::chrono::milliseconds(20));
	std::this_thread::sleep_for(std::chrono::milliseconds(100));
	kill(pid, signal);
	int status = 0;
	waitpid(pid, &status, 0);
	const int done_before = complete();
	ASSERT_GE(done_before, 1);
	ASSERT_LT(done_before, 6) << "the campaign ended before it was killed";

	// The finished runs, as left by the killed campaign.
	std::map<std::string, std::string> finished;
	for (int i = 1; i <= 6; ++i)
	{
		const path dir = out / ("k-00" + std::to_string(i));
		if (test::fs::exists(dir / "summary.json") && summaryStatus(dir) == "max_frames")
			finished[dir.filename()] = test::readFile(dir / "summary.json");
	}
	const auto r = runCampaignCommand(file, out, "-j 2 --resume");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const auto rows = csvStatus(out / "campaign.csv");
	ASSERT_EQ(rows.size(), 6u);
	for (const auto& [name, status] : rows) EXPECT_EQ(status, "max_frames") << name;
	for (const auto& [name, summary] : finished)
		EXPECT_EQ(test::readFile(out / name / "summary.json"), summary)
			<< name << " was recomputed";  // its wall time would differ
	EXPECT_NE(r.err.find("reused"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Signals, CampaignKill, ::testing::Values(SIGTERM, SIGKILL), [](const auto& info) {
	return info.param == SIGTERM ? "SIGTERM" : "SIGKILL";
});

TEST(Campaign, ASecondCampaignIntoTheSameFolderIsRefused)
{
	// Two campaigns with one --out: the second is refused (exit 2, naming
	// the first's pid) before it writes; the first, stopped, still writes
	// its tables, none of its records lost.
	const path file = campaignFile(
		"busy",
		"set = [output.images=none experiment.max_frames=100000 experiment.stop_error_px=1e-9]\n"
		"[sweep.k]\nbase = " +
			base("table1_thresholds") + "\ncontroller.rho = 0.05 0.1 0.15 0.2\n");
	const path out = test::scratch("out_busy");
	const pid_t first = test::startCampaign(file, out);
	ASSERT_GE(first, 0);
	ASSERT_TRUE(test::waitUntil(
		[&] { return test::fs::exists(out / "k-001" / "trace.csv"); }, std::chrono::seconds(60),
		std::chrono::milliseconds(20)));
	const auto second = runCampaignCommand(
		campaignFile("other", "[sweep.k]\nbase = " + base("table1_none") + "\ncontroller.rho = 0.1\n"), out,
		"-j 1 --quiet");
	EXPECT_EQ(second.exit_code, 2) << second.err;
	EXPECT_NE(second.err.find("process " + std::to_string(first) + " holds"), std::string::npos) << second.err;
	EXPECT_FALSE(test::fs::exists(out / "k-001" / "summary.json")) << "a run of the first was touched";
	kill(first, SIGTERM);
	int status = 0;
	waitpid(first, &status, 0);
	ASSERT_TRUE(WIFEXITED(status));
	EXPECT_EQ(WEXITSTATUS(status), 130);
	const auto rows = csvStatus(out / "campaign.csv");
	ASSERT_EQ(rows.size(), 4u);
	for (const auto& [name, status] : rows) EXPECT_TRUE(status == "interrupted" || status == "not_run") << name;
}

TEST(Campaign, AStopEndsRunsInSlowFramesWithinASecond)
{
	if (test::kSanitized) GTEST_SKIP() << "a wall-time bound: tested in the Release build";
	// Two runs whose frames take seconds (an 8000 x 6000 noisy image
	// searched whole): before, the campaign waited for the frames under
	// way; now it ends within a second of SIGTERM, both records kept as
	// interrupted. The resolution is a vector: in the base file, not `set`.
	std::string slow = test::readFile(base("table1_position"));
	const std::string resolution = "resolution = [640 480]";
	ASSERT_NE(slow.find(resolution), std::string::npos);
	slow.replace(slow.find(resolution), resolution.size(), "resolution = [8000 6000]");
	const path slow_ini = test::scratch("slow_position.ini");
	std::ofstream(slow_ini) << slow;
	const path file = campaignFile(
		"slow",
		"set = [output.images=none camera.fx=10000 camera.fy=10000 camera.cx=4000 camera.cy=3000 camera.noise_std=2 "
		"features.roi_margin_px=0]\n[sweep.k]\nbase = " +
			slow_ini.string() + "\ncontroller.rho = 0.1 0.12\n");
	const path out = test::scratch("out_slow");
	const pid_t pid = fork();
	ASSERT_GE(pid, 0);
	if (pid == 0)
	{
		execl(
			TFSERVO_CAMPAIGN_EXE, TFSERVO_CAMPAIGN_EXE, file.c_str(), "--out", out.c_str(), "-j", "2", "--quiet",
			static_cast<char*>(nullptr));
		_exit(127);
	}
	const auto recording = [&](const char* run) { return test::traceRowsSoFar(out / run / "trace.csv") >= 1; };
	const bool started = test::waitUntil(
		[&] { return recording("k-001") && recording("k-002"); }, std::chrono::seconds(180),
		std::chrono::milliseconds(10));
	const auto start = std::chrono::steady_clock::now();
	kill(pid, SIGTERM);
	int status = 0;
	waitpid(pid, &status, 0);
	const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
	ASSERT_TRUE(started) << "the slow runs never recorded a frame";
	EXPECT_LT(seconds, 1.5);
	ASSERT_TRUE(WIFEXITED(status));
	EXPECT_EQ(WEXITSTATUS(status), 130);
	const auto rows = csvStatus(out / "campaign.csv");
	ASSERT_EQ(rows.size(), 2u);
	for (const auto& [name, status] : rows)
	{
		EXPECT_EQ(status, "interrupted") << name;
		EXPECT_EQ(summaryStatus(out / name), "interrupted") << name;
	}
}

TEST(Campaign, SlurmWithoutItsControllerWritesNothing)
{
	// Before: exit code 1 and a slurm/ folder left. An empty slurm.conf:
	// sinfo fails at once (a missing one, after a minute of retries).
	const path file =
		campaignFile("no_slurm", "[sweep.k]\nbase = " + base("table1_thresholds") + "\ncontroller.rho = 0.1\n");
	const path conf = test::scratch("empty_slurm.conf");
	std::ofstream{conf};
	const path out = test::scratch("out_no_slurm");
	const auto r = test::shell(
		"SLURM_CONF=" + quote(conf.string()) + " " + TFSERVO_CAMPAIGN_EXE + " " + quote(file.string()) + " --out " +
		quote(out.string()) + " --backend slurm --quiet");
	EXPECT_EQ(r.exit_code, 2) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_NE(
		r.err.find(
			"tfservo-campaign: --backend: 'slurm': expected a Slurm cluster that answers (sinfo exited with code "),
		std::string::npos)
		<< r.err;
	EXPECT_FALSE(test::fs::exists(out));
}

TEST(Campaign, BadCampaignFileRunsNothing)
{
	for (const auto& [body, expected] : std::vector<std::pair<std::string, std::string>>{
			 {"experiments = [nowhere.ini]\n",
			  "[campaign] experiments = 'nowhere.ini': expected existing experiment files"},
			 {"experimnts = [a.ini]\n", "did you mean 'experiments'"},
			 {"[sweep.x]\ncontroller.rho = 0.1\n", "[sweep.x] base: missing"},
			 {"[sweep.x]\nbase = " + base("table1_thresholds") + "\nrho = 0.1\n",
			  "[sweep.x] rho = '0.1': expected base, set, or a swept section.key"},
			 {"[swept]\nbase = a.ini\n",
			  "[swept]: expected [campaign], [sweep.NAME], [random.NAME] or [reference.RUN]"},
			 // NAME names the runs' folders: nothing outside the campaign's.
			 {"[sweep.../up]\nbase = " + base("table1_thresholds") + "\ncontroller.rho = 0.1\n",
			  "[sweep.../up]: expected [sweep.NAME] with NAME of 1 to 243 letters, digits, '_', '-' or '.' (it names "
			  "the runs' folders)"},
			 {"[random./tmp/x]\nbase = " + base("table1_thresholds") + "\ncount = 1\n",
			  "[random./tmp/x]: expected [random.NAME] with NAME of 1 to 243"},
			 {"experiments = [" + base("table1_none") + "]\n[reference.nope]\nsource = T\nfinal = [0 0 0 0 0 0]\n",
			  "[reference.nope]: expected the name of a run of this campaign"},
			 {"experiments = [" + base("table1_none") + "]\n[reference.table1_none]\nfinal = [0 0 0 0 0 0]\n",
			  "[reference.table1_none] source: missing"},
			 {"experiments = [" + base("table1_none") +
				  "]\n[reference.table1_none]\nsource = T\nfinal = [0 0 0 0 0 0]\nexcluded = [7]\n",
			  "[reference.table1_none] excluded = '[7]': expected joint numbers 1 to 6"},
			 {"experiments = [" + base("table1_none") +
				  "]\n[reference.table1_none]\nsource = T\nfinal = [0 0 0 0 0 0]\nfitted = [controller.nosuch]\n",
			  "[reference.table1_none] fitted = 'controller.nosuch': expected keys of the run's experiment"},
			 {"", "expected at least one run"}})
	{
		const path file = campaignFile("bad", body);
		const path out = test::scratch("out_bad");
		const auto r = runCampaignCommand(file, out);
		EXPECT_EQ(r.exit_code, 2) << body;
		EXPECT_NE(r.err.find(expected), std::string::npos) << body << "\n" << r.err;
		EXPECT_FALSE(test::fs::exists(out)) << body;
	}
}

TEST(Campaign, ItsNameStaysInsideTheOutputFolder)
{
	// The default output folder is out/<name>: an absolute name or one with
	// ".." would be a folder elsewhere.
	const path cwd = test::scratch("names_cwd");
	test::fs::create_directories(cwd);
	const path elsewhere = test::scratch("elsewhere");
	for (const std::string& name : {elsewhere.string(), std::string("../up"), std::string("..")})
	{
		const path file = test::scratch("named.ini");
		std::ofstream(file) << "[campaign]\nname = " << name << "\nexperiments = [" << base("table1_none") << "]\n";
		const auto r = test::shell(
			"cd " + quote(cwd.string()) + " && " + TFSERVO_CAMPAIGN_EXE + " " + quote(file.string()) + " --quiet");
		EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.err;
		EXPECT_NE(
			r.err.find("[campaign] name = '" + name + "': expected a name of 1 to 248 letters"), std::string::npos)
			<< r.err;
	}
	EXPECT_FALSE(test::fs::exists(elsewhere));
	EXPECT_FALSE(test::fs::exists(test::scratch("up")));
	EXPECT_TRUE(test::fs::is_empty(cwd));
}

TEST(Campaign, JobsWithoutASpaceAndResumeRedoesARunWhoseFilesAreGone)
{
	const path file = campaignFile(
		"redo", "set = [features.source=projection output.rawlog=false experiment.max_frames=20]\n[sweep.r]\nbase = " +
					base("table1_thresholds") + "\ncontroller.rho = 0.1 0.2\n");
	const path out = test::scratch("out_redo");
	const auto first = runCampaignCommand(file, out, "-j2");
	ASSERT_EQ(first.exit_code, 0) << first.err;
	const std::string kept = test::readFile(out / "r-002" / "summary.json");
	test::fs::remove(out / "r-001" / "trace.csv");
	const auto again = runCampaignCommand(file, out, "-j1 --resume");
	ASSERT_EQ(again.exit_code, 0) << again.err;
	EXPECT_NE(again.err.find("r-001: max_frames (20 frames"), std::string::npos) << again.err;
	EXPECT_NE(again.err.find("r-002: max_frames, reused"), std::string::npos) << again.err;
	EXPECT_EQ(record::TraceReader((out / "r-001" / "trace.csv").string()).rows(), 20u);
	EXPECT_EQ(test::readFile(out / "r-002" / "summary.json"), kept);
}

TEST(Campaign, ReportComparesARunWithItsPublishedResult)
{
	// One frame: the run ends where it starts, so its final position is the
	// start, q_init = (740 mm, -241 mm, -495 mm, 22, 3, -45 deg), and the
	// published one below differs by -15 mm on q1 and +10 deg on q6.
	const path file = campaignFile(
		"published",
		"set = [features.source=projection output.rawlog=false experiment.max_frames=1 controller.beta=0.35]\n"
		"experiments = [" +
			base("table1_none") +
			"]\n"
			"[reference.table1_none]\nsource = Table 9, final position\n"
			"final = [0.755 -0.241 -0.495 22 3 -35]\nexcluded = [6]\n"
			"fitted = [controller.beta experiment.frame_period_s]\nfigures = Figure 9\nnote = q6 misprinted\n");
	const path out = test::scratch("out_published");
	const auto r = runCampaignCommand(file, out);
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const std::string report = test::readFile(out / "report.md");
	for (const char* text :
		 {"| **Table 9, final position** | 755 | -241 | -495 | 22 | 3 | -35 | |",
		  "| table1_none (max_frames, 1 frames) | 740 | -241 | -495 | 22 | 3 | -45 | |",
		  // (15 / 30)^2, q6 left out (in brackets); q6 beyond its tolerance (bold).
		  "| difference | -15 | +0 | +0 | +0 | +0 | (**-10**) | 0.25 |",
		  "residual 0.25 (without q6), 5 of 6 joints within tolerance (30 30 30 5 5 5 mm/deg).",
		  "Fitted: `controller.beta = 0.35`, `experiment.frame_period_s = 0.04`.",
		  "Figures (paper: Figure 9): not drawn (output.plots = false).", "\n  q6 misprinted"})
		EXPECT_NE(report.find(text), std::string::npos) << text << "\n" << report;
}

TEST(Plots, EveryFigureIsAPngOfTheExpectedSize)
{
	for (const std::string experiment : {"table1_thresholds", "line_thresholds"})
	{
		const path out = test::scratch("plot_" + experiment);
		const auto run = test::shell(
			std::string(TFSERVO_RUN_EXE) + " " + quote(base(experiment)) + " --quiet --out " + quote(out.string()) +
			" --set features.source=projection --set output.plots=true");
		ASSERT_EQ(run.exit_code, 0) << run.err;
		const bool line = experiment == "line_thresholds";
		for (const auto& figure : experiment::figureNames(line))
		{
			EXPECT_EQ(pngSize(out / "plots" / (figure + ".png")), std::make_pair(900, 600)) << figure;
			EXPECT_NE(test::readFile(out / "plots" / (figure + ".svg")).find("<svg"), std::string::npos);
		}
		EXPECT_EQ(experiment::figureNames(line).size(), line ? 6u : 7u);
		// tfservo-plot redraws them from the folder.
		const auto plot = test::shell(std::string(TFSERVO_PLOT_EXE) + " " + quote(out.string()));
		EXPECT_EQ(plot.exit_code, 0) << plot.err;
	}
}

TEST(Plots, MissingGnuplotIsAClearMessage)
{
	const path out = test::scratch("plot_nognuplot");
	ASSERT_EQ(
		test::shell(
			std::string(TFSERVO_RUN_EXE) + " " + quote(base("table1_none")) + " --quiet --out " + quote(out.string()))
			.exit_code,
		0);
	const auto r = test::shell("PATH=/nonexistent " + std::string(TFSERVO_PLOT_EXE) + " " + quote(out.string()));
	EXPECT_EQ(r.exit_code, 1);
	EXPECT_NE(r.err.find("gnuplot not found"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("apt-get install gnuplot-nox"), std::string::npos) << r.err;
	const auto not_a_run = test::shell(std::string(TFSERVO_PLOT_EXE) + " /tmp");
	EXPECT_EQ(not_a_run.exit_code, 2);
	EXPECT_NE(not_a_run.err.find("expected a tfservo run folder"), std::string::npos);
}

TEST(Plots, TemplatesComeFromTheSharedFolder)
{
	// A copy of the shipped templates, one of them edited, found through
	// TFSERVO_SHARE_DIR as the shipped ones are.
	const path out = test::scratch("plot_templates");
	ASSERT_EQ(
		test::shell(
			std::string(TFSERVO_RUN_EXE) + " " + quote(base("table1_none")) + " --quiet --no-images --out " +
			quote(out.string()))
			.exit_code,
		0);
	const path share = test::scratch("share_copy");
	test::fs::create_directories(share);
	test::fs::copy(path(TFSERVO_SOURCE_DIR) / "share" / "tfservo" / "gnuplot", share / "gnuplot");
	const auto plot = [&] {
		return test::shell(
			"TFSERVO_SHARE_DIR=" + quote(share.string()) + " " + TFSERVO_PLOT_EXE + " " + quote(out.string()));
	};
	auto cost = test::readFile(share / "gnuplot" / "cost.gp");
	const std::string title = "@TITLE@.': secondary cost function h_s'";
	ASSERT_NE(cost.find(title), std::string::npos);
	std::ofstream(share / "gnuplot" / "cost.gp")
		<< cost.replace(cost.find(title), title.size(), "@TITLE@.': edited title'");
	ASSERT_EQ(plot().exit_code, 0);
	const std::string script = test::readFile(out / "plots" / "figures.gp");
	EXPECT_NE(script.find("set title 'table1_none'.': edited title' noenhanced"), std::string::npos);
	// The "##" comments of the templates stay out of the script.
	EXPECT_EQ(script.find("##"), std::string::npos);

	const std::string edited = test::readFile(share / "gnuplot" / "cost.gp");
	std::ofstream(share / "gnuplot" / "cost.gp", std::ios::app) << "set label '@NO_SUCH_FIELD@'\n";
	auto r = plot();
	EXPECT_EQ(r.exit_code, 1);
	EXPECT_NE(r.err.find("gnuplot template cost.gp: unknown field @NO_SUCH_FIELD@"), std::string::npos) << r.err;
	std::ofstream(share / "gnuplot" / "cost.gp") << edited;
	test::fs::remove(share / "gnuplot" / "page.gp");
	r = plot();
	EXPECT_EQ(r.exit_code, 1);
	EXPECT_NE(
		r.err.find("gnuplot template " + (share / "gnuplot" / "page.gp").string() + " not found"), std::string::npos)
		<< r.err;
}

TEST(Campaign, PaperCampaignReproducesTheTablesAndFigures)
{
	const path out = test::scratch("out_paper");
	const auto r = test::shell(
		std::string(TFSERVO_CAMPAIGN_EXE) + " " + quote(std::string(TFSERVO_SOURCE_DIR) + "/ini/campaigns/paper.ini") +
		" --out " + quote(out.string()) + " -j 2");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const auto rows = csvStatus(out / "campaign.csv");
	ASSERT_EQ(rows.size(), 10u);
	for (const auto& [name, status] : rows)
	{
		const bool none = name.find("_none") != std::string::npos;
		EXPECT_EQ(status, none ? "joint_limit" : "converged") << name;
		const bool line = name.rfind("line_", 0) == 0;
		for (const auto& figure : experiment::figureNames(line))
			EXPECT_EQ(pngSize(out / name / "plots" / (figure + ".png")), std::make_pair(900, 600))
				<< name << " " << figure;
	}
	const std::string report = test::readFile(out / "report.md");
	// Table 1 and Table 2 of the paper: limits, thresholds (rho = 0.1), starts.
	for (const char* row :
		 {"| Joint limit max | 750 | 640 | 500 | 162 | 141 | 90 |",
		  "| Joint limit min | -740 | -750 | -496 | -171 | -5 | -90 |",
		  "| Initial joint position | 740 | -241 | -495 | 22 | 3 | -45 |",
		  "| Initial joint position | 741 | 634 | 170 | -145 | 90 | 83 |",
		  "| Act. threshold max (rho = 0.1) | 601 | 501 | 400 | 129 | 126 | 72 |",
		  "| Final position: table1_thresholds (thresholds, converged,",
		  "| Final position: table2_thresholds_singularity (thresholds, converged,",
		  "[error](table1_position/plots/error.png)",
		  // Against the paper's printed rows (ini/campaigns/paper.ini), in
		  // the paper's order, with its figure numbers.
		  "| **Table 1, final position (position spec.)** | 244 | -110 | -90 | 0 | 19 | -41 | |",
		  "| **Table 2, final position (thresholds and singularity avoidance)** | 601 | 501 | 171 | -121 | 101 | 52 | "
		  "|",
		  "Figures (paper: Figure 6: (a) error, (b) joints): [error](table2_none/plots/error.png)",
		  "Figures (paper: Figure 7: (a) error, (b) h_s, (c) joints, (d) q5): "
		  "[error](table2_thresholds_singularity/plots/error.png)"})
		EXPECT_NE(report.find(row), std::string::npos) << row;
	EXPECT_LT(
		report.find("| **Table 1, final position (position spec.)**"),
		report.find("| **Table 1, final position (velocity spec.)**"));
	EXPECT_LT(
		report.find("| **Table 1, final position (velocity spec.)**"),
		report.find("| **Table 1, final position (activation thresholds)**"));
}
