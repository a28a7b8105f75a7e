#include "tfservo/campaign/HtmlReport.h"

#include <tfservo/campaign/CampaignReport.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigText.h>
#include <tfservo/config/paths.h>
#include <tfservo/config/readers.h>
#include <tfservo/core/text.h>
#include <tfservo/core/version.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/record/atomic_file.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace tfservo::campaign
{
namespace fs = std::filesystem;

std::string htmlEscaped(const std::string& text)
{
	std::string out;
	out.reserve(text.size());
	for (const char c : printable(text)) switch (c)
		{
			case '&': out += "&amp;"; break;
			case '<': out += "&lt;"; break;
			case '>': out += "&gt;"; break;
			case '"': out += "&quot;"; break;
			case '\'': out += "&#39;"; break;
			default: out += c;
		}
	return out;
}

std::string headingId(const std::string& heading)
{
	std::string id;
	for (const char c : heading)
	{
		if (std::isalnum(static_cast<unsigned char>(c)))
			id += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
		else if (!id.empty() && id.back() != '-')
			id += '-';
	}
	while (!id.empty() && id.back() == '-') id.pop_back();
	return id.empty() ? "section" : id;
}

namespace
{
bool isAsciiPunctuation(char c) { return c > 0x20 && c < 0x7F && !std::isalnum(static_cast<unsigned char>(c)); }

bool isAlnum(const std::string& s, std::size_t i)
{
	return i < s.size() && std::isalnum(static_cast<unsigned char>(s[i]));
}

/// The length of the run of backquotes at text[i].
std::size_t backquotes(const std::string& text, std::size_t i)
{
	const std::size_t end = text.find_first_not_of('`', i);
	return (end == std::string::npos ? text.size() : end) - i;
}
}  // namespace

std::string markdownText(const std::string& text)
{
	const std::string shown = printable(text);
	std::string out;
	for (std::size_t i = 0; i < shown.size(); ++i)
	{
		const char c = shown[i];
		const bool intraword = c == '_' && i > 0 && isAlnum(shown, i - 1) && isAlnum(shown, i + 1);
		const bool read = std::string("\\`*[]<|&~").find(c) != std::string::npos || (c == '_' && !intraword) ||
						  (i == 0 && std::string("#>-+=").find(c) != std::string::npos);
		if (read) out += '\\';
		out += c;
	}
	return out;
}

std::string markdownCode(const std::string& text)
{
	const std::string shown = printable(text);
	std::size_t longest = 0;
	for (std::size_t i = 0; i < shown.size(); ++i)
		if (shown[i] == '`')
		{
			const std::size_t n = backquotes(shown, i);
			longest = std::max(longest, n);
			i += n - 1;
		}
	const std::string fence(longest + 1, '`');
	const bool pad = !shown.empty() && (shown.front() == '`' || shown.back() == '`');
	return fence + (pad ? " " + shown + " " : shown) + fence;
}

namespace
{
/// A markdown line's inline parts as HTML: `code`, **bold**, [text](target),
/// a backslash escape.
std::string inlineHtml(const std::string& text)
{
	std::string out;
	bool bold = false;
	for (std::size_t i = 0; i < text.size();)
	{
		if (text[i] == '\\' && i + 1 < text.size() && isAsciiPunctuation(text[i + 1]))
		{
			out += htmlEscaped(std::string(1, text[i + 1]));
			i += 2;
			continue;
		}
		if (text[i] == '`')
		{
			// Up to the next run of as many backquotes; one space each side
			// dropped when both are there.
			const std::size_t n = backquotes(text, i);
			std::size_t end = i + n;
			while ((end = text.find(std::string(n, '`'), end)) != std::string::npos && backquotes(text, end) != n)
				end += backquotes(text, end);
			if (end != std::string::npos)
			{
				std::string code = text.substr(i + n, end - i - n);
				if (code.size() >= 2 && code.front() == ' ' && code.back() == ' ' &&
					code.find_first_not_of(' ') != std::string::npos)
					code = code.substr(1, code.size() - 2);
				out += "<code>" + htmlEscaped(code) + "</code>";
				i = end + n;
				continue;
			}
			out += htmlEscaped(std::string(n, '`'));
			i += n;
			continue;
		}
		if (text.compare(i, 2, "**") == 0)
		{
			out += bold ? "</strong>" : "<strong>";
			bold = !bold;
			i += 2;
			continue;
		}
		if (text[i] == '[')
		{
			const std::size_t close = text.find("](", i);
			const std::size_t end = close == std::string::npos ? close : text.find(')', close);
			if (end != std::string::npos && text.find('\n', i) > end)
			{
				out += "<a href=\"" + htmlEscaped(text.substr(close + 2, end - close - 2)) + "\">" +
					   inlineHtml(text.substr(i + 1, close - i - 1)) + "</a>";
				i = end + 1;
				continue;
			}
		}
		// A character whole (a byte that is not UTF-8 alone).
		const std::size_t n = std::max<std::size_t>(1, utf8SequenceLength(text, i));
		out += htmlEscaped(text.substr(i, n));
		i += n;
	}
	if (bold) out += "</strong>";
	return out;
}

/// A pipe table's row, its cells trimmed; `\|` is a cell's own.
std::vector<std::string> tableCells(const std::string& line)
{
	std::vector<std::string> cells;
	std::string cell;
	for (std::size_t i = 1; i < line.size(); ++i)
	{
		if (line[i] == '\\' && i + 1 < line.size())
			cell += line.substr(i++, 2);
		else if (line[i] == '|')
		{
			const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
			cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
			cell.clear();
		}
		else
			cell += line[i];
	}
	return cells;
}

/// A cell that holds a number (or a percentage, an interval of them): set
/// right-aligned.
bool numericCell(const std::string& cell)
{
	if (cell.empty()) return false;
	return cell.find_first_not_of("0123456789.+-eE %[], ") == std::string::npos &&
		   cell.find_first_of("0123456789") != std::string::npos;
}

std::string tableHtml(const std::vector<std::string>& lines)
{
	std::string html = "<div class=\"scroll\"><table>\n<thead><tr>";
	for (const auto& c : tableCells(lines[0])) html += "<th scope=\"col\">" + inlineHtml(c) + "</th>";
	html += "</tr></thead>\n<tbody>\n";
	for (std::size_t r = 2; r < lines.size(); ++r)
	{
		html += "<tr>";
		const auto cells = tableCells(lines[r]);
		for (std::size_t c = 0; c < cells.size(); ++c)
		{
			const std::string tag = c == 0 ? "th" : "td";
			html += "<" + tag +
					(c == 0					 ? " scope=\"row\""
					 : numericCell(cells[c]) ? " class=\"num\""
											 : "") +
					">" + inlineHtml(cells[c]) + "</" + tag + ">";
		}
		html += "</tr>\n";
	}
	return html + "</tbody></table></div>\n";
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }
}  // namespace

std::string markdownToHtml(const std::string& markdown, const std::function<std::string(const std::string&)>& figure)
{
	std::vector<std::string> lines;
	std::istringstream in(markdown);
	for (std::string line; std::getline(in, line);) lines.push_back(line);
	std::string html;
	std::map<std::string, int> ids;	 // a repeated heading's id gets -2, -3, ...
	for (std::size_t i = 0; i < lines.size();)
	{
		const std::string& line = lines[i];
		if (line.empty())
		{
			++i;
			continue;
		}
		if (startsWith(line, "#"))
		{
			const std::size_t level = line.find_first_not_of('#');
			const std::string text = line.substr(std::min(line.size(), level + 1));
			const std::string h = "h" + std::to_string(level);
			std::string id = headingId(text);
			if (const int seen = ids[id]++; seen > 0) id += "-" + std::to_string(seen + 1);
			html += "<" + h + " id=\"" + id + "\">" + inlineHtml(text) + "</" + h + ">\n";
			++i;
		}
		else if (startsWith(line, "|"))
		{
			std::vector<std::string> table;
			while (i < lines.size() && startsWith(lines[i], "|")) table.push_back(lines[i++]);
			html += tableHtml(table);
		}
		else if (startsWith(line, "- "))
		{
			html += "<ul>\n";
			while (i < lines.size() && startsWith(lines[i], "- "))
			{
				html += "<li>" + inlineHtml(lines[i++].substr(2));
				for (; i < lines.size() && startsWith(lines[i], "  "); ++i)
					html += "<br>" + inlineHtml(lines[i].substr(lines[i].find_first_not_of(' ')));
				html += "</li>\n";
			}
			html += "</ul>\n";
		}
		else if (startsWith(line, "!["))
		{
			// A line of figures: ![name](plots/name.png) ...
			for (std::size_t at = 0; (at = line.find("](", at)) != std::string::npos;)
			{
				const std::size_t end = line.find(')', at);
				if (end == std::string::npos) break;
				const fs::path target(line.substr(at + 2, end - at - 2));
				html += figure(target.stem().string());
				at = end;
			}
			++i;
		}
		else
		{
			std::string paragraph = line;
			for (++i; i < lines.size() && !lines[i].empty() && !startsWith(lines[i], "#") &&
					  !startsWith(lines[i], "|") && !startsWith(lines[i], "- ");
				 ++i)
				paragraph += " " + lines[i];
			html += "<p>" + inlineHtml(paragraph) + "</p>\n";
		}
	}
	return html;
}

namespace
{
std::string readFile(const fs::path& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in)
		throw experiment::PlotError(
			"report file " + path.string() +
			" not found: point TFSERVO_SHARE_DIR at the folder that holds report/, gnuplot/ and ini/");
	std::ostringstream s;
	s << in.rdbuf();
	return s.str();
}

void replaceAll(std::string& s, const std::string& from, const std::string& to)
{
	for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
		s.replace(at, from.size(), to);
}

/// plots/NAME.svg as an inline figure: its ids made the page's own
/// (NAME-...), its title the figure's name, scaled to the column; a
/// figure not drawn says so.
std::string inlineFigure(const fs::path& plots, const std::string& name)
{
	std::ifstream in(plots / (name + ".svg"));
	if (!in) return "<p class=\"missing\">Figure " + htmlEscaped(name) + " not drawn.</p>\n";
	std::ostringstream s;
	s << in.rdbuf();
	std::string svg = s.str();
	const std::size_t start = svg.find("<svg");
	if (start == std::string::npos) return "<p class=\"missing\">Figure " + htmlEscaped(name) + " unreadable.</p>\n";
	svg.erase(0, start);
	const std::string prefix = headingId(name) + "-";
	for (const char* q : {"\"", "'"})
	{
		replaceAll(svg, std::string("id=") + q, std::string("id=") + q + prefix);
		replaceAll(svg, std::string("href=") + q + "#", std::string("href=") + q + "#" + prefix);
	}
	replaceAll(svg, "url(#", "url(#" + prefix);
	replaceAll(svg, "<title>Gnuplot</title>", "<title>" + htmlEscaped(name) + "</title>");
	replaceAll(svg, "<svg ", "<svg role=\"img\" aria-label=\"" + htmlEscaped(name) + "\" ");
	return "<figure id=\"figure-" + headingId(name) + "\">" + svg + "<figcaption>" + htmlEscaped(name) +
		   " (<a href=\"plots/" + htmlEscaped(name) + ".svg\">SVG</a>, <a href=\"plots/" + htmlEscaped(name) +
		   ".png\">PNG</a>)</figcaption></figure>\n";
}

/// A JSON string literal that is safe inside a <script> element; a byte
/// that is not UTF-8 as text.h's printable writes it (\xHH).
std::string jsonString(const std::string& s)
{
	std::string out = "\"";
	for (std::size_t i = 0; i < s.size(); ++i)
	{
		const char c = s[i];
		switch (c)
		{
			case '"': out += "\\\""; break;
			case '\\': out += "\\\\"; break;
			case '\n': out += "\\n"; break;
			case '\t': out += "\\t"; break;
			case '\r': out += "\\r"; break;
			case '<': out += "\\u003c"; break;
			case '>': out += "\\u003e"; break;
			case '&': out += "\\u0026"; break;
			default: {
				const auto byte = static_cast<unsigned char>(c);
				const std::size_t n = utf8SequenceLength(s, i);
				char buf[8];
				if (byte < 0x20)
					std::snprintf(buf, sizeof(buf), "\\u%04x", byte);
				else if (!n)
					std::snprintf(buf, sizeof(buf), "\\\\x%02X", byte);
				else
				{
					out += s.substr(i, n);
					i += n - 1;
					break;
				}
				out += buf;
			}
		}
	}
	return out + "\"";
}

/// A number of the runs table: six significant digits (what the table
/// shows and sorts by), null when unknown.
std::string jsonNumber(double v)
{
	if (!std::isfinite(v)) return "null";
	char buf[32];
	std::snprintf(buf, sizeof(buf), "%.6g", v);
	return buf;
}

/// Strings used many times (experiment files, shared overrides, the
/// starts of paired groups) written once: their index.
class StringTable
{
   public:
	int index(const std::string& s)
	{
		const auto [it, added] = index_.emplace(s, static_cast<int>(strings_.size()));
		if (added) strings_.push_back(s);
		return it->second;
	}
	const std::vector<std::string>& strings() const { return strings_; }

   private:
	std::unordered_map<std::string, int> index_;
	std::vector<std::string> strings_;
};

/// What a full-output run's folder holds, for its links: bit 0 its
/// figures, bit 1 its rawlog.
int folderFiles(const fs::path& out, const PlannedRun& run)
{
	const fs::path folder = out / run.name;
	return (fs::is_directory(folder / "plots") ? 1 : 0) |
		   (fs::is_regular_file(folder / (run.name + ".rawlog")) ? 2 : 0);
}

/// Each planned run's group: its index in stats.groups.
std::vector<std::size_t> runGroups(const CampaignPlan& plan, const CampaignStatistics& stats)
{
	std::vector<std::size_t> group_of(plan.runs.size());
	for (std::size_t k = 0; k < stats.groups.size(); ++k)
		for (const std::size_t i : stats.groups[k].runs) group_of[i] = k;
	return group_of;
}

/// The joints at a limit at the run's end, space separated.
std::string jointsAtLimit(const RunSummary& r)
{
	std::string at_limit;
	for (const int j : r.joints_at_limit) at_limit += (at_limit.empty() ? "" : " ") + std::to_string(j);
	return at_limit;
}

/// The page's data: the runs column by column, the groups, the pairs.
std::string runsData(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats,
	const std::vector<std::size_t>& group_of, const std::vector<std::string>& group_names, const fs::path& out)
{
	const bool full = plan.run_outputs == RunOutputs::Full;
	StringTable strings;
	std::string name = "[", group = "[", status = "[", start = "[", frames = "[", err = "[", margin = "[", limits = "[",
				scale = "[", wall = "[", hash = "[", command = "[", files = "[", error = "[";
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const PlannedRun& run = plan.runs[i];
		const RunSummary& r = records[i];
		const std::string sep = i ? "," : "";
		name += sep + jsonString(run.name);
		group += sep + std::to_string(group_of[i]);
		status += sep + jsonString(toString(r.status));
		start += sep + std::to_string(run.start);
		frames += sep + std::to_string(r.frames);
		err += sep + jsonNumber(r.final_err_px);
		margin += sep + jsonNumber(r.min_limit_margin);
		limits += sep + jsonString(jointsAtLimit(r));
		scale += sep + jsonNumber(r.task_scale_min);
		wall += sep + jsonNumber(r.wall_time_s);
		hash += sep + jsonString(runConfigHash(run));
		// The rerun command's words: the experiment file, then each
		// override; -1 stands for the run's own experiment.name.
		command += sep + "[" + std::to_string(strings.index(run.ini));
		for (const auto& o : run.overrides)
			command +=
				"," + (o == "experiment.name=" + run.name ? std::string("-1") : std::to_string(strings.index(o)));
		command += "]";
		if (full) files += sep + std::to_string(folderFiles(out, run));
		error += sep + jsonString(r.error);
	}
	std::string json = "{\"version\":" + jsonString(kVersion) + ",\"full\":" + (full ? "true" : "false");
	json += ",\"groups\":[";
	for (std::size_t k = 0; k < stats.groups.size(); ++k)
		json += std::string(k ? "," : "") + "{\"label\":" + jsonString(stats.groups[k].label) +
				",\"short\":" + jsonString(group_names[k]) + "}";
	json += "],\"pairs\":[";
	for (std::size_t p = 0; p < stats.pairs.size(); ++p)
	{
		const auto& c = stats.pairs[p];
		auto list = [](const std::vector<int>& v) {
			std::string s = "[";
			for (std::size_t k = 0; k < v.size(); ++k) s += (k ? "," : "") + std::to_string(v[k]);
			return s + "]";
		};
		json += std::string(p ? "," : "") + "{\"a\":" + std::to_string(c.a) + ",\"b\":" + std::to_string(c.b) +
				",\"a_only\":" + list(c.a_only_starts) + ",\"b_only\":" + list(c.b_only_starts) + "}";
	}
	json += "],\"figures\":[";
	bool any_line = false;
	for (const auto& run : plan.runs)
		any_line = any_line || (run.config && run.config->target.type == vision::TargetType::Line);
	const auto figure_names = experiment::figureNames(any_line);
	for (std::size_t k = 0; k < figure_names.size(); ++k)
		json += std::string(k ? "," : "") + jsonString(figure_names[k]);
	json += "],\"strings\":[";
	std::string words;
	for (std::size_t k = 0; k < strings.strings().size(); ++k)
	{
		const std::string& text = strings.strings()[k];
		json += std::string(k ? "," : "") + jsonString(text);
		// A string the page holds only in printable's form: its shell word
		// from here, for the rerun command (report.js quotes the others).
		if (printable(text) != text)
			words += (words.empty() ? "\"" : ",\"") + std::to_string(k) + "\":" + jsonString(shellWord(text));
	}
	json += "],\"words\":{" + words + "},\"name\":" + name + "],\"group\":" + group + "],\"status\":" + status +
			"],\"start\":" + start + "],\"frames\":" + frames + "],\"err\":" + err + "],\"margin\":" + margin +
			"],\"limits\":" + limits + "],\"scale\":" + scale + "],\"wall\":" + wall + "],\"hash\":" + hash +
			"],\"command\":" + command + "],\"files\":" + files + "],\"error\":" + error + "]}";
	return json;
}

