/// The paper's experiments (ini/paper/, placed and tuned as the paper's,
/// docs/paper.md) reproduce its claims, with features from rendered images
/// and detectors and from exact projection: without avoidance the robot
/// halts at a joint limit (Table 1 and Table 2 starts); with it the task
/// converges (< 1 px) with no axis at a limit; thresholds converge fastest,
/// then the velocity specification, then the position specification; h_s
/// decreases along the position-spec. run and increases along the
/// velocity-spec. run (the paper's Fig. 3b and 4b); after
/// table1_thresholds the joints that started beyond a threshold end at it;
/// in table2 q5 leaves the singularity; the Kalman motion compensation
/// halves the tracking error (at least). No joint ever leaves its limits in
/// any trace.

#include <tfservo/record/TraceReader.h>

#include "experiment_outcome.h"

using namespace tfservo;
using test::expectConverged;
using test::Outcome;

namespace
{
Outcome run(const std::string& name, const std::string& source)
{
	const Outcome r = test::runExperiment(test::paperIni(name), name + "_" + source, {"features.source=" + source});
	// Whatever the outcome, the hard stops hold in every recorded frame.
	const record::TraceReader trace((r.dir / "trace.csv").string());
	EXPECT_EQ(static_cast<int>(trace.rows()), r.summary.frames);
	const robot::JointLimits& lim = r.config.robot.limits;
	for (int i = 0; i < robot::kGantryJoints; ++i)
	{
		const auto q = trace.column("q" + std::to_string(i + 1));
		for (std::size_t k = 0; k < q.size(); ++k)
		{
			EXPECT_GE(q[k], lim.q_min[i]) << name << " frame " << k;
			EXPECT_LE(q[k], lim.q_max[i]) << name << " frame " << k;
		}
	}
	return r;
}

/// A run that halted on a hard stop ends with the frame measured where the
/// robot stopped: joint_limit after running frames, no command, no
/// secondary cost, the target still measured, an axis exactly on its stop.
void expectHaltedFrame(const Outcome& r)
{
	EXPECT_EQ(r.summary.status, RunStatus::JointLimit) << r.summary.name;
	const record::TraceReader trace((r.dir / "trace.csv").string());
	ASSERT_GE(trace.rows(), 2u);
	const std::size_t last = trace.rows() - 1;
	EXPECT_EQ(trace.cell(last, "status"), "joint_limit");
	EXPECT_EQ(trace.cell(last - 1, "status"), "running");
	for (int i = 1; i <= robot::kGantryJoints; ++i) EXPECT_EQ(trace.column("dq" + std::to_string(i))[last], 0.0);
	EXPECT_TRUE(std::isnan(trace.column("h_s")[last]));
	EXPECT_FALSE(std::isnan(trace.column("h_s")[last - 1]));
	EXPECT_TRUE(std::isfinite(trace.column("err_px")[last]));
	EXPECT_EQ(r.summary.min_limit_margin, 0.0);
	ASSERT_FALSE(r.summary.joints_at_limit.empty());
	const int axis = r.summary.joints_at_limit.front() - 1;
	const double q = trace.column("q" + std::to_string(axis + 1))[last];
	const robot::JointLimits& lim = r.config.robot.limits;
	EXPECT_TRUE(q == lim.q_min[axis] || q == lim.q_max[axis]) << q;
}

/// h_s of every running frame (the halted frame has none).
std::vector<double> runningCost(const Outcome& r)
{
	const record::TraceReader trace((r.dir / "trace.csv").string());
	std::vector<double> h;
	for (std::size_t k = 0; k < trace.rows(); ++k)
		if (trace.cell(k, "status") == "running" || trace.cell(k, "status") == "converged")
			h.push_back(trace.column("h_s")[k]);
	return h;
}

class PaperExperiments : public ::testing::TestWithParam<std::string>
{};
}  // namespace

