#pragma once
/// The plan of a campaign: its INI file read into the list of runs, each
/// with its validated configuration. Pure: no process, no file written;
/// executors (LocalExecutor.h) run it and reports (CampaignReport.h) present it.
///
/// Schema (docs/campaigns.md):
///   [campaign]
///   name = paper                       ; required; names the output folder
///   description = ...
///   experiments = [a.ini b.ini]        ; experiment files, relative to this file
///   set = [features.source=projection] ; overrides applied to every run
///   run_outputs = full                 ; full: a folder per run; summary: runs.jsonl
///   max_runs = 1000000                 ; more runs in all is refused (exit 2)
///   [sweep.NAME]                       ; the grid product of its keys' values
///   base = a.ini                       ; required
///   controller.secondary = none position velocity thresholds
///   controller.rho = 0.05 0.1 0.2      ; values separated by spaces; [..] is one value
///   set = [...]                        ; fixed overrides of this sweep
///   [random.NAME]                      ; random starts inside the joint limits
///   base = a.ini                       ; required
///   count = 100                        ; required
///   seed = 1
///   margin = 0.05                      ; fraction of each range kept from its limits
///   starts = uniform                   ; | near_limits | near_singularity (RandomStarts.h)
///   near_limits_joints = 2
///   singularity_band = 5               ; deg, the gantry
///   singularity_quantile = 0.05        ; any robot
///   target_in_view_margin_px = 40      ; px; not set: the base's target pose
///   set = [...]
///   controller.secondary = none thresholds  ; swept keys: every grid point
///                                      ; gets the same count starts (paired)
///   [reference.RUN]                    ; a published result that run RUN reproduces
///   source = Table 1, final position   ; required
///   final = [0.244 -0.110 -0.090 0 19 -41] ; m m m deg deg deg; none: figures only
///   tolerance = [0.03 0.03 0.03 5 5 5] ; the residual weighs each joint by it
///   excluded = [4]                     ; joints left out of the residual
///   fitted = [controller.beta]         ; keys whose values the report shows
///   figures = Figure 3                 ; the published figures of the run
///   note = ...

#include <tfservo/experiment/ExperimentConfig.h>

#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tfservo::campaign
{
/// What a campaign keeps of each run: full, a folder DIR/<run>/ with the
/// run's files (effective.ini, trace.csv, summary.json, ...); summary, one
/// line of DIR/runs.jsonl and nothing else (fast: docs/campaigns.md).
enum class RunOutputs
{
	Full,
	Summary
};
constexpr EnumTable<RunOutputs, 2> enumNames(RunOutputs)
{
	return {{{RunOutputs::Full, "full"}, {RunOutputs::Summary, "summary"}}};
}
using tfservo::toString;

/// [campaign] max_runs by default: the plan and its records, about 3.2 KB
/// a run, fit in the memory of a workstation (3.2 GB).
constexpr int kDefaultMaxRuns = 1000000;

/// Space-separated tokens; a bracketed group "[0 0]" is one token. The
/// outer brackets of a list value "[a b]" are dropped first. How a grid key's
/// values, a set list and a group's label split.
std::vector<std::string> gridTokens(std::string text, bool outer_brackets);

/// One run of a campaign, fully resolved.
struct PlannedRun
{
	std::string name;  ///< its folder, unique in the campaign
	std::string group;	///< "experiments", "sweep.NAME" or "random.NAME"
	/// A [random.NAME] with swept keys: the run's grid point, its
	/// section.key=value overrides separated by spaces; empty otherwise.
	std::string point;
	/// A random start: its index in its section, 0-based; the same index
	/// is the same q_init at every grid point. -1 for other runs.
	int start = -1;
	std::string ini;  ///< the experiment file (absolute)
	std::vector<std::string> overrides;	 ///< section.key=value, in order
	/// The validated configuration, or the error that makes the run fail
	/// (a bad override fails its run, not the campaign).
	std::optional<experiment::ExperimentConfig> config;
	std::string config_error;
	/// runConfigHash's value once computed (RunStore.h): the plan record,
	/// --resume, the records read back and report.html all need it, and it
	/// costs the configuration's whole effective INI text.
	mutable std::shared_ptr<const std::string> config_hash;

	/// The group its statistics are in: `group`, then the grid point if any
	/// ("random.starts controller.secondary=none"); campaign.csv's group.
	std::string groupLabel() const { return point.empty() ? group : group + " " + point; }
};

/// [reference.RUN]: a published result that a run of the campaign
/// reproduces; the report compares them joint by joint.
struct PublishedResult
{
	std::string run;  ///< the name of a run of the plan
	std::string source;	 ///< where it is published
	Vector6d final_q;  ///< the published final position (SI); NaN when not given
	bool hasFinal() const { return final_q.allFinite(); }
	Vector6d tolerance;	 ///< SI; the residual is sum((q - final_q) / tolerance)^2
	std::vector<int> excluded;	///< joints (1..6) left out of the residual
	std::vector<std::string> fitted;  ///< section.key of the run's fitted values
	std::string figures;  ///< the published figures of the run
	std::string note;

	PublishedResult();
};

/// CampaignPlan::load stopped by its caller (a SIGINT while the plan is drawn).
struct PlanStopped : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

struct CampaignPlan
{
	std::string file;  ///< the campaign file
	std::vector<std::string> overrides;	 ///< applied to it (tfservo-campaign --set)
	std::string effective_ini;	///< the campaign file's text, the overrides applied
	std::string name, description;
	RunOutputs run_outputs = RunOutputs::Full;
	std::vector<PlannedRun> runs;
	std::vector<PublishedResult> references;  ///< in the order of their runs
	/// The keys the campaign's overrides set where they have no effect and
	/// that act in no run of the campaign: a line each (the first run's),
	/// with the number of runs it concerns; the runs' configurations keep
	/// none.
	std::vector<std::pair<std::string, std::size_t>> warnings;
	/// Each warning as a line to show: "... (N runs)".
	std::vector<std::string> warningLines() const;

	/// Reads and checks the campaign file (config::ConfigError: exit 2,
	/// nothing run) with `overrides` "SECTION.KEY=VALUE" applied (SECTION
	/// one of its sections, e.g. random.starts.count=10000), and resolves
	/// and validates every run. Drawing the starts and validating the runs
	/// of a large campaign takes a minute: once `*stop` is set (may be
	/// null), between two starts or two runs, it throws PlanStopped.
	static CampaignPlan load(
		const std::string& path, const std::vector<std::string>& overrides = {},
		const std::atomic<bool>* stop = nullptr);

	/// Where its outputs go when no folder is given: out/<name>, relative to
	/// the working folder.
	std::string defaultOutDir() const;
};

}  // namespace tfservo::campaign
