/// tfservo.run_campaign, tfservo.load_runs and the statistics: a campaign
/// file run on this machine exactly as tfservo-campaign runs it, and its
/// records as numpy arrays.

#include <tfservo/campaign/CampaignStatistics.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/config/paths.h>
#include <tfservo/core/text.h>
#include <tfservo/core/units.h>
#include <tfservo/executors/Campaign.h>
#include <tfservo/executors/LocalExecutor.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/experiment/SignalStop.h>
#include <tfservo/record/JsonLines.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>

#include "arrays.h"
#include "bindings.h"
#include "runs_jsonl.h"

namespace tfservo::python
{
namespace
{
using campaign::CampaignPlan;
using campaign::GroupStatistics;
using campaign::PairedComparison;

py::dict groupDict(const GroupStatistics& g)
{
	py::dict d;
	d["group"] = g.label;
	d["runs"] = g.runs.size();
	d["finished"] = g.finished;
	d["successes"] = g.successes;
	d["success_rate"] = g.success_rate;
	d["success_interval"] = py::make_tuple(g.success_interval.low, g.success_interval.high);
	d["frames_median"] = g.frames_median;
	d["frames_p90"] = g.frames_p90;
	d["frames_max"] = g.frames_max;
	d["margin_min"] = g.margin_min;
	d["margin_p5"] = g.margin_p5;
	d["margin_median"] = g.margin_median;
	d["task_scale_runs"] = g.task_scale_runs;
	d["task_scale_min"] = g.task_scale_min;
	d["task_scale_p5"] = g.task_scale_p5;
	d["task_scale_median"] = g.task_scale_median;
	py::dict counts;
	for (const auto& [word, n] : campaign::byName(g.counts)) counts[word.c_str()] = n;
	d["statuses"] = counts;
	return d;
}

/// A paired comparison of report.md, its start-by-start lists with each
/// start's two run names.
py::dict pairDict(const CampaignPlan& plan, const campaign::CampaignStatistics& stats, const PairedComparison& p)
{
	const GroupStatistics &a = stats.groups[p.a], &b = stats.groups[p.b];
	const auto runs = [&](const std::vector<int>& starts) {
		py::list names;
		for (const int s : starts)
		{
			const auto k = static_cast<std::size_t>(s);
			names.append(py::make_tuple(plan.runs[a.runs[k]].name, plan.runs[b.runs[k]].name));
		}
		return names;
	};
	py::dict d;
	d["a"] = a.label;
	d["b"] = b.label;
	d["starts"] = p.starts;
	d["a_not_b"] = p.a_not_b;
	d["b_not_a"] = p.b_not_a;
	d["a_only_starts"] = p.a_only_starts;
	d["b_only_starts"] = p.b_only_starts;
	d["a_only_runs"] = runs(p.a_only_starts);
	d["b_only_runs"] = runs(p.b_only_starts);
	return d;
}

/// report.md's statistics: (per group, the paired comparisons).
py::tuple statisticsLists(const CampaignPlan& plan, const std::vector<campaign::RunSummary>& records)
{
	const campaign::CampaignStatistics stats = campaign::campaignStatistics(plan, records);
	py::list groups, pairs;
	for (const auto& g : stats.groups) groups.append(groupDict(g));
	for (const auto& p : stats.pairs) pairs.append(pairDict(plan, stats, p));
	return py::make_tuple(groups, pairs);
}

/// The plan of a campaign file, drawn without the GIL: a stop while it is
/// drawn (a minute for a large campaign), Ctrl-C, raises KeyboardInterrupt
/// at once, its result None: nothing was written.
CampaignPlan planOf(
	const std::string& ini, const std::vector<std::string>& overrides, const experiment::SignalStop& stop)
{
	const std::string file = config::resolveIniFile(ini).string();
	try
	{
		const py::gil_scoped_release unlocked;
		return CampaignPlan::load(file, overrides, &stop.flag());
	}
	catch (const campaign::PlanStopped&)
	{
		raiseInterrupted(py::none());
	}
}

/// The callback of run_campaign, called with the GIL held; the first
/// exception it raises stops the campaign (as a SIGINT would) and is raised
/// again once the campaign has ended.
class ProgressCallback
{
   public:
	explicit ProgressCallback(py::object callback) : callback_(std::move(callback)) {}