/// The plan: the campaign file and its overrides, the version, each
/// section's keys (base files, counts, seeds, grids) and runs.
std::string planSection(const CampaignPlan& plan, const CampaignStatistics& stats)
{
	std::map<std::string, std::size_t> runs_of;
	for (const auto& run : plan.runs) ++runs_of[run.group];
	char when[32];
	const std::time_t now = std::time(nullptr);
	std::strftime(when, sizeof(when), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
	std::string html = "<h2 id=\"plan\">Plan</h2>\n<dl class=\"plan\">\n<dt>Campaign file</dt><dd><code>" +
					   htmlEscaped(fs::absolute(plan.file).lexically_normal().string()) + "</code></dd>\n";
	if (!plan.overrides.empty())
	{
		html += "<dt>Overrides (--set)</dt><dd>";
		for (const auto& o : plan.overrides) html += "<code>" + htmlEscaped(o) + "</code> ";
		html += "</dd>\n";
	}
	html += "<dt>Runs</dt><dd>" + std::to_string(plan.runs.size()) + " in " + std::to_string(stats.groups.size()) +
			" groups, outputs " + toString(plan.run_outputs) + "</dd>\n<dt>tfservo</dt><dd>" + kVersion +
			"</dd>\n<dt>Plan hash</dt><dd><code>" + planHash(plan) +
			"</code> (of every run's name, file and overrides; each run's configuration hash is in its row)</dd>\n"
			"<dt>Written</dt><dd>" +
			when + "</dd>\n</dl>\n";

	const auto text = config::ConfigText::fromText(plan.effective_ini, plan.file);
	html +=
		"<div class=\"scroll\"><table>\n<caption>The campaign file's sections, the overrides "
		"applied</caption>\n<thead><tr><th scope=\"col\">section</th><th scope=\"col\">runs</th><th "
		"scope=\"col\">keys</th></tr></thead>\n<tbody>\n";
	for (const auto& section : text.sections())
	{
		std::vector<std::string> keys;
		text.getAllKeys(section, keys);
		html += "<tr><th scope=\"row\">" + htmlEscaped(section) + "</th><td class=\"num\">" +
				(runs_of.count(section)	 ? std::to_string(runs_of[section])
				 : section == "campaign" ? std::to_string(runs_of["experiments"])
										 : "") +
				"</td><td><ul class=\"keys\">";
		for (const auto& key : keys)
			html += "<li><code>" + htmlEscaped(key) + " = " +
					htmlEscaped(config::rawValue(text, section, key).value_or("")) + "</code></li>";
		html += "</ul></td></tr>\n";
	}
	return html + "</tbody></table></div>\n";
}

/// The paired comparisons' start-by-start lists, under their table.
std::string pairLists(const CampaignStatistics& stats, const std::vector<std::string>& names)
{
	if (stats.pairs.empty()) return "";
	std::string html = "<h3 id=\"paired-starts\">Start by start</h3>\n<ul class=\"pairs\">\n";
	auto starts = [](const std::vector<int>& v) {
		constexpr std::size_t kListed = 200;
		std::string s;
		for (std::size_t k = 0; k < v.size() && k < kListed; ++k) s += (k ? ", " : "") + std::to_string(v[k] + 1);
		if (v.size() > kListed) s += " and " + std::to_string(v.size() - kListed) + " more";
		return s.empty() ? std::string("none") : s;
	};
	for (std::size_t p = 0; p < stats.pairs.size(); ++p)
	{
		const auto& c = stats.pairs[p];
		const std::string a = htmlEscaped(names[c.a]), b = htmlEscaped(names[c.b]);
		html += "<li><details><summary><strong>" + a + "</strong> against <strong>" + b +
				"</strong>: " + std::to_string(c.a_only_starts.size()) + " and " +
				std::to_string(c.b_only_starts.size()) + " starts solved by one alone</summary>\n<p>" + a +
				" solves, " + b + " does not (<a href=\"#pair=" + std::to_string(p) +
				"a\">show their runs</a>): starts " + starts(c.a_only_starts) + ".</p>\n<p>" + b + " solves, " + a +
				" does not (<a href=\"#pair=" + std::to_string(p) + "b\">show their runs</a>): starts " +
				starts(c.b_only_starts) + ".</p></details></li>\n";
	}
	return html + "</ul>\n";
}

/// The runs table's first rows, written out for a reader without
/// JavaScript (the script draws the table again, every run in reach).
std::string staticRows(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const std::vector<std::size_t>& group_of,
	const std::vector<std::string>& names, std::size_t count)
{
	auto number = [](double v, const char* format) {
		if (!std::isfinite(v)) return std::string();
		char buf[32];
		std::snprintf(buf, sizeof(buf), format, v);
		return std::string(buf);
	};
	std::string html;
	for (std::size_t i = 0; i < plan.runs.size() && i < count; ++i)
	{
		const PlannedRun& run = plan.runs[i];
		const RunSummary& r = records[i];
		std::string overrides;
		for (const auto& o : visibleOverrides(run)) overrides += (overrides.empty() ? "" : " ") + o;
		html += "<tr><th scope=\"row\">" + htmlEscaped(run.name) + "</th><td>" + htmlEscaped(names[group_of[i]]) +
				"</td><td class=\"ovr\">" + htmlEscaped(overrides) + "</td><td>" + toString(r.status) +
				"</td><td class=\"num\">" + std::to_string(r.frames) + "</td><td class=\"num\">" +
				number(r.final_err_px, "%.3f") + "</td><td class=\"num\">" + number(r.min_limit_margin, "%.4f") +
				"</td><td>" + jointsAtLimit(r) + "</td><td class=\"num\">" + number(r.task_scale_min, "%.4f") +
				"</td><td class=\"num\">" + number(r.wall_time_s, "%.3f") + "</td><td><code>" +
				htmlEscaped(rerunCommand(run)) + "</code></td></tr>\n";
	}
	return html;
}

/// report.md's sections ("## Title" to the next), split.
std::vector<std::pair<std::string, std::string>> markdownSections(const std::string& md)
{
	std::vector<std::pair<std::string, std::string>> sections = {{"", ""}};
	std::istringstream in(md);
	for (std::string line; std::getline(in, line);)
	{
		if (startsWith(line, "## ")) sections.emplace_back(line.substr(3), "");
		sections.back().second += line + "\n";
	}
	return sections;
}
}  // namespace

