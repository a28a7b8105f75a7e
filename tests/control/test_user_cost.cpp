/// A cost of the user's own (user_strategy.h), the test-only example of
/// CONTRIBUTING.md's "Add a strategy" recipe for a cost: the example costs
/// of user_costs.h against finite differences, the controller with one
/// against the shipped cost it re-derives, a barrier against no cost, and
/// the contract (names in the records, refused combinations, no NaN out).

#include <tfservo/control/TaskFunctionController.h>

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "seven_joints.h"
#include "two_controllers.h"
#include "user_costs.h"

using namespace tfservo;
using namespace tfservo::control;

namespace
{
/// g against the central difference of h in q, d(g)/dt against that of g
/// in t, at random joints inside the limits.
void expectDerivativesOfH(const UserCost& cost, const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max)
{
	test::Random rnd(7);
	const Eigen::Index n = q_min.size();
	Eigen::VectorXd g(n), dg_dt(n), scratch(n), g_plus(n), g_minus(n);
	for (int trial = 0; trial < 50; ++trial)
	{
		Eigen::VectorXd q(n);
		for (Eigen::Index i = 0; i < n; ++i)
		{
			const double r = q_max[i] - q_min[i];
			q[i] = rnd.uniform(q_min[i] + 0.05 * r, q_max[i] - 0.05 * r);
		}
		const double t = rnd.uniform(0, 10);
		g.setZero();
		dg_dt.setZero();
		cost.evaluate(q, t, q_min, q_max, g, dg_dt);
		const double dq = 1e-6, dt = 1e-6;
		for (Eigen::Index i = 0; i < n; ++i)
		{
			Eigen::VectorXd qp = q, qm = q;
			qp[i] += dq;
			qm[i] -= dq;
			const double hp = cost.evaluate(qp, t, q_min, q_max, scratch, scratch);
			const double hm = cost.evaluate(qm, t, q_min, q_max, scratch, scratch);
			EXPECT_NEAR(g[i], (hp - hm) / (2 * dq), 1e-6 * std::max(1.0, std::abs(g[i])))
				<< cost.name() << " joint " << i << " trial " << trial;
		}
		g_plus.setZero();
		g_minus.setZero();
		cost.evaluate(q, t + dt, q_min, q_max, g_plus, scratch);
		cost.evaluate(q, t - dt, q_min, q_max, g_minus, scratch);
		EXPECT_LE((dg_dt - (g_plus - g_minus) / (2 * dt)).lpNorm<Eigen::Infinity>(), 1e-6) << cost.name();
	}
}

/// The same inputs to two controllers, step by step over a servo (the
/// reference's command moves the robot, the features shrink): their qdot
/// and h_s agree to rounding.
template <int N>
void expectSameSteps(
	const ControllerParamsTpl<N>& ref_params, const ControllerParamsTpl<N>& user_params,
	const MotionBoundsTpl<N>& bounds, const char* what)
{
	double largest = 0.0;
	test::servoTwo<N>(
		ref_params, user_params, bounds, what,
		[&](const StepReportTpl<N>& a, const StepReportTpl<N>& b, const JointVector<N>&, int k) {
			const double scale = std::max(1.0, a.qdot.template lpNorm<Eigen::Infinity>());
			EXPECT_LE((a.qdot - b.qdot).template lpNorm<Eigen::Infinity>(), 1e-12 * scale) << what << " step " << k;
			EXPECT_NEAR(a.cost.h, b.cost.h, 1e-12 * std::max(1.0, std::abs(a.cost.h))) << what << " step " << k;
			largest = std::max(largest, (a.P * a.cost.g).template lpNorm<Eigen::Infinity>());
		});
	// The cost acted: a test of a cost that moves nothing would pass alone.
	EXPECT_GT(largest, 1e-3) << what;
}

/// The strategies a user cost combines with (user_strategy.h).
struct Combination
{
	Projection projection;
	LimitMode limits;
	const char* what;
};
const Combination kCombinations[] = {
	{Projection::Classic, LimitMode::Soft, "classic"},
	{Projection::Large, LimitMode::Soft, "large"},
	{Projection::Classic, LimitMode::Sns, "sns"},
	{Projection::Classic, LimitMode::MoveitServo, "moveit_servo"}};

template <int N>
void expectThePositionCostAgain()
{
	MotionBoundsTpl<N> bounds;
	bounds.period_s = 0.04;
	// Tight, so that SNS and MoveIt act.
	bounds.dq_max.setConstant(0.05);
	for (const Combination& c : kCombinations)
	{
		ControllerParamsTpl<N> shipped;
		shipped.secondary.joint = JointCost::Position;
		shipped.secondary.beta = 2.0;
		shipped.secondary.singularity_K = 0.0005;
		shipped.projection = c.projection;
		shipped.limits = c.limits;
		ControllerParamsTpl<N> user = shipped;
		user.secondary.joint = JointCost::None;
		user.secondary.user_cost = std::make_shared<test::PositionUserCost>(2.0);
		expectSameSteps<N>(shipped, user, bounds, c.what);

		// Added to h_s: the shipped cost and the same again is twice it.
		ControllerParamsTpl<N> twice = shipped;
		twice.secondary.beta = 4.0;
		ControllerParamsTpl<N> both = shipped;
		both.secondary.user_cost = user.secondary.user_cost;
		expectSameSteps<N>(twice, both, bounds, c.what);
	}
}
}  // namespace

