#include "tfservo/campaign/CampaignReport.h"

#include <tfservo/campaign/CampaignFigures.h>
#include <tfservo/campaign/CampaignStatistics.h>
#include <tfservo/campaign/Report.h>
#include <tfservo/campaign/ReportFormats.h>
#include <tfservo/core/text.h>
#include <tfservo/core/units.h>
#include <tfservo/record/atomic_file.h>

#include <filesystem>

namespace tfservo::campaign
{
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

void writeCsv(const CampaignPlan& plan, const std::vector<RunSummary>& records, const fs::path& path)
{
	record::AtomicFile f(path.string(), record::Durability::Synced);
	f << "name,group,overrides,status,frames,final_err_px,min_limit_margin,wall_time_s,error\n";
	for (std::size_t i = 0; i < records.size(); ++i)
	{
		const auto& r = records[i];
		std::string overrides;
		for (const auto& o : visibleOverrides(plan.runs[i])) overrides += (overrides.empty() ? "" : " ") + o;
		f << csvField(plan.runs[i].name) + ',' + csvField(plan.runs[i].groupLabel()) + ',' + csvField(overrides) + ',' +
				 toString(r.status) + ',' + std::to_string(r.frames) + ',' + formatNumber(r.final_err_px, "%.17g") +
				 ',' + formatNumber(r.min_limit_margin, "%.17g") + ',' + formatNumber(r.wall_time_s, "%.17g") + ',' +
				 csvField(r.error) + '\n';
	}
	f.commit();
}
}  // namespace

void writeCampaignReports(const CampaignPlan& plan, const CampaignResult& result, const std::string& out_dir)
{
	const fs::path out(out_dir);
	writeCsv(plan, result.records, out / "campaign.csv");
	const CampaignStatistics stats = campaignStatistics(plan, result.records);
	const DrawnFigures figures = drawCampaignFigures(stats, result.records, out);
	const report::Report report = report::buildReport(plan, result, stats, figures, out);
	report::writeMarkdown(report, out / "report.md");
	report::writeHtml(report, out / "report.html");
}

}  // namespace tfservo::campaign
