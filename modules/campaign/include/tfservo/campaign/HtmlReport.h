#pragma once
/// report.html: a campaign's report as one self-contained page to open from
/// the results folder or share (inline CSS, JavaScript and SVG figures; no
/// request leaves the file). Its text is report.md's, turned into HTML; its
/// plan and its table of every run (sorted, filtered, paged in the browser,
/// the view in the URL) are its own. The tables and figures read without
/// JavaScript; the page's script is share/tfservo/report/report.js.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignStatistics.h>

#include <functional>
#include <string>
#include <vector>

namespace tfservo::campaign
{
/// `text` with &, <, >, " and ' as character references, its control
/// characters and bytes that are not UTF-8 as text.h's printable writes
/// them (\n, \xHH): one line of valid UTF-8.
std::string htmlEscaped(const std::string& text);

/// `text` (a user's: a label, a value, a path, a message) as report.md's
/// markdown shows it, literally: control characters and bytes that are not
/// UTF-8 as text.h's printable writes them (\n, \xHH), then a backslash
/// before each character that markdown would read: \ ` * [ ] < | & ~, an
/// `_` unless it stands between two letters or digits (where it starts no
/// emphasis: "q_init" stays as it is), and a # > - + = that begins the text.
std::string markdownText(const std::string& text);

/// `text` as a markdown code span, shown as it is (a command to copy):
/// printable's form of it between runs of backquotes longer than any run it
/// holds, padded by a space when it begins or ends with a backquote.
std::string markdownCode(const std::string& text);

/// The markdown that report.md is written in (headings, pipe tables, "- "
/// lists with indented continuation lines, paragraphs, `code` (between runs
/// of backquotes of any length), **bold**, [links](target),
/// ![figures](plots/NAME.png), backslash escapes of ASCII punctuation, a
/// table's `\|` inside a cell) as HTML. A line of figures becomes
/// figure(NAME) for each; headings get ids (headingId).
std::string markdownToHtml(const std::string& markdown, const std::function<std::string(const std::string&)>& figure);

/// A heading's id: its words in lower case joined by '-'.
std::string headingId(const std::string& heading);

/// Writes out_dir/report.html (through a temporary file and a rename) from
/// report.md's text (without its runs table's rows) and the figures' SVG in
/// out_dir/plots/.
void writeHtmlReport(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, const CampaignStatistics& stats,
	const std::string& report_md, const std::string& out_dir);

}  // namespace tfservo::campaign
