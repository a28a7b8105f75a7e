#include <tfservo/apps/CampaignReport.h>
#include <tfservo/apps/Plots.h>
#include <tfservo/config/readers.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/record/atomic_file.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <map>

namespace tfservo::apps
{
namespace fs = std::filesystem;

namespace
{
std::string csvField(const std::string& s)
{
	if (s.find_first_of(",\"\n") == std::string::npos) return s;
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

/// The overrides that distinguish a run (its own name is its folder).
std::vector<std::string> visibleOverrides(const PlannedRun& run)
{
	std::vector<std::string> v;
	for (const auto& o : run.overrides)
		if (o.rfind("experiment.name=", 0) != 0) v.push_back(o);
	return v;
}

std::string fmt(double v, const char* format = "%.3f")
{
	if (!std::isfinite(v)) return "";
	char buf[48];
	std::snprintf(buf, sizeof(buf), format, v);
	return buf;
}

void writeCsv(
	const CampaignPlan& plan, const std::vector<RunRecord>& records, const fs::path& path)
{
	std::ostringstream f;
	f << "name,group,overrides,status,frames,final_err_px,min_limit_margin,wall_time_s,error\n";
	for (std::size_t i = 0; i < records.size(); ++i)
	{
		const auto& r = records[i];
		f << csvField(plan.runs[i].name) << ',' << csvField(plan.runs[i].group) << ','
		  << csvField(joined(visibleOverrides(plan.runs[i]), " ")) << ',' << toString(r.status) << ','
		  << r.frames << ',' << fmt(r.final_err_px, "%.17g") << ','
		  << fmt(r.min_limit_margin, "%.17g") << ',' << fmt(r.wall_time_s, "%.17g") << ','
		  << csvField(r.error) << '\n';
	}
	record::writeFileAtomically(path.string(), f.str(), record::Durability::Synced);
}

/// q in the paper's units, as table cells.
std::string displayRow(const std::string& label, const Vector6d& q)
{
	const Vector6d d = toDisplayUnits(q);
	std::string row = "| " + label + " |";
	for (int i = 0; i < kJoints; ++i) row += " " + fmt(d[i], "%.0f") + " |";
	return row + "\n";
}

void writeReport(
	const CampaignPlan& plan, const std::vector<RunRecord>& records, const fs::path& out,
	double wall_s)
{
	std::string md = "# Campaign " + plan.name + "\n\n";
	if (!plan.description.empty()) md += plan.description + "\n\n";
	md += "From `" + plan.file + "`: " + std::to_string(records.size()) + " runs (";
	std::string sep;
	for (const auto& [status, n] : byName(countStatuses(records)))
	{
		md += sep + std::to_string(n) + " " + status;
		sep = ", ";
	}
	md += "), " + fmt(wall_s, "%.1f") + " s wall time. One row per run in `campaign.csv`.\n\n";

	md +=
		"## Runs\n\n| run | overrides | status | frames | final error (px) | min limit margin | wall (s) | figures |\n"
		"| --- | --- | --- | --- | --- | --- | --- | --- |\n";
	for (std::size_t i = 0; i < records.size(); ++i)
	{
		const auto& run = plan.runs[i];
		const auto& r = records[i];
		std::string figures;
		if (run.config && fs::exists(out / run.name / "plots"))
			for (const auto& f : figureNames(run.config->target.type == vision::TargetType::Line))
				figures += "[" + f + "](" + run.name + "/plots/" + f + ".png) ";
		md += "| [" + run.name + "](" + run.name + "/summary.json) | " +
			  joined(visibleOverrides(run), ", ") + " | " + toString(r.status) +
			  (r.error.empty() ? "" : ": " + r.error) + " | " + std::to_string(r.frames) + " | " +
			  fmt(r.final_err_px) + " | " + fmt(r.min_limit_margin) + " | " +
			  fmt(r.wall_time_s, "%.2f") + " | " + figures + "|\n";
	}

	// Table 1 / Table 2 of the paper: one table per start (limits, initial
	// position, rho), the final position of each run from its trace.
	md += "\n## Joint positions (as the paper's Tables 1 and 2, mm and deg)\n";
	std::vector<std::string> keys;
	std::map<std::string, std::vector<std::size_t>> groups;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const auto& c = plan.runs[i].config;
		if (!c) continue;
		const std::string key =
			config::formatVector<6>(c->robot.q_init) + config::formatVector<6>(c->robot.limits.q_min) +
			config::formatVector<6>(c->robot.limits.q_max) +
			config::formatDouble(c->controller.secondary.rho);
		if (!groups.count(key)) keys.push_back(key);
		groups[key].push_back(i);
	}
	for (const auto& key : keys)
	{
		const auto& members = groups[key];
		const ExperimentConfig& c = *plan.runs[members.front()].config;
		const JointLimits& lim = c.robot.limits;
		const double rho = c.controller.secondary.rho;
		md +=
			"\n| | q1 (mm) | q2 (mm) | q3 (mm) | q4 (deg) | q5 (deg) | q6 (deg) |\n"
			"| --- | --- | --- | --- | --- | --- | --- |\n";
		md += displayRow("Joint limit max", lim.q_max);
		md += displayRow("Joint limit min", lim.q_min);
		md += displayRow("Initial joint position", c.robot.q_init);
		md += displayRow("Act. threshold max (rho = " + config::formatDouble(rho) + ")", lim.activationMax(rho));
		md += displayRow("Act. threshold min", lim.activationMin(rho));
		for (const std::size_t i : members)
		{
			const auto& run = plan.runs[i];
			const fs::path trace = out / run.name / "trace.csv";
			if (!fs::exists(trace)) continue;
			const record::TraceReader t(trace.string());
			if (!t.rows()) continue;
			Vector6d q;
			for (int a = 0; a < kJoints; ++a) q[a] = t.column("q" + std::to_string(a + 1)).back();
			md += displayRow(
				"Final position: " + run.name + " (" +
					control::toString(run.config->controller.secondary.joint) + ", " +
					toString(records[i].status) + ", " + std::to_string(records[i].frames) + " frames)",
				q);
		}
	}
	record::writeFileAtomically((out / "report.md").string(), md);
}
}  // namespace

void writeCampaignReports(
	const CampaignPlan& plan, const CampaignResult& result, const std::string& out_dir)
{
	const fs::path out(out_dir);
	writeCsv(plan, result.records, out / "campaign.csv");
	writeReport(plan, result.records, out, result.wall_time_s);
}

}  // namespace tfservo::apps
