#pragma once
/// A campaign's report as data, built once (buildReport) from the plan, the
/// records, the statistics, the figures drawn and the run folders, then
/// rendered to report.md and report.html (ReportFormats.h) through the
/// page templates of share/tfservo/report/. Its sections, in order: the
/// verdict (the success rate of each strategy from each kind of start, with
/// the success figure), the plan, the statistics per group, the paired
/// comparisons, the first failures, the figures, the joint positions as the
/// paper's Tables 1 and 2 and the runs against the published results; last
/// the table of every run, whose rows are made one at a time from the
/// records as a rendering writes them (never held whole).

#include <tfservo/campaign/CampaignFigures.h>
#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>
#include <tfservo/campaign/CampaignStatistics.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace tfservo::campaign
{
/// The overrides that distinguish a run, as the reports show them: all but
/// its experiment.name (its own name is its folder).
std::vector<std::string> visibleOverrides(const PlannedRun& run);

namespace report
{
/// A piece of inline text: a user's text shown as it is (Plain), a code
/// span (a command, a file, a key and its value), bold, or a link.
struct Span
{
	enum class Style
	{
		Plain,
		Code,
		Bold,
		Link
	};
	Style style = Style::Plain;
	std::string text;
	std::string target;	 ///< a link's, relative to the report's folder
};

/// Inline text: spans in a row. A string converts to one plain span.
struct Text
{
	std::vector<Span> spans;
	Text() = default;
	Text(std::string plain);
	Text(const char* plain);
	Text& operator+=(Text more);
	bool empty() const { return spans.empty(); }
};
Text operator+(Text a, Text b);
Text code(std::string text);
Text bold(std::string text);
Text hyperlink(std::string text, std::string target);

/// A table's cell: a number (set right-aligned; `value` is what a sorted
/// table orders it by) or text (ordered by its text).
struct Cell
{
	Text text;
	bool number = false;
	double value = std::nan("");
	Cell(Text t = {}) : text(std::move(t)) {}
	Cell(std::string plain) : text(std::move(plain)) {}
	Cell(const char* plain) : text(plain) {}
	static Cell numeric(Text t, double v);
};

struct Paragraph
{
	Text text;
};
/// A subsection's heading (the sections' own are theirs).
struct Heading
{
	Text text;
};
/// Each row's first cell is the row's heading.
struct Table
{
	std::string id;	 ///< report.html's id for it ("" none)
	std::vector<std::string> columns;
	std::vector<std::vector<Cell>> rows;
	bool sortable = false;	///< report.html sorts it by a column's heading
};
/// Items of one or more lines (a failure and its rerun command); folded:
/// report.html shows an item's later lines when its first is opened.
struct List
{
	std::vector<std::vector<Text>> items;
	bool folded = false;
};
/// Terms and their values (the plan's).
struct Definitions
{
	std::vector<std::pair<std::string, Text>> entries;
};
/// The campaign's figures, plots/NAME.png and plots/NAME.svg.
struct Figures
{
	std::vector<std::string> names;
};
using Block = std::variant<Paragraph, Heading, Table, List, Definitions, Figures>;

struct Section
{
	std::string title;
	std::vector<Block> blocks;
	/// report.html sets the blocks side by side where the page is wide
	/// enough (the verdict's matrix and its figure).
	bool side_by_side = false;
};

/// The joints (1-based) at a limit at a run's end, space separated.
std::string jointsAtLimit(const RunSummary& r);

/// The table of every run, one row per planned run made when asked.
class RunsTable
{
   public:
	RunsTable(
		const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats,
		std::filesystem::path out);

	struct Column
	{
		const char* key;  ///< report.html's sort key of the column ("" none)
		const char* title;
	};
	static const std::vector<Column>& columns();
	std::size_t size() const { return plan_->runs.size(); }
	std::vector<Cell> row(std::size_t i) const;

	const CampaignPlan& plan() const { return *plan_; }
	const std::vector<RunSummary>& records() const { return *records_; }
	const CampaignStatistics& statistics() const { return *stats_; }
	const std::filesystem::path& out() const { return out_; }
	/// Each run's group (an index into the statistics' groups) and each
	/// group's name (groupNames).
	std::size_t group(std::size_t run) const { return group_of_[run]; }
	const std::vector<std::string>& groupNames() const { return names_; }
	/// A folder per run (run_outputs = full).
	bool full() const { return plan_->run_outputs == RunOutputs::Full; }

   private:
	const CampaignPlan* plan_;
	const std::vector<RunSummary>* records_;
	const CampaignStatistics* stats_;
	std::filesystem::path out_;
	std::vector<std::size_t> group_of_;
	std::vector<std::string> names_;
};

struct Report
{
	std::string title;	///< "Campaign NAME"
	std::vector<Block> intro;
	std::vector<Section> sections;
	RunsTable runs;
	/// report.md lists the runs too (run_outputs = full; summary-only runs
	/// are campaign.csv's rows).
	bool runs_in_markdown = true;
};

/// The report of a campaign whose figures `figures` are (drawn or not) in
/// out/plots/; reads the final positions of full-output runs from their
/// trace.csv. A result whose wall time is NaN is a campaign's records read
/// back (--report-only).
Report buildReport(
	const CampaignPlan& plan, const CampaignResult& result, const CampaignStatistics& stats,
	const DrawnFigures& figures, const std::filesystem::path& out);

/// The verdict: the success rate (solved over finished, with its Wilson
/// interval) of the runs of each strategy (control::strategyName) from each
/// kind of start (a [random.NAME]'s `starts` word, "listed" for the listed
/// experiments, "grid" for a [sweep.NAME]'s points), the rows also told
/// apart by robot (the arm's URDF file name, or the model's word), task
/// (the target's type) and perturbation (ExperimentConfig::perturbations,
/// "none" for an ideal run) where the campaign has more than one of them. A
/// cell pools every run of its coordinates, whatever its group; a run whose
/// configuration did not load is in none.
struct VerdictCell
{
	int finished = 0, successes = 0;
	double rate = std::nan("");	 ///< NaN: no finished run
	Interval interval{std::nan(""), std::nan("")};
	/// The highest rate of its column among the rows of the same robot, task
	/// and perturbation, where two rows or more have finished runs there
	/// (ties all marked).
	bool best = false;
};
struct Verdict
{
	/// The rows' coordinates: "robot", "task", "perturbation" where they
	/// differ, then "strategy".
	std::vector<std::string> dimensions;
	/// The columns, in order of first appearance in the plan.
	std::vector<std::string> start_kinds;
	struct Row
	{
		std::vector<std::string> keys;	///< one per dimension
		std::vector<VerdictCell> cells;	 ///< one per start kind
	};
	/// Grouped by robot, task and perturbation, each in order of first
	/// appearance in the plan.
	std::vector<Row> rows;
};
Verdict verdict(const CampaignPlan& plan, const std::vector<RunSummary>& records);

}  // namespace report
}  // namespace tfservo::campaign
