#include "tfservo/campaign/Report.h"

#include <tfservo/campaign/RandomStarts.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigText.h>
#include <tfservo/config/readers.h>
#include <tfservo/core/version.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/record/TraceReader.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace tfservo::campaign
{
namespace fs = std::filesystem;
using experiment::ExperimentConfig;

std::vector<std::string> visibleOverrides(const PlannedRun& run)
{
	std::vector<std::string> v;
	for (const auto& o : run.overrides)
		if (o.rfind("experiment.name=", 0) != 0) v.push_back(o);
	return v;
}

namespace report
{
Text::Text(std::string plain) : spans{{Span::Style::Plain, std::move(plain), {}}} {}
Text::Text(const char* plain) : Text(std::string(plain)) {}

Text& Text::operator+=(Text more)
{
	for (auto& s : more.spans) spans.push_back(std::move(s));
	return *this;
}

Text operator+(Text a, Text b) { return a += std::move(b); }

Text code(std::string text)
{
	Text t;
	t.spans.push_back({Span::Style::Code, std::move(text), {}});
	return t;
}

Text bold(std::string text)
{
	Text t;
	t.spans.push_back({Span::Style::Bold, std::move(text), {}});
	return t;
}

Text hyperlink(std::string text, std::string target)
{
	Text t;
	t.spans.push_back({Span::Style::Link, std::move(text), std::move(target)});
	return t;
}

Cell Cell::numeric(Text t, double v)
{
	Cell c(std::move(t));
	c.number = true;
	c.value = v;
	return c;
}

namespace
{
std::string joined(const std::vector<std::string>& v, const char* sep)
{
	std::string s;
	for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
	return s;
}

/// A number cell as printf's `format` writes it; empty when unknown.
Cell number(double v, const char* format) { return Cell::numeric(formatNumber(v, format), v); }
Cell count(std::size_t n) { return Cell::numeric(std::to_string(n), static_cast<double>(n)); }

std::string percent(double fraction)
{
	return formatNumber(100 * fraction, "%.1f") + (std::isfinite(fraction) ? " %" : "");
}

std::string interval(const Interval& i) { return "[" + percent(i.low) + ", " + percent(i.high) + "]"; }

/// The statuses present and their counts, "converged 3, joint_limit 2"
/// (or, count first, "3 converged, 2 joint_limit").
std::string statusList(const StatusCounts& counts, bool count_first = false)
{
	std::string text;
	for (const auto& [status, n] : byName(counts))
		text += (text.empty() ? "" : ", ") +
				(count_first ? std::to_string(n) + " " + status : status + " " + std::to_string(n));
	return text;
}

// ----------------------------------------------------------- the verdict

/// The robot of a configuration: the arm's URDF file name, or the model's word.
std::string robotName(const robot::RobotOptions& r)
{
	return r.chain ? fs::path(r.urdf_file).stem().string() : std::string(toString(r.model));
}

std::string perturbationName(const ExperimentConfig& c)
{
	std::string text;
	for (const auto& [key, value] : c.perturbations()) text += (text.empty() ? "" : " ") + key + "=" + value;
	return text.empty() ? "none" : text;
}

/// Each section's start kind: its `starts` word ([random.NAME]), "grid"
/// ([sweep.NAME]), "listed" (the [campaign] experiments).
std::string startKind(const config::ConfigText& campaign_text, const std::string& group)
{
	if (group.rfind("random.", 0) == 0)
		return config::rawValue(campaign_text, group, "starts").value_or(toString(StartOptions().kind));
	return group.rfind("sweep.", 0) == 0 ? "grid" : "listed";
}

/// The values in order of first appearance, and each one's index.
class Values
{
   public:
	std::size_t index(const std::string& v)
	{
		const auto [it, added] = index_.emplace(v, order_.size());
		if (added) order_.push_back(v);
		return it->second;
	}
	const std::vector<std::string>& order() const { return order_; }

   private:
	std::map<std::string, std::size_t> index_;
	std::vector<std::string> order_;
};
}  // namespace

Verdict verdict(const CampaignPlan& plan, const std::vector<RunSummary>& records)
{
	const auto campaign_text = config::ConfigText::fromText(plan.effective_ini, plan.file);
	enum Dimension
	{
		RobotKey,
		TaskKey,
		PerturbationKey,
		StrategyKey,
		StartKey,
		Dimensions
	};
	std::array<Values, Dimensions> values;
	std::map<std::string, std::size_t> kind_of_group;
	struct Counts
	{
		int finished = 0, successes = 0;
	};
	std::map<std::array<std::size_t, Dimensions>, Counts> cells;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const PlannedRun& run = plan.runs[i];
		if (!run.config) continue;
		const ExperimentConfig& c = *run.config;
		auto kind = kind_of_group.find(run.group);
		if (kind == kind_of_group.end())
			kind = kind_of_group.emplace(run.group, values[StartKey].index(startKind(campaign_text, run.group))).first;
		const std::array<std::size_t, Dimensions> at = {
			values[RobotKey].index(robotName(c.robot)), values[TaskKey].index(toString(c.target.type)),
			values[PerturbationKey].index(perturbationName(c)),
			values[StrategyKey].index(control::strategyName(c.controller)), kind->second};
		Counts& n = cells[at];
		if (!isFinal(records[i].status)) continue;
		++n.finished;
		n.successes += solved(records[i]);
	}

	Verdict v;
	v.start_kinds = values[StartKey].order();
	const char* names[] = {"robot", "task", "perturbation"};
	std::vector<int> shown;	 // the row dimensions with more than one value
	for (int d = RobotKey; d < StrategyKey; ++d)
		if (values[d].order().size() > 1)
		{
			shown.push_back(d);
			v.dimensions.push_back(names[d]);
		}
	v.dimensions.push_back("strategy");
	shown.push_back(StrategyKey);

	// The rows in order of (robot, task, perturbation, strategy), each by
	// first appearance: std::map orders the indices so.
	const auto rowKey = [](const std::array<std::size_t, Dimensions>& at) {
		return std::array<std::size_t, StartKey>{at[RobotKey], at[TaskKey], at[PerturbationKey], at[StrategyKey]};
	};
	std::map<std::array<std::size_t, StartKey>, std::size_t> row_of;
	for (const auto& cell : cells) row_of.emplace(rowKey(cell.first), 0);
	for (auto& [row_key, index] : row_of)
	{
		index = v.rows.size();
		Verdict::Row row;
		for (const int d : shown) row.keys.push_back(values[d].order()[row_key[d]]);
		row.cells.resize(v.start_kinds.size());
		v.rows.push_back(std::move(row));
	}
	for (const auto& [at, n] : cells)
	{
		VerdictCell& cell = v.rows[row_of.at(rowKey(at))].cells[at[StartKey]];
		cell.finished = n.finished;
		cell.successes = n.successes;
		if (n.finished > 0)
		{
			cell.rate = static_cast<double>(n.successes) / n.finished;
			cell.interval = wilsonInterval(n.successes, n.finished);
		}
	}

	// The best of each column within each block of rows of the same robot,
	// task and perturbation.
	std::map<std::array<std::size_t, StrategyKey>, std::vector<std::size_t>> blocks;
	for (const auto& [row_key, index] : row_of)
		blocks[{row_key[RobotKey], row_key[TaskKey], row_key[PerturbationKey]}].push_back(index);
	for (const auto& [block, rows] : blocks)
		for (std::size_t col = 0; col < v.start_kinds.size(); ++col)
		{
			double best = -1;
			int candidates = 0;
			for (const std::size_t r : rows)
				if (const VerdictCell& c = v.rows[r].cells[col]; c.finished > 0)
				{
					best = std::max(best, c.rate);
					++candidates;
				}
			if (candidates < 2) continue;
			for (const std::size_t r : rows)
				if (VerdictCell& c = v.rows[r].cells[col]; c.finished > 0 && c.rate == best) c.best = true;
		}
	return v;
}

std::string jointsAtLimit(const RunSummary& r)
{
	std::string at_limit;
	for (const int j : r.joints_at_limit) at_limit += (at_limit.empty() ? "" : " ") + std::to_string(j);
	return at_limit;
}

namespace
{
/// The figure names of a run, if its folder has its figures.
std::vector<std::string> runFigures(const fs::path& out, const PlannedRun& run)
{
	if (!run.config || !fs::exists(out / run.name / "plots")) return {};
	return experiment::figureNames(run.config->target.type == vision::TargetType::Line);
}

/// Links to a run's figures, separated by spaces.
Text figureLinks(const fs::path& out, const PlannedRun& run)
{
	Text links;
	for (const auto& f : runFigures(out, run))
		links += Text(links.empty() ? "" : " ") + hyperlink(f, run.name + "/plots/" + f + ".png");
	return links;
}
}  // namespace

RunsTable::RunsTable(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats, fs::path out)
	: plan_(&plan), records_(&records), stats_(&stats), out_(std::move(out)), group_of_(plan.runs.size())
{
	std::vector<std::string> labels;
	for (std::size_t k = 0; k < stats.groups.size(); ++k)
	{
		labels.push_back(stats.groups[k].label);
		for (const std::size_t i : stats.groups[k].runs) group_of_[i] = k;
	}
	names_ = campaign::groupNames(labels);
}

const std::vector<RunsTable::Column>& RunsTable::columns()
{
	static const std::vector<Column> columns = {
		{"name", "run"},
		{"group", "group"},
		{"overrides", "overrides"},
		{"status", "status"},
		{"frames", "frames"},
		{"err", "final error (px)"},
		{"margin", "min limit margin"},
		{"limits", "joints at limit"},
		{"scale", "task scale min"},
		{"wall", "wall (s)"},
		{"", "rerun"}};
	return columns;
}

std::vector<Cell> RunsTable::row(std::size_t i) const
{
	const PlannedRun& run = plan_->runs[i];
	const RunSummary& r = (*records_)[i];
	Text rerun = code(rerunCommand(run));
	if (full())
		if (Text links = figureLinks(out_, run); !links.empty()) rerun += " " + links;
	return {
		full() ? hyperlink(run.name, run.name + "/summary.json") : Text(run.name),
		names_[group_of_[i]],
		joined(visibleOverrides(run), " "),
		std::string(toString(r.status)) + (r.error.empty() ? "" : ": " + r.error),
		count(static_cast<std::size_t>(std::max(0, r.frames))),
		number(r.final_err_px, "%.3f"),
		number(r.min_limit_margin, "%.4f"),
		jointsAtLimit(r),
		number(r.task_scale_min, "%.4f"),
		number(r.wall_time_s, "%.3f"),
		std::move(rerun)};
}

namespace
{
// ---------------------------------------------------------- the sections

Section verdictSection(const CampaignPlan& plan, const std::vector<RunSummary>& records, const DrawnFigures& figures)
{
	const Verdict v = verdict(plan, records);
	Section s{"Verdict", {}, true};
	if (v.rows.empty())
		s.blocks.push_back(Paragraph{"No planned run has a valid configuration: no success rate to compare."});
	else
	{
		std::vector<std::string> apart(v.dimensions.begin(), v.dimensions.end() - 1);
		s.blocks.push_back(Paragraph{
			"The success rate (converged, no joint ever at a hard stop) of each strategy from each kind of start, "
			"over the runs that ended on their own, with its 95 % Wilson interval and their count; the best of each "
			"column in bold" +
			(apart.empty() ? std::string() : " (among the rows of the same " + joined(apart, ", ") + ")") +
			". Every group below, in the statistics and the figure."});
		Table t{"verdict-matrix", v.dimensions, {}, true};
		t.columns.insert(t.columns.end(), v.start_kinds.begin(), v.start_kinds.end());
		for (const auto& row : v.rows)
		{
			std::vector<Cell> cells(row.keys.begin(), row.keys.end());
			for (const VerdictCell& c : row.cells)
			{
				if (c.finished == 0)
				{
					cells.push_back(Cell::numeric({}, std::nan("")));
					continue;
				}
				const std::string rate = percent(c.rate);
				cells.push_back(Cell::numeric(
					(c.best ? bold(rate) : Text(rate)) + " " + interval(c.interval) + ", " +
						std::to_string(c.finished) + " runs" + (c.best ? ", best" : ""),
					c.rate));
			}
			t.rows.push_back(std::move(cells));
		}
		s.blocks.push_back(std::move(t));
	}
	if (std::find(figures.names.begin(), figures.names.end(), "success_rate") != figures.names.end())
		s.blocks.push_back(Figures{{"success_rate"}});
	return s;
}

Section planSection(const CampaignPlan& plan, const CampaignStatistics& stats)
{
	std::map<std::string, std::size_t> runs_of;
	for (const auto& run : plan.runs) ++runs_of[run.group];
	Definitions d;
	d.entries.emplace_back("Campaign file", code(fs::absolute(plan.file).lexically_normal().string()));
	if (!plan.overrides.empty())
	{
		Text overrides;
		for (const auto& o : plan.overrides) overrides += Text(overrides.empty() ? "" : " ") + code(o);
		d.entries.emplace_back("Overrides (--set)", overrides);
	}
	d.entries.emplace_back(
		"Runs", std::to_string(plan.runs.size()) + " in " + std::to_string(stats.groups.size()) + " groups, outputs " +
					toString(plan.run_outputs));
	d.entries.emplace_back("tfservo", kVersion);
	d.entries.emplace_back(
		"Plan hash", code(planHash(plan)) +
						 " (of every run's name, file and overrides; each run's configuration hash is in report.html's "
						 "runs)");

	Table sections{"plan-sections", {"section", "runs", "keys"}, {}, false};
	const auto text = config::ConfigText::fromText(plan.effective_ini, plan.file);
	for (const auto& section : text.sections())
	{
		std::vector<std::string> keys;
		text.getAllKeys(section, keys);
		Text values;
		for (const auto& key : keys)
			values +=
				Text(values.empty() ? "" : " ") + code(key + " = " + config::rawValue(text, section, key).value_or(""));
		// [campaign] plans the listed experiments.
		const auto runs = runs_of.find(section == "campaign" ? "experiments" : section);
		sections.rows.push_back(
			{section,
			 runs != runs_of.end()	 ? count(runs->second)
			 : section == "campaign" ? count(0)
									 : Cell(),
			 std::move(values)});
	}
	return {
		"Plan",
		{std::move(d),
		 Paragraph{"The campaign file's sections as read, the overrides applied: the runs each plans, "
				   "and its keys."},
		 std::move(sections)}};
}

Section statisticsSection(const CampaignStatistics& stats)
{
	bool scales = false;
	for (const auto& g : stats.groups) scales = scales || g.task_scale_runs > 0;
	Table t{
		"group-statistics",
		{"group", "runs", "finished", "solved", "success rate", "95 % interval", "frames median", "frames p90",
		 "frames max", "margin min", "margin p5", "margin median"},
		{},
		true};
	if (scales) t.columns.insert(t.columns.end(), {"task scale min", "task scale p5", "task scale median"});
	t.columns.push_back("statuses");
	for (const auto& g : stats.groups)
	{
		std::vector<Cell> row = {
			g.label,
			count(g.runs.size()),
			count(static_cast<std::size_t>(g.finished)),
			count(static_cast<std::size_t>(g.successes)),
			Cell::numeric(percent(g.success_rate), g.success_rate),
			Cell::numeric(g.finished ? interval(g.success_interval) : "", g.success_interval.low),
			number(g.frames_median, "%.1f"),
			number(g.frames_p90, "%.1f"),
			number(g.frames_max, "%.0f"),
			number(g.margin_min, "%.3g"),
			number(g.margin_p5, "%.4f"),
			number(g.margin_median, "%.4f")};
		if (scales)
			for (const double v : {g.task_scale_min, g.task_scale_p5, g.task_scale_median})
				row.push_back(number(v, "%.4f"));
		row.push_back(statusList(g.counts));
		t.rows.push_back(std::move(row));
	}
	return {
		"Statistics per group",
		{Paragraph{"Solved: converged with no joint ever at a hard stop (min limit margin > 0). The rate is over the "
				   "runs that ended on their own (converged, joint_limit, target_lost, max_frames), with its 95 % "
				   "Wilson score interval; frames over the converged runs, margins over the finished runs "
				   "(quantiles of type 7)."},
		 std::move(t)}};
}

/// A list of starts (1-based), the first 200 of them.
std::string startList(const std::vector<int>& starts)
{
	constexpr std::size_t kListed = 200;
	std::string s;
	for (std::size_t k = 0; k < starts.size() && k < kListed; ++k) s += (k ? ", " : "") + std::to_string(starts[k] + 1);
	if (starts.size() > kListed) s += " and " + std::to_string(starts.size() - kListed) + " more";
	return s.empty() ? std::string("none") : s;
}

Section pairsSection(const CampaignStatistics& stats, const std::vector<std::string>& names)
{
	Table t{"pairs", {"A", "B", "starts", "A solves, B does not", "B solves, A does not"}, {}, false};
	List starts{{}, true};
	for (std::size_t p = 0; p < stats.pairs.size(); ++p)
	{
		const auto& c = stats.pairs[p];
		t.rows.push_back(
			{stats.groups[c.a].label, stats.groups[c.b].label, count(static_cast<std::size_t>(c.starts)),
			 count(static_cast<std::size_t>(c.a_not_b)), count(static_cast<std::size_t>(c.b_not_a))});
		const std::string& a = names[c.a];
		const std::string& b = names[c.b];
		const std::string view = "report.html#pair=" + std::to_string(p);
		starts.items.push_back(
			{bold(a) + " against " + bold(b) + ": " + std::to_string(c.a_only_starts.size()) + " and " +
				 std::to_string(c.b_only_starts.size()) + " starts solved by one alone",
			 a + " solves, " + b + " does not (" + hyperlink("show their runs", view + "a") + "): starts " +
				 startList(c.a_only_starts) + ".",
			 b + " solves, " + a + " does not (" + hyperlink("show their runs", view + "b") + "): starts " +
				 startList(c.b_only_starts) + "."});
	}
	Section s{
		"Paired comparisons",
		{Paragraph{"Groups with the same random starts, compared start by start over the starts finished in both."},
		 std::move(t)}};
	if (stats.pairs_left_out > 0)
		s.blocks.push_back(Paragraph{std::to_string(stats.pairs_left_out) + " more pairs are left out."});
	s.blocks.push_back(Heading{"Start by start"});
	s.blocks.push_back(std::move(starts));
	return s;
}

Section failuresSection(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats)
{
	Section s{"First failures", {Paragraph{"Each runs again on its own, with its files, by the command shown."}}};
	for (const auto& g : stats.groups)
	{
		if (g.first_failures.empty()) continue;
		s.blocks.push_back(Heading{g.label});
		List failures;
		for (const std::size_t i : g.first_failures)
		{
			const RunSummary& r = records[i];
			failures.items.push_back(
				{plan.runs[i].name + ": " + toString(r.status) + " after " + std::to_string(r.frames) +
					 " frames, min limit margin " + formatNumber(r.min_limit_margin, "%.4f"),
				 code(rerunCommand(plan.runs[i]))});
		}
		s.blocks.push_back(std::move(failures));
	}
	return s;
}

Section figuresSection(const CampaignStatistics& stats, const DrawnFigures& figures)
{
	Section s{"Figures", {}};
	if (figures.groups < stats.groups.size())
		s.blocks.push_back(Paragraph{
			"The first " + std::to_string(figures.groups) + " of the " + std::to_string(stats.groups.size()) +
			" groups (the table above has them all)."});
	if (!figures.error.empty())
	{
		s.blocks.push_back(Paragraph{"No figures: " + figures.error});
		return s;
	}
	Figures shown;	// the success rate is the verdict's
	for (const auto& name : figures.names)
		if (name != "success_rate") shown.names.push_back(name);
	s.blocks.push_back(std::move(shown));
	s.blocks.push_back(
		Paragraph{"PNG and SVG in " + code("plots/") + "; " + code("gnuplot figures.gp") + " there redraws them."});
	return s;
}

// ------------------------------------------- the joints, as the paper's

/// q in the paper's units (mm, deg), as a table's row.
std::vector<Cell> displayRow(Text label, const JointVectorX& q, const JointUnits& units = robot::kGantryUnits)
{
	const JointVectorX d = units.toDisplay(q);
	std::vector<Cell> row = {std::move(label)};
	for (int i = 0; i < d.size(); ++i) row.push_back(number(d[i], "%.0f"));
	return row;
}

/// A joint table's columns: the rows' headings, then q1 (mm) ... qN (deg).
std::vector<std::string> jointColumns(const JointUnits& units)
{
	std::vector<std::string> columns = {""};
	for (int i = 0; i < units.joints; ++i)
		columns.push_back("q" + std::to_string(i + 1) + " (" + units.displayName(i) + ")");
	return columns;
}

/// The last joint position of a run's trace (its robot's `joints`), if it has one.
std::optional<JointVectorX> finalPosition(const fs::path& out, const std::string& run, int joints)
{
	const fs::path trace = out / run / "trace.csv";
	if (!fs::exists(trace)) return std::nullopt;
	const record::TraceReader t(trace.string());
	if (!t.rows()) return std::nullopt;
	JointVectorX q(joints);
	for (int a = 0; a < joints; ++a) q[a] = t.column("q" + std::to_string(a + 1)).back();
	return q;
}

/// Table 1 / Table 2 of the paper: one table per start (limits, initial
/// position, rho), the final position of each run from its trace.
Section jointsSection(const CampaignPlan& plan, const std::vector<RunSummary>& records, const fs::path& out)
{
	std::vector<std::string> keys;
	std::map<std::string, std::vector<std::size_t>> groups;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const auto& c = plan.runs[i].config;
		if (!c) continue;
		const std::string key = c->robot.urdf_path +
								config::formatVector(c->robot.q_init.data(), c->robot.q_init.size()) +
								config::formatVector(c->robot.limits.q_min.data(), c->robot.limits.q_min.size()) +
								config::formatVector(c->robot.limits.q_max.data(), c->robot.limits.q_max.size()) +
								config::formatDouble(c->controller.secondary.rho);
		if (!groups.count(key)) keys.push_back(key);
		groups[key].push_back(i);
	}
	Section s{"Joint positions (as the paper's Tables 1 and 2, mm and deg)", {}};
	for (const auto& key : keys)
	{
		const auto& members = groups[key];
		const ExperimentConfig& c = *plan.runs[members.front()].config;
		const JointLimitsX& lim = c.robot.limits;
		const JointUnits& units = c.robot.units;
		const double rho = c.controller.secondary.rho;
		if (const auto robot = c.robot.recordedName()) s.blocks.push_back(Paragraph{*robot + ":"});
		Table t{"", jointColumns(units), {}, false};
		t.rows.push_back(displayRow("Joint limit max", lim.q_max, units));
		t.rows.push_back(displayRow("Joint limit min", lim.q_min, units));
		t.rows.push_back(displayRow("Initial joint position", c.robot.q_init, units));
		t.rows.push_back(
			displayRow("Act. threshold max (rho = " + config::formatDouble(rho) + ")", lim.activationMax(rho), units));
		t.rows.push_back(displayRow("Act. threshold min", lim.activationMin(rho), units));
		for (const std::size_t i : members)
		{
			const auto& run = plan.runs[i];
			const std::optional<JointVectorX> q = finalPosition(out, run.name, c.robot.joints());
			if (!q) continue;
			t.rows.push_back(displayRow(
				"Final position: " + run.name + " (" + control::strategyName(run.config->controller) + ", " +
					toString(records[i].status) + ", " + std::to_string(records[i].frames) + " frames)",
				*q, units));
		}
		s.blocks.push_back(std::move(t));
	}
	return s;
}

/// q in the paper's units, space separated.
std::string toDisplayRow(const Vector6d& q)
{
	const JointVectorX d = robot::kGantryUnits.toDisplay(q);
	std::string text;
	for (int i = 0; i < robot::kGantryJoints; ++i) text += (i ? " " : "") + formatNumber(d[i], "%.0f");
	return text + " mm/deg";
}

/// One published final position against a run's: the table's three rows
/// (published, tfservo, difference with the residual) and the residual's
/// words.
Text comparison(const PublishedResult& ref, const JointVectorX& q, const std::string& run_label, Table& table)
{
	const Vector6d diff = q - ref.final_q;
	const JointVectorX diff_display = robot::kGantryUnits.toDisplay(diff);
	double residual = 0;
	int within = 0;
	std::vector<Cell> diff_row = {"difference"};
	std::string excluded;
	for (int a = 0; a < robot::kGantryJoints; ++a)
	{
		const bool in = std::find(ref.excluded.begin(), ref.excluded.end(), a + 1) == ref.excluded.end();
		const bool close = std::abs(diff[a]) <= ref.tolerance[a];
		within += close;
		if (in) residual += std::pow(diff[a] / ref.tolerance[a], 2);
		if (!in) excluded += (excluded.empty() ? "q" : ", q") + std::to_string(a + 1);
		// A joint beyond its tolerance in bold; an excluded one in brackets.
		const std::string d = formatNumber(diff_display[a], "%+.0f");
		const Text cell = close ? Text(d) : bold(d);
		diff_row.push_back(Cell::numeric(in ? cell : "(" + cell + ")", diff_display[a]));
	}
	table.rows.push_back(displayRow(bold(ref.source), ref.final_q));
	table.rows.push_back(displayRow(run_label, q));
	for (auto* row : {&table.rows[table.rows.size() - 2], &table.rows.back()}) row->emplace_back();
	diff_row.push_back(number(residual, "%.2f"));
	table.rows.push_back(std::move(diff_row));
	return ": residual " + formatNumber(residual, "%.2f") + (excluded.empty() ? "" : " (without " + excluded + ")") +
		   ", " + std::to_string(within) + " of 6 joints within tolerance (" + toDisplayRow(ref.tolerance) + ").";
}

/// The published results against the runs: one table (per result with a
/// final position: the published row, the run's, their difference and the
/// residual), then per result its fitted values, its figures next to the
/// published ones and its note.
Section referencesSection(const CampaignPlan& plan, const std::vector<RunSummary>& records, const fs::path& out)
{
	Table table{"", jointColumns(robot::kGantryUnits), {}, false};
	table.columns.push_back("residual");
	List details;
	for (const auto& ref : plan.references)
	{
		const auto it =
			std::find_if(plan.runs.begin(), plan.runs.end(), [&](const PlannedRun& r) { return r.name == ref.run; });
		const RunSummary& record = records[static_cast<std::size_t>(it - plan.runs.begin())];
		const std::string outcome =
			std::string(toString(record.status)) + ", " + std::to_string(record.frames) + " frames";
		Text line = bold(ref.source) + ", run " + hyperlink(ref.run, ref.run + "/summary.json");
		const std::optional<JointVectorX> q = finalPosition(out, ref.run, robot::kGantryJoints);
		if (!ref.hasFinal())
			line += " (" + outcome + ").";
		else if (q)
			line += comparison(ref, *q, ref.run + " (" + outcome + ")", table);
		else
			line += ": no trace (" + outcome + ").";
		if (!ref.fitted.empty() && it->config)
		{
			const auto effective = config::ConfigText::fromText(it->config->effectiveIni(), ref.run);
			line += " Fitted:";
			std::string sep = " ";
			for (const auto& key : ref.fitted)
			{
				const auto dot = key.find('.');
				line += sep + code(
								  key + " = " +
								  config::rawValue(effective, key.substr(0, dot), key.substr(dot + 1)).value_or(""));
				sep = ", ";
			}
			line += ".";
		}
		const Text links = figureLinks(out, *it);
		if (!ref.figures.empty() || !links.empty())
			line += " Figures" + (ref.figures.empty() ? std::string() : " (paper: " + ref.figures + ")") + ": " +
					(links.empty() ? Text("not drawn (output.plots = false).") : links);
		details.items.push_back({std::move(line)});
		if (!ref.note.empty()) details.items.back().push_back(ref.note);
	}
	return {
		"Against the published results",
		{Paragraph{"Per published result: its row, the run's final position, their difference (tfservo - published; "
				   "beyond the tolerance in bold, joints left out of the residual in brackets) and the residual, the "
				   "sum of ((tfservo - published) / tolerance)^2 over the other joints."},
		 std::move(table), std::move(details)}};
}

/// "From FILE: N runs (counts), W s wall time." and where the runs are.
Text summaryLine(const CampaignPlan& plan, const CampaignResult& result)
{
	return "From " + code(plan.file) + ": " + std::to_string(result.records.size()) + " runs (" +
		   statusList(countStatuses(result.records), true) +
		   (std::isfinite(result.wall_time_s) ? "), " + formatNumber(result.wall_time_s, "%.1f") + " s wall time."
											  : std::string("), read back from the campaign folder (--report-only).")) +
		   " One row per run in " + code("campaign.csv") + ", every run in " + code("report.html") + ".";
}
}  // namespace

