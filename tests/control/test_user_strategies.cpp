/// A velocity term and a limit policy of the user's own
/// (user_strategy.h), the test-only examples of
/// CONTRIBUTING.md's "Add a strategy" recipe for those kinds: the examples
/// of user_strategies.h against their closed forms step by step, their
/// properties on a constant task (J = I), and the contract (names in the
/// records, refused combinations, the rate bound after a policy, no NaN out).

#include <tfservo/control/TaskFunctionController.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "seven_joints.h"
#include "two_controllers.h"
#include "user_costs.h"
#include "user_strategies.h"

using namespace tfservo;
using namespace tfservo::control;

namespace
{
/// A controller with the pull and one without, on the same inputs over a
/// servo (the pull's command moves the robot): the pull's q2 is
/// -k P (q - q_mid) from its report's P, and its qdot the other's plus q2.
template <int N>
void expectThePullsClosedForm(Projection projection, JointCost joint, const char* what)
{
	const JointLimitsTpl<N> lim = test::limitsOf<N>();
	MotionBoundsTpl<N> bounds;
	bounds.period_s = 0.04;
	ControllerParamsTpl<N> without;
	without.secondary.joint = joint;
	without.projection = projection;
	ControllerParamsTpl<N> with = without;
	const double k = 0.5;
	with.user_term = std::make_shared<test::MidRangePullTerm>(k);
	double largest = 0.0;
	test::servoTwo<N>(
		with, without, bounds, what,
		[&](const StepReportTpl<N>& a, const StepReportTpl<N>& b, const JointVector<N>& q, int step) {
			const JointVector<N> q2 = -k * a.P * (q - lim.middle());
			const double scale = std::max(1.0, a.qdot.template lpNorm<Eigen::Infinity>());
			EXPECT_LE((a.q2 - q2).template lpNorm<Eigen::Infinity>(), 1e-12 * scale) << what << " step " << step;
			EXPECT_LE((a.qdot - (b.qdot + q2)).template lpNorm<Eigen::Infinity>(), 1e-12 * scale)
				<< what << " step " << step;
			largest = std::max(largest, q2.template lpNorm<Eigen::Infinity>());
		});
	// The term acted: a test of a term that adds nothing would pass alone.
	EXPECT_GT(largest, 1e-3) << what;
}

/// J = I and the interaction matrix at the desired point (0, 0), Z = 1, as
/// in UserCost.ABarrierKeepsAJointInsideWhereNoneLeavesIt: H = [-1 0 0 0 -1
/// 0; 0 -1 0 1 0 0] is constant, and the primary task alone ends at q =
/// (0.1, -0.05, 0, 0.05, 0.1, 0) from q = 0.
ControllerParams constantTaskParams()
{
	ControllerParams p;
	p.interaction = InteractionMode::Desired;
	p.depth_source = DepthSource::True;
	p.lambda = 1.0;
	p.secondary.joint = JointCost::None;  // the default is thresholds
	return p;
}
const Vector6d kEndOfTheTaskAlone(0.1, -0.05, 0, 0.05, 0.1, 0);

Task constantTask()
{
	Task task;
	task.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
	return task;
}

/// The robot after a step of the constant task: the point moves by H qdot dt.
void moveBy(const StepReport& r, double dt, Task& task, RobotState& robot)
{
	const TaskVector dP = r.H * r.qdot * dt;
	task[0].s += dP.head<2>();
	robot.q += dt * r.qdot;
}

/// Limits far away but for the ones a test sets.
JointLimits wideLimits()
{
	JointLimits lim;
	lim.q_min.setConstant(-10);
	lim.q_max.setConstant(10);
	return lim;
}
}  // namespace

TEST(UserVelocityTerm, AMidRangePullIsItsClosedFormStepByStep)
{
	for (const JointCost joint : {JointCost::None, JointCost::Thresholds})
	{
		expectThePullsClosedForm<6>(Projection::Classic, joint, "classic");
		expectThePullsClosedForm<6>(Projection::Large, joint, "large");
		expectThePullsClosedForm<7>(Projection::Classic, joint, "classic, 7 joints");
	}
}

