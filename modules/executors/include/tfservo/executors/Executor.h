#pragma once
/// What runs a campaign's plan: one interface, and the registry by name
/// that tfservo-campaign's --backend and Python's run_campaign(backend=)
/// choose from. Built in: "local" (a process per run; the workers for a
/// summary-only campaign), "workers" (the worker pool, summary-only
/// campaigns) and "slurm" (a job array through the cluster core,
/// ClusterExecutor.h). Campaign.h's runCampaign drives any of them.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>
#include <tfservo/executors/CampaignOptions.h>
#include <tfservo/experiment/SignalStop.h>

#include <mrpt/system/COutputLogger.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tfservo::executors
{
/// What a cluster executor submitted, as DIR/<backend>/plan.json holds it.
struct Submission
{
	std::string dir;  ///< DIR/<backend>, absolute
	int number = 1;	 ///< 1, then one more per --resume
	std::vector<std::size_t> todo;	///< plan indices
	int array_size = 1;
	std::string array_job, collect_job;	 ///< ids, once submitted
	double started_at = 0;	///< the first submission's time, s since the epoch
};

/// What an executor gives back: the runs' records when they ran under this
/// process (runCampaign then writes the tables from them), or what it
/// submitted to a cluster (whose collect job writes them).
struct ExecutorOutcome
{
	std::optional<campaign::CampaignResult> result;
	std::optional<Submission> submission;
	/// tfservo-campaign's exit code: 0 ran (or submitted), 130 stopped by a
	/// signal; a cluster followed to its end, its collect job's.
	int exit_code = 0;
};

class Executor
{
   public:
	virtual ~Executor() = default;
	/// Its name in the registry (--backend NAME).
	virtual std::string name() const = 0;
	/// Before anything is written, the folder and its lock included:
	/// config::ConfigError when it cannot run `plan` here (workers for a
	/// campaign with run folders, a cluster whose controller does not answer).
	virtual void check(const campaign::CampaignPlan& plan) const = 0;
	/// True when this process is the campaign folder's one writer while
	/// run() runs, so that its caller holds the folder's lock
	/// (experiment::OutputLock); false for a cluster, whose array tasks write
	/// side by side.
	virtual bool writesAlone() const = 0;
	/// Runs `plan` into options.out_dir, whose plan record is written
	/// (startCampaignFolder), or submits it. A SIGINT/SIGTERM (`stop`) stops
	/// the runs under way (interrupted) and starts no other (not_run); a
	/// cluster executor following its jobs stops following, the jobs go on.
	virtual ExecutorOutcome run(
		const campaign::CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop,
		mrpt::system::COutputLogger& log) = 0;
};

/// An option an executor takes: --NAME on the command line, "NAME" in
/// Python's options={...}.
struct ExecutorOption
{
	std::string name;
	std::string value;	///< what its value is, e.g. "P"; empty: a switch
	std::string doc;
	bool repeated = false;	///< given any number of times
};

/// The options given, by name: each value in order; a switch given is {"true"}.
using ExecutorSettings = std::map<std::string, std::vector<std::string>>;

class ClusterEngine;

/// A backend of the registry.
struct ExecutorEntry
{
	std::string name;
	std::string doc;  ///< one line: what runs where
	std::vector<ExecutorOption> options;
	/// Its executor for these settings (only options of its own, checked by
	/// makeExecutor); config::ConfigError for a bad value.
	std::function<std::unique_ptr<Executor>(const ExecutorSettings&)> make;
	/// A cluster backend's engine, made with no option: what an array task
	/// or a collect of its submission asks of it. Empty for the others.
	std::function<std::unique_ptr<ClusterEngine>()> engine;
};

/// Adds a backend (a program's own, before its command line is read);
/// std::logic_error for a name the registry holds already.
void registerExecutor(ExecutorEntry entry);
/// Every backend: local, workers, slurm, then those registered, in order.
const std::vector<ExecutorEntry>& executorRegistry();
/// Their names, "local|workers|slurm".
std::string executorNames();
/// The backends that take `option`: "--backend slurm", or
/// "--backend a or --backend b"; "" for none.
std::string backendsTaking(const std::string& option);
/// The backend of that name; config::ConfigError (--backend) otherwise.
const ExecutorEntry& findExecutor(const std::string& name);
/// findExecutor(name).make(settings), after checking that each setting is an
/// option of that backend (config::ConfigError naming the backends that
/// take it) and that a switch is "true" or "false" and given once.
std::unique_ptr<Executor> makeExecutor(const std::string& name, const ExecutorSettings& settings = {});

/// A setting's value, its last one given, or `absent`.
std::string settingValue(const ExecutorSettings& settings, const std::string& name, const std::string& absent = "");
/// Every value of a repeated option, in order.
std::vector<std::string> settingValues(const ExecutorSettings& settings, const std::string& name);
/// A switch: given, and not "false".
bool settingSwitch(const ExecutorSettings& settings, const std::string& name);

}  // namespace tfservo::executors
