/// limits = moveit_servo, the MoveIt-Servo-style baseline (moveit_servo.h),
/// on constructed cases of each branch:
/// - the condition number equals sigma_max / sigma_min of Eigen's SVD, and
///   is infinite where J lost rank;
/// - the velocity scale: 1 below the lower threshold, linear to 0 at the
///   hard stop while approaching, to 0 at the widened upper threshold while
///   leaving, 0 at and beyond the hard stop either way;
/// - a joint is halted when its next position, moving toward a bound, is
///   within its margin; not when it moves away or ends outside the margin;
/// - through the controller: qdot is the soft law's times the scale of J's
///   condition number (approaching on the first step, leaving when it
///   fell), and a joint heading into its margin halts every joint
///   (moveit_halt_all_joints) or itself only.

#include <tfservo/control/TaskFunctionController.h>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "helpers.h"

using namespace tfservo;
using namespace tfservo::control;

namespace
{
/// J = U diag(sigma) V^T with random orthogonal U, V: condition number
/// sigma_max / sigma_min exactly as chosen.
Matrix6d jacobianWithSingularValues(test::Random& rnd, const Vector6d& sigma)
{
	const Matrix6d U = Eigen::HouseholderQR<Matrix6d>(rnd.matrix<6, 6>()).householderQ();
	const Matrix6d V = Eigen::HouseholderQR<Matrix6d>(rnd.matrix<6, 6>()).householderQ();
	return U * sigma.asDiagonal() * V.transpose();
}

Vector6d singularValuesFor(double kappa)
{
	Vector6d s;
	s << 1.0, 0.8, 0.6, 0.5, 0.3, 1.0 / kappa;
	return s;
}

Task pointTask()
{
	Task t;
	t.add(Feature::point({0.1, -0.05}, {0.0, 0.0}, 1.0, 1.0));
	return t;
}

ControllerParams baseline(bool halt_all = true)
{
	ControllerParams p;
	p.depth_source = DepthSource::True;
	p.interaction = InteractionMode::Current;
	p.secondary.joint = JointCost::None;
	p.limits = LimitMode::MoveitServo;
	p.moveit.halt_all_joints = halt_all;
	return p;
}
}  // namespace

TEST(MoveitServo, ConditionNumberIsTheSingularValuesRatio)
{
	test::Random rnd(1);
	for (int k = 0; k < 200; ++k)
	{
		const Matrix6d J = rnd.matrix<6, 6>();
		const Vector6d s = Eigen::JacobiSVD<Matrix6d>(J).singularValues();
		EXPECT_NEAR(conditionNumber<6>(J), s[0] / s[5], 1e-8 * s[0] / s[5]);
		const Eigen::Matrix<double, 6, 7> J7 = rnd.matrix<6, 7>();
		const Vector6d s7 = Eigen::JacobiSVD<Eigen::Matrix<double, 6, 7>>(J7).singularValues();
		EXPECT_NEAR(conditionNumber<7>(J7), s7[0] / s7[5], 1e-8 * s7[0] / s7[5]);
	}
	// Repeated singular values (the extreme ones included) and ratios up to
	// 10^4: U diag(s) V^T with U, V orthogonal.
	for (const Vector6d& sv :
		 {Vector6d::Ones().eval(), (Vector6d() << 2, 2, 2, 1, 1, 1).finished(),
		  (Vector6d() << 30, 30, 5, 1, 1, 1).finished(), (Vector6d() << 1e4, 3, 3, 2, 1, 1).finished()})
	{
		const Matrix6d U = Eigen::HouseholderQR<Matrix6d>(rnd.matrix<6, 6>()).householderQ();
		const Matrix6d V = Eigen::HouseholderQR<Matrix6d>(rnd.matrix<6, 6>()).householderQ();
		const double kappa = sv.maxCoeff() / sv.minCoeff();
		EXPECT_NEAR(conditionNumber<6>(U * sv.asDiagonal() * V.transpose()), kappa, 1e-8 * kappa) << sv.transpose();
	}
	Matrix6d rank5 = rnd.matrix<6, 6>();
	rank5.col(5) = rank5.col(0);
	EXPECT_TRUE(std::isinf(conditionNumber<6>(rank5)) || conditionNumber<6>(rank5) > 1e7);
	EXPECT_TRUE(std::isinf(conditionNumber<6>(Matrix6d::Zero())));
}

TEST(MoveitServo, VelocityScaleOfEachBand)
{
	const MoveitServoParams p;	// 17, 30, x2: MoveIt's defaults
	EXPECT_EQ(singularityVelocityScale(p, 5.0, false), 1.0);
	EXPECT_EQ(singularityVelocityScale(p, 17.0, false), 1.0);
	// Approaching: linear from 17 to the hard stop at 30.
	EXPECT_NEAR(singularityVelocityScale(p, 23.5, false), 0.5, 1e-15);
	EXPECT_NEAR(singularityVelocityScale(p, 29.99, false), 0.01 / 13, 1e-12);
	// Leaving: to 17 + 2 (30 - 17) = 43, so slowed half as much.
	EXPECT_NEAR(singularityVelocityScale(p, 23.5, true), 0.75, 1e-15);
	EXPECT_NEAR(singularityVelocityScale(p, 29.99, true), 1 - 12.99 / 26, 1e-12);
	// At and beyond the hard stop: halted, leaving or not.
	for (const bool leaving : {false, true})
	{
		EXPECT_EQ(singularityVelocityScale(p, 30.0, leaving), 0.0);
		EXPECT_EQ(singularityVelocityScale(p, 1e9, leaving), 0.0);
		EXPECT_EQ(singularityVelocityScale(p, std::numeric_limits<double>::infinity(), leaving), 0.0);
		EXPECT_EQ(singularityVelocityScale(p, std::nan(""), leaving), 0.0);
	}
}

