#include "tfservo/campaign/RunStore.h"

#include <tfservo/campaign/CampaignResult.h>
#include <tfservo/core/text.h>
#include <tfservo/record/JsonLines.h>
#include <tfservo/record/JsonWriter.h>
#include <tfservo/record/atomic_file.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace tfservo::campaign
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

StatusCounts countStatuses(const std::vector<RunSummary>& records)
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

std::string countsText(const StatusCounts& counts)
{
	std::string text;
	for (const auto& [status, n] : byName(counts)) text += " " + status + " " + std::to_string(n);
	return text;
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

std::string pathToJson(const std::string& absolute_path)
{
	if (firstInvalidUtf8(absolute_path) == std::string::npos) return absolute_path;
	std::string text = "bytes:";
	char hex[3];
	for (const unsigned char c : absolute_path)
	{
		std::snprintf(hex, sizeof(hex), "%02x", c);
		text += hex;
	}
	return text;
}

std::string pathFromJson(const std::string& text)
{
	static const std::string prefix = "bytes:";
	const std::string hex = text.substr(std::min(text.size(), prefix.size()));
	// Anything else (a hand-edited record) is taken as it is: a path not found.
	if (text.rfind(prefix, 0) != 0 || hex.size() % 2 || hex.find_first_not_of("0123456789abcdef") != std::string::npos)
		return text;
	std::string path;
	for (std::size_t i = 0; i < hex.size(); i += 2) path += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
	return path;
}

std::string planHash(const CampaignPlan& plan)
{
	std::string text;
	for (const auto& run : plan.runs)
	{
		text += run.name + '\n' + run.ini + '\n';
		for (const auto& o : run.overrides) text += o + '\n';
	}
	return configHash(text);
}

std::string runConfigHash(const PlannedRun& run)
{
	// Two threads may compute it at once: each stores the same value.
	auto hash = std::atomic_load(&run.config_hash);
	if (!hash)
	{
		hash = std::make_shared<const std::string>(run.config ? configHash(run.config->effectiveIni()) : std::string());
		std::atomic_store(&run.config_hash, hash);
	}
	return *hash;
}

std::string runsLine(const PlannedRun& run, const RunSummary& r, const std::string& config_hash)
{
	nlohmann::ordered_json o;
	o["name"] = run.name;
	o["group"] = run.groupLabel();
	std::vector<std::string> overrides;
	for (const auto& ov : run.overrides)
		if (ov.rfind("experiment.name=", 0) != 0) overrides.push_back(ov);
	o["overrides"] = overrides;
	if (run.config)
		o["q_init"] = experiment::jointValuesJson(run.config->robot.q_init, run.config->robot.units);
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

RunSummary recordFromRunsLine(const std::string& line)
{
	const auto json = nlohmann::json::parse(line, nullptr, false);
	if (json.is_object()) return experiment::summaryFromJson(json);
	RunSummary r;
	r.error = "an unreadable runs.jsonl line";
	return r;
}

std::string recordProblem(const nlohmann::json& json)
{
	const auto number = [&](const char* key) {
		const auto it = json.find(key);
		return it != json.end() && it->is_number() ? it->get<double>() : std::nan("");
	};
	const auto outside = [&](const char* key, double lo, double hi) {
		const double v = number(key);
		return json.contains(key) && !json[key].is_null() && !(v >= lo && v <= hi);
	};
	const std::string status = json.value("status", std::string());
	if (!fromString<RunStatus>(status)) return "status '" + status + "' is no run status";
	if (!json.contains("frames") || !json["frames"].is_number_integer() || json["frames"].get<long long>() < 0)
		return "frames is no count >= 0";
	// A margin is a fraction of the joint's range: 0.5 at its middle; a
	// joint past its stop is below 0, but never by more than its range.
	if (outside("min_limit_margin", -1.0, 0.5)) return "min_limit_margin outside [-1, 0.5]";
	if (outside("final_err_px", 0.0, 1e9)) return "final_err_px outside [0, 1e9]";
	if (outside("task_scale_min", 0.0, 1.0)) return "task_scale_min outside [0, 1]";
	if (outside("wall_time_s", 0.0, 1e9)) return "wall_time_s outside [0, 1e9] s";
	if (const auto it = json.find("joints_at_limit"); it != json.end())
	{
		if (!it->is_array()) return "joints_at_limit is no list";
		for (const auto& j : *it)
			if (!j.is_number_integer() || j.get<int>() < 1 || j.get<int>() > kMaxJoints)
				return "joints_at_limit holds no joint number 1 to " + std::to_string(kMaxJoints);
	}
	return "";
}

std::vector<std::string> planChanges(const nlohmann::json& recorded, const CampaignPlan& plan)
{
	std::vector<std::string> changes;
	const auto runs = recorded.value("runs", nlohmann::json::object());
	const auto groups = recorded.value("groups", nlohmann::json::object());
	std::map<std::string, std::size_t> planned;
	for (const auto& run : plan.runs) ++planned[run.group];
	for (const auto& [group, n] : groups.items())
		if (!planned.count(group)) changes.push_back("[" + group + "] removed");
	// Per section: runs of its own that are new, gone or configured anew.
	std::map<std::string, std::size_t> added, changed;
	for (const auto& run : plan.runs)
	{
		const auto it = runs.find(run.name);
		if (it == runs.end())
			++added[run.group];
		else if (!it->is_string() || it->get<std::string>() != runConfigHash(run))
			++changed[run.group];
	}
	for (const auto& [group, n] : planned)
	{
		const auto was = groups.find(group);
		if (was == groups.end())
		{
			changes.push_back("[" + group + "] added");
			continue;
		}
		const auto before = was->is_number_unsigned() ? was->get<std::size_t>() : 0;
		if (before != n)
			changes.push_back("[" + group + "] " + std::to_string(before) + " -> " + std::to_string(n) + " runs");
		if (changed[group] > 0)
			changes.push_back("[" + group + "] " + std::to_string(changed[group]) + " runs with another configuration");
		else if (added[group] > 0 && before == n)
			changes.push_back("[" + group + "] " + std::to_string(added[group]) + " runs renamed");
	}
	return changes;
}

RunStore::RunStore(const fs::path& out_dir, Warn warn) : dir_(out_dir), warn_(std::move(warn)) {}

fs::path RunStore::folder(const PlannedRun& run) const { return dir_ / run.name; }

std::optional<RunSummary> RunStore::folderRecord(const PlannedRun& run) const
{
	const fs::path dir = folder(run);
	if (!fs::exists(dir / "summary.json")) return std::nullopt;
	// A run without a configuration has an error summary alone.
	if (run.config && (!fs::exists(dir / "effective.ini") ||
					   configHash(readText(dir / "effective.ini")) != configHash(run.config->effectiveIni())))
		return std::nullopt;
	const auto json = nlohmann::json::parse(readText(dir / "summary.json"), nullptr, false);
	const std::string problem = json.is_object() ? recordProblem(json) : "not a JSON object";
	if (problem.empty()) return experiment::summaryFromJson(json);
	if (warn_) warn_((dir / "summary.json").string() + ": " + problem + "; the run is done again");
	return std::nullopt;
}

std::optional<RunSummary> RunStore::completedRecord(const PlannedRun& run) const
{
	auto r = folderRecord(run);
	if (!r || !isFinal(r->status)) return std::nullopt;
	// Every file the run records, or it is done again.
	if (run.config)
	{
		const experiment::ExperimentConfig& c = *run.config;
		const std::string& name = c.experiment.name;
		const fs::path dir = folder(run);
		// A row per frame after the header: a trace cut short is no result.
		const auto traced = [&] {
			return fs::exists(dir / "trace.csv") && record::readCompleteLines((dir / "trace.csv").string()).size() ==
														static_cast<std::size_t>(r->frames) + 1;
		};
		if ((c.output.csv && !traced()) || (c.output.rawlog && !fs::exists(dir / (name + ".rawlog"))) ||
			(c.output.rawlog && c.output.images == record::ImageStorage::External &&
			 !fs::is_directory(dir / (name + "_Images"))) ||
			(c.output.plots && !fs::exists(dir / "plots" / "figures.gp")))
			return std::nullopt;
	}
	return r;
}

std::vector<fs::path> RunStore::submissionFolders() const
{
	std::vector<fs::path> folders;
	std::error_code ec;
	for (const auto& e : fs::directory_iterator(dir_, ec))
		if (e.is_directory(ec) && fs::is_regular_file(e.path() / "plan.json", ec)) folders.push_back(e.path());
	std::sort(folders.begin(), folders.end());
	return folders;
}

std::vector<fs::path> RunStore::logFiles() const
{
	std::vector<fs::path> files;
	if (fs::is_regular_file(dir_ / "runs.jsonl")) files.push_back(dir_ / "runs.jsonl");
	std::vector<fs::path> slices;
	std::error_code ec;
	for (const auto& folder : submissionFolders())
		for (const auto& e : fs::directory_iterator(folder / "runs", ec))
			if (e.path().extension() == ".jsonl") slices.push_back(e.path());
	std::sort(slices.begin(), slices.end());
	files.insert(files.end(), slices.begin(), slices.end());
	return files;
}

std::vector<std::optional<RunSummary>> RunStore::loggedRecords(
	const CampaignPlan& plan, std::vector<std::string>* lines) const
{
	if (lines) lines->assign(plan.runs.size(), "");
	std::map<std::string, std::size_t> index;
	for (std::size_t i = 0; i < plan.runs.size(); ++i) index[plan.runs[i].name] = i;
	std::vector<std::optional<RunSummary>> records(plan.runs.size());
	std::vector<std::optional<std::string>> hashes(plan.runs.size());  // computed once, when needed
	for (const auto& file : logFiles())
	{
		std::size_t line_number = 0, garbage = 0, first_garbage = 0;
		for (const auto& line : record::readCompleteLines(file.string()))
		{
			++line_number;
			const auto json = nlohmann::json::parse(line, nullptr, false);
			if (!json.is_object() || !json.contains("name") || !json["name"].is_string())
			{
				if (garbage++ == 0) first_garbage = line_number;
				continue;
			}
			const auto it = index.find(json["name"].get<std::string>());
			if (it == index.end()) continue;
			const std::size_t i = it->second;
			if (!hashes[i]) hashes[i] = runConfigHash(plan.runs[i]);
			if (json.value("config", std::string("?")) != *hashes[i]) continue;
			if (const std::string problem = recordProblem(json); !problem.empty())
			{
				if (warn_) warn_(file.string() + ": " + plan.runs[i].name + ": " + problem + "; the run is done again");
				continue;
			}
			records[i] = experiment::summaryFromJson(json);
			if (lines) (*lines)[i] = line;
		}
		if (garbage && warn_)
			warn_(
				file.string() + ": line " + std::to_string(first_garbage) +
				(garbage > 1 ? " and " + std::to_string(garbage - 1) + " more" : std::string()) +
				" not a run's record (no JSON object with a name); dropped");
	}
	return records;
}

void RunStore::compactLog(const std::vector<std::string>& lines) const
{
	// The lines kept stay where they are, in runs.jsonl's order, so that the
	// records already there are the same bytes; those from elsewhere (a Slurm
	// task's file) follow in plan order.
	std::unordered_map<std::string_view, bool> kept;
	for (const auto& line : lines)
		if (!line.empty()) kept.emplace(line, false);
	std::string text;
	const fs::path log = dir_ / "runs.jsonl";
	if (fs::is_regular_file(log))
		for (const auto& line : record::readCompleteLines(log.string()))
			if (const auto it = kept.find(line); it != kept.end() && !it->second)
			{
				it->second = true;
				text += line + "\n";
			}
	for (const auto& line : lines)
		if (const auto it = kept.find(line); it != kept.end() && !it->second)
		{
			it->second = true;
			text += line + "\n";
		}
	record::writeFileAtomically(log.string(), text, record::Durability::Synced);
}

std::vector<RunSummary> RunStore::records(const CampaignPlan& plan, std::vector<std::string>* lines) const
{
	const bool logged = plan.run_outputs == RunOutputs::Summary;
	const auto from_log = logged ? loggedRecords(plan, lines) : std::vector<std::optional<RunSummary>>{};
	std::vector<RunSummary> records(plan.runs.size());
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const auto r = logged ? from_log[i] : folderRecord(plan.runs[i]);
		if (r) records[i] = *r;
		records[i].name = plan.runs[i].name;
		if (!r) records[i].status = RunStatus::NotRun;
	}
	return records;
}

void RunStore::writePlanRecord(const CampaignPlan& plan) const
{
	// std::map-backed: a campaign of millions of runs inserts in log time.
	nlohmann::json runs = nlohmann::json::object(), groups = nlohmann::json::object();
	for (const auto& run : plan.runs)
	{
		runs[run.name] = runConfigHash(run);
		groups[run.group] = groups.value(run.group, std::size_t{0}) + 1;
	}
	nlohmann::json o;
	// Absolute: --report-only plans the campaign again from any folder.
	o["file"] = pathToJson(fs::absolute(plan.file).lexically_normal().string());
	o["overrides"] = plan.overrides;
	o["groups"] = groups;
	o["runs"] = runs;
	record::writeFileAtomically(planRecordFile().string(), o.dump() + "\n", record::Durability::Synced);
}

std::optional<nlohmann::json> RunStore::readPlanRecord() const
{
	if (!fs::is_regular_file(planRecordFile())) return std::nullopt;
	auto json = nlohmann::json::parse(readText(planRecordFile()), nullptr, false);
	if (!json.is_object()) json = nlohmann::json::object();	 // unreadable: every run counts as changed
	return json;
}

}  // namespace tfservo::campaign
