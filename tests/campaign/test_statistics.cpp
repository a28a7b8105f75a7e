/// The campaign statistics against independent references: the Wilson
/// interval against its closed form written out here and published values
/// (Newcombe 1998, Table I; Wilson 1927's own example), quantiles against
/// the type 7 values R and NumPy give, the group statistics and paired
/// comparisons of a hand-made plan and records counted by hand, and the
/// tfservo-run command of a failure, which must reproduce it.

#include <tfservo/campaign/CampaignStatistics.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace tfservo;

namespace
{
/// The Wilson score interval from its definition: the p whose score test
/// |p_hat - p| / sqrt(p (1 - p) / n) = z, the roots of
/// (1 + z^2/n) p^2 - (2 p_hat + z^2/n) p + p_hat^2 = 0.
std::pair<double, double> wilsonRoots(int k, int n, double z)
{
	const double ph = static_cast<double>(k) / n, a = 1 + z * z / n, b = -(2 * ph + z * z / n), c = ph * ph;
	const double d = std::sqrt(b * b - 4 * a * c);
	return {(-b - d) / (2 * a), (-b + d) / (2 * a)};
}

experiment::RunSummary makeRecord(RunStatus status, int frames, double margin, double scale = std::nan(""))
{
	experiment::RunSummary r;
	r.status = status;
	r.frames = frames;
	r.min_limit_margin = margin;
	r.task_scale_min = scale;
	return r;
}

campaign::PlannedRun run(const std::string& group, const std::string& point, int start)
{
	campaign::PlannedRun r;
	r.name = group + point + std::to_string(start);
	r.group = group;
	r.point = point;
	r.start = start;
	r.ini = "/x/base.ini";
	r.overrides = {"robot.q_init=[0 0 0 " + std::to_string(start) + " 0 0]"};
	return r;
}
}  // namespace

TEST(Statistics, WilsonIntervalIsTheScoreTestsInterval)
{
	for (const int n : {1, 2, 7, 40, 263, 2000, 10000})
		for (const int k : {0, 1, n / 3, n / 2, n - 1, n})
		{
			if (k < 0 || k > n) continue;
			const auto [lo, hi] = wilsonRoots(k, n, campaign::kZ95);
			const campaign::Interval w = campaign::wilsonInterval(k, n);
			EXPECT_NEAR(w.low, std::max(0.0, lo), 1e-12) << k << "/" << n;
			EXPECT_NEAR(w.high, std::min(1.0, hi), 1e-12) << k << "/" << n;
			EXPECT_LE(w.low, static_cast<double>(k) / n);
			EXPECT_GE(w.high, static_cast<double>(k) / n);
		}
	// Newcombe (1998), Table I, method 3 (score): 81/263 -> 0.2553-0.3662,
	// 15/148 -> 0.0624-0.1605, 0/20 -> 0-0.1611, 1/29 -> 0.0061-0.1718.
	const struct
	{
		int k, n;
		double low, high;
	} published[] = {
		{81, 263, 0.2553, 0.3662}, {15, 148, 0.0624, 0.1605}, {0, 20, 0.0, 0.1611}, {1, 29, 0.0061, 0.1718}};
	for (const auto& p : published)
	{
		const campaign::Interval w = campaign::wilsonInterval(p.k, p.n);
		EXPECT_NEAR(w.low, p.low, 5e-5) << p.k << "/" << p.n;
		EXPECT_NEAR(w.high, p.high, 5e-5) << p.k << "/" << p.n;
	}
	// All successes: the upper bound is 1, the lower n / (n + z^2).
	const campaign::Interval all = campaign::wilsonInterval(2000, 2000);
	EXPECT_EQ(all.high, 1.0);
	EXPECT_NEAR(all.low, 2000 / (2000 + campaign::kZ95 * campaign::kZ95), 1e-12);
}