TEST(UserVelocityTerm, APullInKerHLeavesTheTaskAndEndsAtMidRange)
{
	// Mid-range at 0.5 for joint 0 (in the task) and 1 for joint 2 (free).
	JointLimits lim = wideLimits();
	lim.q_min[0] = -9;
	lim.q_max[2] = 12;
	const Vector6d q_mid = lim.middle();
	ControllerParams p = constantTaskParams();
	const double k = 1.0;
	p.user_term = std::make_shared<test::MidRangePullTerm>(k);
	TaskFunctionController c(p, lim);
	RobotState robot;
	c.reset(robot.q, 0.0);
	Task task = constantTask();
	const double dt = 1e-3, error0 = std::hypot(0.2, 0.1);
	double previous = error0;
	Vector6d away_before = Vector6d::Zero();
	Matrix6d P = Matrix6d::Zero();
	for (int step = 0; step < 8000; ++step)
	{
		const StepReport& r = c.step(task, robot, step * dt);
		ASSERT_EQ(r.status, StepStatus::Ok) << step;
		// The term is in Ker H: the error decays at exactly (1 - lambda dt).
		ASSERT_NEAR(r.error.norm(), previous, 1e-9 * error0) << step;
		previous = (1 - p.lambda * dt) * r.error.norm();
		// And the distance to mid-range in Ker H at exactly (1 - k dt).
		const Vector6d away = r.P * (robot.q - q_mid);
		if (step > 0)
		{
			ASSERT_LE((away - (1 - k * dt) * away_before).norm(), 1e-12) << step;
		}
		away_before = away;
		P = r.P;
		moveBy(r, dt, task, robot);
	}
	EXPECT_LT(previous, 1e-3 * error0);
	// The task's end in the row space of H, mid-range in Ker H (q0 = 0).
	EXPECT_LE((robot.q - (kEndOfTheTaskAlone + P * q_mid)).lpNorm<Eigen::Infinity>(), 1e-3);
	EXPECT_NEAR(robot.q[2], q_mid[2], 1e-3);
}

TEST(UserLimitPolicy, AMarginClipKeepsAJointInsideWhereSoftLeavesIt)
{
	// Joint 0's upper limit at 0.05 is in the task's way (it ends at 0.1).
	JointLimits lim = wideLimits();
	lim.q_max[0] = 0.05;
	const double margin = 0.01, dt = 1e-3;
	const ControllerParams soft = constantTaskParams();
	for (const bool clip : {false, true})
	{
		ControllerParams p = soft;
		if (clip) p.user_limits = std::make_shared<test::MarginClipPolicy>(margin);
		MotionBounds bounds;
		bounds.period_s = dt;  // the policy's period
		TaskFunctionController c(p, lim, {}, bounds), reference(soft, lim, {}, bounds);
		RobotState robot;
		c.reset(robot.q, 0.0);
		Task task = constantTask();
		double highest = -INFINITY;
		for (int step = 0; step < 8000; ++step)
		{
			const StepReport law = reference.step(task, robot, step * dt);
			const StepReport& r = c.step(task, robot, step * dt);
			ASSERT_EQ(r.status, StepStatus::Ok) << "clip " << clip << " step " << step;
			// The policy's closed form on the soft command of the same inputs.
			for (int i = 0; i < 6 && clip; ++i)
				ASSERT_EQ(
					r.qdot[i], std::clamp(
								   law.qdot[i], (lim.q_min[i] + margin - robot.q[i]) / dt,
								   (lim.q_max[i] - margin - robot.q[i]) / dt))
					<< "step " << step << " joint " << i;
			moveBy(r, dt, task, robot);
			highest = std::max(highest, robot.q[0]);
		}
		if (clip)
		{
			// At the margin but for rounding, never beyond it.
			EXPECT_LE(highest, lim.q_max[0] - margin + 1e-15);
			EXPECT_GT(highest, lim.q_max[0] - margin - 1e-6);
		}
		else
		{
			EXPECT_LE((robot.q - kEndOfTheTaskAlone).lpNorm<Eigen::Infinity>(), 1e-3);
			EXPECT_GT(highest, lim.q_max[0] + 0.04);
		}
	}
}

TEST(UserLimitPolicy, TheRateBoundStillFollowsIt)
{
	ControllerParams p;
	p.user_limits = std::make_shared<test::BrokenUserParts>(2);	 // qdot[0] = 1e300
	MotionBounds bounds;
	bounds.dq_max.setConstant(0.05);
	TaskFunctionController bounded(p, test::paperLimits(), {}, bounds);
	const RobotState robot = test::robotAt<6>(test::gantryStart<6>());
	const StepReport& r = bounded.step(test::pointLineTask(), robot, 0.0);
	EXPECT_EQ(r.status, StepStatus::Ok);
	EXPECT_NEAR(r.qdot[0], 0.05, 1e-15);
	EXPECT_LE(r.qdot.lpNorm<Eigen::Infinity>(), 0.05);
	EXPECT_LT(r.rate_scale, 1e-298);
	// No rate limit: beyond kMaxJointRate is a failure.
	TaskFunctionController unbounded(p, test::paperLimits());
	const StepReport& u = unbounded.step(test::pointLineTask(), robot, 0.0);
	EXPECT_EQ(u.status, StepStatus::NumericalFailure);
	EXPECT_TRUE((u.qdot.array() == 0.0).all());
}