TEST_P(PaperExperiments, Table1MethodsRankAsInThePaper)
{
	const std::string source = GetParam();
	const Outcome none = run("table1_none", source);
	expectHaltedFrame(none);

	const Outcome position = run("table1_position", source);
	const Outcome velocity = run("table1_velocity", source);
	const Outcome thresholds = run("table1_thresholds", source);
	for (const Outcome* r : {&position, &velocity, &thresholds}) expectConverged(*r);
	EXPECT_LT(velocity.summary.frames, position.summary.frames);
	EXPECT_LT(thresholds.summary.frames, velocity.summary.frames);

	// The joints that started beyond an activation threshold end at it, at
	// +-(1 - 2 rho) = +-0.8 in the normalized position of the paper's
	// figures, within 0.03 (the paper's own row has q5 at -0.822).
	const robot::JointLimits& lim = thresholds.config.robot.limits;
	const double rho = thresholds.config.controller.secondary.rho;
	const Vector6d q0 = thresholds.summary.q_init;
	const Vector6d jl = lim.normalized(thresholds.summary.q_final);
	int started_beyond = 0;
	for (int i = 0; i < robot::kGantryJoints; ++i)
	{
		if (q0[i] >= lim.activationMin(rho)[i] && q0[i] <= lim.activationMax(rho)[i]) continue;
		++started_beyond;
		EXPECT_NEAR(std::abs(jl[i]), 1 - 2 * rho, 0.03) << "axis " << i + 1;
	}
	EXPECT_EQ(started_beyond, 3);  // q1, q3, q5 as in the paper
}

TEST_P(PaperExperiments, CostFallsWithPositionAndRisesWithVelocitySpecification)
{
	// Section 4.1: h_s "increases using the velocity specification (Figure
	// 4.b) while it logically decreases using the position specification"
	// (printed "Figure 7.b", Figure 3.b meant): the robot lags the moving
	// reference q*(t) of eq. (11), while eq. (8) has a fixed minimum.
	const std::string source = GetParam();
	const std::vector<double> position = runningCost(run("table1_position", source));
	const std::vector<double> velocity = runningCost(run("table1_velocity", source));
	ASSERT_GT(position.size(), 100u);
	ASSERT_GT(velocity.size(), 100u);
	for (std::size_t k = 1; k < position.size(); ++k) EXPECT_LE(position[k], position[k - 1]) << "frame " << k;
	for (std::size_t k = 1; k < velocity.size(); ++k) EXPECT_GE(velocity[k], velocity[k - 1]) << "frame " << k;
	EXPECT_LT(position.back(), 0.5 * position.front());
	// q*(t0) = q0: the velocity cost starts at zero (to rounding).
	EXPECT_LT(velocity.front(), 1e-9 * velocity.back());
}

TEST_P(PaperExperiments, Table2LeavesTheSingularity)
{
	const std::string source = GetParam();
	const Outcome none = run("table2_none", source);
	expectHaltedFrame(none);
	const Outcome avoid = run("table2_thresholds_singularity", source);
	expectConverged(avoid);
	EXPECT_DOUBLE_EQ(avoid.summary.q_init[4], M_PI / 2);
	EXPECT_GT(std::abs(avoid.summary.q_final[4] - M_PI / 2), 5 * M_PI / 180);
	EXPECT_GT(std::abs(std::cos(avoid.summary.q_final[4])), 0.08);
}

TEST_P(PaperExperiments, KalmanHalvesTheTrackingError)
{
	const std::string source = GetParam();
	const Outcome plain = run("tracking_thresholds", source);
	const Outcome kalman = run("tracking_kalman", source);
	expectConverged(plain);
	expectConverged(kalman);
	EXPECT_LE(kalman.summary.mean_err_moving_px, 0.5 * plain.summary.mean_err_moving_px);
}

TEST_P(PaperExperiments, LineWithThresholdsAvoidsTheQ4Limit)
{
	const std::string source = GetParam();
	const Outcome none = run("line_none", source);
	expectHaltedFrame(none);
	EXPECT_EQ(none.summary.joints_at_limit, std::vector<int>{4});
	const Outcome avoid = run("line_thresholds", source);
	expectConverged(avoid);
	const robot::JointLimits& lim = avoid.config.robot.limits;
	EXPECT_LE(lim.normalized(avoid.summary.q_final)[3], 0.8 + 0.02);
}

INSTANTIATE_TEST_SUITE_P(Sources, PaperExperiments, ::testing::Values("image", "projection"), [](const auto& info) {
	return info.param;
});