	void operator()(std::size_t done, std::size_t total, const std::string& name, const campaign::RunSummary& r)
	{
		const py::gil_scoped_acquire locked;
		if (failure_) return;
		try
		{
			callback_(done, total, name, toString(r.status));
		}
		catch (py::error_already_set& e)
		{
			failure_.emplace(std::move(e));
			std::raise(SIGINT);
		}
	}

	void rethrow()
	{
		if (failure_) throw std::move(*failure_);
	}

   private:
	py::object callback_;
	std::optional<py::error_already_set> failure_;
};

/// The logger of a campaign's own lines (a cluster's submission, the
/// reports written): errors only when quiet.
class CampaignLog : public mrpt::system::COutputLogger
{
   public:
	explicit CampaignLog(bool quiet) : COutputLogger("tfservo")
	{
		setMinLoggingLevel(quiet ? mrpt::system::LVL_ERROR : mrpt::system::LVL_INFO);
	}
};

/// What run_campaign and write_reports return: (out, groups, wall time, pairs).
py::tuple campaignOutcome(
	const std::string& out, const CampaignPlan& plan, const std::vector<campaign::RunSummary>& records,
	double wall_time_s)
{
	const py::tuple statistics = statisticsLists(plan, records);
	return py::make_tuple(out, statistics[0], wall_time_s, statistics[1]);
}

py::tuple runCampaign(
	const std::string& ini, const std::vector<std::string>& overrides, const std::string& out, int jobs, bool resume,
	bool resume_changed, bool quiet, py::object progress, const std::string& backend,
	const executors::ExecutorSettings& settings, const std::string& campaign_command)
{
	// Ctrl-C from here on stops the campaign: while its plan is drawn
	// (planOf), or while it starts its folder (no run starts then, and the
	// tables are written, as for a stop during the runs).
	experiment::SignalStop stop;
	takePendingInterrupt(stop);
	const std::unique_ptr<executors::Executor> executor = executors::makeExecutor(backend, settings);
	// A cluster's jobs run tfservo-campaign, which this process is not.
	if (!executor->writesAlone() && campaign_command.empty())
		throw config::ConfigError(
			"tfservo.run_campaign", "", "backend", backend,
			"tfservo-campaign on PATH: the command the cluster's jobs run (not found)");
	const CampaignPlan plan = planOf(ini, overrides, stop);
	warnOfKeys(plan.warningLines());
	executors::CampaignOptions options;
	options.out_dir = out.empty() ? plan.defaultOutDir() : out;
	experiment::checkOutputFolder(options.out_dir, "out");
	if (jobs < 1) throw config::ConfigError("tfservo.run_campaign", "", "jobs", std::to_string(jobs), "at least 1");
	options.jobs = jobs;
	options.resume = resume || resume_changed;
	options.resume_changed = resume_changed;
	options.quiet = quiet;
	options.campaign_command = campaign_command;
	std::optional<ProgressCallback> callback;
	if (!progress.is_none())
	{
		callback.emplace(progress);
		options.on_finished = [&](std::size_t done, std::size_t total, const std::string& name,
								  const campaign::RunSummary& r) { (*callback)(done, total, name, r); };
	}
	executors::ExecutorOutcome outcome;
	{
		const py::gil_scoped_release unlocked;
		CampaignLog log(quiet);
		outcome = executors::runCampaign(*executor, plan, options, stop, log, "out");
	}
	if (callback) callback->rethrow();
	if (!outcome.result)
	{
		// A cluster's submission: its jobs, and the records so far (all of
		// them once --wait has seen the collect job end).
		const executors::Submission& s = *outcome.submission;
		const py::tuple submitted =
			py::make_tuple(s.dir, s.number, s.todo.size(), s.array_size, s.array_job, s.collect_job);
		py::tuple so_far =
			campaignOutcome(options.out_dir, plan, campaign::RunStore(options.out_dir).records(plan), std::nan(""));
		if (stop.requested()) raiseInterrupted(py::make_tuple(so_far, submitted));
		return py::make_tuple(so_far, submitted);
	}
	py::tuple done = campaignOutcome(options.out_dir, plan, outcome.result->records, outcome.result->wall_time_s);
	if (outcome.result->interrupted) raiseInterrupted(py::make_tuple(done, py::none()));
	return py::make_tuple(done, py::none());
}

/// The planned run of that name, by its index; config::ConfigError naming
/// the closest name otherwise.
std::size_t plannedIndex(const CampaignPlan& plan, const std::string& name)
{
	std::vector<std::string> names;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		if (plan.runs[i].name == name) return i;
		names.push_back(plan.runs[i].name);
	}
	throw config::ConfigError(
		plan.file, "", "", name,
		"the name of a run of campaign " + plan.name +
			(names.empty() ? std::string() : " (did you mean " + closestMatch(name, names) + "?)"));
}

/// tfservo.plan_campaign: each planned run's (name, group, section,
/// overrides, config hash, error, done); with `out`, that folder started
/// as a campaign starts it.
py::list planCampaign(
	const std::string& ini, const std::vector<std::string>& overrides, const std::string& out, bool resume)
{
	experiment::SignalStop stop;
	takePendingInterrupt(stop);
	const CampaignPlan plan = planOf(ini, overrides, stop);
	warnOfKeys(plan.warningLines());
	std::vector<std::optional<campaign::RunSummary>> kept(plan.runs.size());
	if (!out.empty())
	{
		experiment::checkOutputFolder(out, "out");
		executors::CampaignOptions options;
		options.out_dir = out;
		options.resume = resume;
		const py::gil_scoped_release unlocked;
		const experiment::OutputLock lock(out, "out");
		executors::startCampaignFolder(plan, options);
		kept = executors::keptRecords(plan, options);
		// As a summary-only campaign without resume starts a new log.
		if (plan.run_outputs == campaign::RunOutputs::Summary && !resume)
			record::JsonLinesWriter((std::filesystem::path(out) / "runs.jsonl").string(), true).close();
	}
	py::list runs;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const campaign::PlannedRun& run = plan.runs[i];
		runs.append(py::make_tuple(
			run.name, run.groupLabel(), run.group, run.overrides, campaign::runConfigHash(run),
			run.config ? py::object(py::none()) : py::object(py::str(run.config_error)), kept[i].has_value()));
	}
	return runs;
}

