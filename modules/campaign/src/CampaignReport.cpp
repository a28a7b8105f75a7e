#include "tfservo/campaign/CampaignReport.h"

#include <tfservo/campaign/CampaignStatistics.h>
#include <tfservo/campaign/HtmlReport.h>
#include <tfservo/config/ConfigText.h>
#include <tfservo/config/readers.h>
#include <tfservo/core/text.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/record/atomic_file.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

namespace tfservo::campaign
{
using experiment::ExperimentConfig;
using experiment::Figure;
using experiment::gnuplotString;
using experiment::PlotError;
namespace fs = std::filesystem;

namespace
{
/// A text cell of campaign.csv (its numbers are never text cells): one
/// line of valid UTF-8 (text.h's printable), a ' first when it begins with
/// = + - or @, which a spreadsheet would evaluate as a formula (OWASP's
/// rule), and in double quotes (RFC 4180, a quote doubled) when it holds a
/// comma or a quote.
std::string csvField(const std::string& text)
{
	std::string s = printable(text);
	if (!s.empty() && std::string("=+-@").find(s.front()) != std::string::npos) s.insert(0, "'");
	if (s.find_first_of(",\"") == std::string::npos) return s;
	std::string q = "\"";
	for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
	return q + "\"";
}

std::string joined(const std::vector<std::string>& v, const char* sep)
{
	std::string s;
	for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
	return s;
}

std::string fmt(double v, const char* format = "%.3f")
{
	if (!std::isfinite(v)) return "";
	char buf[48];
	std::snprintf(buf, sizeof(buf), format, v);
	return buf;
}

void writeCsv(const CampaignPlan& plan, const std::vector<RunSummary>& records, const fs::path& path)
{
	record::AtomicFile f(path.string(), record::Durability::Synced);
	f << "name,group,overrides,status,frames,final_err_px,min_limit_margin,wall_time_s,error\n";
	for (std::size_t i = 0; i < records.size(); ++i)
	{
		const auto& r = records[i];
		f << csvField(plan.runs[i].name) + ',' + csvField(plan.runs[i].groupLabel()) + ',' +
				 csvField(joined(visibleOverrides(plan.runs[i]), " ")) + ',' + toString(r.status) + ',' +
				 std::to_string(r.frames) + ',' + fmt(r.final_err_px, "%.17g") + ',' +
				 fmt(r.min_limit_margin, "%.17g") + ',' + fmt(r.wall_time_s, "%.17g") + ',' + csvField(r.error) + '\n';
	}
	f.commit();
}

/// q in the paper's units (mm, deg), as table cells.
std::string displayRow(const std::string& label, const JointVectorX& q, const JointUnits& units = kGantryUnits)
{
	const JointVectorX d = units.toDisplay(q);
	std::string row = "| " + label + " |";
	for (int i = 0; i < d.size(); ++i) row += " " + fmt(d[i], "%.0f") + " |";
	return row + "\n";
}

/// The joint table's header: q1 (mm) ... qN (deg).
std::string jointHeader(const JointUnits& units, const std::string& last_column = "")
{
	std::string head = "| |", rule = "| --- |";
	for (int i = 0; i < units.joints; ++i)
	{
		head += " q" + std::to_string(i + 1) + " (" + units.displayName(i) + ") |";
		rule += " --- |";
	}
	if (!last_column.empty())
	{
		head += " " + last_column + " |";
		rule += " --- |";
	}
	return head + "\n" + rule + "\n";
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

/// The figure links of a run, if it has its figures.
std::string figureLinks(const fs::path& out, const PlannedRun& run)
{
	std::string links;
	if (run.config && fs::exists(out / run.name / "plots"))
		for (const auto& f : experiment::figureNames(run.config->target.type == vision::TargetType::Line))
			links += "[" + f + "](" + run.name + "/plots/" + f + ".png) ";
	return links;
}

/// q in the paper's units, space separated.
std::string toDisplayRow(const Vector6d& q)
{
	const JointVectorX d = kGantryUnits.toDisplay(q);
	std::string text;
	for (int i = 0; i < kJoints; ++i) text += (i ? " " : "") + fmt(d[i], "%.0f");
	return text + " mm/deg";
}

/// One published final position against a run's: the table's three rows
/// (published, tfservo, difference with the residual) and the residual's
/// sentence.
void comparison(
	const PublishedResult& ref, const JointVectorX& q, const std::string& run_label, std::string& table,
	std::string& details)
{
	const Vector6d diff = q - ref.final_q;
	const JointVectorX diff_display = kGantryUnits.toDisplay(diff);
	double residual = 0;
	int within = 0;
	std::string diff_row = "| difference |", excluded;
	for (int a = 0; a < kJoints; ++a)
	{
		const bool in = std::find(ref.excluded.begin(), ref.excluded.end(), a + 1) == ref.excluded.end();
		const bool close = std::abs(diff[a]) <= ref.tolerance[a];
		within += close;
		if (in) residual += std::pow(diff[a] / ref.tolerance[a], 2);
		if (!in) excluded += (excluded.empty() ? "q" : ", q") + std::to_string(a + 1);
		// A joint beyond its tolerance in bold; an excluded one in brackets.
		const std::string d = fmt(diff_display[a], "%+.0f");
		const std::string cell = close ? d : "**" + d + "**";
		diff_row += " " + (in ? cell : "(" + cell + ")") + " |";
	}
	for (const auto& [label, v] :
		 {std::pair<std::string, JointVectorX>{"**" + markdownText(ref.source) + "**", ref.final_q}, {run_label, q}})
	{
		table += displayRow(label, v);
		table.insert(table.size() - 1, " |");
	}
	table += diff_row + " " + fmt(residual, "%.2f") + " |\n";
	details += ": residual " + fmt(residual, "%.2f") + (excluded.empty() ? "" : " (without " + excluded + ")") + ", " +
			   std::to_string(within) + " of 6 joints within tolerance (" + toDisplayRow(ref.tolerance) + ").";
}

/// The published results against the runs: one table (per result with a
/// final position: the published row, the run's, their difference and the
/// residual), then per result its fitted values, its figures next to the
/// published ones and its note.
std::string referencesSection(const CampaignPlan& plan, const std::vector<RunSummary>& records, const fs::path& out)
{
	std::string table = jointHeader(kGantryUnits, "residual");
	std::string details;
	for (const auto& ref : plan.references)
	{
		const auto it =
			std::find_if(plan.runs.begin(), plan.runs.end(), [&](const PlannedRun& r) { return r.name == ref.run; });
		const RunSummary& record = records[static_cast<std::size_t>(it - plan.runs.begin())];
		const std::string outcome =
			std::string(toString(record.status)) + ", " + std::to_string(record.frames) + " frames";
		details += "\n- **" + markdownText(ref.source) + "**, run [" + markdownText(ref.run) + "](" + ref.run +
				   "/summary.json)";
		const std::optional<JointVectorX> q = finalPosition(out, ref.run, kJoints);
		if (!ref.hasFinal())
			details += " (" + outcome + ").";
		else if (q)
			comparison(ref, *q, markdownText(ref.run) + " (" + outcome + ")", table, details);
		else
			details += ": no trace (" + outcome + ").";
		if (!ref.fitted.empty() && it->config)
		{
			const auto effective = config::ConfigText::fromText(it->config->effectiveIni(), ref.run);
			details += " Fitted:";
			std::string sep = " ";
			for (const auto& key : ref.fitted)
			{
				const auto dot = key.find('.');
				details += sep + markdownCode(
									 key + " = " +
									 config::rawValue(effective, key.substr(0, dot), key.substr(dot + 1)).value_or(""));
				sep = ", ";
			}
			details += ".";
		}
		const std::string links = figureLinks(out, *it);
		if (!ref.figures.empty() || !links.empty())
			details += " Figures" +
					   (ref.figures.empty() ? std::string() : " (paper: " + markdownText(ref.figures) + ")") + ": " +
					   (links.empty() ? std::string("not drawn (output.plots = false).") : links);
		if (!ref.note.empty()) details += "\n  " + markdownText(ref.note);
	}
	return "\n## Against the published results\n\n"
		   "Per published result: its row, the run's final position, their difference (tfservo - published; "
		   "beyond the tolerance in bold, joints left out of the residual in brackets) and the residual, "
		   "the sum of ((tfservo - published) / tolerance)^2 over the other joints.\n\n" +
		   table + details + "\n";
}

std::string percent(double fraction) { return fmt(100 * fraction, "%.1f") + (std::isfinite(fraction) ? " %" : ""); }

/// A group's name in a figure: without the section kind and the
/// controller section ("classic secondary=none" for "random.classic
/// controller.secondary=none").
std::string figureLabel(std::string label)
{
	for (const char* prefix : {"random.", "sweep."})
		if (label.rfind(prefix, 0) == 0) label.erase(0, std::string(prefix).size());
	for (std::size_t at; (at = label.find("controller.")) != std::string::npos;) label.erase(at, 11);
	return label;
}

/// The frames-to-converge ECDF of a group as a gnuplot block: the fraction
/// of its finished runs converged within f frames (a run that did not
/// converge counts as never).
std::string ecdfBlock(const GroupStatistics& g, const std::vector<RunSummary>& records)
{
	std::map<int, int> converged;
	for (const std::size_t i : g.runs)
		if (records[i].status == RunStatus::Converged) ++converged[records[i].frames];
	std::string block = "0 0\n";
	int cumulated = 0;
	for (const auto& [frames, count] : converged)
	{
		cumulated += count;
		block +=
			std::to_string(frames) + " " + config::formatDouble(static_cast<double>(cumulated) / g.finished) + "\n";
	}
	return block;
}

/// A grid value as a figure's abscissa: the number, or a vector's first.
std::optional<double> level(std::string value)
{
	if (value.size() >= 2 && value.front() == '[' && value.back() == ']') value = value.substr(1, value.size() - 2);
	const auto words = gridTokens(value, false);
	if (words.empty()) return std::nullopt;
	char* end = nullptr;
	const double x = std::strtod(words[0].c_str(), &end);
	if (end != words[0].c_str() + words[0].size() || !std::isfinite(x)) return std::nullopt;
	return x;
}

/// A numeric grid key and its groups: per method (the group's label
/// without that key), the group index at each level.
struct Sweep
{
	std::string key;
	bool vector = false;  ///< its values are vectors: the abscissa is their first number
	std::map<std::string, std::map<double, std::size_t>> methods;
	std::vector<double> levels() const
	{
		std::vector<double> all;
		for (const auto& [method, at] : methods)
			for (const auto& [x, k] : at) all.push_back(x);
		std::sort(all.begin(), all.end());
		all.erase(std::unique(all.begin(), all.end()), all.end());
		return all;
	}
};

/// The keys swept over 3 levels or more by some method, in key order.
std::vector<Sweep> numericSweeps(const CampaignStatistics& stats)
{
	std::map<std::string, Sweep> by_key;
	for (std::size_t k = 0; k < stats.groups.size(); ++k)
	{
		const auto& g = stats.groups[k];
		if (!g.finished) continue;
		const auto words = gridTokens(g.label, false);
		for (std::size_t i = 1; i < words.size(); ++i)
		{
			const auto eq = words[i].find('=');
			if (eq == std::string::npos) continue;
			const std::string value = words[i].substr(eq + 1);
			const auto x = level(value);
			if (!x) continue;
			std::string method;
			for (std::size_t j = 0; j < words.size(); ++j)
				if (j != i) method += (method.empty() ? "" : " ") + words[j];
			Sweep& sweep = by_key[words[i].substr(0, eq)];
			sweep.key = words[i].substr(0, eq);
			sweep.vector = sweep.vector || value.front() == '[';
			sweep.methods[method][*x] = k;
		}
	}
	std::vector<Sweep> out;
	for (auto& [key, sweep] : by_key)
	{
		std::size_t most = 0;
		for (const auto& [method, at] : sweep.methods) most = std::max(most, at.size());
		if (most >= 3) out.push_back(std::move(sweep));
	}
	return out;
}

/// Labels (figureLabel's) without the start of the section names they all
/// share (a section named that start, then "latency" of latency and
/// latency_marey: "marey ..."): the names a figure's axis or legend shows.
std::vector<std::string> shortNames(const std::vector<std::string>& labels)
{
	if (labels.empty()) return {};
	auto section = [](const std::string& label) { return label.substr(0, label.find(' ')); };
	std::string common = section(labels.front());
	for (const auto& l : labels)
	{
		const std::string name = section(l);
		std::size_t n = 0;
		while (n < common.size() && n < name.size() && common[n] == name[n]) ++n;
		common.resize(n);
	}
	std::vector<std::string> names;
	for (const auto& label : labels)
	{
		const std::string name = section(label);
		std::string rest = label.substr(common.size());
		if (labels.size() < 2 || !(name == common || name[common.size()] == '_'))
			rest = label;  // no whole word to drop
		else if (!rest.empty() && (rest[0] == '_' || rest[0] == ' '))
			rest.erase(0, 1);
		names.push_back(rest.empty() ? label : rest);
	}
	return names;
}

/// The methods' names in a sweep's legend.
std::map<std::string, std::string> legendNames(const Sweep& sweep)
{
	std::vector<std::string> labels;
	for (const auto& [method, at] : sweep.methods) labels.push_back(figureLabel(method));
	const std::vector<std::string> names = shortNames(labels);
	std::map<std::string, std::string> by_method;
	std::size_t i = 0;
	for (const auto& [method, at] : sweep.methods) by_method[method] = names[i++];
	return by_method;
}

/// A success-rate axis ("x" or "y") zoomed to the intervals [low, high] it
/// shows, with room around them so that a rate of 0 or 1 stays off the
/// border.
std::string rateRange(const char* axis, double low, double high)
{
	const double pad = std::max(0.01, 0.05 * (high - low));
	return std::string("set ") + axis + "range [" + config::formatDouble(low - pad) + ":" +
		   config::formatDouble(high + pad) + "]\n";
}

/// Per swept numeric key: the success rate against its level, one curve
/// per method with its Wilson interval, the axis zoomed to the data; and
/// the frames-to-converge ECDF of each method at the middle level.
std::vector<Figure> sweepFigures(
	const CampaignStatistics& stats, const std::vector<RunSummary>& records,
	std::vector<std::pair<std::string, std::string>>& data)
{
	std::vector<Figure> figures;
	const std::string common = "set termoption noenhanced\n";
	for (const Sweep& sweep : numericSweeps(stats))
	{
		// A part of the figures' file names: a key read back from a group's
		// label may hold any character but a space.
		std::string id = sweep.key;
		for (char& c : id)
			if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
		const auto names = legendNames(sweep);
		const std::vector<double> levels = sweep.levels();
		const double middle = levels[levels.size() / 2];
		std::string rate_plot = "plot ", ecdf_plot = "plot ";
		double low = 1, high = 0;
		std::size_t m = 0;
		for (const auto& [method, at] : sweep.methods)
		{
			std::string block;
			for (const auto& [x, k] : at)
			{
				const auto& g = stats.groups[k];
				block += config::formatDouble(x) + " " + config::formatDouble(g.success_rate) + " " +
						 config::formatDouble(g.success_interval.low) + " " +
						 config::formatDouble(g.success_interval.high) + "\n";
				low = std::min(low, g.success_interval.low);
				high = std::max(high, g.success_interval.high);
			}
			const std::string name = id + "_" + std::to_string(m++);
			data.emplace_back(name, block);
			const std::string title = " title " + gnuplotString(names.at(method));
			rate_plot += std::string(rate_plot.size() > 5 ? ", " : "") + "$" + name +
						 " using 1:2:3:4 with yerrorlines lw 2 pt 7" + title;
			if (const auto it = at.find(middle); it != at.end())
			{
				data.emplace_back(name + "_ecdf", ecdfBlock(stats.groups[it->second], records));
				ecdf_plot += std::string(ecdf_plot.size() > 5 ? ", " : "") + "$" + name +
							 "_ecdf using 1:2 with steps lw 2" + title;
			}
		}
		const std::string x_label = sweep.key + (sweep.vector ? " (its first number)" : "");
		figures.push_back(
			{"success_vs_" + id, common + "set title " +
									 gnuplotString("Success rate against " + sweep.key + ", 95 % Wilson interval") +
									 "\nset xlabel " + gnuplotString(x_label) + "\nset ylabel 'success rate'\n" +
									 rateRange("y", low, high) + "set offsets graph 0.03, graph 0.03, 0, 0\n" +
									 "set key below\n" + rate_plot});
		if (ecdf_plot.size() > 5)
			figures.push_back(
				{"frames_ecdf_" + id,
				 common + "set title " +
					 gnuplotString(
						 "Frames to converge at " + sweep.key + " = " + config::formatDouble(middle) +
						 (sweep.vector ? " (first)" : "")) +
					 "\nset xlabel 'frames'\nset ylabel 'fraction of the finished runs'\nset yrange [0:1.05]\n"
					 "set key below\n" +
					 ecdf_plot});
	}
	return figures;
}

/// The groups' labels (figureLabel's) without the keys whose value is the
/// same in every group of their section (a section of one group is named
/// by its section alone): "large projection=large secondary=thresholds"
/// becomes "large" beside "paper secondary=none", "paper secondary=velocity".
std::vector<std::string> withoutConstantKeys(const std::vector<std::string>& labels)
{
	std::map<std::string, std::map<std::string, std::set<std::string>>> values;	 // section: key: values
	std::map<std::string, int> groups;
	std::vector<std::vector<std::string>> words;
	for (const auto& label : labels)
	{
		words.push_back(gridTokens(label, false));
		if (words.back().empty()) words.back().push_back(label);
		const std::string& section = words.back().front();
		++groups[section];
		for (std::size_t i = 1; i < words.back().size(); ++i)
		{
			const std::string& w = words.back()[i];
			const auto eq = w.find('=');
			values[section][w.substr(0, eq)].insert(eq == std::string::npos ? "" : w.substr(eq + 1));
		}
	}
	std::vector<std::string> out;
	for (const auto& w : words)
	{
		std::string name = w.front();
		for (std::size_t i = 1; i < w.size(); ++i)
			if (values[w.front()][w[i].substr(0, w[i].find('='))].size() > 1) name += " " + w[i];
		out.push_back(name);
	}
	return out;
}

}  // namespace

std::vector<std::string> visibleOverrides(const PlannedRun& run)
{
	std::vector<std::string> v;
	for (const auto& o : run.overrides)
		if (o.rfind("experiment.name=", 0) != 0) v.push_back(o);
	return v;
}

std::vector<std::string> groupNames(const std::vector<std::string>& labels)
{
	std::vector<std::string> shown;
	for (const auto& label : labels) shown.push_back(figureLabel(label));
	return shortNames(withoutConstantKeys(shown));
}

namespace
{
/// The left margin, in characters, that the longest name needs.
int labelMargin(const std::vector<std::string>& names)
{
	std::size_t longest = 0;
	for (const auto& name : names) longest = std::max(longest, name.size());
	return std::clamp(static_cast<int>(longest) + 2, 10, 70);
}

/// The groups a figure shows at most: beyond, its curves are no longer
/// told apart (and gnuplot takes minutes); the table has them all.
constexpr std::size_t kFigureGroups = 40;

/// The campaign's figures in out/plots/: success rate with its interval,
/// ECDF of the frames to converge, histogram of the min limit margin, one
/// entry or curve per group, for the first kFigureGroups groups. Returns
/// report.md's figure section.
std::string campaignFigures(
	const CampaignStatistics& stats, const std::vector<RunSummary>& records, const fs::path& out)
{
	const std::size_t n = std::min(stats.groups.size(), kFigureGroups);
	std::vector<std::string> labels;
	for (std::size_t k = 0; k < n; ++k) labels.push_back(stats.groups[k].label);
	const std::vector<std::string> names = groupNames(labels);
	// The groups' names as the tics' labels, not as strings of the data
	// block: a command's string is the one gnuplot reads literally.
	std::string rate, tics;
	double low = 1, high = 0, margin_max = 0;
	for (std::size_t k = 0; k < n; ++k)
	{
		const auto& g = stats.groups[k];
		if (!g.finished) continue;
		rate += std::to_string(k) + " " + config::formatDouble(g.success_rate) + " " +
				config::formatDouble(g.success_interval.low) + " " + config::formatDouble(g.success_interval.high) +
				"\n";
		// A tic's label is a format (gnuplot's gprintf): its '%' doubled.
		std::string tic;
		for (const char c : names[k]) tic += c == '%' ? std::string("%%") : std::string(1, c);
		tics += (tics.empty() ? "" : ", ") + gnuplotString(tic) + " " + std::to_string(k);
		low = std::min(low, g.success_interval.low);
		high = std::max(high, g.success_interval.high);
	}
	std::vector<std::pair<std::string, std::string>> data = {{"rate", rate}};
	std::string ecdf_plot = "plot ", margin_plot = "plot ";
	const double bin = 0.01;
	const int bins = 50;  // the margin is in [0, 0.5]
	std::vector<std::vector<double>> histogram(n, std::vector<double>(bins, 0.0));
	for (std::size_t k = 0; k < n; ++k)
	{
		const auto& g = stats.groups[k];
		if (!g.finished) continue;
		for (const std::size_t i : g.runs)
		{
			const RunSummary& r = records[i];
			if (isFinal(r.status) && std::isfinite(r.min_limit_margin))
			{
				histogram[k][std::clamp(static_cast<int>(r.min_limit_margin / bin), 0, bins - 1)] += 1.0 / g.finished;
				margin_max = std::max(margin_max, r.min_limit_margin);
			}
		}
		data.emplace_back("ecdf" + std::to_string(k), ecdfBlock(g, records));
		const std::string title = " title " + gnuplotString(names[k]);
		ecdf_plot += std::string(ecdf_plot.size() > 5 ? ", " : "") + "$ecdf" + std::to_string(k) +
					 " using 1:2 with steps lw 2" + title;
		margin_plot += std::string(margin_plot.size() > 5 ? ", " : "") + "$margin using 1:" + std::to_string(k + 2) +
					   " with histeps lw 2" + title;
	}
	std::string margins;
	for (int b = 0; b < bins; ++b)
	{
		margins += config::formatDouble((b + 0.5) * bin);
		for (std::size_t k = 0; k < n; ++k) margins += " " + config::formatDouble(histogram[k][b]);
		margins += "\n";
	}
	data.emplace_back("margin", margins);
	if (rate.empty()) return "";

	const std::string common = "set termoption noenhanced\n";
	// The curves' names beside the plot, where they cover no curve, one
	// line each: the figure as tall as they need.
	const std::string key = "set key outside right top Left reverse samplen 2\n";
	const int key_height = std::max(600, 140 + 17 * static_cast<int>(n));
	std::vector<Figure> figures = {
		// One row per group, its name on the left where it reads whole, the
		// rate axis zoomed to the intervals, the figure as tall as its rows.
		{"success_rate",
		 common +
			 "set title 'Success rate per group, 95 % Wilson interval'\n"
			 "set xlabel 'success rate (converged, no joint at a hard stop)'\n" +
			 rateRange("x", low, high) + "set yrange [" + std::to_string(n) + " - 0.5:-0.5]\nset ytics scale 0 (" +
			 tics + ")\nset lmargin " + std::to_string(labelMargin(names)) +
			 "\nset grid xtics noytics\nunset key\n"
			 "plot $rate using 2:1:3:4 with xerrorbars pt 7 ps 1.2 lw 2",
		 std::max(600, 120 + 22 * static_cast<int>(n))},
		{"frames_ecdf",
		 common +
			 "set title 'Frames to converge (ECDF of the finished runs)'\n"
			 "set xlabel 'frames'\nset ylabel 'fraction of the finished runs converged within N frames'\nset yrange "
			 "[0:1.05]\n" +
			 key + ecdf_plot,
		 key_height},
		{"limit_margin",
		 common +
			 "set title 'Min limit margin per run, 0.01 bins'\n"
			 "set xlabel 'min limit margin (of the range)'\n"
			 "set ylabel 'fraction of the finished runs'\nset xrange [0:" +
			 config::formatDouble(std::min(0.5, std::ceil((margin_max + bin) / bin) * bin)) + "]\n" + key + margin_plot,
		 key_height}};
	for (Figure& f : sweepFigures(stats, records, data)) figures.push_back(std::move(f));
	std::string md = "\n## Figures\n\n";
	if (n < stats.groups.size())
		md += "The first " + std::to_string(n) + " of the " + std::to_string(stats.groups.size()) +
			  " groups (the table above has them all).\n\n";
	try
	{
		experiment::drawFigures((out / "plots").string(), experiment::inlineData(data), figures);
		for (const auto& f : figures) md += "![" + f.name + "](plots/" + f.name + ".png) ";
		md += "\n\nPNG and SVG in `plots/`; `gnuplot figures.gp` there redraws them.\n";
	}
	catch (const PlotError& e)
	{
		md += "No figures: " + markdownText(e.what()) + "\n";
	}
	return md;
}

/// report.md as it is written: streamed to its file, and kept for
/// report.html but for the runs table, which grows with the runs (the page
/// has a table of its own).
class ReportText
{
   public:
	explicit ReportText(const fs::path& path) : file_(path.string()) {}
	ReportText& operator+=(const std::string& text)
	{
		file_ << text;
		if (kept_) text_ += text;
		return *this;
	}
	void keep(bool kept) { kept_ = kept; }
	/// Renames the file into place; returns the text kept.
	std::string commit()
	{
		file_.commit();
		return std::move(text_);
	}

