/// The report's model and its two renderings: each kind of block as
/// Markdown and as HTML against the text written by hand; the verdict's
/// cells against the runs of a planned campaign counted here (and, where a
/// cell is one group, against campaignStatistics), the Wilson interval
/// against its closed form, the best of each column against the rates; the
/// whole report.md and report.html of a campaign, verdict first; and the
/// page templates' errors.

#include <tfservo/campaign/CampaignReport.h>
#include <tfservo/campaign/Report.h>
#include <tfservo/campaign/ReportFormats.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

using namespace tfservo;
using namespace tfservo::campaign::report;
using campaign::markdownCode;
using campaign::markdownText;
namespace fs = std::filesystem;

namespace
{
std::string html(const Block& b)
{
	PageIds ids;
	return tfservo::campaign::report::html(b, ids, test::scratch("no_plots") / "plots");
}

/// The Wilson score interval from its definition: the roots of
/// (1 + z^2/n) p^2 - (2 p_hat + z^2/n) p + p_hat^2 = 0.
std::pair<double, double> wilsonRoots(int k, int n)
{
	const double z = campaign::kZ95, ph = static_cast<double>(k) / n, a = 1 + z * z / n, b = -(2 * ph + z * z / n),
				 c = ph * ph;
	const double d = std::sqrt(b * b - 4 * a * c);
	return {k == 0 ? 0.0 : (-b - d) / (2 * a), k == n ? 1.0 : (-b + d) / (2 * a)};
}

std::string ini(const std::string& name) { return std::string(TFSERVO_SOURCE_DIR) + "/ini/" + name; }

/// A campaign of every kind of start, two robots, two tasks and a
/// perturbation, planned (not run).
campaign::CampaignPlan mixedPlan()
{
	const std::string random = "\ncount = 5\nseed = 3\nset = [features.source=projection]\n";
	return campaign::CampaignPlan::load(test::campaignFile(
											"verdict", "experiments = [" + ini("paper/table1_none.ini") +
														   "]\nrun_outputs = summary\n"
														   "[random.uniform]\nbase = " +
														   ini("paper-guessed/table1_thresholds.ini") + random +
														   "controller.secondary = none thresholds\n"
														   "[random.near]\nbase = " +
														   ini("paper-guessed/table1_thresholds.ini") + random +
														   "starts = near_limits\n"
														   "[random.lag]\nbase = " +
														   ini("paper-guessed/table1_thresholds.ini") + random +
														   "experiment.latency_frames = 2\n"
														   "[random.arm]\nbase = " +
														   ini("robot/panda_point.ini") + random +
														   "controller.secondary = none thresholds\n"
														   "[sweep.line]\nbase = " +
														   ini("paper/line_thresholds.ini") +
														   "\ncontroller.secondary = none thresholds\n")
											.string());
}

/// Records of every kind: solved, converged on a stop (margin 0), at a
/// limit, and not finished (error, interrupted).
std::vector<experiment::RunSummary> mixedRecords(std::size_t n)
{
	std::vector<experiment::RunSummary> records(n);
	for (std::size_t i = 0; i < n; ++i)
	{
		auto& r = records[i];
		r.status = i % 7 == 6	 ? RunStatus::Error
				   : i % 11 == 5 ? RunStatus::Interrupted
				   : i % 3 == 0	 ? RunStatus::JointLimit
								 : RunStatus::Converged;
		r.frames = 10 + static_cast<int>(i);
		r.min_limit_margin = i % 4 == 1 ? 0.0 : 0.05;
	}
	return records;
}

/// What the test knows of each run of mixedPlan: robot, task,
/// perturbation, strategy, start kind.
using Coordinates = std::tuple<std::string, std::string, std::string, std::string, std::string>;
Coordinates expected(const campaign::PlannedRun& run)
{
	std::string strategy = run.group == "experiments" ? "none" : "thresholds";
	for (const auto& o : run.overrides)
		if (o.rfind("controller.secondary=", 0) == 0) strategy = o.substr(o.find('=') + 1);
	const std::string robot = run.group == "random.arm" ? "panda" : "afma6";
	const std::string task = run.group == "sweep.line" ? "line" : "point";
	const std::string perturbation = run.group == "random.lag" ? "experiment.latency_frames=2" : "none";
	const std::string kind = run.group == "experiments"	  ? "listed"
							 : run.group == "sweep.line"  ? "grid"
							 : run.group == "random.near" ? "near_limits"
														  : "uniform";
	return {robot, task, perturbation, strategy, kind};
}
}  // namespace

