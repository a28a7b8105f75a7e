/// The redundancy strategies after the paper (ini/strategies/) in closed
/// loop, features from rendered images and from exact projection:
/// - limits = sns: from the Table 1 and Table 2 starts the task converges
///   with no joint at a hard stop and every frame strictly inside the
///   limits, where the paper's runs without avoidance halt; the bound is
///   really used (an axis rides it);
/// - projection = large with thresholds against the paper's thresholds
///   (I - W+W, ini/paper-guessed/: the same target): measured, see
///   LargeProjectionBarelyActsOnAPointTask;
/// - secondary = marey converges from both starts;
/// - the 6-DOF corners task: with I - W+W no secondary task can act and the
///   robot halts on a stop; the large operator with marey converges; SNS
///   converges, the task scaled (or clamped, task_scale = 0, on the frames
///   where no scale > 0 is feasible: q3 on its bound).

#include <tfservo/control/projection.h>
#include <tfservo/record/TraceReader.h>

#include "experiment_outcome.h"

using namespace tfservo;
using test::expectConverged;
using test::Outcome;

namespace
{
std::string strategiesIni(const std::string& name)
{
	return std::string(TFSERVO_SOURCE_DIR) + "/ini/strategies/" + name + ".ini";
}

/// The paper's runs with the target of ini/strategies/ (ini/paper/ places
/// it where the paper's tables put it, elsewhere).
std::string guessedIni(const std::string& name)
{
	return std::string(TFSERVO_SOURCE_DIR) + "/ini/paper-guessed/" + name + ".ini";
}

Outcome run(const std::string& path, const std::string& source, const std::string& extra = "")
{
	std::vector<std::string> overrides{"features.source=" + source};
	if (!extra.empty()) overrides.push_back(extra);
	return test::runExperiment(
		path, test::fs::path(path).stem().string() + "_" + source + (extra.empty() ? "" : "_" + extra), overrides);
}

/// limits = sns: every frame strictly inside the limits, the task scale of
/// each measured frame in [0, 1]; returns the smallest distance of an axis
/// to its limit over the run, as a fraction of its range.
double expectStrictlyInside(const Outcome& r)
{
	const record::TraceReader trace((r.dir / "trace.csv").string());
	EXPECT_EQ(static_cast<int>(trace.rows()), r.summary.frames);
	const robot::JointLimits& lim = r.config.robot.limits;
	double margin = 0.5;
	for (int i = 0; i < robot::kGantryJoints; ++i)
	{
		const auto q = trace.column("q" + std::to_string(i + 1));
		for (std::size_t k = 0; k < q.size(); ++k)
		{
			EXPECT_GT(q[k], lim.q_min[i]) << r.summary.name << " q" << i + 1 << " frame " << k;
			EXPECT_LT(q[k], lim.q_max[i]) << r.summary.name << " q" << i + 1 << " frame " << k;
			margin =
				std::min(margin, std::min(q[k] - lim.q_min[i], lim.q_max[i] - q[k]) / (lim.q_max[i] - lim.q_min[i]));
		}
	}
	const auto s = trace.column("task_scale");
	for (std::size_t k = 0; k < s.size(); ++k)
		if (!std::isnan(s[k]))
		{
			EXPECT_GE(s[k], 0.0) << k;
			EXPECT_LE(s[k], 1.0) << k;
		}
	return margin;
}

int frames(const Outcome& r) { return r.summary.frames; }

class Strategies : public ::testing::TestWithParam<std::string>
{};
}  // namespace

TEST_P(Strategies, SnsKeepsEveryJointOffItsStopsWhereThePaperHalts)
{
	const std::string source = GetParam();
	for (const char* start : {"table1", "table2"})
	{
		const Outcome sns = run(strategiesIni(std::string(start) + "_sns_none"), source);
		expectConverged(sns);
		// An axis rode its bound (the paper's *_none halt on q1's stop), kept
		// sns_margin of its range away from it.
		const double margin = expectStrictlyInside(sns);
		EXPECT_LT(margin, 1e-5) << start;
		EXPECT_GE(margin, sns.config.controller.sns.margin * (1 - 1e-6)) << start;
		// The 2-row task never had to be scaled: SNS found joints to saturate.
		const record::TraceReader trace((sns.dir / "trace.csv").string());
		for (const double s : trace.column("task_scale")) EXPECT_EQ(s, 1.0) << start;

		const Outcome thresholds = run(strategiesIni(std::string(start) + "_sns_thresholds"), source);
		expectConverged(thresholds);
		expectStrictlyInside(thresholds);
	}
}

