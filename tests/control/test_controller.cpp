/// The control law of eq. (2)-(6): the projector, the primary task against
/// Eigen's own pseudo-inverse, the full-rank case and the closed loop on
/// the linearised model.

#include <tfservo/control/TaskFunctionController.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/robot/afma6_closed_form.h>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "helpers.h"

using namespace tfservo;
using namespace tfservo::control;

namespace
{
Task pointTask(test::Random& rnd)
{
	Task t;
	t.add(Feature::point(
		{rnd.uniform(-0.3, 0.3), rnd.uniform(-0.3, 0.3)}, {rnd.uniform(-0.1, 0.1), rnd.uniform(-0.1, 0.1)},
		rnd.uniform(0.5, 2), rnd.uniform(0.5, 2)));
	return t;
}

Task pointLineTask(test::Random& rnd)
{
	Task t = pointTask(rnd);
	t.add(Feature::line(
		{rnd.uniform(-0.3, 0.3), rnd.uniform(-M_PI, M_PI)}, {rnd.uniform(-0.3, 0.3), rnd.uniform(-M_PI, M_PI)},
		rnd.plane(), rnd.plane()));
	return t;
}

Task threePointTask(test::Random& rnd)
{
	Task t = pointTask(rnd);
	t.add(pointTask(rnd)[0]);
	t.add(pointTask(rnd)[0]);
	return t;
}

/// A tag's four corners as points (8 rows), the error scaled by `gain`.
Task cornersTask(test::Random& rnd, double gain)
{
	Task t;
	const double h = 0.04 / rnd.uniform(0.5, 1.5);
	const Eigen::Vector2d c(rnd.uniform(-0.1, 0.1), rnd.uniform(-0.1, 0.1));
	const Eigen::Vector2d corners[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
	for (const auto& k : corners)
	{
		const Eigen::Vector2d e(rnd.uniform(-1, 1), rnd.uniform(-1, 1));
		t.add(Feature::point(c + k + gain * e, c + k, rnd.uniform(0.5, 2), rnd.uniform(0.5, 2)));
	}
	return t;
}

ControllerParams trueDepthParams(const JointLimitAvoidance& avoidance = {JointCost::Thresholds})
{
	ControllerParams p;
	p.depth_source = DepthSource::True;
	p.interaction = InteractionMode::Current;
	p.setJointLimitAvoidance(avoidance);
	p.secondary.beta = 2.0;	 // large, so that a leak would show
	return p;
}

/// A robot state with a random J of the given rank (6: full).
RobotState randomRobot(test::Random& rnd, const JointLimits& lim, int rank)
{
	RobotState r;
	r.q = rnd.jointsWithin(lim);
	Matrix6d J = Matrix6d::Zero();
	for (int k = 0; k < rank; ++k) J += rnd.matrix<6, 1>() * rnd.matrix<1, 6>();
	r.J = J;
	return r;
}

void expectProjectorProperties(const StepReport& r, const char* what)
{
	const Matrix6d& P = r.WpW;
	EXPECT_LE((P * P - P).lpNorm<Eigen::Infinity>(), 1e-12) << what;
	EXPECT_LE((P - P.transpose()).lpNorm<Eigen::Infinity>(), 1e-12) << what;
	EXPECT_LE((P + r.I_WpW - Matrix6d::Identity()).lpNorm<Eigen::Infinity>(), 1e-12) << what;
	const double scale = std::max(1.0, r.H.lpNorm<Eigen::Infinity>());
	EXPECT_LE((r.H * r.I_WpW).lpNorm<Eigen::Infinity>(), 1e-12 * scale) << what;
	EXPECT_NEAR(P.trace(), r.rank, 1e-12) << what;
}
}  // namespace

TEST(Controller, ProjectorOfRank2And4)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(20);
	TaskFunctionController c(trueDepthParams(), lim);
	for (int k = 0; k < 50; ++k)
	{
		// rows 2 rank 2; rows 4 rank 4; rows 4 but J of rank 2: rank 2.
		const StepReport& r2 = c.step(pointTask(rnd), randomRobot(rnd, lim, 6), 0);
		EXPECT_EQ(r2.rank, 2);
		expectProjectorProperties(r2, "rank 2");
		const StepReport& r4 = c.step(pointLineTask(rnd), randomRobot(rnd, lim, 6), 0);
		EXPECT_EQ(r4.rank, 4);
		expectProjectorProperties(r4, "rank 4");
		const StepReport& d2 = c.step(pointLineTask(rnd), randomRobot(rnd, lim, 2), 0);
		EXPECT_EQ(d2.rank, 2);
		expectProjectorProperties(d2, "4 rows of rank 2");
	}
}