   private:
	record::AtomicFile file_;
	std::string text_;
	bool kept_ = true;
};

/// report.md's statistics: per group, the paired comparisons, the first
/// failures with the command that reruns each, the figures.
void statisticsSection(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats,
	const fs::path& out, ReportText& md)
{
	bool scales = false;
	for (const auto& g : stats.groups) scales = scales || g.task_scale_runs > 0;
	md +=
		"## Statistics per group\n\n"
		"Solved: converged with no joint ever at a hard stop (min limit margin > 0). The rate is over the "
		"runs that ended on their own (converged, joint_limit, target_lost, max_frames), with its 95 % "
		"Wilson score interval; frames over the converged runs, margins over the finished runs "
		"(quantiles of type 7).\n\n";
	std::vector<std::string> columns = {"group",		"runs",			 "finished",	  "solved",
										"success rate", "95 % interval", "frames median", "frames p90",
										"frames max",	"margin min",	 "margin p5",	  "margin median"};
	if (scales) columns.insert(columns.end(), {"task scale min", "task scale p5", "task scale median"});
	columns.push_back("statuses");
	md += "| " + joined(columns, " | ") + " |\n|";
	for (std::size_t c = 0; c < columns.size(); ++c) md += " --- |";
	md += "\n";
	for (const auto& g : stats.groups)
	{
		std::string statuses, sep;
		for (const auto& [status, count] : byName(g.counts))
		{
			statuses += sep + status + " " + std::to_string(count);
			sep = ", ";
		}
		md +=
			"| " + markdownText(g.label) + " | " + std::to_string(g.runs.size()) + " | " + std::to_string(g.finished) +
			" | " + std::to_string(g.successes) + " | " + percent(g.success_rate) + " | " +
			(g.finished ? "[" + percent(g.success_interval.low) + ", " + percent(g.success_interval.high) + "]" : "") +
			" | " + fmt(g.frames_median, "%.1f") + " | " + fmt(g.frames_p90, "%.1f") + " | " +
			fmt(g.frames_max, "%.0f") + " | " + fmt(g.margin_min, "%.3g") + " | " + fmt(g.margin_p5, "%.4f") + " | " +
			fmt(g.margin_median, "%.4f") + " | " +
			(scales ? fmt(g.task_scale_min, "%.4f") + " | " + fmt(g.task_scale_p5, "%.4f") + " | " +
						  fmt(g.task_scale_median, "%.4f") + " | "
					: std::string()) +
			statuses + " |\n";
	}

	if (!stats.pairs.empty())
	{
		md +=
			"\n## Paired comparisons\n\n"
			"Groups with the same random starts, compared start by start over the starts finished in both.\n\n"
			"| A | B | starts | A solves, B does not | B solves, A does not |\n| --- | --- | --- | --- | --- |\n";
		for (const auto& p : stats.pairs)
			md += "| " + markdownText(stats.groups[p.a].label) + " | " + markdownText(stats.groups[p.b].label) + " | " +
				  std::to_string(p.starts) + " | " + std::to_string(p.a_not_b) + " | " + std::to_string(p.b_not_a) +
				  " |\n";
		if (stats.pairs_left_out > 0) md += "\n" + std::to_string(stats.pairs_left_out) + " more pairs are left out.\n";
	}

	bool failures = false;
	for (const auto& g : stats.groups) failures = failures || !g.first_failures.empty();
	if (failures)
	{
		md += "\n## First failures\n\nEach runs again on its own, with its files, by the command shown.\n";
		for (const auto& g : stats.groups)
		{
			if (g.first_failures.empty()) continue;
			md += "\n### " + markdownText(g.label) + "\n\n";
			for (const std::size_t i : g.first_failures)
			{
				const RunSummary& r = records[i];
				md += "- " + markdownText(plan.runs[i].name) + ": " + toString(r.status) + " after " +
					  std::to_string(r.frames) + " frames, min limit margin " + fmt(r.min_limit_margin, "%.4f") +
					  "\n  " + markdownCode(rerunCommand(plan.runs[i])) + "\n";
			}
		}
	}
	md += campaignFigures(stats, records, out);
}

/// Writes report.md; returns its text but for the runs table.
std::string writeReport(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats,
	const fs::path& out, double wall_s)
{
	ReportText md(out / "report.md");
	md += "# Campaign " + plan.name + "\n\n";
	if (!plan.description.empty()) md += markdownText(plan.description) + "\n\n";
	md += "From " + markdownCode(plan.file) + ": " + std::to_string(records.size()) + " runs (";
	std::string sep;
	for (const auto& [status, n] : byName(countStatuses(records)))
	{
		md += sep + std::to_string(n) + " " + status;
		sep = ", ";
	}
	md +=
		(std::isfinite(wall_s) ? "), " + fmt(wall_s, "%.1f") + " s wall time."
							   : std::string("), read back from the campaign folder (--report-only)."));
	md += " One row per run in `campaign.csv`, every run in `report.html`.\n\n";
	statisticsSection(plan, records, stats, out, md);
	md += "\n";
	if (plan.run_outputs == RunOutputs::Summary)
	{
		// No run folder, no trace: the runs are the lines of campaign.csv.
		return md.commit();
	}

	md += "## Runs\n\n";
	md.keep(false);
	md +=
		"| run | overrides | status | frames | final error (px) | min limit margin | wall (s) | figures "
		"|\n"
		"| --- | --- | --- | --- | --- | --- | --- | --- |\n";
	for (std::size_t i = 0; i < records.size(); ++i)
	{
		const auto& run = plan.runs[i];
		const auto& r = records[i];
		const std::string figures = figureLinks(out, run);
		md += "| [" + markdownText(run.name) + "](" + run.name + "/summary.json) | " +
			  markdownText(joined(visibleOverrides(run), ", ")) + " | " + toString(r.status) +
			  (r.error.empty() ? "" : ": " + markdownText(r.error)) + " | " + std::to_string(r.frames) + " | " +
			  fmt(r.final_err_px) + " | " + fmt(r.min_limit_margin) + " | " + fmt(r.wall_time_s, "%.2f") + " | " +
			  figures + "|\n";
	}

	md.keep(true);

	// Table 1 / Table 2 of the paper: one table per start (limits, initial
	// position, rho), the final position of each run from its trace.
	md += "\n## Joint positions (as the paper's Tables 1 and 2, mm and deg)\n";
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
	for (const auto& key : keys)
	{
		const auto& members = groups[key];
		const ExperimentConfig& c = *plan.runs[members.front()].config;
		const JointLimitsX& lim = c.robot.limits;
		const JointUnits& units = c.robot.units;
		const double rho = c.controller.secondary.rho;
		md += "\n" + (c.robot.model == robot::RobotModel::Urdf ? markdownText(c.robot.urdf_file) + ":\n\n" : "") +
			  jointHeader(units);
		md += displayRow("Joint limit max", lim.q_max, units);
		md += displayRow("Joint limit min", lim.q_min, units);
		md += displayRow("Initial joint position", c.robot.q_init, units);
		md += displayRow("Act. threshold max (rho = " + config::formatDouble(rho) + ")", lim.activationMax(rho), units);
		md += displayRow("Act. threshold min", lim.activationMin(rho), units);
		for (const std::size_t i : members)
		{
			const auto& run = plan.runs[i];
			const std::optional<JointVectorX> q = finalPosition(out, run.name, c.robot.joints());
			if (!q) continue;
			md += displayRow(
				"Final position: " + markdownText(run.name) + " (" + control::strategyName(run.config->controller) +
					", " + toString(records[i].status) + ", " + std::to_string(records[i].frames) + " frames)",
				*q, units);
		}
	}
	if (!plan.references.empty()) md += referencesSection(plan, records, out);
	return md.commit();
}
}  // namespace

void writeCampaignReports(const CampaignPlan& plan, const CampaignResult& result, const std::string& out_dir)
{
	const fs::path out(out_dir);
	writeCsv(plan, result.records, out / "campaign.csv");
	const CampaignStatistics stats = campaignStatistics(plan, result.records);
	const std::string md = writeReport(plan, result.records, stats, out, result.wall_time_s);
	writeHtmlReport(plan, result.records, stats, md, out_dir);
}

}  // namespace tfservo::campaign
