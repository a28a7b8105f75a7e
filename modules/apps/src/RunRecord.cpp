#include <nlohmann/json.hpp>
#include <tfservo/apps/RunRecord.h>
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

RunRecord readRunRecord(const fs::path& summary_json)
{
	RunRecord r;
	const auto json = nlohmann::json::parse(readText(summary_json), nullptr, false);
	if (!json.is_object())
	{
		r.error = summary_json.string() + ": not a JSON object";
		return r;
	}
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
	r.wall_time_s = number("wall_time_s");
	r.error = text("error");
	return r;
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

std::optional<RunRecord> completedRecord(const PlannedRun& run, const fs::path& dir)
{
	if (!fs::exists(dir / "summary.json") || !fs::exists(dir / "effective.ini") ||
		configHash(readText(dir / "effective.ini")) != configHash(run.config->effectiveIni()))
		return std::nullopt;
	// Every file the run records, or it is done again.
	const ExperimentConfig& c = *run.config;
	const std::string& name = c.experiment.name;
	if ((c.output.csv && !fs::exists(dir / "trace.csv")) || (c.output.rawlog && !fs::exists(dir / (name + ".rawlog"))) ||
		(c.output.rawlog && c.output.images == record::ImageStorage::External && !fs::is_directory(dir / (name + "_Images"))) ||
		(c.output.plots && !fs::exists(dir / "plots" / "figures.gp")))
		return std::nullopt;
	RunRecord r = readRunRecord(dir / "summary.json");
	if (!isFinal(r.status)) return std::nullopt;
	r.reused = true;
	return r;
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
