// report.html's markdown: report.md's subset turned into HTML, element by
// element, against the HTML written by hand.
#include <tfservo/campaign/HtmlReport.h>

#include <gtest/gtest.h>

#include <string>

using tfservo::campaign::headingId;
using tfservo::campaign::htmlEscaped;
using tfservo::campaign::markdownToHtml;

namespace
{
std::string html(const std::string& md)
{
	return markdownToHtml(md, [](const std::string& name) { return "[figure " + name + "]"; });
}
}  // namespace

TEST(HtmlReport, EscapesWhatHtmlReads)
{
	EXPECT_EQ(htmlEscaped("a<b & 'c' \"d\">"), "a&lt;b &amp; &#39;c&#39; &quot;d&quot;&gt;");
}

TEST(HtmlReport, HeadingsGetIdsOfTheirWords)
{
	EXPECT_EQ(headingId("Statistics per group"), "statistics-per-group");
	EXPECT_EQ(
		headingId("Joint positions (as the paper's Tables 1 and 2, mm and deg)"),
		"joint-positions-as-the-paper-s-tables-1-and-2-mm-and-deg");
	EXPECT_EQ(html("### a.b\n### a b\n"), "<h3 id=\"a-b\">a.b</h3>\n<h3 id=\"a-b-2\">a b</h3>\n");
	EXPECT_EQ(
		html("# Campaign x\n\n## Paired comparisons\n"),
		"<h1 id=\"campaign-x\">Campaign x</h1>\n<h2 id=\"paired-comparisons\">Paired comparisons</h2>\n");
}

TEST(HtmlReport, PipeTablesWithNumbersRightAligned)
{
	EXPECT_EQ(
		html("| group | rate |\n| --- | --- |\n| random.a x=1 | 97.5 % |\n| b | [1.0 %, 2.0 %] |\n"),
		"<div class=\"scroll\"><table>\n<thead><tr><th scope=\"col\">group</th><th "
		"scope=\"col\">rate</th></tr></thead>\n"
		"<tbody>\n<tr><th scope=\"row\">random.a x=1</th><td class=\"num\">97.5 %</td></tr>\n"
		"<tr><th scope=\"row\">b</th><td class=\"num\">[1.0 %, 2.0 %]</td></tr>\n</tbody></table></div>\n");
}

TEST(HtmlReport, ListsKeepTheirContinuationLines)
{
	EXPECT_EQ(
		html("- run-1: joint_limit after 6 frames\n  `tfservo-run a.ini --set 'robot.q_init=[1 2]' <x>`\n- b\n"),
		"<ul>\n<li>run-1: joint_limit after 6 frames<br><code>tfservo-run a.ini --set &#39;robot.q_init=[1 2]&#39; "
		"&lt;x&gt;</code></li>\n<li>b</li>\n</ul>\n");
}

TEST(HtmlReport, InlineBoldCodeLinksAndFigures)
{
	EXPECT_EQ(
		html("From `c.ini`: **bold** [run](run/summary.json)\nnext line.\n\n![a](plots/a.png) ![b](plots/b.png)\n"),
		"<p>From <code>c.ini</code>: <strong>bold</strong> <a href=\"run/summary.json\">run</a> next line.</p>\n"
		"[figure a][figure b]");
	// An unclosed bold ends with its paragraph; a lone bracket stays text.
	EXPECT_EQ(html("**a [b\n"), "<p><strong>a [b</strong></p>\n");
}
