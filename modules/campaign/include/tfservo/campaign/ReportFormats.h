#pragma once
/// The two renderings of a campaign's report (Report.h), each through its
/// page template of share/tfservo/report/ (the fields @NAME@ filled in by
/// the model's parts):
/// - report.md (report.md): Markdown (CommonMark with GitHub's pipe
///   tables), its table of every run written row by row;
/// - report.html (report.html, with report.css and report.js written into
///   it): one self-contained page to open from the results folder or share
///   (inline CSS, script and SVG figures; no request leaves the file), its
///   runs table the page's data (sorted, filtered and paged in the browser,
///   the view in the URL), its first 100 rows written out for a reader
///   without JavaScript.
/// A user's text (a label, a value, a path, a message) is escaped for each
/// format as the functions below say.

#include <tfservo/campaign/Report.h>

#include <filesystem>
#include <map>
#include <string>

namespace tfservo::campaign
{
/// `text` (a user's: a label, a value, a path, a message) as report.md's
/// Markdown shows it, literally: control characters and bytes that are not
/// UTF-8 as text.h's printable writes them (\n, \xHH), then a backslash
/// before each character that Markdown would read: \ ` * [ ] < | & ~, an
/// `_` unless it stands between two letters or digits (where it starts no
/// emphasis: "q_init" stays as it is), and, where the text begins a line
/// (`line_start`), a # > - + = that begins it.
std::string markdownText(const std::string& text, bool line_start = true);

/// `text` as a Markdown code span, shown as it is (a command to copy):
/// printable's form of it between runs of backquotes longer than any run it
/// holds, padded by a space when it begins or ends with a backquote.
std::string markdownCode(const std::string& text);

/// A heading's id in report.html: its words in lower case joined by '-'.
std::string headingId(const std::string& heading);

namespace report
{
/// Inline text as Markdown: plain spans by markdownText (the first one's
/// beginning read as a line's when `line_start`), code spans by
/// markdownCode, **bold**, [links](target). Inside a table's cell
/// (`in_cell`) a | is escaped in code spans too, as pipe tables read it.
std::string markdown(const Text& text, bool line_start = true, bool in_cell = false);
/// A block as report.md writes it, its lines each ended by a newline.
std::string markdown(const Block& block);

/// Inline text as HTML: <code>, <strong>, <a href>.
std::string html(const Text& text);

/// The ids of one page: each id once, a repeated one with -2, -3, ...
class PageIds
{
   public:
	std::string unique(const std::string& id);

   private:
	std::map<std::string, int> seen_;
};
/// A block as report.html writes it; its figures from `plots` (NAME.svg
/// inline), its headings' ids from `ids`.
std::string html(const Block& block, PageIds& ids, const std::filesystem::path& plots);

/// Writes report.md, report.html, each through a temporary file and a
/// rename.
void writeMarkdown(const Report& report, const std::filesystem::path& file);
void writeHtml(const Report& report, const std::filesystem::path& file);

}  // namespace report
}  // namespace tfservo::campaign