TEST_P(Strategies, LargeProjectionBarelyActsOnAPointTask)
{
	// Measured: thresholds + large does not converge in fewer frames than
	// thresholds + I - W+W. With ViSP's switching (e0 = 0.1, e1 = 0.7) and a
	// point task whose error is at most 0.22 (Table 1, 179 px / 800 px) or
	// 0.11 (Table 2), sigma stays below sigma(0.224) = 0.03, and the slow end
	// of both runs (the joints settling on their thresholds while |e| is a
	// few pixels, sigma = 0) is the same.
	const std::string source = GetParam();
	const control::LargeProjectionParams visp;
	EXPECT_LT(control::largeProjectionSwitch(0.224, visp), 0.03);
	for (const char* start : {"table1", "table2"})
	{
		const Outcome large = run(strategiesIni(std::string(start) + "_large_thresholds"), source);
		const Outcome classic = run(
			guessedIni(std::string(start) == "table1" ? "table1_thresholds" : "table2_thresholds_singularity"), source);
		expectConverged(large);
		expectConverged(classic);
		const record::TraceReader trace((large.dir / "trace.csv").string());
		double max_error = 0;
		for (const double px : trace.column("err_px"))
			max_error = std::max(max_error, px / large.config.camera.intrinsics.fx);
		EXPECT_LT(max_error, 0.225);
		std::printf(
			"%s, %s: thresholds + large %d frames, thresholds + I - W+W %d frames\n", start, source.c_str(),
			frames(large), frames(classic));
		EXPECT_LE(std::abs(frames(large) - frames(classic)), frames(classic) / 50);
	}
}

TEST_P(Strategies, MareyConvergesFromBothStarts)
{
	const std::string source = GetParam();
	const Outcome t1 = run(strategiesIni("table1_marey"), source);
	expectConverged(t1);
	const Outcome t2 = run(strategiesIni("table2_marey"), source);
	expectConverged(t2);
	// With the singularity term, q5 leaves 90 deg.
	EXPECT_GT(std::abs(t2.summary.q_final[4] - M_PI / 2), 5 * M_PI / 180);
	// Faster than the paper's thresholds from the Table 1 start.
	const Outcome thresholds = run(guessedIni("table1_thresholds"), source);
	EXPECT_LT(frames(t1), frames(thresholds));
}

TEST_P(Strategies, CornersTaskNeedsTheLargeOperatorOrSns)
{
	const std::string source = GetParam();
	// I - W+W = 0: the thresholds cannot act, q3 runs into its stop.
	const Outcome classic = run(strategiesIni("corners_classic_thresholds"), source);
	EXPECT_EQ(classic.summary.status, RunStatus::JointLimit);
	EXPECT_EQ(classic.summary.joints_at_limit, std::vector<int>{3});
	// With secondary = none the same commands, bit for bit: the thresholds
	// changed nothing.
	const Outcome none = run(strategiesIni("corners_classic_thresholds"), source, "controller.secondary=none");
	EXPECT_EQ(frames(none), frames(classic));
	EXPECT_EQ(none.summary.q_final, classic.summary.q_final);
	const record::TraceReader a((classic.dir / "trace.csv").string()), b((none.dir / "trace.csv").string());
	for (int i = 1; i <= robot::kGantryJoints; ++i)
		EXPECT_EQ(a.column("dq" + std::to_string(i)), b.column("dq" + std::to_string(i)));
	const Outcome large = run(strategiesIni("corners_large_marey"), source);
	expectConverged(large);
	EXPECT_GT(large.summary.min_limit_margin, 0.0);

	const Outcome sns = run(strategiesIni("corners_sns_none"), source);
	expectConverged(sns);
	expectStrictlyInside(sns);
	// Six DOF constrained: SNS can only scale the task.
	const record::TraceReader trace((sns.dir / "trace.csv").string());
	int scaled = 0;
	for (const double s : trace.column("task_scale")) scaled += s < 1.0;
	EXPECT_GT(scaled, 0);
}

INSTANTIATE_TEST_SUITE_P(Sources, Strategies, ::testing::Values("image", "projection"), [](const auto& info) {
	return info.param;
});
