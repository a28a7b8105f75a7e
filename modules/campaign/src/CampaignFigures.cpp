#include "tfservo/campaign/CampaignFigures.h"

#include <tfservo/config/readers.h>
#include <tfservo/experiment/Plots.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace tfservo::campaign
{
using experiment::Figure;
using experiment::gnuplotString;
namespace fs = std::filesystem;

namespace
{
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

/// The left margin, in characters, that the longest name needs.
int labelMargin(const std::vector<std::string>& names)
{
	std::size_t longest = 0;
	for (const auto& name : names) longest = std::max(longest, name.size());
	return std::clamp(static_cast<int>(longest) + 2, 10, 70);
}

}  // namespace

std::vector<std::string> groupNames(const std::vector<std::string>& labels)
{
	std::vector<std::string> shown;
	for (const auto& label : labels) shown.push_back(figureLabel(label));
	return shortNames(withoutConstantKeys(shown));
}

DrawnFigures drawCampaignFigures(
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
	if (rate.empty()) return {};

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
	DrawnFigures drawn;
	drawn.groups = n;
	try
	{
		experiment::drawFigures((out / "plots").string(), experiment::inlineData(data), figures);
		for (const auto& f : figures) drawn.names.push_back(f.name);
	}
	catch (const experiment::PlotError& e)
	{
		drawn.error = e.what();
	}
	return drawn;
}

}  // namespace tfservo::campaign
