#include "tfservo/executors/LocalExecutor.h"

#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/executors/Progress.h>
#include <tfservo/executors/WorkerPool.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/record/JsonLines.h>

#include <fcntl.h>
#include <mrpt/system/COutputLogger.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "posix.h"

namespace tfservo::executors
{
namespace fs = std::filesystem;

using campaign::CampaignPlan;
using campaign::CampaignResult;
using campaign::PlannedRun;
using campaign::RunStore;
using experiment::RunSummary;

namespace
{
/// The child process of one run: never returns. The campaign's SignalStop,
/// inherited, stops this run on a SIGTERM to this process.
[[noreturn]] void runChild(
	const PlannedRun& run, const fs::path& dir, const CampaignOptions& options, const experiment::SignalStop& stop)
{
	dieWithParent();
	fs::create_directories(dir);
	const int log = open((dir / "run.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
	if (log >= 0)
	{
		dup2(log, STDOUT_FILENO);
		dup2(log, STDERR_FILENO);
		close(log);
	}
	try
	{
		if (options.before_run) options.before_run(run);
		mrpt::system::COutputLogger logger(run.name);
		logger.setMinLoggingLevel(mrpt::system::LVL_INFO);
		const RunSummary s = experiment::Experiment(*run.config).run(dir.string(), stop, logger);
		std::fprintf(stderr, "%s: %s after %d frames\n", run.name.c_str(), toString(s.status), s.frames);
		if (run.config->output.plots)
		{
			try
			{
				experiment::plotRun(dir.string());
			}
			catch (const experiment::PlotError& e)
			{
				std::fprintf(stderr, "no figures: %s\n", e.what());
			}
		}
		std::fflush(nullptr);
		_exit(0);
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "error: %s\n", oneLine(e.what()).c_str());
		std::fflush(nullptr);
		_exit(1);
	}
}

std::string lastLine(const fs::path& p)
{
	std::ifstream in(p);
	std::string line, last;
	while (std::getline(in, line))
		if (!line.empty()) last = line;
	return last;
}

}  // namespace

void runProcesses(
	const CampaignPlan& plan, const std::vector<std::size_t>& todo, const CampaignOptions& options,
	const experiment::SignalStop& stop, Progress& progress, std::vector<RunSummary>& records)
{
	const RunStore store(options.out_dir);
	fs::create_directories(store.dir());
	std::vector<std::size_t> queue;
	for (const std::size_t i : todo)
	{
		const PlannedRun& run = plan.runs[i];
		records[i].name = run.name;
		if (run.config)
		{
			queue.push_back(i);
			continue;
		}
		experiment::writeErrorSummary(store.folder(run), run.name, run.config_error);
		records[i].error = run.config_error;
		progress.finished(run.name, records[i]);
	}

	/// A run under way: its plan index, and the read end of a pipe whose
	/// only write end its process holds, so that the pipe's end of file
	/// tells at once that the run ended, however it ended.
	struct Running
	{
		pid_t pid;
		std::size_t index;
		int ended;
	};
	std::vector<Running> running;
	std::size_t next = 0;
	// Once: a second signal would cut a run short (StopDeadline).
	bool forwarded = false;
	while ((next < queue.size() && !stop.requested()) || !running.empty())
	{
		while (!stop.requested() && next < queue.size() && static_cast<int>(running.size()) < std::max(1, options.jobs))
		{
			const std::size_t i = queue[next++];
			const fs::path dir = store.folder(plan.runs[i]);
			fs::remove_all(dir);  // a stale or partial folder is redone whole
			int ends[2];
			// Close-on-exec: a program the run starts (gnuplot) must not hold it open.
			if (pipe2(ends, O_CLOEXEC) != 0)
				throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
			const pid_t pid = forkChecked();
			if (pid == 0)
			{
				::close(ends[0]);
				runChild(plan.runs[i], dir, options, stop);
			}
			::close(ends[1]);
			running.push_back({pid, i, ends[0]});
		}
		if (stop.requested() && !forwarded)
		{
			for (const auto& r : running) kill(r.pid, SIGTERM);
			forwarded = true;
		}

		const std::vector<pollfd> fds = awaitReadable(running, [](const Running& r) { return r.ended; });
		progress.tick();
		if (fds.empty()) continue;
		for (std::size_t k = running.size(); k-- > 0;)
		{
			if (!fds[k].revents) continue;
			const Running ended = running[k];
			running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
			::close(ended.ended);
			const int status = waitForEnd(ended.pid);
			const std::size_t i = ended.index;
			const fs::path dir = store.folder(plan.runs[i]);
			const bool summarized = WIFEXITED(status) && fs::exists(dir / "summary.json");
			RunSummary r = summarized ? experiment::readSummary(dir / "summary.json") : RunSummary{};
			// A run that failed has written why (status error); a crash, or a
			// failure without a summary, is told by how the child ended.
			if (!summarized || (WEXITSTATUS(status) != 0 && r.status != RunStatus::Error))
			{
				r = RunSummary{};
				r.error = endReason(status, lastLine(dir / "run.log"));
				experiment::writeErrorSummary(dir, plan.runs[i].name, r.error);
			}
			r.name = plan.runs[i].name;
			records[i] = r;
			progress.finished(plan.runs[i].name, r);
		}
	}
	for (std::size_t k = next; k < queue.size(); ++k) records[queue[k]].status = RunStatus::NotRun;
}

CampaignResult runLocal(const CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop)
{
	std::vector<RunSummary> records;
	Progress progress(plan.runs.size(), options.quiet, true, options.on_finished);
	const std::vector<std::size_t> todo = resumeRecords(plan, options, progress, records);
	runProcesses(plan, todo, options, stop, progress, records);
	progress.end();
	return {std::move(records), stop.requested(), progress.elapsed()};
}

RunSummary runPlanned(
	const CampaignPlan& plan, std::size_t index, const CampaignOptions& options, const experiment::SignalStop& stop)
{
	CampaignOptions one = options;
	one.resume = false;
	one.quiet = true;
	if (plan.run_outputs == campaign::RunOutputs::Summary)
	{
		fs::create_directories(options.out_dir);
		std::vector<RunSummary> records(plan.runs.size());
		records[index].name = plan.runs[index].name;
		Progress progress(1, true, false, options.on_finished);
		record::JsonLinesWriter log((fs::path(options.out_dir) / "runs.jsonl").string(), false);
		runWorkers(plan, {index}, one, stop, log, progress, records);
		log.close();
		return records[index];
	}
	std::vector<RunSummary> records(plan.runs.size());
	Progress progress(1, true, true, options.on_finished);
	runProcesses(plan, {index}, one, stop, progress, records);
	return records[index];
}

namespace
{
/// This machine's backends: a process per run, or the workers for a
/// summary-only campaign; `summary_only` refuses run folders before
/// anything is written.
class MachineExecutor : public Executor
{
   public:
	MachineExecutor(std::string name, bool summary_only) : name_(std::move(name)), summary_only_(summary_only) {}
	std::string name() const override { return name_; }
	void check(const CampaignPlan& plan) const override
	{
		if (summary_only_ && plan.run_outputs != campaign::RunOutputs::Summary)
			throw config::ConfigError(
				"--backend", "", "", name_,
				"a campaign with run_outputs = summary (the workers write no run folder; " + plan.file +
					" asks for them: --backend local runs a process per run)");
	}
	bool writesAlone() const override { return true; }
	ExecutorOutcome run(
		const CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop,
		mrpt::system::COutputLogger&) override
	{
		return {
			plan.run_outputs == campaign::RunOutputs::Summary ? runLocalSummary(plan, options, stop)
															  : runLocal(plan, options, stop),
			std::nullopt, 0};
	}

   private:
	std::string name_;
	bool summary_only_;
};

ExecutorEntry machineEntry(const std::string& name, std::string doc, bool summary_only)
{
	return {
		name,
		std::move(doc),
		{},
		[name, summary_only](const ExecutorSettings&) {
			return std::unique_ptr<Executor>(std::make_unique<MachineExecutor>(name, summary_only));
		},
		{}};
}
}  // namespace

ExecutorEntry localExecutorEntry()
{
	return machineEntry("local", "this machine: a process per run (the workers for run_outputs = summary)", false);
}

ExecutorEntry workersExecutorEntry()
{
	return machineEntry("workers", "this machine: -j worker processes forked once (run_outputs = summary only)", true);
}

}  // namespace tfservo::executors
