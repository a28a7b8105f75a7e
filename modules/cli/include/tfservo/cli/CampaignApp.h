#pragma once
/// tfservo-campaign as a class, in the mrpt::apps style:
///   tfservo-campaign CAMPAIGN.ini [--out DIR] [-j N] [--resume] [--quiet]
///       [--set SECTION.KEY=VALUE]... [--backend local|slurm]
///       [--slurm-partition P] [--slurm-array-size N] [--slurm-sbatch-arg ARG]... [--wait]
///   tfservo-campaign --collect DIR
///   tfservo-campaign --slurm-task DIR [-j N]   (a task of the generated job array)
/// initialize() parses the command line and the whole campaign (nothing
/// runs before it succeeds); run() runs it.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/executors/CampaignOptions.h>
#include <tfservo/executors/SlurmExecutor.h>

#include <mrpt/system/COutputLogger.h>

#include <optional>

namespace tfservo::cli
{
/// Where a campaign's runs run.
enum class Backend
{
	Local,
	Slurm
};
constexpr EnumTable<Backend, 2> enumNames(Backend) { return {{{Backend::Local, "local"}, {Backend::Slurm, "slurm"}}}; }

class CampaignApp : public mrpt::system::COutputLogger
{
   public:
	CampaignApp();
	/// Throws config::ConfigError (exit code 2) and ExitRequest (App.h).
	void initialize(int argc, const char** argv);
	/// Local: 0 when every run was attempted, 130 when stopped by a signal.
	/// Slurm: 0 once submitted; with --wait, the collect job's code.
	/// --collect: 0 when every run has a final record, 1 otherwise.
	int run();

   private:
	/// --out: every run's files fit in PATH_MAX (config::ConfigError, before
	/// anything is created).
	void checkRunPaths() const;

	enum class Mode
	{
		Campaign,
		Collect,
		ReportOnly,
		SlurmTask
	};
	Mode mode_ = Mode::Campaign;
	Backend backend_ = Backend::Local;
	std::optional<campaign::CampaignPlan> plan_;
	executors::CampaignOptions options_;
	executors::SlurmOptions slurm_;
	int task_ = -1;	 ///< --slurm-task: SLURM_ARRAY_TASK_ID
};

}  // namespace tfservo::cli