TEST(ReportFormats, EachFormatEscapesWhatItReads)
{
	EXPECT_EQ(htmlEscaped("a<b & 'c' \"d\">\n"), "a&lt;b &amp; &#39;c&#39; &quot;d&quot;&gt;\\n");
	EXPECT_EQ(markdownText("-x|y*_z a_b [c]"), "\\-x\\|y\\*\\_z a_b \\[c\\]");
	EXPECT_EQ(markdownText("-x", false), "-x");
	EXPECT_EQ(markdownCode("a `b` c"), "``a `b` c``");
	EXPECT_EQ(markdownCode("`x"), "`` `x ``");
	EXPECT_EQ(
		campaign::headingId("Joint positions (as the paper's Tables 1 and 2)"),
		"joint-positions-as-the-paper-s-tables-1-and-2");
}

TEST(ReportFormats, InlineTextInBothFormats)
{
	const Text t = "From " + code("c.ini") + ": " + bold("b*ld") + " " + hyperlink("run_1", "run_1/summary.json") + ".";
	EXPECT_EQ(markdown(t), "From `c.ini`: **b\\*ld** [run_1](run_1/summary.json).");
	EXPECT_EQ(
		tfservo::campaign::report::html(t),
		"From <code>c.ini</code>: <strong>b*ld</strong> <a href=\"run_1/summary.json\">run_1</a>.");
	// A text that begins a line is read as Markdown there; inside it is not.
	EXPECT_EQ(markdown(Paragraph{"-15 " + bold("-15")}), "\\-15 **-15**\n");
}

TEST(ReportFormats, TablesAreSortableByTheNumbersTheyShow)
{
	Table t{"t", {"group", "rate", "command"}, {}, true};
	t.rows.push_back({"random.a x=1", Cell::numeric("97.5 %", 0.975), code("a | b")});
	t.rows.push_back({"b", Cell::numeric("", std::nan("")), "-15"});
	EXPECT_EQ(
		markdown(t),
		"| group | rate | command |\n| --- | --- | --- |\n| random.a x=1 | 97.5 % | `a \\| b` |\n| b | | -15 |\n");
	EXPECT_EQ(
		html(t),
		"<div class=\"scroll\"><table id=\"t\" class=\"sortable\">\n<thead><tr><th scope=\"col\">group</th><th "
		"scope=\"col\">rate</th><th scope=\"col\">command</th></tr></thead>\n<tbody>\n"
		"<tr><th scope=\"row\">random.a x=1</th><td class=\"num\" data-value=\"0.975\">97.5 %</td><td><code>a | "
		"b</code></td></tr>\n"
		"<tr><th scope=\"row\">b</th><td class=\"num\"></td><td>-15</td></tr>\n</tbody></table></div>\n");
}

TEST(ReportFormats, ListsHeadingsDefinitionsAndFigures)
{
	const List failures{{{"run-1: joint_limit after 6 frames", code("tfservo-run a.ini --set 'q=[1 2]' <x>")}}, false};
	EXPECT_EQ(markdown(failures), "- run-1: joint_limit after 6 frames\n  `tfservo-run a.ini --set 'q=[1 2]' <x>`\n");
	EXPECT_EQ(
		html(failures),
		"<ul>\n<li>run-1: joint_limit after 6 frames<br><code>tfservo-run a.ini --set &#39;q=[1 2]&#39; "
		"&lt;x&gt;</code></li>\n</ul>\n");
	const List folded{{{bold("a") + " against b", "starts 1, 2."}}, true};
	EXPECT_EQ(markdown(folded), "- **a** against b\n  starts 1, 2.\n");
	EXPECT_EQ(
		html(folded),
		"<ul>\n<li><details><summary><strong>a</strong> against b</summary>\n<p>starts 1, 2.</p>\n"
		"</details></li>\n</ul>\n");

	PageIds ids;
	const fs::path plots = test::scratch("no_plots") / "plots";
	EXPECT_EQ(tfservo::campaign::report::html(Heading{"a.b"}, ids, plots), "<h3 id=\"a-b\">a.b</h3>\n");
	EXPECT_EQ(tfservo::campaign::report::html(Heading{"a b"}, ids, plots), "<h3 id=\"a-b-2\">a b</h3>\n");
	EXPECT_EQ(markdown(Heading{"#1"}), "### \\#1\n");

	const Definitions d{{{"Runs", "3 in 1 groups"}, {"Plan hash", code("ab12")}}};
	EXPECT_EQ(markdown(d), "- Runs: 3 in 1 groups\n- Plan hash: `ab12`\n");
	EXPECT_EQ(
		html(d), "<dl>\n<dt>Runs</dt><dd>3 in 1 groups</dd>\n<dt>Plan hash</dt><dd><code>ab12</code></dd>\n</dl>\n");

	const Figures f{{"a", "b"}};
	EXPECT_EQ(markdown(f), "![a](plots/a.png) ![b](plots/b.png)\n");
	EXPECT_EQ(html(f), "<p class=\"missing\">Figure a not drawn.</p>\n<p class=\"missing\">Figure b not drawn.</p>\n");
	EXPECT_EQ(markdown(Figures{}), "");
}