TEST(Controller, PrimaryTaskIsPseudoInverseOfH)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(21);
	TaskFunctionController c(trueDepthParams(), lim);
	for (int k = 0; k < 50; ++k)
	{
		const int rank = k % 2 ? 6 : 3;
		const Task t = pointLineTask(rnd);
		const StepReport& r = c.step(t, randomRobot(rnd, lim, rank), 0);
		const Eigen::MatrixXd H = r.H;
		const Eigen::MatrixXd Hp = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(H).pseudoInverse();
		const Eigen::VectorXd err = r.error;
		EXPECT_LE(
			(r.primary - Hp * err).lpNorm<Eigen::Infinity>(),
			1e-9 * std::max(1.0, r.primary.lpNorm<Eigen::Infinity>()));
		// W+ e1 = W^T e1 reproduces it, and e1 has rank rows.
		EXPECT_EQ(r.e1.size(), r.rank);
		EXPECT_LE((r.WpW * r.primary - r.primary).norm(), 1e-9 * (1 + r.primary.norm()));
	}
}

TEST(Controller, FullRankTaskHasNoSecondaryMotion)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(22);
	TaskFunctionController with(trueDepthParams({JointCost::Position}), lim);
	TaskFunctionController without(trueDepthParams({JointCost::None}), lim);
	for (int k = 0; k < 20; ++k)
	{
		const Task t = threePointTask(rnd);
		const RobotState robot = randomRobot(rnd, lim, 6);
		const StepReport& a = with.step(t, robot, 0);
		EXPECT_EQ(a.rank, 6);
		EXPECT_EQ(a.I_WpW, Matrix6d::Zero());
		EXPECT_GT(a.cost.g.norm(), 0.0);
		const StepReport& b = without.step(t, robot, 0);
		EXPECT_EQ(a.qdot, b.qdot);
	}
}

TEST(Controller, CornersTaskWithClassicProjectionLeavesNoDofAndLargeStillActs)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(23);
	ControllerParams classic = trueDepthParams({JointCost::Thresholds});
	ControllerParams none = trueDepthParams({JointCost::None});
	ControllerParams large = classic;
	large.projection = Projection::Large;
	ControllerParams marey = trueDepthParams(test::kMarey);
	TaskFunctionController a(classic, lim), b(none, lim), c(large, lim), d(marey, lim);
	int acting = 0;
	for (int k = 0; k < 50; ++k)
	{
		const Task t = cornersTask(rnd, k % 2 ? 0.05 : 0.8);
		RobotState robot = randomRobot(rnd, lim, 6);
		// Beyond the activation thresholds: a non-zero secondary cost.
		robot.q[0] = lim.q_max[0] - 0.01;
		const StepReport& ra = a.step(t, robot, 0);
		EXPECT_EQ(ra.rows, 8);
		EXPECT_EQ(ra.rank, 6);
		EXPECT_TRUE(ra.I_WpW == Matrix6d::Zero());	// exactly, not noise
		EXPECT_TRUE(ra.P == Matrix6d::Zero());
		EXPECT_GT(ra.cost.g.norm(), 0.0);
		const Vector6d qa = ra.qdot;
		EXPECT_EQ(qa, b.step(t, robot, 0).qdot);  // thresholds change nothing
		EXPECT_TRUE(d.step(t, robot, 0).q2 == Vector6d::Zero());  // nor marey

		const StepReport& rc = c.step(t, robot, 0);
		if (rc.error.norm() > large.large.e1)
		{
			// sigma = 1: P = P_|e| has rank 5, the secondary task acts.
			EXPECT_EQ(rc.sigma, 1.0);
			EXPECT_NEAR(rc.P.trace(), 5.0, 1e-12);
			EXPECT_GT((rc.qdot - qa).norm(), 1e-6);
			++acting;
		}
		EXPECT_LE((rc.error.transpose() * rc.H * rc.P).norm(), 1e-12 * rc.error.norm() * rc.H.norm());
	}
	EXPECT_GT(acting, 10);
}

