#pragma once
/// How a campaign is run, whatever runs it (the local pool, the workers, a
/// Slurm array task).

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>

#include <functional>
#include <string>

namespace tfservo::executors
{
struct CampaignOptions
{
	std::string out_dir;
	int jobs = 1;  ///< runs at a time
	bool resume = false;
	/// With resume: a plan changed since the folder was started is resumed
	/// (its changed runs redone, the records of runs no longer planned
	/// dropped) rather than refused.
	bool resume_changed = false;
	bool quiet = false;
	/// The tfservo-campaign that a cluster's jobs run (absolute); empty:
	/// this program, which is tfservo-campaign unless it is Python.
	std::string campaign_command;
	/// Called in the run's own process (a forked child or a worker) just
	/// before each run starts, e.g. by a test to make chosen runs crash; a
	/// run whose process ends here is recorded as the crash it is.
	std::function<void(const campaign::PlannedRun&)> before_run;
	/// Called in the campaign's process each time a run ends or is found
	/// complete (the progress display's moments): runs done so far, of
	/// `total`, the run's name and record (the Python package's callback).
	std::function<void(std::size_t done, std::size_t total, const std::string& name, const campaign::RunSummary&)>
		on_finished;
};

}  // namespace tfservo::executors