TEST(Verdict, CellsPoolTheRunsOfTheirCoordinates)
{
	const campaign::CampaignPlan plan = mixedPlan();
	const auto records = mixedRecords(plan.runs.size());
	const Verdict v = verdict(plan, records);
	EXPECT_EQ(v.dimensions, (std::vector<std::string>{"robot", "task", "perturbation", "strategy"}));
	EXPECT_EQ(v.start_kinds, (std::vector<std::string>{"listed", "uniform", "near_limits", "grid"}));

	// Counted here, run by run, from what the test planned.
	std::map<Coordinates, std::pair<int, int>> counted;	 // finished, solved
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		auto& [finished, solved] = counted[expected(plan.runs[i])];
		const auto& r = records[i];
		const bool final = r.status == RunStatus::Converged || r.status == RunStatus::JointLimit;
		finished += final;
		solved += r.status == RunStatus::Converged && r.min_limit_margin > 0;
	}
	std::size_t cells = 0;
	for (const auto& row : v.rows)
		for (std::size_t k = 0; k < v.start_kinds.size(); ++k)
		{
			const Coordinates at{row.keys[0], row.keys[1], row.keys[2], row.keys[3], v.start_kinds[k]};
			const VerdictCell& cell = row.cells[k];
			const auto it = counted.find(at);
			if (it == counted.end())
			{
				EXPECT_EQ(cell.finished, 0) << row.keys[3] << " " << v.start_kinds[k];
				continue;
			}
			++cells;
			const auto [finished, solved] = it->second;
			ASSERT_GT(finished, 0);
			EXPECT_EQ(cell.finished, finished);
			EXPECT_EQ(cell.successes, solved);
			EXPECT_DOUBLE_EQ(cell.rate, static_cast<double>(solved) / finished);
			const auto [low, high] = wilsonRoots(solved, finished);
			EXPECT_NEAR(cell.interval.low, low, 1e-12);
			EXPECT_NEAR(cell.interval.high, high, 1e-12);
		}
	EXPECT_EQ(cells, counted.size());
	// Grouped by robot, task and perturbation, in order of first appearance.
	std::vector<std::vector<std::string>> keys;
	for (const auto& row : v.rows) keys.push_back(row.keys);
	EXPECT_EQ(
		keys, (std::vector<std::vector<std::string>>{
				  {"afma6", "point", "none", "none"},
				  {"afma6", "point", "none", "thresholds"},
				  {"afma6", "point", "experiment.latency_frames=2", "thresholds"},
				  {"afma6", "line", "none", "none"},
				  {"afma6", "line", "none", "thresholds"},
				  {"panda", "point", "none", "none"},
				  {"panda", "point", "none", "thresholds"}}));
}

