#include "tfservo/executors/WorkerPool.h"

#include <tfservo/campaign/RunStore.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/experiment/Experiment.h>

#include <mrpt/system/COutputLogger.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "posix.h"

namespace tfservo::executors
{
namespace fs = std::filesystem;

using campaign::CampaignPlan;
using campaign::CampaignResult;
using campaign::PlannedRun;
using experiment::RunSummary;

namespace
{
/// A worker's exit code when the stop's deadline cut its run short
/// (StopDeadline): the run was interrupted, not never started.
constexpr int kRunCutShort = 3;

/// One run in the worker's memory: its record and runs.jsonl line.
std::string runLine(
	const PlannedRun& run, const CampaignOptions& options, const experiment::SignalStop& stop,
	mrpt::system::COutputLogger& log)
{
	RunSummary r;
	r.name = run.name;
	// Every line, an error's too, names the configuration it is a record of.
	const std::string hash = campaign::runConfigHash(run);
	if (!run.config)
		r.error = run.config_error;
	else
		try
		{
			if (options.before_run) options.before_run(run);
			r = experiment::Experiment(*run.config).run("", stop, log, kRunCutShort);
		}
		catch (const std::exception& e)
		{
			r = RunSummary{};
			r.name = run.name;
			r.error = e.what();
		}
	return campaign::runsLine(run, r, hash);
}

/// The worker process: reads run indices from `commands` until it closes,
/// writes one line per run to `results`; never returns. The campaign's
/// SignalStop, inherited, stops this worker's run on a SIGTERM to it.
[[noreturn]] void workerMain(
	const CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop, int commands,
	int results)
{
	dieWithParent();
	mrpt::system::COutputLogger log("tfservo-campaign worker");
	log.setMinLoggingLevel(mrpt::system::LVL_WARN);
	std::uint32_t i = 0;
	while (readAll(commands, reinterpret_cast<char*>(&i), sizeof(i)) && i < plan.runs.size())
	{
		// Stopped before this run began: it ends without a line (not_run).
		if (stop.requested()) _exit(0);
		const std::string line = runLine(plan.runs[i], options, stop, log) + "\n";
		if (!writeAll(results, line.data(), line.size())) _exit(1);
		// A signal to this worker alone ends it after its run; the campaign
		// replaces it unless it is stopping too.
		if (stop.requested()) _exit(0);
	}
	_exit(0);
}

struct Worker
{
	pid_t pid = -1;
	int commands = -1, results = -1;
	std::string buffer;	 ///< what arrived of the next line
	std::optional<std::size_t> current;	 ///< the run under way
};

Worker spawn(
	const CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop,
	const std::vector<Worker>& others)
{
	int down[2], up[2];
	if (pipe(down) != 0 || pipe(up) != 0) throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
	const pid_t pid = forkChecked();
	if (pid == 0)
	{
		for (const auto& w : others)
		{
			::close(w.commands);
			::close(w.results);
		}
		::close(down[1]);
		::close(up[0]);
		workerMain(plan, options, stop, down[0], up[1]);
	}
	::close(down[0]);
	::close(up[1]);
	Worker w;
	w.pid = pid;
	w.commands = down[1];
	w.results = up[0];
	return w;
}

}  // namespace

std::size_t runWorkers(
	const CampaignPlan& plan, const std::vector<std::size_t>& todo, const CampaignOptions& options,
	const experiment::SignalStop& stop, record::JsonLinesWriter& log, Progress& progress,
	std::vector<RunSummary>& records)
{
	// A worker whose campaign stopped reading must not kill the campaign.
	const auto previous_pipe = std::signal(SIGPIPE, SIG_IGN);
	std::vector<Worker> workers;
	std::size_t next = 0;
	bool stopping = false;

	auto record = [&](std::size_t i, const RunSummary& r, const std::string& line) {
		records[i] = r;
		log.append(line);
		progress.finished(plan.runs[i].name, r);
	};
	auto dispatch = [&](Worker& w) {
		if (stopping || next >= todo.size())
		{
			if (w.commands >= 0) ::close(w.commands);  // the worker ends
			w.commands = -1;
			return;
		}
		const auto i = static_cast<std::uint32_t>(todo[next]);
		if (writeAll(w.commands, reinterpret_cast<const char*>(&i), sizeof(i)))
		{
			w.current = todo[next++];
			return;
		}
		::close(w.commands);  // it died: its end of file comes next
		w.commands = -1;
	};

	const std::size_t count = std::min(todo.size(), static_cast<std::size_t>(std::max(1, options.jobs)));
	for (std::size_t k = 0; k < count; ++k)
	{
		workers.push_back(spawn(plan, options, stop, workers));
		dispatch(workers.back());
	}

	while (!workers.empty())
	{
		if (stop.requested() && !stopping)
		{
			stopping = true;
			for (auto& w : workers)
			{
				kill(w.pid, SIGTERM);
				if (!w.current) dispatch(w);  // idle: closes its commands
			}
		}
		const std::vector<pollfd> fds = awaitReadable(workers, [](const Worker& w) { return w.results; });
		progress.tick();
		if (fds.empty()) continue;

		for (std::size_t k = workers.size(); k-- > 0;)
		{
			if (!fds[k].revents) continue;
			Worker& w = workers[k];
			char buf[8192];
			const ssize_t n = ::read(w.results, buf, sizeof(buf));
			if (n < 0 && errno == EINTR) continue;
			if (n > 0)
			{
				w.buffer.append(buf, static_cast<std::size_t>(n));
				for (std::size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;)
				{
					const std::string line = w.buffer.substr(0, nl);
					w.buffer.erase(0, nl + 1);
					if (!w.current) continue;  // nothing asked: not a run's line
					const std::size_t i = *w.current;
					w.current.reset();
					record(i, campaign::recordFromRunsLine(line), line);
					dispatch(w);
				}
				continue;
			}
			// End of file: the worker has ended, on its own or not.
			const int status = waitForEnd(w.pid);
			::close(w.results);
			if (w.commands >= 0) ::close(w.commands);
			if (w.current)
			{
				const PlannedRun& run = plan.runs[*w.current];
				RunSummary r;
				r.name = run.name;
				// Code 0 without a line: the worker saw the stop before its
				// run began; kRunCutShort: the stop's deadline cut the run.
				if (WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == kRunCutShort))
				{
					r.status = WEXITSTATUS(status) == 0 ? RunStatus::NotRun : RunStatus::Interrupted;
					records[*w.current] = r;
					progress.finished(run.name, r);
				}
				else
				{
					r.error =
						endReason(status, "the worker process exited with code " + std::to_string(WEXITSTATUS(status)));
					record(*w.current, r, campaign::runsLine(run, r, campaign::runConfigHash(run)));
				}
			}
			workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(k));
			if (!stopping && next < todo.size())
			{
				workers.push_back(spawn(plan, options, stop, workers));
				dispatch(workers.back());
			}
		}
	}
	std::signal(SIGPIPE, previous_pipe);
	for (std::size_t k = next; k < todo.size(); ++k) records[todo[k]].status = RunStatus::NotRun;
	return next;
}

CampaignResult runLocalSummary(
	const CampaignPlan& plan, const CampaignOptions& options, const experiment::SignalStop& stop)
{
	const campaign::RunStore store(options.out_dir, warnOfRecord);
	fs::create_directories(store.dir());
	std::vector<RunSummary> records;
	Progress progress(plan.runs.size(), options.quiet, false, options.on_finished);
	const std::vector<std::size_t> todo = resumeRecords(plan, options, progress, records);

	record::JsonLinesWriter log((store.dir() / "runs.jsonl").string(), !options.resume);
	runWorkers(plan, todo, options, stop, log, progress, records);
	progress.end();
	log.close();
	if (options.resume)
	{
		// Each planned run once: its last line; superseded, torn, garbage
		// lines and those of runs no longer planned go.
		std::vector<std::string> lines;
		campaign::RunStore(store.dir()).loggedRecords(plan, &lines);  // warned of already
		store.compactLog(lines);
	}
	return {std::move(records), stop.requested(), progress.elapsed()};
}

}  // namespace tfservo::executors
