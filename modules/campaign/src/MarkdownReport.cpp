// report.md: the report's model (Report.h) as Markdown, through the page
// template share/tfservo/report/report.md.
#include <tfservo/campaign/ReportFormats.h>
#include <tfservo/core/text.h>
#include <tfservo/experiment/Template.h>
#include <tfservo/record/atomic_file.h>

#include <algorithm>
#include <cctype>

namespace tfservo::campaign
{
namespace
{
bool isAlnum(const std::string& s, std::size_t i)
{
	return i < s.size() && std::isalnum(static_cast<unsigned char>(s[i]));
}
}  // namespace

std::string markdownText(const std::string& text, bool line_start)
{
	const std::string shown = printable(text);
	std::string out;
	for (std::size_t i = 0; i < shown.size(); ++i)
	{
		const char c = shown[i];
		const bool intraword = c == '_' && i > 0 && isAlnum(shown, i - 1) && isAlnum(shown, i + 1);
		const bool read = std::string("\\`*[]<|&~").find(c) != std::string::npos || (c == '_' && !intraword) ||
						  (line_start && i == 0 && std::string("#>-+=").find(c) != std::string::npos);
		if (read) out += '\\';
		out += c;
	}
	return out;
}

std::string markdownCode(const std::string& text)
{
	const std::string shown = printable(text);
	std::size_t longest = 0;
	for (std::size_t i = 0; i < shown.size();)
	{
		const std::size_t end = std::min(shown.find_first_not_of('`', i), shown.size());
		longest = std::max(longest, end - i);
		i = std::max(end, i + 1);
	}
	const std::string fence(longest + 1, '`');
	const bool pad = !shown.empty() && (shown.front() == '`' || shown.back() == '`');
	return fence + (pad ? " " + shown + " " : shown) + fence;
}

namespace report
{
std::string markdown(const Text& text, bool line_start, bool in_cell)
{
	std::string out;
	for (const Span& s : text.spans) switch (s.style)
		{
			case Span::Style::Plain: out += markdownText(s.text, line_start && out.empty()); break;
			case Span::Style::Code: {
				// A pipe table ends its cell at a | even inside a code span.
				std::string span = markdownCode(s.text);
				if (in_cell)
					for (std::size_t at = 0; (at = span.find('|', at)) != std::string::npos; at += 2)
						span.insert(at, "\\");
				out += span;
				break;
			}
			case Span::Style::Bold: out += "**" + markdownText(s.text, false) + "**"; break;
			case Span::Style::Link: out += "[" + markdownText(s.text, false) + "](" + s.target + ")"; break;
		}
	return out;
}

namespace
{
/// A pipe table's row: each cell between bars, an empty one as "| |".
std::string tableRow(const std::vector<std::string>& cells)
{
	std::string row = "|";
	for (const auto& c : cells) row += c.empty() ? " |" : " " + c + " |";
	return row + "\n";
}

struct BlockMarkdown
{
	std::string operator()(const Paragraph& p) const { return markdown(p.text) + "\n"; }
	std::string operator()(const Heading& h) const { return "### " + markdown(h.text) + "\n"; }
	std::string operator()(const Table& t) const
	{
		std::vector<std::string> head, rule;
		for (const auto& c : t.columns)
		{
			head.push_back(markdownText(c, false));
			rule.push_back("---");
		}
		std::string md = tableRow(head) + tableRow(rule);
		for (const auto& row : t.rows)
		{
			std::vector<std::string> cells;
			for (const Cell& c : row) cells.push_back(markdown(c.text, false, true));
			md += tableRow(cells);
		}
		return md;
	}
	std::string operator()(const List& l) const
	{
		std::string md;
		for (const auto& item : l.items)
			for (std::size_t k = 0; k < item.size(); ++k) md += (k ? "  " : "- ") + markdown(item[k]) + "\n";
		return md;
	}
	std::string operator()(const Definitions& d) const
	{
		std::string md;
		for (const auto& [term, value] : d.entries)
			md += "- " + markdownText(term) + ": " + markdown(value, false) + "\n";
		return md;
	}
	std::string operator()(const Figures& f) const
	{
		std::string md;
		for (const auto& name : f.names)
			md += (md.empty() ? "" : " ") + std::string("![") + markdownText(name, false) + "](plots/" + name + ".png)";
		return md.empty() ? md : md + "\n";
	}
};

/// Blocks one after the other, a blank line between two.
std::string blocks(const std::vector<Block>& list)
{
	std::string md;
	for (const Block& b : list)
		if (std::string text = markdown(b); !text.empty()) md += (md.empty() ? "" : "\n") + text;
	return md;
}
}  // namespace

std::string markdown(const Block& block) { return std::visit(BlockMarkdown{}, block); }

void writeMarkdown(const Report& report, const std::filesystem::path& file)
{
	const experiment::Template page("report template", "report", "report.md");
	record::AtomicFile md(file.string());
	page.write(
		[&](std::string_view text) { md << text; }, {{"TITLE", [&] { md << markdownText(report.title); }},
													 {"INTRO", [&] { md << blocks(report.intro); }},
													 {"SECTIONS",
													  [&] {
														  for (const Section& s : report.sections)
															  md << "\n## " + markdownText(s.title) + "\n\n" +
																		blocks(s.blocks);
													  }},
													 {"RUNS", [&] {
														  // Row by row: a campaign of many full-output runs is never
														  // held as text.
														  if (!report.runs_in_markdown) return;
														  std::vector<std::string> head, rule;
														  for (const auto& c : RunsTable::columns())
														  {
															  head.push_back(c.title);
															  rule.push_back("---");
														  }
														  md << "\n## Runs\n\n" + tableRow(head) + tableRow(rule);
														  for (std::size_t i = 0; i < report.runs.size(); ++i)
														  {
															  std::vector<std::string> cells;
															  for (const Cell& c : report.runs.row(i))
																  cells.push_back(markdown(c.text, false, true));
															  md << tableRow(cells);
														  }
													  }}});
	md.commit();
}

}  // namespace report
}  // namespace tfservo::campaign
