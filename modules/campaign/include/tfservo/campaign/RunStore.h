#pragma once
/// The contracts of a campaign's output folder DIR, that every executor
/// (the local process pool, the workers, the Slurm array) reads and writes
/// the same way, and the reports read:
/// - run_outputs = full, a folder DIR/<run>/ per run: its summary.json
///   (experiment/RunSummary.h) is the run's record, a run that never
///   reached the loop still gets one (writeErrorSummary), and a folder
///   already complete for the same configuration is reused by --resume;
/// - run_outputs = summary, no folder: one JSON line per finished run in
///   DIR/runs.jsonl (and, from a cluster's array tasks, the runs/*.jsonl of
///   its submission folder, DIR/slurm/runs/*.jsonl for Slurm),
///   the run's record and the hash of its configuration; --resume and
///   --collect read them back.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/experiment/RunSummary.h>

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tfservo::campaign
{
using experiment::RunSummary;

/// Hash of an effective configuration (FNV-1a, 64 bits, hex).
std::string configHash(const std::string& effective_ini);

/// A hash of every planned run (name, file, overrides): a Slurm task or a
/// collect whose campaign file no longer plans the same runs must not mix
/// them, and report.html shows it.
std::string planHash(const CampaignPlan& plan);

/// The configHash of the run's effective configuration; "" for a run
/// without one (a bad configuration).
std::string runConfigHash(const PlannedRun& run);

/// A line of runs.jsonl: name, group (groupLabel), overrides, q_init (si,
/// mm_deg), status, frames, final_err_px, min_limit_margin,
/// joints_at_limit, task_scale_min (when the run has one), wall_time_s,
/// error, config (runConfigHash).
std::string runsLine(const PlannedRun& run, const RunSummary& record, const std::string& config_hash);

/// The record a runs.jsonl line holds; status error if it is unreadable.
RunSummary recordFromRunsLine(const std::string& line);

/// Why a record read back (a summary.json, a runs.jsonl line) is no result
/// a campaign can keep: a status that is no status word, frames < 0, an
/// error or margin or time out of its range; "" for a sane record.
std::string recordProblem(const nlohmann::json& json);

/// An absolute path as a JSON string (the plan record, Slurm's plan.json):
/// JSON text is UTF-8 and a Linux path any bytes, so a path that is not
/// UTF-8 is written "bytes:" and its bytes in hex (an absolute path starts
/// with '/'); pathFromJson reads either back, byte for byte.
std::string pathToJson(const std::string& absolute_path);
std::string pathFromJson(const std::string& text);

/// What --resume finds changed between the plan recorded in the output
/// folder (RunStore::writePlanRecord) and `plan`: one phrase per change
/// (sections added or removed, runs per section added, removed or with
/// another configuration); empty when the plans are the same.
std::vector<std::string> planChanges(const nlohmann::json& recorded, const CampaignPlan& plan);

class RunStore
{
   public:
	/// `warn` is told of each record found unusable, which is then redone.
	using Warn = std::function<void(const std::string&)>;
	explicit RunStore(const std::filesystem::path& out_dir, Warn warn = {});
	const std::filesystem::path& dir() const { return dir_; }

	/// Full outputs: the run's folder, DIR/<run name>.
	std::filesystem::path folder(const PlannedRun& run) const;
	/// The record in the run's folder: its summary.json, if its
	/// effective.ini is the run's configuration now (the same configHash; a
	/// run without a configuration has its error summary alone); nullopt
	/// otherwise.
	std::optional<RunSummary> folderRecord(const PlannedRun& run) const;
	/// folderRecord with a final status, when the folder also holds every
	/// file the run records (trace.csv with a row per frame, the rawlog, its
	/// images folder, the figures' script, as its [output] says), so that
	/// --resume need not run it again; nullopt otherwise.
	std::optional<RunSummary> completedRecord(const PlannedRun& run) const;

	/// The folders of the cluster submissions made into DIR: each folder
	/// DIR/<backend>/ that holds a plan.json (DIR/slurm/ for Slurm).
	std::vector<std::filesystem::path> submissionFolders() const;
	/// Summary-only outputs: the JSON Lines files, runs.jsonl, then the
	/// array tasks' runs/*.jsonl of every submission folder, in name order;
	/// those present.
	std::vector<std::filesystem::path> logFiles() const;
	/// The record each planned run has in logFiles(): its last line whose
	/// config hash is the run's configuration's now (a line of an edited
	/// campaign is no record of it) and whose record is sane (recordProblem,
	/// else a warning); nullopt for a run without one. Lines of other names,
	/// torn or unreadable lines are skipped. With `lines`, each record's line
	/// too ("" for none).
	std::vector<std::optional<RunSummary>> loggedRecords(
		const CampaignPlan& plan, std::vector<std::string>* lines = nullptr) const;

	/// The record of every planned run, in plan order, as the reports take
	/// them: its loggedRecords line (summary outputs) or its folderRecord
	/// (full outputs), named as planned; status not_run for a run without
	/// one. With `lines` (summary outputs), each record's line ("" for none).
	std::vector<RunSummary> records(const CampaignPlan& plan, std::vector<std::string>* lines = nullptr) const;

	/// Rewrites runs.jsonl with `lines` (one per planned run, "" for none)
	/// alone, each once, in the order runs.jsonl has them: through a
	/// temporary file in DIR, fsync'd, and a rename, so that a reader sees
	/// the old log or the new one.
	void compactLog(const std::vector<std::string>& lines) const;

	/// DIR/.tfservo-plan.json: the hash of each planned run's configuration by name,
	/// and the runs per section; written through a rename when a campaign
	/// starts, read back by --resume (planChanges). nullopt: no such file.
	std::filesystem::path planRecordFile() const { return dir_ / ".tfservo-plan.json"; }
	void writePlanRecord(const CampaignPlan& plan) const;
	std::optional<nlohmann::json> readPlanRecord() const;

   private:
	std::filesystem::path dir_;
	Warn warn_;
};

}  // namespace tfservo::campaign