TEST(Verdict, AOneGroupCellIsItsGroupsStatisticsAndTheBestOfEachColumnIsMarked)
{
	// One robot, task and perturbation: the strategy is the only row key,
	// each cell one group (the plan lists its sections by name: uniform
	// starts first).
	const std::string random = "\ncount = 9\nseed = 3\nset = [features.source=projection]\n";
	const campaign::CampaignPlan plan = campaign::CampaignPlan::load(
		test::campaignFile(
			"verdict_groups",
			"run_outputs = summary\n[random.a]\nbase = " + ini("paper-guessed/table1_thresholds.ini") + random +
				"controller.secondary = none position thresholds\n[random.b]\nbase = " +
				ini("paper-guessed/table1_thresholds.ini") + random +
				"starts = near_singularity\ncontroller.secondary = none position thresholds\n")
			.string());
	// Each group solves its first starts, the others end at a limit:
	// position and thresholds tie for the best of the second column.
	const std::map<std::string, int> solving = {
		{"random.a controller.secondary=none", 2},		 {"random.a controller.secondary=position", 4},
		{"random.a controller.secondary=thresholds", 8}, {"random.b controller.secondary=none", 3},
		{"random.b controller.secondary=position", 6},	 {"random.b controller.secondary=thresholds", 6}};
	std::vector<experiment::RunSummary> records(plan.runs.size());
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const bool solves = plan.runs[i].start < solving.at(plan.runs[i].groupLabel());
		records[i].status = solves ? RunStatus::Converged : RunStatus::JointLimit;
		records[i].min_limit_margin = solves ? 0.05 : 0.0;
	}
	const Verdict v = verdict(plan, records);
	const campaign::CampaignStatistics stats = campaign::campaignStatistics(plan, records);
	EXPECT_EQ(v.dimensions, (std::vector<std::string>{"strategy"}));
	EXPECT_EQ(v.start_kinds, (std::vector<std::string>{"uniform", "near_singularity"}));
	ASSERT_EQ(v.rows.size(), 3u);
	for (std::size_t k = 0; k < 2; ++k)
	{
		double best = -1;
		for (const auto& row : v.rows) best = std::max(best, row.cells[k].rate);
		for (const auto& row : v.rows)
		{
			const std::string label = std::string(k ? "random.b" : "random.a") + " controller.secondary=" + row.keys[0];
			const auto g = std::find_if(
				stats.groups.begin(), stats.groups.end(), [&](const auto& group) { return group.label == label; });
			ASSERT_NE(g, stats.groups.end()) << label;
			const VerdictCell& cell = row.cells[k];
			EXPECT_EQ(cell.finished, g->finished) << label;
			EXPECT_EQ(cell.successes, g->successes) << label;
			EXPECT_EQ(cell.rate, g->success_rate) << label;
			EXPECT_EQ(cell.interval.low, g->success_interval.low) << label;
			EXPECT_EQ(cell.interval.high, g->success_interval.high) << label;
			EXPECT_EQ(cell.best, cell.rate == best) << label;
		}
	}
	std::vector<std::string> best;
	for (std::size_t k = 0; k < 2; ++k)
		for (const auto& row : v.rows)
			if (row.cells[k].best) best.push_back(v.start_kinds[k] + " " + row.keys[0]);
	EXPECT_EQ(
		best,
		(std::vector<std::string>{"uniform thresholds", "near_singularity position", "near_singularity thresholds"}));
}

TEST(Verdict, AColumnOfOneRowMarksNoBest)
{
	const campaign::CampaignPlan plan = campaign::CampaignPlan::load(
		test::campaignFile(
			"verdict_one", "run_outputs = summary\n[random.u]\nbase = " + ini("paper-guessed/table1_thresholds.ini") +
							   "\ncount = 4\nseed = 3\n")
			.string());
	const Verdict v = verdict(plan, mixedRecords(plan.runs.size()));
	ASSERT_EQ(v.rows.size(), 1u);
	EXPECT_EQ(v.rows[0].keys, (std::vector<std::string>{"thresholds"}));
	EXPECT_FALSE(v.rows[0].cells[0].best);
}

