// report.html: the report's model (Report.h) as one self-contained page,
// through the page template share/tfservo/report/report.html, with the
// style report.css, the script report.js and the figures' SVG inline.
#include <tfservo/campaign/ReportFormats.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/core/text.h>
#include <tfservo/core/units.h>
#include <tfservo/core/version.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/experiment/Template.h>
#include <tfservo/record/atomic_file.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace tfservo::campaign
{
namespace fs = std::filesystem;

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

namespace report
{
std::string html(const Text& text)
{
	std::string out;
	for (const Span& s : text.spans) switch (s.style)
		{
			case Span::Style::Plain: out += htmlEscaped(s.text); break;
			case Span::Style::Code: out += "<code>" + htmlEscaped(s.text) + "</code>"; break;
			case Span::Style::Bold: out += "<strong>" + htmlEscaped(s.text) + "</strong>"; break;
			case Span::Style::Link:
				out += "<a href=\"" + htmlEscaped(s.target) + "\">" + htmlEscaped(s.text) + "</a>";
				break;
		}
	return out;
}

std::string PageIds::unique(const std::string& id)
{
	const int seen = seen_[id]++;
	return seen ? id + "-" + std::to_string(seen + 1) : id;
}

namespace
{
std::string plainText(const Text& text)
{
	std::string s;
	for (const Span& span : text.spans) s += span.text;
	return s;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to)
{
	for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
		s.replace(at, from.size(), to);
}

/// plots/NAME.svg as an inline figure: its ids made the page's own
/// (NAME-...), its title the figure's name, scaled to the column; a
/// figure not drawn says so.
std::string inlineFigure(const fs::path& plots, const std::string& name, PageIds& ids)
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
	return "<figure id=\"" + ids.unique("figure-" + headingId(name)) + "\">" + svg + "<figcaption>" +
		   htmlEscaped(name) + " (<a href=\"plots/" + htmlEscaped(name) + ".svg\">SVG</a>, <a href=\"plots/" +
		   htmlEscaped(name) + ".png\">PNG</a>)</figcaption></figure>\n";
}

/// A row of cells, the first its heading; a sorted table's numbers carry
/// the value they sort by.
std::string tableRow(const std::vector<Cell>& cells, bool sortable)
{
	std::string html = "<tr>";
	for (std::size_t c = 0; c < cells.size(); ++c)
	{
		const Cell& cell = cells[c];
		const std::string tag = c == 0 ? "th" : "td";
		html += "<" + tag + (c == 0 ? " scope=\"row\"" : cell.number ? " class=\"num\"" : "");
		if (sortable && cell.number && std::isfinite(cell.value))
			html += " data-value=\"" + formatDouble(cell.value) + "\"";
		html += ">" + report::html(cell.text) + "</" + tag + ">";
	}
	return html + "</tr>\n";
}

struct BlockHtml
{
	PageIds& ids;
	const fs::path& plots;

	std::string operator()(const Paragraph& p) const { return "<p>" + html(p.text) + "</p>\n"; }
	std::string operator()(const Heading& h) const
	{
		return "<h3 id=\"" + ids.unique(headingId(plainText(h.text))) + "\">" + html(h.text) + "</h3>\n";
	}
	std::string operator()(const Table& t) const
	{
		std::string html = "<div class=\"scroll\"><table";
		if (!t.id.empty()) html += " id=\"" + ids.unique(t.id) + "\"";
		if (t.sortable) html += " class=\"sortable\"";
		html += ">\n<thead><tr>";
		for (const auto& c : t.columns) html += "<th scope=\"col\">" + htmlEscaped(c) + "</th>";
		html += "</tr></thead>\n<tbody>\n";
		for (const auto& row : t.rows) html += tableRow(row, t.sortable);
		return html + "</tbody></table></div>\n";
	}
	std::string operator()(const List& l) const
	{
		std::string html = "<ul>\n";
		for (const auto& item : l.items)
		{
			if (l.folded && item.size() > 1)
			{
				html += "<li><details><summary>" + report::html(item[0]) + "</summary>\n";
				for (std::size_t k = 1; k < item.size(); ++k) html += "<p>" + report::html(item[k]) + "</p>\n";
				html += "</details></li>\n";
				continue;
			}
			html += "<li>";
			for (std::size_t k = 0; k < item.size(); ++k) html += (k ? "<br>" : "") + report::html(item[k]);
			html += "</li>\n";
		}
		return html + "</ul>\n";
	}
	std::string operator()(const Definitions& d) const
	{
		std::string html = "<dl>\n";
		for (const auto& [term, value] : d.entries)
			html += "<dt>" + htmlEscaped(term) + "</dt><dd>" + report::html(value) + "</dd>\n";
		return html + "</dl>\n";
	}
	std::string operator()(const Figures& f) const
	{
		std::string html;
		for (const auto& name : f.names) html += inlineFigure(plots, name, ids);
		return html;
	}
};

std::string blocks(const std::vector<Block>& list, PageIds& ids, const fs::path& plots)
{
	std::string html;
	for (const Block& b : list) html += report::html(b, ids, plots);
	return html;
}

// ------------------------------------------------------- the page's data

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
	const std::string text = formatNumber(v, "%.6g");
	return text.empty() ? "null" : text;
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

/// The page's data: the runs column by column, the groups, the pairs.
std::string runsData(const RunsTable& runs)
{
	const CampaignPlan& plan = runs.plan();
	const std::vector<RunSummary>& records = runs.records();
	const CampaignStatistics& stats = runs.statistics();
	StringTable strings;
	std::string name = "[", group = "[", status = "[", start = "[", frames = "[", err = "[", margin = "[", limits = "[",
				scale = "[", wall = "[", hash = "[", command = "[", files = "[", error = "[";
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const PlannedRun& run = plan.runs[i];
		const RunSummary& r = records[i];
		const std::string sep = i ? "," : "";
		name += sep + jsonString(run.name);
		group += sep + std::to_string(runs.group(i));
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
		if (runs.full()) files += sep + std::to_string(folderFiles(runs.out(), run));
		error += sep + jsonString(r.error);
	}
	std::string json = "{\"version\":" + jsonString(kVersion) + ",\"full\":" + (runs.full() ? "true" : "false");
	json += ",\"groups\":[";
	for (std::size_t k = 0; k < stats.groups.size(); ++k)
		json += std::string(k ? "," : "") + "{\"label\":" + jsonString(stats.groups[k].label) +
				",\"short\":" + jsonString(runs.groupNames()[k]) + "}";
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

/// The rows written out for a reader without JavaScript (the script draws
/// the table again, every run in reach).
constexpr std::size_t kStaticRows = 100;

std::string utcNow()
{
	char when[32];
	const std::time_t now = std::time(nullptr);
	std::strftime(when, sizeof(when), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
	return when;
}
}  // namespace

std::string html(const Block& block, PageIds& ids, const fs::path& plots)
{
	return std::visit(BlockHtml{ids, plots}, block);
}

void writeHtml(const Report& report, const fs::path& file)
{
	const experiment::Template page("report template", "report", "report.html");
	const std::string css = experiment::Template("report template", "report", "report.css").fill({});
	const std::string script = experiment::Template("report template", "report", "report.js").fill({});
	const fs::path plots = report.runs.out() / "plots";
	PageIds ids;  // the template's own first
	for (const char* id : {"runs-section", "runs",	 "filters", "f-group", "f-status",	 "f-q",		   "f-col",
						   "f-min",		   "f-max",	 "f-size",	"f-reset", "runs-count", "runs-table", "pager",
						   "p-first",	   "p-prev", "p-page",	"p-pages", "p-next",	 "p-last",	   "tfservo-data"})
		ids.unique(id);

	std::string contents, sections;
	for (const Section& s : report.sections)
	{
		const std::string id = ids.unique(headingId(s.title));
		contents += "<li><a href=\"#" + id + "\">" + htmlEscaped(s.title) + "</a></li>";
		const std::string body = blocks(s.blocks, ids, plots);
		sections += "<section>\n<h2 id=\"" + id + "\">" + htmlEscaped(s.title) + "</h2>\n" +
					(s.side_by_side ? "<div class=\"beside\">\n" + body + "</div>\n" : body) + "</section>\n";
	}
	contents += "<li><a href=\"#runs\">Runs</a></li>";
	std::string head;
	for (const auto& c : RunsTable::columns())
		head += std::string("<th scope=\"col\"") + (*c.key ? std::string(" data-key=\"") + c.key + "\"" : "") + ">" +
				c.title + "</th>";

	record::AtomicFile html(file.string());
	page.write(
		[&](std::string_view text) { html << text; }, {{"TITLE", [&] { html << htmlEscaped(report.title); }},
													   {"VERSION", [&] { html << htmlEscaped(kVersion); }},
													   {"CSS", [&] { html << css; }},
													   {"SCRIPT", [&] { html << script; }},
													   {"CONTENTS", [&] { html << contents; }},
													   {"INTRO", [&] { html << blocks(report.intro, ids, plots); }},
													   {"SECTIONS", [&] { html << sections; }},
													   {"RUNS_HEAD", [&] { html << head; }},
													   {"RUNS_ROWS",
														[&] {
															for (std::size_t i = 0;
																 i < report.runs.size() && i < kStaticRows; ++i)
																html << tableRow(report.runs.row(i), false);
														}},
													   {"WRITTEN", [&] { html << utcNow(); }},
													   {"DATA", [&] { html << runsData(report.runs); }}});
	html.commit();
}

}  // namespace report
}  // namespace tfservo::campaign