TEST(UserStrategies, ANonFiniteTermOrPolicyIsANumericalFailureWithZeroRates)
{
	const JointLimits lim = test::paperLimits();
	MotionBounds bounds;
	bounds.dq_max.setConstant(1.0);
	const RobotState robot = test::robotAt<6>(test::gantryStart<6>());
	auto expectFailure = [&](const ControllerParams& p, const char* what) {
		TaskFunctionController c(p, lim, {}, bounds);
		const StepReport& r = c.step(test::pointLineTask(), robot, 0.0);
		EXPECT_EQ(r.status, StepStatus::NumericalFailure) << what;
		EXPECT_TRUE((r.qdot.array() == 0.0).all()) << what;
	};
	for (int which = 0; which < 2; ++which)
		for (const JointCost joint : {JointCost::None, JointCost::Thresholds})
		{
			ControllerParams p;
			p.secondary.joint = joint;
			p.user_term = std::make_shared<test::BrokenUserParts>(which);
			expectFailure(p, "term");
			p.limits = LimitMode::MoveitServo;
			expectFailure(p, "term, moveit_servo");
			// A policy that clips must not make a NaN term a command.
			p.limits = LimitMode::Soft;
			p.user_limits = std::make_shared<test::MarginClipPolicy>(0.01);
			expectFailure(p, "term, a clip");
			p.user_term = nullptr;
			p.user_limits = std::make_shared<test::BrokenUserParts>(which);
			expectFailure(p, "policy");
			p.user_term = std::make_shared<test::MidRangePullTerm>(1.0);
			expectFailure(p, "policy after a term");
		}
}

TEST(UserStrategies, TheStrategyNameSaysATermOrPolicyRan)
{
	ControllerParams p;
	p.user_term = std::make_shared<test::MidRangePullTerm>(1.0);
	EXPECT_EQ(strategyName(p), "thresholds + user_term:mid_pull");
	p.secondary.joint = JointCost::None;
	p.secondary.user_cost = std::make_shared<test::BarrierUserCost>(0.01);
	p.projection = Projection::Large;
	p.user_limits = std::make_shared<test::MarginClipPolicy>(0.01);
	EXPECT_EQ(strategyName(p), "none + user:barrier + user_term:mid_pull + large + user_limits:margin_clip");
	EXPECT_NO_THROW(TaskFunctionController(p, test::paperLimits()));
	p.user_limits = nullptr;
	p.limits = LimitMode::MoveitServo;
	EXPECT_EQ(strategyName(p), "none + user:barrier + user_term:mid_pull + large + moveit_servo");
	EXPECT_NO_THROW(TaskFunctionController(p, test::paperLimits()));
}

TEST(UserStrategies, NonsenseCombinationsAndNamelessOnesAreRefused)
{
	struct Nameless : test::MidRangePullTerm
	{
		Nameless() : MidRangePullTerm(1.0) {}
		std::string name() const override { return ""; }
	};
	struct NamelessPolicy : test::MarginClipPolicy
	{
		NamelessPolicy() : MarginClipPolicy(0.01) {}
		std::string name() const override { return ""; }
	};
	MotionBounds bounds;
	bounds.dq_max.setConstant(1.0);
	auto build = [&](const ControllerParams& q) { TaskFunctionController c(q, test::paperLimits(), {}, bounds); };
	ControllerParams term;
	term.user_term = std::make_shared<test::MidRangePullTerm>(1.0);
	ControllerParams p = term;
	p.setJointLimitAvoidance(test::kMarey);	 // two velocity terms
	EXPECT_THROW(build(p), std::invalid_argument);
	p = term;
	p.limits = LimitMode::Sns;	// SNS takes no velocity term
	EXPECT_THROW(build(p), std::invalid_argument);
	p = term;
	p.user_term = std::make_shared<Nameless>();
	EXPECT_THROW(build(p), std::invalid_argument);

	ControllerParams policy;
	policy.user_limits = std::make_shared<test::MarginClipPolicy>(0.01);
	for (const LimitMode limits : {LimitMode::Sns, LimitMode::MoveitServo})	 // two policies
	{
		p = policy;
		p.limits = limits;
		EXPECT_THROW(build(p), std::invalid_argument);
	}
	p = policy;
	p.user_limits = std::make_shared<NamelessPolicy>();
	EXPECT_THROW(build(p), std::invalid_argument);
	// With Marey's term, a policy is fine.
	p = policy;
	p.setJointLimitAvoidance(test::kMarey);
	EXPECT_NO_THROW(build(p));
}