TEST(Statistics, QuantilesAreType7)
{
	// R: quantile(c(1, 2, 3, 4), c(0, 0.05, 0.5, 0.9, 1)) = 1 1.15 2.5 3.7 4
	const std::vector<double> v = {4, 1, 3, 2};
	EXPECT_DOUBLE_EQ(campaign::quantile(v, 0.0), 1.0);
	EXPECT_DOUBLE_EQ(campaign::quantile(v, 0.05), 1.15);
	EXPECT_DOUBLE_EQ(campaign::quantile(v, 0.5), 2.5);
	EXPECT_DOUBLE_EQ(campaign::quantile(v, 0.9), 3.7);
	EXPECT_DOUBLE_EQ(campaign::quantile(v, 1.0), 4.0);
	// numpy.percentile([10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 1000], 90) = 100
	EXPECT_DOUBLE_EQ(campaign::quantile({10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 1000}, 0.9), 100.0);
	EXPECT_DOUBLE_EQ(campaign::quantile({7}, 0.3), 7.0);
	EXPECT_TRUE(std::isnan(campaign::quantile({}, 0.5)));
}

TEST(Statistics, GroupsPairsAndFailuresCountedByHand)
{
	// Two grid points of one random section with the same 5 starts, and a
	// sweep run that pairs with nothing.
	campaign::CampaignPlan plan;
	std::vector<experiment::RunSummary> records;
	const std::vector<experiment::RunSummary> a = {
		makeRecord(RunStatus::Converged, 100, 0.2),	 // solved
		makeRecord(RunStatus::Converged, 300, 0.0),	 // converged on a stop: not solved
		makeRecord(RunStatus::JointLimit, 50, 0.0), makeRecord(RunStatus::Converged, 200, 0.1),
		makeRecord(RunStatus::Error, 0, std::nan(""))};	 // not finished: not in the rate
	const std::vector<experiment::RunSummary> b = {
		makeRecord(RunStatus::Converged, 150, 0.3, 0.5), makeRecord(RunStatus::Converged, 250, 0.05, 1.0),
		makeRecord(RunStatus::MaxFrames, 2000, 0.01, 0.25), makeRecord(RunStatus::TargetLost, 80, 0.2, 1.0),
		makeRecord(RunStatus::Converged, 120, 0.2, 0.75)};
	for (int s = 0; s < 5; ++s)
	{
		plan.runs.push_back(run("random.r", "controller.secondary=none", s));
		records.push_back(a[s]);
	}
	for (int s = 0; s < 5; ++s)
	{
		plan.runs.push_back(run("random.r", "controller.secondary=thresholds", s));
		records.push_back(b[s]);
	}
	plan.runs.push_back(run("sweep.s", "", -1));
	records.push_back(makeRecord(RunStatus::Converged, 10, 0.4));

	const campaign::CampaignStatistics stats = campaign::campaignStatistics(plan, records, 2);
	ASSERT_EQ(stats.groups.size(), 3u);
	const auto& ga = stats.groups[0];
	EXPECT_EQ(ga.label, "random.r controller.secondary=none");
	EXPECT_EQ(ga.runs.size(), 5u);
	EXPECT_EQ(ga.finished, 4);
	EXPECT_EQ(ga.successes, 2);
	EXPECT_DOUBLE_EQ(ga.success_rate, 0.5);
	EXPECT_DOUBLE_EQ(ga.success_interval.low, campaign::wilsonInterval(2, 4).low);
	EXPECT_DOUBLE_EQ(ga.frames_median, 200.0);	// converged: 100, 200, 300
	EXPECT_DOUBLE_EQ(ga.frames_p90, 280.0);
	EXPECT_DOUBLE_EQ(ga.frames_max, 300.0);
	EXPECT_DOUBLE_EQ(ga.margin_median, 0.05);  // 0, 0, 0.1, 0.2
	EXPECT_DOUBLE_EQ(ga.margin_min, 0.0);
	EXPECT_EQ(ga.task_scale_runs, 0);
	EXPECT_EQ(ga.counts.at(RunStatus::Error), 1);
	EXPECT_EQ(ga.first_failures, (std::vector<std::size_t>{1, 2}));	 // at most 2
	const auto& gb = stats.groups[1];
	EXPECT_EQ(gb.successes, 3);
	EXPECT_EQ(gb.finished, 5);
	EXPECT_EQ(gb.task_scale_runs, 5);
	EXPECT_DOUBLE_EQ(gb.task_scale_min, 0.25);
	EXPECT_DOUBLE_EQ(gb.task_scale_median, 0.75);
	EXPECT_EQ(gb.first_failures, (std::vector<std::size_t>{7, 8}));

	// Paired start by start over the starts finished in both (0 to 3):
	// none solves 0 and 3, thresholds 0 and 1.
	ASSERT_EQ(stats.pairs.size(), 1u);
	EXPECT_EQ(stats.pairs[0].a, 0u);
	EXPECT_EQ(stats.pairs[0].b, 1u);
	EXPECT_EQ(stats.pairs[0].starts, 4);
	EXPECT_EQ(stats.pairs[0].a_not_b, 1);
	EXPECT_EQ(stats.pairs[0].b_not_a, 1);
	EXPECT_EQ(stats.pairs[0].a_only_starts, std::vector<int>{3});  // none solves 3, thresholds does not
	EXPECT_EQ(stats.pairs[0].b_only_starts, std::vector<int>{1});  // 1 converged on a stop under none

	// Other starts: no pair.
	plan.runs[9].overrides = {"robot.q_init=[1 0 0 0 0 0]"};
	EXPECT_TRUE(campaign::campaignStatistics(plan, records).pairs.empty());
}