/// The plan run_planned runs from: drawn once per process for the same
/// campaign file (and its modification time) and overrides, since a
/// scheduler's worker runs many runs of one campaign and drawing random
/// starts near the limits takes seconds. Called with the GIL held, which
/// guards the cache; a plan in use stays alive when the cache moves on.
std::shared_ptr<const CampaignPlan> cachedPlan(
	const std::string& ini, const std::vector<std::string>& overrides, const experiment::SignalStop& stop)
{
	struct Key
	{
		std::string file;
		std::filesystem::file_time_type modified;
		std::vector<std::string> overrides;
		bool operator==(const Key& o) const
		{
			return file == o.file && modified == o.modified && overrides == o.overrides;
		}
	};
	static std::optional<std::pair<Key, std::shared_ptr<const CampaignPlan>>> last;
	const std::string file = config::resolveIniFile(ini).string();
	std::error_code ec;
	const Key key{file, std::filesystem::last_write_time(file, ec), overrides};
	if (!last || !(last->first == key))
		last.emplace(key, std::make_shared<const CampaignPlan>(planOf(ini, overrides, stop)));
	return last->second;
}

/// tfservo.run_planned: the run's record as its runs.jsonl line says it.
std::string runPlanned(
	const std::string& ini, const std::string& name, const std::vector<std::string>& overrides, const std::string& out)
{
	experiment::SignalStop stop;
	takePendingInterrupt(stop);
	const std::shared_ptr<const CampaignPlan> planned = cachedPlan(ini, overrides, stop);
	const CampaignPlan& plan = *planned;
	const std::size_t index = plannedIndex(plan, name);
	executors::CampaignOptions options;
	options.out_dir = out.empty() ? plan.defaultOutDir() : out;
	experiment::checkOutputFolder(options.out_dir, "out");
	campaign::RunSummary record;
	{
		const py::gil_scoped_release unlocked;
		record = executors::runPlanned(plan, index, options, stop);
	}
	const campaign::PlannedRun& run = plan.runs[index];
	const std::string line = campaign::runsLine(run, record, campaign::runConfigHash(run));
	if (stop.requested()) raiseInterrupted(py::str(line));
	return line;
}

