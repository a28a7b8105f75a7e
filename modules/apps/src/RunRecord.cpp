#include <nlohmann/json.hpp>
#include <tfservo/apps/RunRecord.h>
#include <tfservo/record/JsonLines.h>
#include <tfservo/record/JsonWriter.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace tfservo::apps
{
namespace fs = std::filesystem;

namespace
{
std::string readText(const fs::path& p)
{
	std::ifstream in(p);
	std::ostringstream s;
	s << in.rdbuf();
	return s.str();
}
}  // namespace

StatusCounts countStatuses(const std::vector<RunRecord>& records)
{
	StatusCounts counts;
	for (const auto& r : records) ++counts[r.status];
	return counts;
}

std::vector<std::pair<std::string, int>> byName(const StatusCounts& counts)
{
	std::vector<std::pair<std::string, int>> list;
	for (const auto& [status, n] : counts) list.emplace_back(toString(status), n);
	std::sort(list.begin(), list.end());
	return list;
}

namespace
{
/// The record's members of a summary.json or runs.jsonl object.
RunRecord recordFromJson(const nlohmann::json& json)
{
	RunRecord r;
	// A member of the expected type, or the value of a missing one.
	auto member = [&](const char* key) -> const nlohmann::json* {
		const auto it = json.find(key);
		return it == json.end() ? nullptr : &*it;
	};
	auto number = [&](const char* key) {
		const auto* v = member(key);
		return v && v->is_number() ? v->get<double>() : std::nan("");
	};
	auto text = [&](const char* key) {
		const auto* v = member(key);
		return v && v->is_string() ? v->get<std::string>() : std::string();
	};
	r.status = fromString<RunStatus>(text("status")).value_or(RunStatus::Error);
	const auto* frames = member("frames");
	r.frames = frames && frames->is_number_integer() ? frames->get<int>() : 0;
	r.final_err_px = number("final_err_px");
	r.min_limit_margin = number("min_limit_margin");
	if (const auto* joints = member("joints_at_limit"); joints && joints->is_array())
		for (const auto& j : *joints)
			if (j.is_number_integer()) r.joints_at_limit.push_back(j.get<int>());
	r.task_scale_min = number("task_scale_min");
	r.wall_time_s = number("wall_time_s");
	r.error = text("error");
	return r;
}
}  // namespace

RunRecord readRunRecord(const fs::path& summary_json)
{
	const auto json = nlohmann::json::parse(readText(summary_json), nullptr, false);
	if (!json.is_object())
	{
		RunRecord r;
		r.error = summary_json.string() + ": not a JSON object";
		return r;
	}
	return recordFromJson(json);
}

RunRecord runRecordFromSummary(const RunSummary& summary, const ExperimentConfig& config)
{
	return recordFromJson(nlohmann::json(summaryJson(summary, config)));
}

void writeErrorSummary(const fs::path& dir, const std::string& name, const std::string& error)
{
	fs::create_directories(dir);
	nlohmann::ordered_json o;
	o["name"] = name;
	o["status"] = toString(RunStatus::Error);
	o["error"] = error;
	record::writeJsonFile(o, (dir / "summary.json").string());
}

std::optional<RunRecord> folderRecord(const PlannedRun& run, const fs::path& dir)
{
	if (!fs::exists(dir / "summary.json")) return std::nullopt;
	// A run without a configuration has an error summary alone.
	if (run.config && (!fs::exists(dir / "effective.ini") ||
					   configHash(readText(dir / "effective.ini")) != configHash(run.config->effectiveIni())))
		return std::nullopt;
	return readRunRecord(dir / "summary.json");
}

std::optional<RunRecord> completedRecord(const PlannedRun& run, const fs::path& dir)
{
	auto r = folderRecord(run, dir);
	if (!r || !isFinal(r->status)) return std::nullopt;
	// Every file the run records, or it is done again.
	if (run.config)
	{
		const ExperimentConfig& c = *run.config;
		const std::string& name = c.experiment.name;
		if ((c.output.csv && !fs::exists(dir / "trace.csv")) || (c.output.rawlog && !fs::exists(dir / (name + ".rawlog"))) ||
			(c.output.rawlog && c.output.images == record::ImageStorage::External && !fs::is_directory(dir / (name + "_Images"))) ||
			(c.output.plots && !fs::exists(dir / "plots" / "figures.gp")))
			return std::nullopt;
	}
	r->reused = true;
	return r;
}

std::string runConfigHash(const PlannedRun& run)
{
	return run.config ? configHash(run.config->effectiveIni()) : std::string();
}

std::string runsLine(const PlannedRun& run, const RunRecord& r, const std::string& config_hash)
{
	nlohmann::ordered_json o;
	o["name"] = run.name;
	o["group"] = run.groupLabel();
	std::vector<std::string> overrides;
	for (const auto& ov : run.overrides)
		if (ov.rfind("experiment.name=", 0) != 0) overrides.push_back(ov);
	o["overrides"] = overrides;
	if (run.config)
	{
		const Vector6d& q = run.config->robot.q_init;
		const Vector6d d = toDisplayUnits(q);
		o["q_init"]["si"] = std::vector<double>(q.data(), q.data() + kJoints);
		o["q_init"]["mm_deg"] = std::vector<double>(d.data(), d.data() + kJoints);
	}
	else
		o["q_init"] = nullptr;
	o["status"] = toString(r.status);
	o["frames"] = r.frames;
	o["final_err_px"] = r.final_err_px;
	o["min_limit_margin"] = r.min_limit_margin;
	o["joints_at_limit"] = r.joints_at_limit;
	if (std::isfinite(r.task_scale_min)) o["task_scale_min"] = r.task_scale_min;
	o["wall_time_s"] = r.wall_time_s;
	o["error"] = r.error;
	o["config"] = config_hash;
	return record::jsonLine(o);
}

RunRecord recordFromRunsLine(const std::string& line)
{
	const auto json = nlohmann::json::parse(line, nullptr, false);
	if (json.is_object()) return recordFromJson(json);
	RunRecord r;
	r.error = "an unreadable runs.jsonl line";
	return r;
}

std::vector<fs::path> runsLogFiles(const fs::path& out_dir)
{
	std::vector<fs::path> files;
	if (fs::is_regular_file(out_dir / "runs.jsonl")) files.push_back(out_dir / "runs.jsonl");
	std::vector<fs::path> slices;
	std::error_code ec;
	for (const auto& e : fs::directory_iterator(out_dir / "slurm" / "runs", ec))
		if (e.path().extension() == ".jsonl") slices.push_back(e.path());
	std::sort(slices.begin(), slices.end());
	files.insert(files.end(), slices.begin(), slices.end());
	return files;
}

std::vector<std::optional<RunRecord>> loggedRecords(
	const CampaignPlan& plan, const std::vector<fs::path>& files, std::vector<std::string>* lines)
{
	if (lines) lines->assign(plan.runs.size(), "");
	std::map<std::string, std::size_t> index;
	for (std::size_t i = 0; i < plan.runs.size(); ++i) index[plan.runs[i].name] = i;
	std::vector<std::optional<RunRecord>> records(plan.runs.size());
	std::vector<std::optional<std::string>> hashes(plan.runs.size());  // computed once, when needed
	for (const auto& file : files)
		for (const auto& line : record::readCompleteLines(file.string()))
		{
			const auto json = nlohmann::json::parse(line, nullptr, false);
			if (!json.is_object() || !json.contains("name") || !json["name"].is_string()) continue;
			const auto it = index.find(json["name"].get<std::string>());
			if (it == index.end()) continue;
			const std::size_t i = it->second;
			if (!hashes[i]) hashes[i] = runConfigHash(plan.runs[i]);
			if (json.value("config", std::string("?")) != *hashes[i]) continue;
			records[i] = recordFromJson(json);
			if (lines) (*lines)[i] = line;
		}
	return records;
}

std::string configHash(const std::string& effective_ini)
{
	std::uint64_t h = 14695981039346656037ull;
	for (const unsigned char c : effective_ini)
	{
		h ^= c;
		h *= 1099511628211ull;
	}
	char buf[20];
	std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
	return buf;
}

}  // namespace tfservo::apps