TEST(Statistics, AFailuresCommandRerunsIt)
{
	// A Table 1 start that hits its stop without avoidance.
	campaign::PlannedRun r;
	r.name = "rerun-me";
	r.ini = test::paperIni("table1_none");
	r.overrides = {"features.source=projection", "experiment.description=it's \"quoted\"", "experiment.name=rerun-me"};
	const std::string command = campaign::rerunCommand(r);
	EXPECT_EQ(command.rfind("tfservo-run ", 0), 0u) << command;
	const auto out = test::scratch("rerun");
	const auto result = test::shell(
		std::string(TFSERVO_RUN_EXE) + command.substr(std::string("tfservo-run").size()) + " --quiet --out " +
		test::quote(out.string()));
	ASSERT_EQ(result.exit_code, 0) << command << "\n" << result.err;
	const std::string summary = test::readFile(out / "summary.json");
	EXPECT_NE(summary.find("\"status\": \"joint_limit\""), std::string::npos) << summary;
	EXPECT_NE(summary.find("it's \\\"quoted\\\""), std::string::npos) << summary;
}

TEST(Statistics, ManySectionsOfTheSameStartsArePairedUpToTheCap)
{
	// 2,000 sections of the same one start: 1,999,000 pairs; the first 1,000
	// compared, the rest counted. A second set of starts pairs apart.
	campaign::CampaignPlan plan;
	std::vector<experiment::RunSummary> records;
	for (int k = 0; k < 2000; ++k)
	{
		plan.runs.push_back(run("random.s" + std::to_string(k), "", 0));
		records.push_back(makeRecord(k % 2 ? RunStatus::Converged : RunStatus::MaxFrames, 10, 0.2));
	}
	for (int k = 0; k < 2; ++k)
	{
		plan.runs.push_back(run("random.t" + std::to_string(k), "", 1));
		records.push_back(makeRecord(RunStatus::Converged, 10, 0.2));
	}
	const auto stats = campaign::campaignStatistics(plan, records, 20, 1000);
	EXPECT_EQ(stats.groups.size(), 2002u);
	ASSERT_EQ(stats.pairs.size(), 1000u);
	EXPECT_EQ(stats.pairs_left_out, 2000u * 1999u / 2 + 1 - 1000u);
	for (const auto& p : stats.pairs)
	{
		EXPECT_LT(p.a, p.b);
		EXPECT_EQ(p.starts, 1);
		// Odd sections solve the start, even ones do not.
		EXPECT_EQ(p.a_not_b, static_cast<int>(p.a % 2 == 1 && p.b % 2 == 0));
		EXPECT_EQ(p.b_not_a, static_cast<int>(p.b % 2 == 1 && p.a % 2 == 0));
	}
}
