/// Velocity-controlled stepping: exact zero-order hold, saturation that keeps
/// the direction, hard stops that are never crossed and are reported at the
/// right step, the stop and clamp policies, and the dynamic servo's lag.

#include <tfservo/robot/Gantry.h>
#include <tfservo/test/random_joints.h>

#include <gtest/gtest.h>

using namespace tfservo;
using robot::Gantry;
using robot::GantryOptions;
using robot::JointLimitPolicy;
using robot::ServoModel;

namespace
{
constexpr double kDt = 0.04;

GantryOptions optionsWith(JointLimitPolicy policy, ServoModel servo)
{
	GantryOptions o;
	o.on_joint_limit = policy;
	o.servo = servo;
	return o;
}

/// Random commands up to twice the speed limits, so saturation and hard
/// stops both happen often.
Vector6d randomCommand(const Vector6d& dq_max, std::mt19937& rng)
{
	Vector6d qdot;
	for (int i = 0; i < robot::kGantryJoints; ++i)
		qdot[i] = std::uniform_real_distribution<double>(-2, 2)(rng) * dq_max[i];
	return qdot;
}

void expectNeverLeavesLimits(const GantryOptions& o, int steps)
{
	Gantry gantry(o);
	std::mt19937 rng(7);
	int hits = 0;
	for (int k = 0; k < steps; ++k)
	{
		// Long pushes in one direction reach the stops.
		static Vector6d qdot;
		if (k % 20 == 0) qdot = randomCommand(o.dq_max, rng);
		const auto report = gantry.step(qdot, kDt);
		hits += report.anyHit();
		const Vector6d& q = gantry.jointPositions();
		ASSERT_TRUE(o.limits.contains(q)) << "step " << k << ": q = " << q.transpose();
		if (gantry.halted()) gantry.setJointPositions(test::randomJoints(o.limits, rng));
	}
	EXPECT_GT(hits, steps / 100) << "the test must actually reach the stops";
}
}  // namespace

TEST(Stepping, IdealStepIsExactZeroOrderHold)
{
	Gantry gantry(GantryOptions{});
	Vector6d q;
	q << 0.1, 0.1, 0.1, 0.2, 0.5, 0.1;
	gantry.setJointPositions(q);
	Vector6d qdot;
	qdot << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2;  // inside dq_max
	for (int k = 0; k < 10; ++k)
	{
		const Vector6d expected = gantry.jointPositions() + kDt * qdot;
		const auto report = gantry.step(qdot, kDt);
		EXPECT_EQ(report.saturation_scale, 1.0);
		EXPECT_FALSE(report.anyHit());
		for (int i = 0; i < robot::kGantryJoints; ++i)
			EXPECT_EQ(gantry.jointPositions()[i], expected[i]);	 // bit for bit
	}
	EXPECT_NEAR(gantry.time(), 10 * kDt, 1e-12);
}

TEST(Stepping, SaturationKeepsTheDirection)
{
	const GantryOptions o;
	std::mt19937 rng(5);
	for (int k = 0; k < 1000; ++k)
	{
		const Vector6d qdot = randomCommand(o.dq_max, rng);
		Vector6d sat;
		const double scale = robot::saturateVelocity(qdot, o.dq_max, sat);
		const double expected_scale = std::min(1.0, (o.dq_max.array() / qdot.array().abs()).minCoeff());
		EXPECT_DOUBLE_EQ(scale, expected_scale);
		EXPECT_LE((sat - expected_scale * qdot).cwiseAbs().maxCoeff(), 1e-15);
		EXPECT_TRUE((sat.array().abs() <= o.dq_max.array() * (1 + 1e-15)).all());
		// Parallel: the normalized vectors agree.
		EXPECT_LE((sat.normalized() - qdot.normalized()).norm(), 1e-12);
	}
}

TEST(Stepping, TenThousandRandomCommandsNeverLeaveTheLimits)
{
	for (auto policy : {JointLimitPolicy::Stop, JointLimitPolicy::Clamp})
	{
		SCOPED_TRACE(robot::toString(policy));
		expectNeverLeavesLimits(optionsWith(policy, ServoModel::Ideal), 10000);
	}
}