TEST(UserCost, GradientsAreCentralDifferencesOfH)
{
	// Any joint count: the 7-joint robot's limits and the gantry's.
	const JointLimitsTpl<7> lim = test::limitsOf<7>();
	for (const int n : {6, 7})
	{
		const Eigen::VectorXd q_min = lim.q_min.head(n), q_max = lim.q_max.head(n);
		expectDerivativesOfH(test::PositionUserCost(0.4), q_min, q_max);
		expectDerivativesOfH(test::BarrierUserCost(0.05), q_min, q_max);
	}
}

TEST(UserCost, NoneWithThePositionCostReDerivedIsSecondaryPosition)
{
	expectThePositionCostAgain<6>();
	expectThePositionCostAgain<7>();
}

TEST(UserCost, ABarrierKeepsAJointInsideWhereNoneLeavesIt)
{
	// J = I and the interaction matrix at the desired point (0, 0), Z = 1:
	// H = L = [-1 0 0 0 -1 0; 0 -1 0 1 0 0] is constant, H+ = H^T / 2, so
	// the primary task alone ends at q = -H+ (0.2, -0.1) = (0.1, -0.05, 0,
	// 0.05, 0.1, 0). Joint 0's upper limit at 0.05 is in its way; joint 4
	// can do its share of the first row.
	JointLimits lim;
	lim.q_min.setConstant(-10);
	lim.q_max.setConstant(10);
	lim.q_max[0] = 0.05;
	const Vector6d q_end_alone(0.1, -0.05, 0, 0.05, 0.1, 0);
	ControllerParams p;
	p.interaction = InteractionMode::Desired;
	p.depth_source = DepthSource::True;
	p.lambda = 1.0;
	p.secondary.joint = JointCost::None;  // the default is thresholds
	const double dt = 1e-3;
	for (const bool barrier : {false, true})
	{
		p.secondary.user_cost = barrier ? std::make_shared<test::BarrierUserCost>(0.01) : nullptr;
		TaskFunctionController c(p, lim);
		RobotState robot;
		c.reset(robot.q, 0.0);
		Task task;
		task.add(Feature::point({0.2, -0.1}, {0, 0}, 1.0, 1.0));
		const double error0 = std::hypot(0.2, 0.1);
		double previous = error0, highest = -INFINITY;
		for (int k = 0; k < 8000; ++k)
		{
			const StepReport& r = c.step(task, robot, k * dt);
			ASSERT_EQ(r.status, StepStatus::Ok) << "barrier " << barrier << " step " << k;
			// The cost is in Ker H: the error still decays at exactly
			// (1 - lambda dt) per step.
			ASSERT_NEAR(r.error.norm(), previous, 1e-9 * error0) << "barrier " << barrier << " step " << k;
			previous = (1 - p.lambda * dt) * r.error.norm();
			const TaskVector dP = r.H * r.qdot * dt;
			task[0].s += dP.head<2>();
			robot.q += dt * r.qdot;
			highest = std::max(highest, robot.q[0]);
		}
		EXPECT_LT(previous, 1e-3 * error0);
		if (barrier)
			EXPECT_LT(highest, lim.q_max[0]);
		else
		{
			// The continuous limit, within the decay left after 8 s.
			EXPECT_LE((robot.q - q_end_alone).lpNorm<Eigen::Infinity>(), 1e-3);
			EXPECT_GT(highest, lim.q_max[0] + 0.04);
		}
	}
}