Report buildReport(
	const CampaignPlan& plan, const CampaignResult& result, const CampaignStatistics& stats,
	const DrawnFigures& figures, const fs::path& out)
{
	const std::vector<RunSummary>& records = result.records;
	Report report{"Campaign " + plan.name, {}, {}, RunsTable(plan, records, stats, out), true};
	if (!plan.description.empty()) report.intro.push_back(Paragraph{plan.description});
	report.intro.push_back(Paragraph{summaryLine(plan, result)});

	report.sections.push_back(verdictSection(plan, records, figures));
	report.sections.push_back(planSection(plan, stats));
	report.sections.push_back(statisticsSection(stats));
	if (!stats.pairs.empty()) report.sections.push_back(pairsSection(stats, report.runs.groupNames()));
	bool failures = false;
	for (const auto& g : stats.groups) failures = failures || !g.first_failures.empty();
	if (failures) report.sections.push_back(failuresSection(plan, records, stats));
	if (!figures.names.empty() || !figures.error.empty()) report.sections.push_back(figuresSection(stats, figures));
	report.runs_in_markdown = plan.run_outputs == RunOutputs::Full;
	if (report.runs_in_markdown)
	{
		report.sections.push_back(jointsSection(plan, records, out));
		if (!plan.references.empty()) report.sections.push_back(referencesSection(plan, records, out));
	}
	return report;
}
}  // namespace report
}  // namespace tfservo::campaign
