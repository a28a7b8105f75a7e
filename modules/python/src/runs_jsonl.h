#pragma once
/// runs.jsonl read fast, for load_runs: 80,000 lines (70 MB) in well under
/// a second. A line of the form RunStore writes (strings without escapes,
/// numbers, the nesting of q_init) is scanned in place; any other line goes
/// through nlohmann's parser. A line that is no JSON object with a name is
/// dropped and a value out of its range read as unknown, each with a
/// warning naming the file and the line.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace tfservo::python
{
/// The members of a runs.jsonl line that load_runs keeps; NaN, -1 or ""
/// for those a line lacks.
struct RunRecord
{
	static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
	std::string name, group, status, error, config;
	std::string overrides;	///< the overrides, separated by spaces
	std::string joints_at_limit;  ///< 1-based joints, separated by spaces
	std::int64_t frames = -1;
	double final_err_px = kNaN, min_limit_margin = kNaN, task_scale_min = kNaN, wall_time_s = kNaN;
	std::vector<double> q_init;	 ///< SI
};

/// The record of one line; false when the line holds none. `problem`: the
/// values out of their range, read as unknown ("" when none).
bool readRunsLine(std::string_view line, RunRecord& record, std::string& problem);

/// What a campaign's files hold.
struct RunsRead
{
	std::vector<RunRecord> records;
	/// What was dropped or read as unknown, one line each: file, line, what.
	std::vector<std::string> warnings;
	std::size_t lines = 0;	///< lines read (empty ones aside)
	std::size_t dropped = 0;  ///< of which no record
};

/// Every line of `files` in order, the last record of each name kept at the
/// place of its first.
RunsRead readRunsFiles(const std::vector<std::filesystem::path>& files);

}  // namespace tfservo::python
