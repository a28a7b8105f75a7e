#pragma once
/// The statistics of a campaign per group of runs (a method: a section and
/// its grid point, PlannedRun::groupLabel), from the plan and the records
/// alone, so that they are the same whichever executor ran the campaign:
/// - success: converged with no joint ever at a hard stop
///   (min_limit_margin > 0); the rate is over the runs that ended on their
///   own (a final status: converged, joint_limit, target_lost, max_frames),
///   with its 95 % Wilson score interval; error, interrupted and not_run
///   runs are counted per status only;
/// - frames to converge (median, p90, max) over the converged runs; the
///   min limit margin (min, p5, median) and, for runs that have one, the
///   smallest task scale (min, p5, median) over the finished runs;
/// - the first failures (plan order), to be rerun one by one;
/// - paired groups, those with the same random starts (same q_init at each
///   start index: the grid points of a [random.NAME], or sections with the
///   same seed, count, margin and limits): per pair, the starts one solves
///   and the other does not; the first max_pairs pairs only.
/// Quantiles interpolate linearly between order statistics (Hyndman and
/// Fan's type 7, the default of R and NumPy).

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/CampaignResult.h>

#include <cstddef>
#include <string>
#include <vector>

namespace tfservo::campaign
{
/// The 95 % two-sided normal quantile, z = Phi^-1(0.975).
constexpr double kZ95 = 1.959963984540054;

struct Interval
{
	double low = 0, high = 0;
};

/// The Wilson score interval of a binomial proportion, `successes` of `n`
/// (n > 0): (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n).
Interval wilsonInterval(int successes, int n, double z = kZ95);

/// The p-quantile (0 <= p <= 1) of `values` (type 7); NaN when empty.
double quantile(std::vector<double> values, double p);

/// A run that counts as solved: converged, no joint ever on a stop.
bool solved(const RunSummary& r);

struct GroupStatistics
{
	std::string label;	///< PlannedRun::groupLabel
	std::vector<std::size_t> runs;	///< plan indices, in plan order
	int finished = 0;  ///< runs with a final status: the rate's n
	int successes = 0;
	double success_rate = std::nan("");	 ///< NaN without finished runs
	Interval success_interval{std::nan(""), std::nan("")};
	double frames_median = std::nan(""), frames_p90 = std::nan(""), frames_max = std::nan("");
	double margin_min = std::nan(""), margin_p5 = std::nan(""), margin_median = std::nan("");
	/// Over the finished runs that have a task scale; 0 runs: none has.
	int task_scale_runs = 0;
	double task_scale_min = std::nan(""), task_scale_p5 = std::nan(""), task_scale_median = std::nan("");
	StatusCounts counts;
	std::vector<std::size_t> first_failures;  ///< plan indices, at most max_failures
};

/// Two paired groups (indices into CampaignStatistics::groups).
struct PairedComparison
{
	std::size_t a = 0, b = 0;
	int starts = 0;	 ///< starts finished in both
	int a_not_b = 0, b_not_a = 0;  ///< solved by one, not the other
	/// The starts (0-based, PlannedRun::start) solved by a and not b, by b
	/// and not a.
	std::vector<int> a_only_starts, b_only_starts;
};

struct CampaignStatistics
{
	std::vector<GroupStatistics> groups;  ///< in order of first appearance
	std::vector<PairedComparison> pairs;  ///< a < b, by a then b
	std::size_t pairs_left_out = 0;	 ///< paired groups past max_pairs
};

CampaignStatistics campaignStatistics(
	const CampaignPlan& plan, const std::vector<RunSummary>& records, std::size_t max_failures = 20,
	std::size_t max_pairs = 1000);

/// The tfservo-run command line that runs `run` again on its own, into
/// out/<run name>/ with every file of a run (effective.ini, trace.csv,
/// summary.json, ... as its configuration asks): its experiment file and
/// every override, quoted for a POSIX shell.
std::string rerunCommand(const PlannedRun& run);

}  // namespace tfservo::campaign