TEST(Controller, MareyWithClassicProjectionStaysInTheKernelOfH)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(24);
	TaskFunctionController c(trueDepthParams(test::kMarey), lim);
	int active = 0;
	for (int k = 0; k < 100; ++k)
	{
		const Task t = k % 2 ? pointTask(rnd) : pointLineTask(rnd);
		RobotState robot = randomRobot(rnd, lim, 6);
		// q3 alone beyond its outer threshold, the others in the middle.
		robot.q = lim.middle();
		robot.q[2] = lim.q_min[2] + 0.02 * (lim.q_max[2] - lim.q_min[2]);
		const StepReport& r = c.step(t, robot, 0);
		const double scale = std::max(1.0, r.H.norm() * r.q2.norm());
		EXPECT_LE((r.H * r.q2).norm(), 1e-12 * scale) << k;
		active += r.q2.norm() > 0;
		// Its q3 component moves q3 away from its limit.
		if (r.q2.norm() > 0)
		{
			EXPECT_GT(r.q2[2], 0.0);
		}
	}
	EXPECT_GT(active, 30);
}

TEST(Controller, SnsKeepsTheLawInsideTheBoundsAndTheTaskDirection)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(25);
	ControllerParams soft = trueDepthParams({JointCost::Thresholds});
	ControllerParams sns = soft;
	sns.limits = LimitMode::Sns;
	MotionBounds bounds;
	bounds.dq_max << 0.3, 0.3, 0.3, 0.5, 0.5, 0.5;
	TaskFunctionController a(soft, lim, {}, bounds), b(sns, lim, {}, bounds);
	int unchanged = 0, limited = 0;
	for (int k = 0; k < 200; ++k)
	{
		const Task t = k % 2 ? pointTask(rnd) : pointLineTask(rnd);
		RobotState robot = randomRobot(rnd, lim, 6);
		for (int i = 0; i < 6; ++i) robot.qdot[i] = rnd.uniform(-0.03, 0.03);  // 0 stays within the box
		const Vector6d law = a.step(t, robot, 0).qdot;
		const StepReport& r = b.step(t, robot, 0);
		const VelocityBox box = velocityBox(lim, robot.q, robot.qdot, bounds.dq_max, sns.sns, bounds.period_s);
		EXPECT_TRUE(box.contains(r.qdot)) << k;
		if (box.contains(law))
		{
			EXPECT_EQ(r.qdot, law);	 // the paper's law, bit for bit
			EXPECT_EQ(r.task_scale, 1.0);
			++unchanged;
			continue;
		}
		++limited;
		// The task in the row space of H at scale s: H qdot = s H qdot1,
		// qdot1 = -lambda H+ (P - Pd).
		ASSERT_GT(r.task_scale, 0.0);
		const TaskVector want = r.task_scale * (r.H * (-r.lambda * r.primary));
		EXPECT_LE((r.H * r.qdot - want).norm(), 1e-9 * (1 + want.norm())) << k;
	}
	EXPECT_GT(unchanged, 20);
	EXPECT_GT(limited, 20);
}

TEST(Controller, ClosedLoopDecreasesErrorAtRateLambda)
{
	// The linearised model with the exact H: P(k+1) = P(k) + dt H qdot(k).
	const JointLimits lim = test::paperLimits();
	const robot::GantryGeometry geo = robot::GantryOptions{}.geometry();
	test::Random rnd(23);
	for (JointCost joint : {JointCost::None, JointCost::Thresholds})
	{
		ControllerParams p;
		p.interaction = InteractionMode::Desired;
		p.depth_source = DepthSource::True;
		p.lambda = 0.7;
		p.secondary.joint = joint;
		TaskFunctionController c(p, lim);
		RobotState robot;
		robot.q = rnd.jointsWithin(lim, 0.02);
		robot.J = robot::afma6::cameraJacobian(geo, robot.q);
		c.reset(robot.q, 0);
		Task t = pointLineTask(rnd);
		const double dt = 1e-3;
		const int steps = 1000;
		double norm_e0 = 0, norm_err0 = 0;
		StepReport last;
		for (int k = 0; k <= steps; ++k)
		{
			const StepReport& r = c.step(t, robot, k * dt);
			if (k == 0)
			{
				norm_e0 = r.e.norm();
				norm_err0 = r.error.norm();
			}
			else
			{
				// Primary error: exactly (1 - lambda dt) per step, with or
				// without secondary task (H (I - W+W) = 0).
				EXPECT_NEAR(r.error.norm(), (1 - p.lambda * dt) * last.error.norm(), 1e-9 * norm_err0);
				if (joint == JointCost::None)
				{
					EXPECT_NEAR(r.e.norm(), (1 - p.lambda * dt) * last.e.norm(), 1e-9 * norm_e0);
				}
			}
			last = r;
			// Advance the features along H (J and H held: linearised model).
			const TaskVector dP = r.H * r.qdot * dt;
			for (int i = 0; i < t.size(); ++i) t[i].s += dP.segment<2>(2 * i);
			robot.q += dt * r.qdot;
		}
		// Continuous limit: exp(-lambda t) after t = 1 s.
		EXPECT_NEAR(last.error.norm() / norm_err0, std::exp(-p.lambda * 1.0), 1e-3);
	}
}