TEST(Report, TheVerdictComesFirstInBothFormats)
{
	const campaign::CampaignPlan plan = mixedPlan();
	campaign::CampaignResult result;
	result.records = mixedRecords(plan.runs.size());
	result.wall_time_s = 1.5;
	const fs::path out = test::scratch("report_verdict");
	fs::create_directories(out);
	campaign::writeCampaignReports(plan, result, out.string());

	const std::string md = test::readFile(out / "report.md");
	const std::size_t verdict_at = md.find("\n## Verdict\n");
	ASSERT_NE(verdict_at, std::string::npos) << md;
	EXPECT_EQ(md.find("\n## "), verdict_at) << "the first section";
	EXPECT_LT(verdict_at, md.find("\n## Plan\n"));
	EXPECT_LT(md.find("\n## Plan\n"), md.find("\n## Statistics per group\n"));
	const std::string verdict_md = md.substr(verdict_at, md.find("\n## Plan\n") - verdict_at);
	EXPECT_NE(
		verdict_md.find("| robot | task | perturbation | strategy | listed | uniform | near_limits | grid |"),
		std::string::npos)
		<< verdict_md;
	EXPECT_NE(verdict_md.find("![success_rate](plots/success_rate.png)"), std::string::npos) << verdict_md;
	// Each row's cells are the verdict's, rendered.
	const Verdict v = verdict(plan, result.records);
	for (const auto& row : v.rows)
	{
		std::string line = "|";
		for (const auto& key : row.keys) line += " " + key + " |";
		for (const VerdictCell& c : row.cells)
		{
			if (!c.finished)
			{
				line += " |";
				continue;
			}
			char rate[32];
			std::snprintf(rate, sizeof(rate), "%.1f %%", 100 * c.rate);
			char interval[64];
			std::snprintf(
				interval, sizeof(interval), "\\[%.1f %%, %.1f %%\\]", 100 * c.interval.low, 100 * c.interval.high);
			line += " " + (c.best ? "**" + std::string(rate) + "**" : std::string(rate)) + " " + interval + ", " +
					std::to_string(c.finished) + " runs" + (c.best ? ", best" : "") + " |";
		}
		EXPECT_NE(verdict_md.find(line + "\n"), std::string::npos) << line << "\n" << verdict_md;
	}

	const std::string page = test::readFile(out / "report.html");
	const std::size_t first_section = page.find("<section>");
	ASSERT_NE(first_section, std::string::npos);
	EXPECT_EQ(page.find("<h2 id=\"verdict\">Verdict</h2>"), first_section + 10);
	const std::string verdict_html = page.substr(first_section, page.find("</section>", first_section) - first_section);
	EXPECT_NE(verdict_html.find("<table id=\"verdict-matrix\" class=\"sortable\">"), std::string::npos);
	EXPECT_NE(verdict_html.find("<figure id=\"figure-success-rate\">"), std::string::npos);
	EXPECT_LT(page.find("<h2 id=\"verdict\">"), page.find("<h2 id=\"plan\">"));
	for (const char* field : {"@TITLE@", "@SECTIONS@", "@DATA@", "@RUNS_ROWS@"})
		EXPECT_EQ(page.find(field), std::string::npos) << field;
}

TEST(Report, ABrokenTemplateIsNamedAndLeavesTheReportAsItWas)
{
	const fs::path share = test::scratch("share_broken");
	fs::create_directories(share / "report");
	const fs::path shipped = fs::path(TFSERVO_SOURCE_DIR) / "share" / "tfservo" / "report";
	for (const char* f : {"report.md", "report.css", "report.js"}) fs::copy_file(shipped / f, share / "report" / f);
	std::ofstream(share / "report" / "report.html") << "<html>@TITLE@ @NO_SUCH_FIELD@</html>\n";
	fs::create_directory_symlink(fs::path(TFSERVO_SOURCE_DIR) / "share" / "tfservo" / "gnuplot", share / "gnuplot");

	const campaign::CampaignPlan plan = mixedPlan();
	campaign::CampaignResult result;
	result.records = mixedRecords(plan.runs.size());
	const fs::path out = test::scratch("report_broken");
	fs::create_directories(out);
	std::ofstream(out / "report.html") << "the old page";
	setenv("TFSERVO_SHARE_DIR", share.c_str(), 1);
	try
	{
		campaign::writeCampaignReports(plan, result, out.string());
		ADD_FAILURE() << "no error";
	}
	catch (const experiment::PlotError& e)
	{
		EXPECT_EQ(std::string(e.what()), "report template report.html: unknown field @NO_SUCH_FIELD@");
	}
	fs::remove(share / "report" / "report.html");
	try
	{
		campaign::writeCampaignReports(plan, result, out.string());
		ADD_FAILURE() << "no error";
	}
	catch (const experiment::PlotError& e)
	{
		EXPECT_EQ(
			std::string(e.what()), "report template " + (share / "report" / "report.html").string() +
									   " not found: point TFSERVO_SHARE_DIR at the folder that holds report/ and ini/");
	}
	unsetenv("TFSERVO_SHARE_DIR");
	EXPECT_EQ(test::readFile(out / "report.html"), "the old page");
	EXPECT_FALSE(fs::exists(out / "report.html.tmp"));
}
