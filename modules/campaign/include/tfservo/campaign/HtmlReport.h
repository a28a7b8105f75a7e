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
/// `text` with &, <, >, " and ' as character references.
std::string htmlEscaped(const std::string& text);

/// The markdown that report.md is written in (headings, pipe tables, "- "
/// lists with indented continuation lines, paragraphs, `code`, **bold**,
/// [links](target), ![figures](plots/NAME.png)) as HTML. A line of figures
/// becomes figure(NAME) for each; headings get ids (headingId).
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
