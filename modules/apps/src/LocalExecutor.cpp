#include <mrpt/system/COutputLogger.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <tfservo/apps/Experiment.h>
#include <tfservo/apps/LocalExecutor.h>
#include <tfservo/apps/Plots.h>
#include <tfservo/apps/Progress.h>
#include <tfservo/apps/TestHooks.h>
#include <tfservo/core/text.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

namespace tfservo::apps
{
namespace fs = std::filesystem;

namespace
{
std::atomic<bool> g_run_stop{false};
void stopRun(int) { g_run_stop = true; }

/// The child process of one run: never returns.
[[noreturn]] void runChild(const PlannedRun& run, const fs::path& dir)
{
	prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed campaign takes its runs along
	std::signal(SIGINT, stopRun);
	std::signal(SIGTERM, stopRun);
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
		crashIfTestAsks(run.name);
		mrpt::system::COutputLogger logger(run.name);
		logger.setMinLoggingLevel(mrpt::system::LVL_INFO);
		const RunSummary s = Experiment(*run.config).run(dir.string(), &g_run_stop, logger);
		std::fprintf(stderr, "%s: %s after %d frames\n", run.name.c_str(), toString(s.status), s.frames);
		if (run.config->output.plots)
		{
			try
			{
				plotRun(dir.string());
			}
			catch (const PlotError& e)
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

CampaignResult runLocal(
	const CampaignPlan& plan, const CampaignOptions& options, const SignalStop& stop)
{
	const fs::path out(options.out_dir);
	fs::create_directories(out);

	std::vector<RunRecord> records(plan.runs.size());
	Progress progress(plan.runs.size(), options.quiet);
	std::vector<std::size_t> queue;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const PlannedRun& run = plan.runs[i];
		const fs::path dir = out / run.name;
		if (!run.config)
		{
			writeErrorSummary(dir, run.name, run.config_error);
			records[i].error = run.config_error;
			progress.finished(run.name, records[i]);
			continue;
		}
		if (options.resume)
			if (const auto r = completedRecord(run, dir))
			{
				records[i] = *r;
				progress.finished(run.name, *r);
				continue;
			}
		queue.push_back(i);
	}

	std::map<pid_t, std::size_t> running;
	std::size_t next = 0;
	while ((next < queue.size() && !stop.requested()) || !running.empty())
	{
		while (!stop.requested() && next < queue.size() &&
			   static_cast<int>(running.size()) < std::max(1, options.jobs))
		{
			const std::size_t i = queue[next++];
			const fs::path dir = out / plan.runs[i].name;
			fs::remove_all(dir);  // a stale or partial folder is redone whole
			std::fflush(nullptr);
			const pid_t pid = fork();
			if (pid < 0) throw std::runtime_error("fork failed");
			if (pid == 0) runChild(plan.runs[i], dir);
			running[pid] = i;
		}
		if (stop.requested())
			for (const auto& [pid, i] : running) kill(pid, SIGTERM);

		int status = 0;
		const pid_t pid = waitpid(-1, &status, WNOHANG);
		if (pid <= 0)
		{
			std::this_thread::sleep_for(std::chrono::milliseconds(50));
			progress.tick();
			continue;
		}
		const auto it = running.find(pid);
		if (it == running.end()) continue;
		const std::size_t i = it->second;
		running.erase(it);
		const fs::path dir = out / plan.runs[i].name;
		const bool summarized = WIFEXITED(status) && fs::exists(dir / "summary.json");
		RunRecord r = summarized ? readRunRecord(dir / "summary.json") : RunRecord{};
		// A run that failed has written why (status error); a crash, or a
		// failure without a summary, is told by how the child ended.
		if (!summarized || (WEXITSTATUS(status) != 0 && r.status != RunStatus::Error))
		{
			r = RunRecord{};
			r.error = WIFSIGNALED(status)
						  ? std::string("crashed: ") + strsignal(WTERMSIG(status))
						  : "failed: " + lastLine(dir / "run.log");
			writeErrorSummary(dir, plan.runs[i].name, r.error);
		}
		records[i] = r;
		progress.finished(plan.runs[i].name, r);
	}
	progress.end();
	for (std::size_t k = next; k < queue.size(); ++k)
		records[queue[k]].status = RunStatus::NotRun;
	return {std::move(records), stop.requested(), progress.elapsed()};
}

}  // namespace tfservo::apps