TEST(Stepping, DynamicServoNeverLeavesTheLimits)
{
	for (auto policy : {JointLimitPolicy::Stop, JointLimitPolicy::Clamp})
	{
		SCOPED_TRACE(robot::toString(policy));
		expectNeverLeavesLimits(optionsWith(policy, ServoModel::Dynamic), 600);
	}
}

TEST(Stepping, HitReportedAtTheRightStepAndTime)
{
	// q1 starts 10 mm below its stop and moves at 0.1 m/s: 4 mm per frame,
	// so it arrives during the third step, half way through it (0.02 s).
	for (auto policy : {JointLimitPolicy::Stop, JointLimitPolicy::Clamp})
	{
		SCOPED_TRACE(robot::toString(policy));
		GantryOptions o = optionsWith(policy, ServoModel::Ideal);
		Gantry gantry(o);
		Vector6d q = Vector6d::Zero();
		q[0] = o.limits.q_max[0] - 0.010;
		gantry.setJointPositions(q);
		Vector6d qdot = Vector6d::Zero();
		qdot[0] = 0.1;
		qdot[1] = 0.05;
		for (int step = 1; step <= 3; ++step)
		{
			const auto report = gantry.step(qdot, kDt);
			if (step < 3)
			{
				EXPECT_FALSE(report.anyHit()) << "step " << step;
				continue;
			}
			EXPECT_EQ(report.hit_mask, 1u);
			EXPECT_NEAR(report.hit_time_s[0], 0.02, 1e-12);
			EXPECT_TRUE(std::isnan(report.hit_time_s[1]));
			EXPECT_EQ(gantry.jointPositions()[0], o.limits.q_max[0]);
			if (policy == JointLimitPolicy::Stop)
			{
				// Everything stopped at the contact: q2 travelled 2.5 frames.
				EXPECT_TRUE(report.halted);
				EXPECT_NEAR(gantry.jointPositions()[1], 0.05 * 0.1, 1e-12);
			}
			else
			{
				EXPECT_FALSE(report.halted);
				EXPECT_NEAR(gantry.jointPositions()[1], 0.05 * 0.12, 1e-12);
			}
		}
	}
}

TEST(Stepping, StopPolicyHaltsTheRobot)
{
	GantryOptions o = optionsWith(JointLimitPolicy::Stop, ServoModel::Ideal);
	Gantry gantry(o);
	Vector6d q = Vector6d::Zero();
	q[4] = o.limits.q_min[4];  // q5 exactly on its stop
	gantry.setJointPositions(q);
	Vector6d qdot = Vector6d::Zero();
	qdot[4] = -0.1;	 // into the stop: halts at once
	qdot[0] = 0.1;
	auto report = gantry.step(qdot, kDt);
	EXPECT_TRUE(report.halted);
	EXPECT_TRUE(report.hit(4));
	EXPECT_EQ(report.hit_time_s[4], 0.0);
	EXPECT_EQ(gantry.jointPositions(), q);
	// Halted stays halted, whatever the command, until reset.
	qdot[4] = +0.1;
	report = gantry.step(qdot, kDt);
	EXPECT_TRUE(report.halted);
	EXPECT_EQ(gantry.jointPositions(), q);
	gantry.reset();
	EXPECT_FALSE(gantry.halted());
	EXPECT_EQ(gantry.jointPositions(), o.q_init);
}

TEST(Stepping, ClampPolicyHoldsThenReleasesTheAxis)
{
	GantryOptions o = optionsWith(JointLimitPolicy::Clamp, ServoModel::Ideal);
	Gantry gantry(o);
	Vector6d q = Vector6d::Zero();
	q[3] = o.limits.q_max[3] - 0.005;  // reached during the first step
	gantry.setJointPositions(q);
	Vector6d qdot = Vector6d::Zero();
	qdot[3] = 0.2;	// q4 into its stop
	qdot[2] = 0.1;	// q3 free
	for (int k = 0; k < 5; ++k)
	{
		const auto report = gantry.step(qdot, kDt);
		EXPECT_FALSE(report.halted);
		EXPECT_EQ(gantry.jointPositions()[3], o.limits.q_max[3]);
	}
	EXPECT_NEAR(gantry.jointPositions()[2], 5 * kDt * 0.1, 1e-12);
	qdot[3] = -0.2;	 // away from the stop: the axis leaves it
	const auto report = gantry.step(qdot, kDt);
	EXPECT_FALSE(report.hit(3));
	EXPECT_NEAR(gantry.jointPositions()[3], o.limits.q_max[3] - 0.2 * kDt, 1e-12);
}

