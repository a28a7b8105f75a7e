#pragma once
/// tfservo-campaign as a class, in the mrpt::apps style:
///   tfservo-campaign CAMPAIGN.ini [--out DIR] [-j N] [--resume] [--quiet]
///       [--set SECTION.KEY=VALUE]... [--backend local|workers|slurm]
///       [--slurm-partition P] [--slurm-array-size N] [--slurm-sbatch-arg ARG]... [--wait]
///   tfservo-campaign --collect DIR
///   tfservo-campaign --cluster-task DIR [-j N]   (a task of a generated job array; --slurm-task too)
/// The backends and their options are the executors' registry
/// (executors/Executor.h). initialize() parses the command line and the
/// whole campaign (nothing runs before it succeeds); run() runs it.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/cli/App.h>
#include <tfservo/executors/CampaignOptions.h>
#include <tfservo/executors/Executor.h>

#include <mrpt/system/COutputLogger.h>

#include <memory>
#include <optional>

namespace tfservo::cli
{
class CampaignApp : public Command, public mrpt::system::COutputLogger
{
   public:
	CampaignApp();
	void initialize(int argc, const char** argv) override;
	/// Local, workers: 0 when every run was attempted, 130 when stopped by a
	/// signal. A cluster: 0 once submitted; with --wait, the collect job's
	/// code (130 when a signal stopped the following).
	/// --collect: 0 when every run has a final record, 1 otherwise.
	int run() override;

   private:
	/// --out: every run's files fit in PATH_MAX (config::ConfigError, before
	/// anything is created).
	void checkRunPaths() const;

	enum class Mode
	{
		Campaign,
		Collect,
		ReportOnly,
		ClusterTask
	};
	Mode mode_ = Mode::Campaign;
	std::unique_ptr<executors::Executor> executor_;
	std::optional<campaign::CampaignPlan> plan_;
	executors::CampaignOptions options_;
};

}  // namespace tfservo::cli
