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
///   set = [...]
///   [reference.RUN]                    ; a published result that run RUN reproduces
///   source = Table 1, final position   ; required
///   final = [0.244 -0.110 -0.090 0 19 -41] ; m m m deg deg deg; none: figures only
///   tolerance = [0.03 0.03 0.03 5 5 5] ; the residual weighs each joint by it
///   excluded = [4]                     ; joints left out of the residual
///   fitted = [controller.beta]         ; keys whose values the report shows
///   figures = Figure 3                 ; the published figures of the run
///   note = ...

#include <tfservo/apps/ExperimentConfig.h>

#include <optional>
#include <string>
#include <vector>

namespace tfservo::apps
{
/// One run of a campaign, fully resolved.
struct PlannedRun
{
	std::string name;  ///< its folder, unique in the campaign
	std::string group;	///< "experiments", "sweep.NAME" or "random.NAME"
	std::string ini;  ///< the experiment file (absolute)
	std::vector<std::string> overrides;	 ///< section.key=value, in order
	/// The validated configuration, or the error that makes the run fail
	/// (a bad override fails its run, not the campaign).
	std::optional<ExperimentConfig> config;
	std::string config_error;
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

struct CampaignPlan
{
	std::string file;  ///< the campaign file
	std::string name, description;
	std::vector<PlannedRun> runs;
	std::vector<PublishedResult> references;  ///< in the order of their runs

	/// Reads and checks the campaign file (config::ConfigError: exit 2,
	/// nothing run) and resolves and validates every run.
	static CampaignPlan load(const std::string& path);
};

}  // namespace tfservo::apps
