#pragma once
/// tfservo-run as a class, in the mrpt::apps style: initialize() parses the
/// command line and validates the whole configuration (nothing is created
/// before it succeeds); run() runs the experiment.
///
///   tfservo-run EXPERIMENT.ini [--out DIR] [--set section.key=value]...
///               [--no-images] [--gui [--gui-speed X]] [--quiet]
///               [--verbosity LEVEL] [--print-config]

#include <tfservo/cli/App.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/SignalStop.h>

#include <mrpt/system/COutputLogger.h>

#include <memory>
#include <optional>
#include <string>

namespace tfservo::viz
{
class LiveView;
}

namespace tfservo::cli
{
class RunApp : public Command, public mrpt::system::COutputLogger
{
   public:
	RunApp();

	void initialize(int argc, const char** argv) override;
	/// Runs the experiment; returns the process exit code (0: the run
	/// completed, whatever its status).
	int run() override;

	const experiment::ExperimentConfig& config() const { return *config_; }
	const std::string& outputDirectory() const { return out_dir_; }

   private:
	/// The run with every frame shown in `view` (--gui).
	experiment::RunSummary runWatched(viz::LiveView& view, experiment::SignalStop& stop);

	std::optional<experiment::ExperimentConfig> config_;
	std::string out_dir_;
	bool gui_ = false;
	double gui_speed_ = 1;
};

}  // namespace tfservo::cli
