#pragma once
/// How a run ended: the one record of a finished run. tfservo-run writes it
/// as the run's summary.json, a campaign keeps one per run (from the run's
/// summary.json, or as a runs.jsonl line for summary-only runs), and
/// campaign.csv, report.md and the statistics read it.

#include <tfservo/core/RunStatus.h>
#include <tfservo/core/joints.h>

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace tfservo::experiment
{
struct ExperimentConfig;

/// A value not known: what a record read from a file lacks.
inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

struct RunSummary
{
	std::string name;
	RunStatus status = RunStatus::Error;
	int frames = 0;	 ///< frames recorded
	double final_err_px = kUnknown;
	/// One value per joint of the robot; empty when unknown (a summary
	/// without them).
	JointVectorX q_init, q_final;
	std::vector<int> joints_at_limit;  ///< 1-based, at the end
	/// min over time and joints of the distance to the nearest limit over
	/// the axis range.
	double min_limit_margin = kUnknown;
	/// Mean err_px over the frames where the target moves (NaN if static).
	double mean_err_moving_px = kUnknown;
	/// The smallest task scale of a run whose controller scales its task
	/// (limits = sns); NaN for the others, and then absent from the files.
	double task_scale_min = kUnknown;
	double wall_time_s = 0;
	std::string error;	///< why, for status error
};

/// Joint values as summary.json and runs.jsonl write them: {"si": [...],
/// "mm_deg": [...]} (m and rad, mm and deg).
nlohmann::ordered_json jointValuesJson(const JointVectorX& q, const JointUnits& units);

/// summary.json's document: name, description, status, frames,
/// final_err_px, q_init and q_final (si, mm_deg), joints_at_limit,
/// min_limit_margin, mean_err_moving_px, feature_source, secondary,
/// task_scale_min (when known), wall_time_s, error (status error only).
nlohmann::ordered_json summaryJson(const RunSummary& s, const ExperimentConfig& config);

/// The summary a summary.json or runs.jsonl object holds: its members of
/// the expected types, kUnknown (or empty) for the others; status error
/// without a known status.
RunSummary summaryFromJson(const nlohmann::json& json);

/// summary.json of a run, written atomically.
void writeSummary(const RunSummary& s, const ExperimentConfig& config, const std::string& path);

/// The summary in a summary.json file; status error, saying why, when the
/// file cannot be read as one.
RunSummary readSummary(const std::filesystem::path& summary_json);

/// The summary.json of a run that could not complete (a bad configuration,
/// a crash) in its folder `dir`, created: its name, status error and why.
void writeErrorSummary(const std::filesystem::path& dir, const std::string& name, const std::string& error);

}  // namespace tfservo::experiment