TEST(MoveitServo, JointsHeadingIntoTheirMarginAreHalted)
{
	const JointLimits lim = test::paperLimits();
	const Vector6d margins = Vector6d::Constant(0.1);
	const double T = 0.04;
	Vector6d q = lim.middle(), qdot = Vector6d::Zero();
	EXPECT_EQ(jointsToHalt<6>(lim, margins, q, qdot, T), 0);
	// Joint 0 ends 0.05 inside its upper margin, moving up: halted.
	q[0] = lim.q_max[0] - 0.1 + 0.05 - T * 0.5;
	qdot[0] = 0.5;
	EXPECT_EQ(jointsToHalt<6>(lim, margins, q, qdot, T), 1u);
	// The same place moving down (away): free.
	qdot[0] = -0.5;
	EXPECT_EQ(jointsToHalt<6>(lim, margins, q, qdot, T), 0u);
	// Moving up but ending outside the margin: free.
	q[0] = lim.q_max[0] - 0.1 - 0.001 - T * 0.5;
	qdot[0] = 0.5;
	EXPECT_EQ(jointsToHalt<6>(lim, margins, q, qdot, T), 0u);
	// Joint 4 toward its minimum, inside the margin: halted, joint 0 not.
	q[4] = lim.q_min[4] + 0.05;
	qdot[4] = -0.01;
	EXPECT_EQ(jointsToHalt<6>(lim, margins, q, qdot, T), 1u << 4);
	// A zero margin halts only what would pass the bound.
	q[4] = lim.q_min[4] + 0.001;
	EXPECT_EQ(jointsToHalt<6>(lim, Vector6d::Zero(), q, qdot, T), 0u);
	qdot[4] = -0.1;
	EXPECT_EQ(jointsToHalt<6>(lim, Vector6d::Zero(), q, qdot, T), 1u << 4);
}

TEST(MoveitServo, ControllerScalesTheSoftLawByTheConditionNumber)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(3);
	ControllerParams soft_params = baseline();
	soft_params.limits = LimitMode::Soft;
	TaskFunctionController soft(soft_params, lim), moveit(baseline(), lim);
	RobotState robot;
	robot.q = lim.middle();
	// kappa 23.5 on the first step: approaching, scale 0.5; then 20, lower:
	// leaving, scale 1 - 3 / 26; then 25, higher: approaching again.
	const std::pair<double, double> steps[] = {{23.5, 0.5}, {20.0, 1 - 3.0 / 26}, {25.0, 1 - 8.0 / 13}, {10.0, 1.0}};
	for (const auto& [kappa, scale] : steps)
	{
		SCOPED_TRACE(kappa);
		robot.J = jacobianWithSingularValues(rnd, singularValuesFor(kappa));
		const Vector6d expected = scale * soft.step(pointTask(), robot, 0).qdot;
		const StepReport& r = moveit.step(pointTask(), robot, 0);
		ASSERT_EQ(r.status, StepStatus::Ok);
		EXPECT_NEAR(r.condition_number, kappa, 1e-9 * kappa);
		EXPECT_NEAR(r.singularity_scale, scale, 1e-9);
		EXPECT_LT((r.qdot - expected).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, expected.norm()));
		EXPECT_GT(expected.norm(), 0.0);
	}
	robot.J = jacobianWithSingularValues(rnd, singularValuesFor(31));
	EXPECT_EQ(moveit.step(pointTask(), robot, 0).qdot, Vector6d::Zero());  // the hard stop
}

TEST(MoveitServo, AJointHeadingIntoItsMarginHaltsAllOrItself)
{
	const JointLimits lim = test::paperLimits();
	test::Random rnd(4);
	for (const bool halt_all : {true, false})
	{
		SCOPED_TRACE(halt_all);
		ControllerParams soft_params = baseline();
		soft_params.limits = LimitMode::Soft;
		TaskFunctionController soft(soft_params, lim), moveit(baseline(halt_all), lim);
		RobotState robot;
		robot.J = jacobianWithSingularValues(rnd, singularValuesFor(5));
		robot.q = lim.middle();
		const Vector6d free = soft.step(pointTask(), robot, 0).qdot;
		// Put the joint that moves fastest (in units of its range) within
		// its margin, on the side it moves to.
		int i = 0;
		(free.cwiseAbs().array() / lim.range().array()).maxCoeff(&i);
		robot.q[i] = free[i] > 0 ? lim.q_max[i] - 0.05 : lim.q_min[i] + 0.05;
		const Vector6d law = soft.step(pointTask(), robot, 0).qdot;
		ASSERT_GT(law[i] * free[i], 0.0);  // still heading there
		const StepReport& r = moveit.step(pointTask(), robot, 0);
		EXPECT_EQ(r.halted & (1u << i), 1u << i);
		if (halt_all)
		{
			EXPECT_EQ(r.qdot, Vector6d::Zero());
		}
		else
		{
			Vector6d expected = law;
			for (int j = 0; j < 6; ++j) expected[j] = ((r.halted >> j) & 1u) ? 0.0 : expected[j];
			EXPECT_LT((r.qdot - expected).cwiseAbs().maxCoeff(), 1e-12);
			EXPECT_GT(r.qdot.norm(), 0.0);
		}
	}
}
