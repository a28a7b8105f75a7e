/// What step() guarantees (docs/control.md): parameters refused by name at
/// construction, bad inputs and non-finite or unbounded results turned into
/// zero rates with a status, never a previous step's value; rates within
/// the robot's limits. The hostile cases of the reliability review (NaN J,
/// Z = 0, NaN lambda, zero-range limits, q far outside its limits) each
/// appear below; the property test tries the fuzzer's space.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "hostile.h"
#include "seven_joints.h"

namespace tfservo::control
{
namespace
{
using test::cameraJacobian;
using test::limitsOf;

/// A point 10 cm off its goal, seen at 1 m, at the paper's start-like pose.
Task pointTask()
{
	Task t;
	t.add(Feature::point({0.1, -0.05}, {0.0, 0.0}, 1.0, 1.0));
	return t;
}

template <int N>
RobotStateTpl<N> robotAt(const JointVector<N>& q)
{
	RobotStateTpl<N> r;
	r.q = q;
	r.J = cameraJacobian<N>(q);
	return r;
}

JointVector<6> startPose()
{
	JointVector<6> q;
	q << 0.1, -0.2, 0.05, 0.3, 0.6, -0.2;
	return q;
}

ControllerParams trueDepth()
{
	ControllerParams p;
	p.depth_source = DepthSource::True;
	return p;
}

void expectRefused(const std::function<void(ControllerParams&, JointLimits&, MotionBounds&)>& change, const char* name)
{
	ControllerParams p;
	JointLimits lim = limitsOf<6>();
	MotionBounds bounds;
	change(p, lim, bounds);
	try
	{
		TaskFunctionController c(p, lim, {}, bounds);
		ADD_FAILURE() << name << ": accepted";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
	}
}

TEST(ControllerContract, ParametersOutOfRangeAreRefusedByName)
{
	const double nan = std::nan("");
	expectRefused([](auto& p, auto&, auto&) { p.lambda = -1; }, "lambda");
	expectRefused([&](auto& p, auto&, auto&) { p.lambda = nan; }, "lambda");
	expectRefused([](auto& p, auto&, auto&) { p.depth_m = 0; }, "depth_m");
	expectRefused([](auto& p, auto&, auto&) { p.secondary.singularity_epsilon = 0; }, "singularity_epsilon");
	expectRefused([](auto& p, auto&, auto&) { p.secondary.rho = 0.5; }, "rho");
	expectRefused([](auto& p, auto&, auto&) { p.rank_threshold = 0; }, "rank_threshold");
	expectRefused([](auto& p, auto&, auto&) { p.lambda_at_zero = 0.1; }, "lambda_at_zero");
	expectRefused([](auto& p, auto&, auto&) { p.large.e1 = p.large.e0; }, "large_e1");
	expectRefused([](auto& p, auto&, auto&) { p.marey.lambda_tune = 2; }, "marey_lambda_tune");
	expectRefused([](auto& p, auto&, auto&) { p.sns.ddq_max[3] = 0; }, "sns_ddq_max[3]");
	expectRefused([](auto&, auto& lim, auto&) { lim = JointLimits{}; }, "q_max[0] - q_min[0]");
	expectRefused([](auto&, auto& lim, auto&) { std::swap(lim.q_min[2], lim.q_max[2]); }, "q_max[2] - q_min[2]");
	expectRefused([](auto&, auto& lim, auto&) { lim.q_max[1] = INFINITY; }, "q_max[1]");
	expectRefused([](auto&, auto&, auto& b) { b.period_s = 0; }, "period_s");
	expectRefused([](auto&, auto&, auto& b) { b.dq_max[4] = -1; }, "dq_max[4]");
	// SNS brakes with dq_max: it must be finite there.
	expectRefused([](auto& p, auto&, auto&) { p.limits = LimitMode::Sns; }, "dq_max[0]");
	expectRefused(
		[](auto& p, auto&, auto& b) {
			p.limits = LimitMode::Sns;
			p.projection = Projection::Large;
			b.dq_max.setConstant(1.0);
		},
		"limits = sns");
	// SNS takes the secondary motion of a cost, not a velocity term.
	expectRefused(
		[](auto& p, auto&, auto& b) {
			p.limits = LimitMode::Sns;
			p.setJointLimitAvoidance(test::kMarey);
			b.dq_max.setConstant(1.0);
		},
		"limits = sns");
	// A cost (thresholds by default) and a velocity term at once: no
	// [controller] secondary word names the pair.
	expectRefused([](auto& p, auto&, auto&) { p.velocity_term = VelocityTerm::Marey; }, "velocity_term = marey");
}

TEST(ControllerContract, ABadInputGivesZeroRatesNotAPreviousStepsOnes)
{
	const JointLimits lim = limitsOf<6>();
	auto controller = std::make_unique<TaskFunctionController>(trueDepth(), lim);
	const RobotState good = robotAt<6>(startPose());
	const StepReport& ok = controller->step(pointTask(), good, 0.0);
	ASSERT_EQ(ok.status, StepStatus::Ok);
	ASSERT_GT(ok.qdot.norm(), 1e-3);

	struct Bad
	{
		const char* quantity;
		std::function<void(Task&, RobotState&)> change;
	};
	const double nan = std::nan("");
	const std::vector<Bad> bad = {
		{"J", [&](Task&, RobotState& r) { r.J(2, 3) = nan; }},
		{"J", [&](Task&, RobotState& r) { r.J(0, 0) = INFINITY; }},
		{"q", [&](Task&, RobotState& r) { r.q[4] = nan; }},
		{"qdot", [&](Task&, RobotState& r) { r.qdot[0] = -INFINITY; }},
		{"det J", [&](Task&, RobotState& r) { r.ddet_dq[1] = nan; }},
		{"s (features)", [&](Task& t, RobotState&) { t[0].s[1] = nan; }},
		{"s* (desired", [&](Task& t, RobotState&) { t[0].s_star[0] = nan; }},
		{"Z", [&](Task& t, RobotState&) { t[0].Z = 0.0; }},
		{"Z", [&](Task& t, RobotState&) { t[0].Z_star = nan; }},
		{"Z", [&](Task& t, RobotState&) { t[0].Z = -1.0; }},  // behind the camera
	};
	for (const Bad& b : bad)
	{
		Task task = pointTask();
		RobotState robot = good;
		b.change(task, robot);
		const StepReport& r = controller->step(task, robot, 0.04);
		EXPECT_EQ(r.status, StepStatus::InvalidInput) << b.quantity;
		EXPECT_TRUE((r.qdot.array() == 0.0).all()) << b.quantity << ": " << r.qdot.transpose();
		EXPECT_NE(std::string(r.failure).find(b.quantity), std::string::npos) << r.failure;
		// The next good step is the law's again.
		EXPECT_EQ(controller->step(pointTask(), good, 0.0).status, StepStatus::Ok);
	}

	// A fresh controller in the memory of the old one: nothing carried over.
	controller.reset();
	controller = std::make_unique<TaskFunctionController>(trueDepth(), lim);
	RobotState broken = good;
	broken.J(1, 1) = nan;
	const StepReport& r = controller->step(pointTask(), broken, 0.0);
	EXPECT_EQ(r.status, StepStatus::InvalidInput);
	EXPECT_TRUE((r.qdot.array() == 0.0).all());
}

TEST(ControllerContract, AFeatureThatOverflowsHIsANumericalFailure)
{
	ControllerParams p = trueDepth();
	p.interaction = InteractionMode::Current;
	TaskFunctionController c(p, limitsOf<6>());
	Task task;
	task.add(Feature::point({1e200, 0.0}, {0.0, 0.0}, 1.0, 1.0));  // x^2 in L overflows
	const StepReport& r = c.step(task, robotAt<6>(startPose()), 0.0);
	EXPECT_EQ(r.status, StepStatus::NumericalFailure);
	EXPECT_NE(std::string(r.failure).find("H"), std::string::npos) << r.failure;
	EXPECT_TRUE((r.qdot.array() == 0.0).all());
}

/// q far beyond its limits drives the thresholds cost (soft limits) to
/// rates far above the robot's: they come out scaled down whole, in the
/// law's direction, as the robot would scale them.
TEST(ControllerContract, RatesBeyondTheLimitsAreScaledDownWhole)
{
	const JointLimits lim = limitsOf<6>();
	ControllerParams p = trueDepth();
	p.secondary.beta = 50;
	MotionBounds bounds;
	bounds.dq_max << 0.3, 0.3, 0.3, 0.5, 0.5, 0.5;
	TaskFunctionController bounded(p, lim, {}, bounds), unbounded(p, lim);
	JointVector<6> q = startPose();
	q[0] = lim.q_max[0] + 40.0;	 // 40 m past the stop
	const RobotState robot = robotAt<6>(q);
	const StepReport& free = unbounded.step(pointTask(), robot, 0.0);
	const StepReport& r = bounded.step(pointTask(), robot, 0.0);
	ASSERT_EQ(free.status, StepStatus::Ok);
	ASSERT_EQ(r.status, StepStatus::Ok);
	const double expected_scale = (bounds.dq_max.array() / free.qdot.array().abs()).minCoeff();
	ASSERT_LT(expected_scale, 1.0) << free.qdot.transpose();
	EXPECT_DOUBLE_EQ(r.rate_scale, expected_scale);
	EXPECT_LE((r.qdot - expected_scale * free.qdot).norm(), 1e-12 * free.qdot.norm() * expected_scale);
	EXPECT_TRUE((r.qdot.array().abs() <= bounds.dq_max.array() * (1 + 1e-15)).all()) << r.qdot.transpose();

	// With no limit given, an absurd rate is a failure, not a command.
	q[0] = lim.q_max[0] + 1e12;
	const StepReport& absurd = unbounded.step(pointTask(), robotAt<6>(q), 0.04);
	EXPECT_EQ(absurd.status, StepStatus::NumericalFailure);
	EXPECT_TRUE((absurd.qdot.array() == 0.0).all());
}

template <int N>
void expectContractOnHostileCases(unsigned seed)
{
	std::mt19937 gen(seed);
	std::vector<std::uint8_t> bytes(400);
	int ok_steps = 0, constructed = 0, cases = 4000;
	for (int k = 0; k < cases; ++k)
	{
		for (auto& b : bytes) b = static_cast<std::uint8_t>(gen());
		test::ByteSource in(bytes.data(), bytes.size());
		const test::HostileCase<N> c = test::hostileCase<N>(in);
		int ok_before = ok_steps;
		const auto violation = test::contractViolation<N>(c, 3, &ok_steps);
		ASSERT_FALSE(violation) << "N = " << N << ", case " << k << ": " << *violation;
		try
		{
			TaskFunctionControllerTpl<N> probe(c.params, c.limits, c.kalman, c.bounds);
			++constructed;
		}
		catch (const std::invalid_argument&)
		{
			EXPECT_EQ(ok_steps, ok_before);
		}
	}
	// Both sides of the contract were tried: valid controllers that moved,
	// and refused or failed ones.
	EXPECT_GT(ok_steps, cases / 20) << N;
	EXPECT_LT(ok_steps, 3 * constructed) << N;
	EXPECT_LT(constructed, cases) << N;
}

TEST(ControllerContract, HostileInputsGiveBoundedRatesOrAStatus)
{
	expectContractOnHostileCases<6>(1);
	expectContractOnHostileCases<7>(2);
}

}  // namespace
}  // namespace tfservo::control