void writeHtmlReport(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats,
	const std::string& report_md, const std::string& out_dir)
{
	const fs::path out(out_dir);
	const fs::path shared = config::sharedDataDir() / "report";
	const std::string css = readFile(shared / "report.css"), script = readFile(shared / "report.js");
	std::vector<std::string> labels;
	for (const auto& g : stats.groups) labels.push_back(g.label);
	const std::vector<std::string> names = groupNames(labels);
	const std::vector<std::size_t> group_of = runGroups(plan, stats);
	const auto figure = [&](const std::string& name) { return inlineFigure(out / "plots", name); };

	std::string body, contents;
	for (const auto& [title, md] : markdownSections(report_md))
	{
		if (title.empty())
		{
			body += "<header>\n" + markdownToHtml(md, figure) + "</header>\n<main>\n";
			body += planSection(plan, stats);
			contents += "<li><a href=\"#plan\">Plan</a></li>";
			continue;
		}
		if (title == "Runs") continue;	// the table of every run below
		body += "<section>\n" + markdownToHtml(md, figure);
		if (title == "Paired comparisons") body += pairLists(stats, names);
		body += "</section>\n";
		contents += "<li><a href=\"#" + headingId(title) + "\">" + htmlEscaped(title) + "</a></li>";
	}
	contents += "<li><a href=\"#runs\">Runs</a></li>";

	record::AtomicFile html((out / "report.html").string());
	html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
			"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
			// Nothing this page shows comes from elsewhere: a request it
			// would make is refused.
			"<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
			"script-src 'unsafe-inline'; img-src data:; base-uri 'none'; form-action 'none'\">\n"
			"<meta name=\"generator\" content=\"tfservo ";
	html << kVersion;
	html << "\">\n<title>Campaign " + htmlEscaped(plan.name) + ": tfservo report</title>\n<style>\n" + css +
				"</style>\n</head>\n<body>\n<a class=\"skip\" href=\"#runs\">Skip to the runs</a>\n"
				"<nav aria-label=\"Contents\"><ul>" +
				contents + "</ul></nav>\n";
	html << body;
	html << "<section id=\"runs-section\">\n<h2 id=\"runs\">Runs</h2>\n"
			"<p>Every run of the campaign, one row each: sort by a column's heading; filter by group, status, a "
			"range of a column or words of the name and overrides. The view is kept in the page's address, so "
			"that a link opens it. A row's <em>rerun</em> gives the command that runs it again on its own, with "
			"every file of a run.</p>\n"
			"<noscript><p class=\"note\">Without JavaScript the table shows the first runs only; "
			"<a href=\"campaign.csv\">campaign.csv</a> has them all.</p></noscript>\n"
			"<form id=\"filters\" class=\"filters\" hidden>\n"
			"<label>Group <select id=\"f-group\"><option value=\"\">all</option></select></label>\n"
			"<label>Status <select id=\"f-status\"><option value=\"\">all</option></select></label>\n"
			"<label>Search <input id=\"f-q\" type=\"search\" placeholder=\"name or override\" size=\"24\"></label>\n"
			"<fieldset><legend>Range</legend><label>of <select id=\"f-col\"><option "
			"value=\"\">column</option></select></label>\n"
			"<label>from <input id=\"f-min\" type=\"number\" step=\"any\" size=\"8\"></label>\n"
			"<label>to <input id=\"f-max\" type=\"number\" step=\"any\" size=\"8\"></label></fieldset>\n"
			"<label>Rows <select id=\"f-size\"><option>25</option><option selected>100</option><option>500</option>"
			"</select></label>\n"
			"<button type=\"button\" id=\"f-reset\">Reset</button>\n"
			"</form>\n<p id=\"runs-count\" role=\"status\" aria-live=\"polite\"></p>\n"
			"<div class=\"scroll\"><table id=\"runs-table\">\n<thead><tr>"
			"<th scope=\"col\" data-key=\"name\">run</th><th scope=\"col\" data-key=\"group\">group</th>"
			"<th scope=\"col\" data-key=\"overrides\">overrides</th><th scope=\"col\" data-key=\"status\">status</th>"
			"<th scope=\"col\" data-key=\"frames\">frames</th><th scope=\"col\" data-key=\"err\">final error (px)</th>"
			"<th scope=\"col\" data-key=\"margin\">min limit margin</th>"
			"<th scope=\"col\" data-key=\"limits\">joints at limit</th>"
			"<th scope=\"col\" data-key=\"scale\">task scale min</th><th scope=\"col\" data-key=\"wall\">wall (s)</th>"
			"<th scope=\"col\">rerun</th></tr></thead>\n<tbody>\n";
	html << staticRows(plan, records, group_of, names, 100);
	html << "</tbody></table></div>\n<nav id=\"pager\" class=\"pager\" aria-label=\"Pages of runs\" hidden>"
			"<button type=\"button\" id=\"p-first\">First</button> <button type=\"button\" id=\"p-prev\">Previous"
			"</button> <label>Page <input id=\"p-page\" type=\"number\" min=\"1\" size=\"5\"></label> "
			"<span id=\"p-pages\"></span> <button type=\"button\" id=\"p-next\">Next</button> <button type=\"button\" "
			"id=\"p-last\">Last</button></nav>\n</section>\n</main>\n"
			"<footer><p>Written by tfservo ";
	html << kVersion;
	html << " beside report.md, campaign.csv and plots/.</p></footer>\n<script type=\"application/json\" "
			"id=\"tfservo-data\">";
	html << runsData(plan, records, stats, group_of, names, out);
	html << "</script>\n<script>\n" + script + "</script>\n</body>\n</html>\n";
	html.commit();
}

}  // namespace tfservo::campaign