TEST(Controller, ConfigDepthUsesDepthMForPointsAndFrontoParallelPlaneForLines)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(24);
	ControllerParams p;
	p.depth_m = 2.0;
	p.interaction = InteractionMode::Mean;
	TaskFunctionController c(p, lim);
	const Task t = pointLineTask(rnd);
	TaskMatrix L;
	c.interaction(t, L);
	const Feature& pt = t[0];
	const Feature& ln = t[1];
	const Eigen::Vector4d plane(0, 0, 1, -2.0);
	EXPECT_LE(
		(L.topRows<2>() -
		 0.5 * (pointInteraction(pt.s[0], pt.s[1], 2.0) + pointInteraction(pt.s_star[0], pt.s_star[1], 2.0)))
			.norm(),
		1e-15);
	EXPECT_LE(
		(L.bottomRows<2>() -
		 0.5 * (lineInteraction(ln.s[0], ln.s[1], plane) + lineInteraction(ln.s_star[0], ln.s_star[1], plane)))
			.norm(),
		1e-15);
}

TEST(Controller, AdaptiveGainFollowsViSPFormula)
{
	ControllerParams p;
	p.gain = GainMode::Adaptive;
	p.lambda_at_zero = 2.0;
	p.lambda_at_infinity = 0.5;
	p.lambda_slope_at_zero = 30.0;
	Vector6d x = Vector6d::Zero();
	EXPECT_DOUBLE_EQ(p.gainFor(x), 2.0);
	x[2] = -0.1;
	EXPECT_DOUBLE_EQ(p.gainFor(x), 1.5 * std::exp(-20.0 * 0.1) + 0.5);
	x[2] = -1e3;
	EXPECT_NEAR(p.gainFor(x), 0.5, 1e-12);
}

TEST(Controller, SingularityAvoidanceLeavesTheSingularity)
{
	// Table 2 in spirit: start exactly in the wrist singularity (q5 = 90 deg,
	// det J = cos q5 = 0) with K = 0.0005, beta = 0.4. The point task stays of
	// rank 2, converges, and the secondary task drives q5 out.
	const JointLimits lim = test::paperLimits();
	const robot::GantryGeometry geo = robot::GantryOptions{}.geometry();
	double det_end[2] = {0, 0};
	for (int run = 0; run < 2; ++run)
	{
		const double K = run ? 0.0005 : 0.0;
		ControllerParams p;
		p.interaction = InteractionMode::Current;
		p.depth_source = DepthSource::True;
		p.secondary.joint = JointCost::Thresholds;
		p.secondary.singularity_K = K;
		TaskFunctionController c(p, lim);
		RobotState robot;
		robot.q << 0, 0, 0, 0, M_PI / 2, 0;
		c.reset(robot.q, 0);
		Task t;
		t.add(Feature::point({0.15, -0.1}, {0, 0}, 1.0, 1.0));
		const double dt = 0.04;
		double err0 = 0;
		for (int k = 0; k < 250; ++k)
		{
			robot.J = robot::afma6::cameraJacobian(geo, robot.q);
			robot.det_J = robot::afma6::jacobianDeterminant(robot.q);
			robot.ddet_dq = Vector6d::Unit(4) * -std::sin(robot.q[4]);
			const StepReport& r = c.step(t, robot, k * dt);
			EXPECT_EQ(r.rank, 2);
			if (k == 0) err0 = r.error.norm();
			t[0].s += dt * r.H * r.qdot;
			robot.q += dt * r.qdot;
		}
		EXPECT_LT(t[0].error().norm(), 0.01 * err0);
		det_end[run] = std::abs(std::cos(robot.q[4]));
	}
	// The visual task alone moves q5 a little; the singularity cost moves
	// it out of the epsilon band.
	EXPECT_GT(det_end[1], 0.1);
	EXPECT_GT(det_end[1], 2 * det_end[0]) << "without K: " << det_end[0];
}
