#include "tfservo/campaign/CampaignStatistics.h"

#include <tfservo/core/text.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace tfservo::campaign
{
namespace
{
/// A random run's start, as its q_init override says it.
std::string startText(const PlannedRun& run)
{
	for (auto it = run.overrides.rbegin(); it != run.overrides.rend(); ++it)
		if (it->rfind("robot.q_init=", 0) == 0) return *it;
	return {};
}
}  // namespace

Interval wilsonInterval(int successes, int n, double z)
{
	const double N = n, p = successes / N, z2 = z * z;
	const double centre = p + z2 / (2 * N);
	const double half = z * std::sqrt(p * (1 - p) / N + z2 / (4 * N * N));
	const double scale = 1 + z2 / N;
	// At p = 0 (p = 1) the lower (upper) bound is exactly 0 (1); the
	// formula gives it up to rounding, on either side.
	return {successes == 0 ? 0.0 : (centre - half) / scale, successes == n ? 1.0 : (centre + half) / scale};
}

double quantile(std::vector<double> values, double p)
{
	if (values.empty()) return std::nan("");
	std::sort(values.begin(), values.end());
	const double h = (values.size() - 1) * p;
	const std::size_t lo = static_cast<std::size_t>(std::floor(h));
	const std::size_t hi = std::min(lo + 1, values.size() - 1);
	return values[lo] + (h - lo) * (values[hi] - values[lo]);
}

bool solved(const RunSummary& r) { return r.status == RunStatus::Converged && r.min_limit_margin > 0; }

CampaignStatistics campaignStatistics(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, std::size_t max_failures, std::size_t max_pairs)
{
	CampaignStatistics stats;
	std::map<std::string, std::size_t> index;
	for (std::size_t i = 0; i < plan.runs.size(); ++i)
	{
		const std::string label = plan.runs[i].groupLabel();
		auto it = index.find(label);
		if (it == index.end())
		{
			it = index.emplace(label, stats.groups.size()).first;
			stats.groups.emplace_back();
			stats.groups.back().label = label;
		}
		stats.groups[it->second].runs.push_back(i);
	}

	for (auto& g : stats.groups)
	{
		std::vector<double> frames, margins, scales;
		for (const std::size_t i : g.runs)
		{
			const RunSummary& r = records[i];
			++g.counts[r.status];
			if (!isFinal(r.status)) continue;
			++g.finished;
			if (solved(r))
				++g.successes;
			else if (g.first_failures.size() < max_failures)
				g.first_failures.push_back(i);
			if (r.status == RunStatus::Converged) frames.push_back(r.frames);
			if (std::isfinite(r.min_limit_margin)) margins.push_back(r.min_limit_margin);
			if (std::isfinite(r.task_scale_min)) scales.push_back(r.task_scale_min);
		}
		if (g.finished > 0)
		{
			g.success_rate = static_cast<double>(g.successes) / g.finished;
			g.success_interval = wilsonInterval(g.successes, g.finished);
		}
		g.frames_median = quantile(frames, 0.5);
		g.frames_p90 = quantile(frames, 0.9);
		g.frames_max = quantile(frames, 1.0);
		g.margin_min = quantile(margins, 0.0);
		g.margin_p5 = quantile(margins, 0.05);
		g.margin_median = quantile(margins, 0.5);
		g.task_scale_runs = static_cast<int>(scales.size());
		g.task_scale_min = quantile(scales, 0.0);
		g.task_scale_p5 = quantile(scales, 0.05);
		g.task_scale_median = quantile(scales, 0.5);
	}

	// Groups of random runs with the same starts, start by start: the
	// groups of one set of starts found through a map, not group by group,
	// and at most max_pairs pairs compared (100,000 sections of the same
	// seed would make billions).
	std::map<std::vector<std::string>, std::vector<std::size_t>> same_starts;
	for (std::size_t k = 0; k < stats.groups.size(); ++k)
	{
		std::vector<std::string> starts;
		for (const std::size_t i : stats.groups[k].runs)
		{
			if (plan.runs[i].start < 0)
			{
				starts.clear();
				break;
			}
			starts.push_back(startText(plan.runs[i]));
		}
		if (!starts.empty()) same_starts[std::move(starts)].push_back(k);
	}
	for (const auto& [starts, groups] : same_starts)
		for (std::size_t x = 0; x < groups.size(); ++x)
			for (std::size_t y = x + 1; y < groups.size(); ++y)
			{
				if (stats.pairs.size() == max_pairs)
				{
					stats.pairs_left_out += groups.size() - y;
					break;
				}
				PairedComparison c;
				c.a = groups[x];
				c.b = groups[y];
				for (std::size_t s = 0; s < starts.size(); ++s)
				{
					const RunSummary& ra = records[stats.groups[c.a].runs[s]];
					const RunSummary& rb = records[stats.groups[c.b].runs[s]];
					if (!isFinal(ra.status) || !isFinal(rb.status)) continue;
					++c.starts;
					if (solved(ra) && !solved(rb)) c.a_only_starts.push_back(static_cast<int>(s));
					if (solved(rb) && !solved(ra)) c.b_only_starts.push_back(static_cast<int>(s));
				}
				c.a_not_b = static_cast<int>(c.a_only_starts.size());
				c.b_not_a = static_cast<int>(c.b_only_starts.size());
				stats.pairs.push_back(std::move(c));
			}
	std::sort(stats.pairs.begin(), stats.pairs.end(), [](const auto& p, const auto& q) {
		return std::tie(p.a, p.b) < std::tie(q.a, q.b);
	});
	return stats;
}

std::string rerunCommand(const PlannedRun& run)
{
	std::string command = "tfservo-run " + shellWord(run.ini);
	for (const auto& o : run.overrides) command += " --set " + shellWord(o);
	return command;
}

}  // namespace tfservo::campaign