TEST(UserCost, ANonFiniteUserCostIsANumericalFailureWithZeroRates)
{
	const JointLimits lim = test::paperLimits();
	for (JointCost joint : {JointCost::None, JointCost::Thresholds})
		for (int which = 0; which < 4; ++which)
			for (LimitMode limits : {LimitMode::Soft, LimitMode::Sns})
			{
				ControllerParams p;
				p.secondary.joint = joint;
				p.secondary.user_cost = std::make_shared<test::BrokenUserCost>(which);
				p.limits = limits;
				MotionBounds bounds;
				bounds.dq_max.setConstant(1.0);
				TaskFunctionController c(p, lim, {}, bounds);
				const StepReport& r = c.step(test::pointLineTask(), test::robotAt<6>(test::gantryStart<6>()), 0.0);
				EXPECT_EQ(r.status, StepStatus::NumericalFailure) << which;
				EXPECT_TRUE((r.qdot.array() == 0.0).all()) << which;
			}

	// The barrier beyond a limit: the log of a negative distance.
	ControllerParams p;
	p.secondary.user_cost = std::make_shared<test::BarrierUserCost>(0.01);
	TaskFunctionController c(p, lim);
	Vector6d q = test::gantryStart<6>();
	const StepReport& inside = c.step(test::pointLineTask(), test::robotAt<6>(q), 0.0);
	EXPECT_EQ(inside.status, StepStatus::Ok);
	q[2] = lim.q_max[2] + 0.01;
	const StepReport& beyond = c.step(test::pointLineTask(), test::robotAt<6>(q), 0.04);
	EXPECT_EQ(beyond.status, StepStatus::NumericalFailure);
	EXPECT_TRUE((beyond.qdot.array() == 0.0).all());
}

TEST(UserCost, TheStrategyNameSaysAUserCostRan)
{
	ControllerParams p;
	p.secondary.joint = JointCost::None;
	EXPECT_EQ(strategyName(p), "none");
	p.secondary.user_cost = std::make_shared<test::BarrierUserCost>(0.01);
	EXPECT_EQ(strategyName(p), "none + user:barrier");
	p.secondary.joint = JointCost::Thresholds;
	p.limits = LimitMode::Sns;
	EXPECT_EQ(strategyName(p), "thresholds + user:barrier + sns");
	MotionBounds bounds;
	bounds.dq_max.setConstant(1.0);
	EXPECT_NO_THROW(TaskFunctionController(p, test::paperLimits(), {}, bounds));
}

TEST(UserCost, WithAVelocityTermOrWithoutANameItIsRefused)
{
	ControllerParams p;
	p.setJointLimitAvoidance(test::kMarey);
	p.secondary.user_cost = std::make_shared<test::BarrierUserCost>(0.01);
	EXPECT_THROW(TaskFunctionController(p, test::paperLimits()), std::invalid_argument);

	struct Nameless : test::BarrierUserCost
	{
		Nameless() : PerJointUserCost(0.01) {}
		std::string name() const override { return ""; }
	};
	p.setJointLimitAvoidance({JointCost::None});
	p.secondary.user_cost = std::make_shared<Nameless>();
	EXPECT_THROW(TaskFunctionController(p, test::paperLimits()), std::invalid_argument);
}