/// A campaign's records are read from an existing folder.
void requireFolder(const std::string& dir)
{
	if (!std::filesystem::is_directory(dir))
		throw config::ConfigError(dir, "", "", "", "a campaign's output folder (no such folder)");
}

/// `store` must be a folder of `plan`: one it was started in, with the same
/// runs; another folder's records would all read as not_run.
void checkCampaignFolder(const campaign::RunStore& store, const CampaignPlan& plan)
{
	requireFolder(store.dir().string());
	const auto recorded = store.readPlanRecord();
	if (!recorded)
		throw config::ConfigError(
			store.dir().string(), "", "", "",
			"the output folder of campaign " + plan.name + ": one that holds the " +
				store.planRecordFile().filename().string() + " the campaign writes when it starts");
	if (const auto changes = campaign::planChanges(*recorded, plan); !changes.empty())
		throw config::ConfigError(
			store.planRecordFile().string(), "", "", "",
			"the plan of " + plan.file + " (with its set overrides), but " + changes.front() +
				(changes.size() > 1 ? " and " + std::to_string(changes.size() - 1) + " more changes" : std::string()) +
				": not this campaign's folder, or the file changed since it ran");
}

/// tfservo.write_reports: --report-only.
py::tuple writeReports(const std::string& out)
{
	requireFolder(out);
	executors::FolderReports written;
	{
		const py::gil_scoped_release unlocked;
		const experiment::OutputLock lock(out, "out");
		CampaignLog log(true);
		written = executors::writeFolderReports(out, log);
	}
	return campaignOutcome(out, written.plan, written.result.records, written.result.wall_time_s);
}

/// Every runs.jsonl line of a campaign folder (runs.jsonl, then the Slurm
/// tasks' files), the last line of each run name kept, in order of first
/// appearance; as columns.
py::dict loadRuns(const std::string& dir)
{
	const campaign::RunStore store(dir);
	const auto files = store.logFiles();
	if (files.empty())
		throw config::ConfigError(
			dir, "", "", "", "a campaign folder with runs.jsonl (a run_outputs = summary campaign)");
	RunsRead read;
	{
		const py::gil_scoped_release unlocked;
		read = readRunsFiles(files);
	}
	if (read.records.empty() && read.dropped > 0)
		throw config::ConfigError(
			files.size() == 1 ? files.front().string() : dir, "", "", "",
			"runs.jsonl records (a JSON object with a name per line): none of its " + std::to_string(read.lines) +
				" lines is one");
	for (const auto& warning : read.warnings)
		if (PyErr_WarnEx(PyExc_RuntimeWarning, ("tfservo.load_runs: " + warning).c_str(), 1) != 0)
			throw py::error_already_set();
	const std::vector<RunRecord>& records = read.records;
	const auto n = static_cast<py::ssize_t>(records.size());
	std::size_t joints = 0;
	for (const auto& r : records) joints = std::max(joints, r.q_init.size());

	const auto text = [&](std::string RunRecord::*member) {
		std::vector<std::string_view> v;
		v.reserve(records.size());
		for (const auto& r : records) v.emplace_back(r.*member);
		return textArray(v);
	};
	const auto number = [&](double RunRecord::*member) {
		py::array_t<double> a(n);
		for (py::ssize_t i = 0; i < n; ++i) a.mutable_data()[i] = records[static_cast<std::size_t>(i)].*member;
		return a;
	};
	py::array_t<std::int64_t> frames(n);
	py::array_t<double> q_init({n, static_cast<py::ssize_t>(joints)});
	for (py::ssize_t i = 0; i < n; ++i)
	{
		const RunRecord& r = records[static_cast<std::size_t>(i)];
		frames.mutable_data()[i] = r.frames;
		for (std::size_t k = 0; k < joints; ++k)
			q_init.mutable_at(i, static_cast<py::ssize_t>(k)) = k < r.q_init.size() ? r.q_init[k] : RunRecord::kNaN;
	}
	py::dict d;
	d["name"] = text(&RunRecord::name);
	d["group"] = text(&RunRecord::group);
	d["status"] = text(&RunRecord::status);
	d["frames"] = frames;
	d["final_err_px"] = number(&RunRecord::final_err_px);
	d["min_limit_margin"] = number(&RunRecord::min_limit_margin);
	d["task_scale_min"] = number(&RunRecord::task_scale_min);
	d["wall_time_s"] = number(&RunRecord::wall_time_s);
	d["joints_at_limit"] = text(&RunRecord::joints_at_limit);
	d["overrides"] = text(&RunRecord::overrides);
	d["q_init"] = q_init;
	d["error"] = text(&RunRecord::error);
	d["config"] = text(&RunRecord::config);
	return d;
}
}  // namespace