TEST(Stepping, DynamicServoLagsThenTracksTheCommand)
{
	GantryOptions o = optionsWith(JointLimitPolicy::Stop, ServoModel::Dynamic);
	Gantry gantry(o);
	gantry.setJointPositions(Vector6d::Zero());
	Vector6d qdot;
	qdot << 0.05, -0.05, 0.05, 0.1, 0.1, -0.1;
	gantry.step(qdot, kDt);
	// First frame from rest: a first-order loop at bandwidth f reaches
	// 1 - exp(-2 pi f dt) of the command (the drives are not saturated here).
	const double expected_fraction = 1 - std::exp(-2 * M_PI * o.dynamic_bandwidth_hz[0] * kDt);
	const Vector6d fraction = (gantry.jointVelocities().array() / qdot.array()).matrix();
	for (int i = 0; i < robot::kGantryJoints; ++i)
	{
		EXPECT_GT(fraction[i], 0.5) << "axis " << i;
		EXPECT_LT(fraction[i], 0.999) << "axis " << i;	// it lags
		EXPECT_NEAR(fraction[i], expected_fraction, 0.02) << "axis " << i;
	}
	for (int k = 0; k < 10; ++k) gantry.step(qdot, kDt);
	EXPECT_LE((gantry.jointVelocities() - qdot).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Stepping, DynamicServoRefusesMoreSubstepsThanAnInt)
{
	// frame / substep past INT_MAX: the conversion would be undefined (it
	// ran as one substep); the schema keeps files below it, code gets an
	// error.
	GantryOptions o = optionsWith(JointLimitPolicy::Stop, ServoModel::Dynamic);
	o.dynamic_substep_s = 1e-300;
	Gantry gantry(o);
	const Vector6d q = gantry.jointPositions();
	EXPECT_THROW(gantry.step(Vector6d::Constant(0.01), kDt), std::invalid_argument);
	EXPECT_EQ(gantry.jointPositions(), q);
}

TEST(Stepping, DynamicServoSaturatedDriveIsSlower)
{
	// With a tiny force limit on q1 the carriage accelerates at most
	// F / (moving mass): the velocity after one frame is bounded by that.
	GantryOptions o = optionsWith(JointLimitPolicy::Stop, ServoModel::Dynamic);
	o.dynamic_effort_max[0] = 10.0;
	Gantry gantry(o);
	gantry.setJointPositions(Vector6d::Zero());
	Vector6d qdot = Vector6d::Zero();
	qdot[0] = 0.2;
	gantry.step(qdot, kDt);
	const double moving_mass = o.dynamic_masses_kg.sum();
	EXPECT_NEAR(gantry.jointVelocities()[0], 10.0 / moving_mass * kDt, 1e-6);
}

TEST(Stepping, DynamicServoReportsTheHit)
{
	GantryOptions o = optionsWith(JointLimitPolicy::Stop, ServoModel::Dynamic);
	Gantry gantry(o);
	Vector6d q = Vector6d::Zero();
	q[1] = o.limits.q_max[1] - 0.005;
	gantry.setJointPositions(q);
	Vector6d qdot = Vector6d::Zero();
	qdot[1] = 0.2;
	robot::StepReport report;
	int steps = 0;
	while (!report.halted && steps < 50)
	{
		report = gantry.step(qdot, kDt);
		++steps;
	}
	ASSERT_TRUE(report.halted);
	EXPECT_TRUE(report.hit(1));
	EXPECT_GE(report.hit_time_s[1], 0.0);
	EXPECT_LE(report.hit_time_s[1], kDt);
	EXPECT_EQ(gantry.jointPositions()[1], o.limits.q_max[1]);
	EXPECT_EQ(gantry.jointVelocities(), Vector6d::Zero());
}