void bindCampaigns(py::module_& m)
{
	m.def(
		"_run_campaign", &runCampaign, py::arg("ini"), py::arg("overrides"), py::arg("out"), py::arg("jobs"),
		py::arg("resume"), py::arg("resume_changed"), py::arg("quiet"), py::arg("progress"), py::arg("backend"),
		py::arg("options"), py::arg("campaign_command"));
	m.def("_backends", [] {
		py::list names;
		for (const auto& entry : executors::executorRegistry()) names.append(entry.name);
		return names;
	});
	m.def("_plan_campaign", &planCampaign, py::arg("ini"), py::arg("overrides"), py::arg("out"), py::arg("resume"));
	m.def("_run_planned", &runPlanned, py::arg("ini"), py::arg("name"), py::arg("overrides"), py::arg("out"));
	m.def("_write_reports", &writeReports, py::arg("out"));
	m.def("_load_runs", &loadRuns, py::arg("dir"));
	m.def(
		"wilson_interval",
		[](int successes, int n, double z) {
			if (n <= 0 || successes < 0 || successes > n)
				throw py::value_error(
					"wilson_interval: expected 0 <= successes <= n and n > 0, got " + std::to_string(successes) +
					" of " + std::to_string(n));
			// z <= 0 swaps the bounds (lower > upper); NaN or inf makes them no interval.
			if (!(z > 0 && std::isfinite(z)))
				throw py::value_error(
					"wilson_interval: z: expected a finite normal quantile > 0 (1.96 for 95 %), got " +
					formatDouble(z));
			const campaign::Interval i = campaign::wilsonInterval(successes, n, z);
			return py::make_tuple(i.low, i.high);
		},
		py::arg("successes"), py::arg("n"), py::arg("z") = campaign::kZ95,
		R"doc(The Wilson score interval of a binomial proportion: (low, high) for successes of n,
at the normal quantile z (default 1.959963984540054, 95 % two-sided; finite and > 0, else
ValueError). The interval the campaign reports give every success rate.)doc");
	m.def(
		"_campaign_statistics",
		[](const std::string& ini, const std::vector<std::string>& overrides, const std::string& out) {
			if (!out.empty()) requireFolder(out);  // before the plan, which may take a minute
			const CampaignPlan plan = [&] {
				experiment::SignalStop stop;
				takePendingInterrupt(stop);
				CampaignPlan drawn = planOf(ini, overrides, stop);
				if (stop.requested()) raiseInterrupted(py::none());	 // came as the last run was checked
				return drawn;
			}();
			const campaign::RunStore store(out.empty() ? plan.defaultOutDir() : out);
			checkCampaignFolder(store, plan);
			return statisticsLists(plan, store.records(plan));
		},
		py::arg("ini"), py::arg("overrides"), py::arg("out"));
}

}  // namespace tfservo::python
