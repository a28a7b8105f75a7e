/// servo = dynamic for the URDF arms (UrdfArm::stepDynamic behind
/// makeRobot):
/// - let go at rest with the drives' limits near zero, every arm falls as
///   KDL's rigid-body model of the same file says (M qddot = -g, from the
///   links' <inertial>s: the merged bodies, their centres of mass, inertias
///   and the gravity's direction, checked independently);
/// - unsaturated, each joint's velocity loop is the digital first-order lag
///   its drive period and bandwidth give, whatever the arm's inertia,
///   Coriolis and gravity (the computed-torque effort is the exact inverse
///   of Simbody's forward dynamics);
/// - the hard stops hold under the dynamics, with both policies.

#include <tfservo/robot/Robot.h>
#include <tfservo/robot/UrdfArm.h>
#include <tfservo/test/kdl_model.h>
#include <tfservo/test/random_joints.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

using namespace tfservo;
using robot::JointLimitPolicy;
using robot::ServoModel;

namespace
{
const std::string kRobots = TFSERVO_SOURCE_DIR "/share/tfservo/robots/";
const std::vector<std::string> kArms = {"viper850", "ur5e", "panda", "iiwa14"};

robot::RobotOptions dynamicArm(const std::string& arm)
{
	robot::RobotOptions o;
	o.model = robot::RobotModel::Urdf;
	o.adoptChain(std::make_shared<const robot::UrdfChain>(
		robot::loadUrdfChain(kRobots + arm + ".urdf", "base_link", "camera_link")));
	o.servo = ServoModel::Dynamic;
	return o;
}

/// Inside the limits by a tenth of each range: a step of the tests never
/// reaches a stop from there.
JointVectorX interiorJoints(const JointLimitsX& limits, std::mt19937& rng)
{
	const JointVectorX margin = 0.1 * limits.range();
	return test::randomWithin(JointVectorX(limits.q_min + margin), JointVectorX(limits.q_max - margin), rng);
}
}  // namespace

TEST(ArmDynamics, LetGoAtRestEveryArmFallsAsKdlsRigidBodyModel)
{
	constexpr double dt = 1e-3;
	for (const std::string& arm : kArms)
	{
		SCOPED_TRACE(arm);
		robot::RobotOptions o = dynamicArm(arm);
		// The drives can give next to nothing: the arm is let go.
		o.dynamic_effort_max.setConstant(1e-12);
		o.dynamic_substep_s = dt;
		const auto robot = robot::makeRobot(o);
		test::KdlModel kdl(kRobots + arm + ".urdf", "base_link", "camera_link", o.cameraMount());
		std::mt19937 rng(11);
		double worst = 0;
		for (int trial = 0; trial < 100; ++trial)
		{
			const JointVectorX q0 = interiorJoints(o.limits, rng);
			robot->setJointPositions(q0);
			robot->step(JointVectorX::Zero(q0.size()), dt);
			// From rest, q(t) = q0 + a t^2 / 2 + O(t^4) (the jerk is zero at
			// zero speed): the measured a is KDL's to O(t^2).
			const Eigen::VectorXd measured = 2 * (robot->jointPositions() - q0) / (dt * dt);
			const Eigen::VectorXd expected = kdl.freeFallAcceleration(q0, o.dynamic_gravity_mps2);
			ASSERT_GT(expected.norm(), 1.0) << "gravity must move the arm";
			const double error = (measured - expected).norm() / expected.norm();
			EXPECT_LT(error, 1e-4) << "q0 = " << q0.transpose() << "\nmeasured " << measured.transpose()
								   << "\nKDL      " << expected.transpose();
			worst = std::max(worst, error);
		}
		std::printf("%s free fall vs KDL: max relative error %.2g\n", arm.c_str(), worst);
	}
}

TEST(ArmDynamics, GravityAlongTheKeyIsTheGravityTheArmFeels)
{
	// The Panda hung from the ceiling (gravity along +z of its base): it falls
	// as KDL says with that gravity, the opposite way of the floor's.
	robot::RobotOptions o = dynamicArm("panda");
	o.dynamic_effort_max.setConstant(1e-12);
	o.dynamic_gravity_mps2 = {0, 0, 9.81};
	const auto robot = robot::makeRobot(o);
	test::KdlModel kdl(kRobots + "panda.urdf", "base_link", "camera_link", o.cameraMount());
	JointVectorX q0(7);
	q0 << 0.3, -0.8, 0.2, -2.0, 0.4, 1.6, 0.7;
	robot->setJointPositions(q0);
	constexpr double dt = 1e-3;
	robot->step(JointVectorX::Zero(7), dt);
	const Eigen::VectorXd measured = 2 * (robot->jointPositions() - q0) / (dt * dt);
	const Eigen::VectorXd ceiling = kdl.freeFallAcceleration(q0, o.dynamic_gravity_mps2);
	EXPECT_LT((measured - ceiling).norm(), 1e-4 * ceiling.norm());
	const Eigen::VectorXd floor = kdl.freeFallAcceleration(q0, robot::kArmGravity_mps2);
	EXPECT_LT((measured + floor).norm(), 1e-4 * floor.norm());
}

TEST(ArmDynamics, EachJointLagsAsTheDigitalFirstOrderLoopOfItsDrive)
{
	// The drive asks for qddot = 2 pi f (qdot_cmd - qdot), held over each
	// drive period h: from rest, after k periods the rate is c (1 - r^k),
	// r = 1 - 2 pi f h, joint by joint, whatever the arm's inertia, Coriolis
	// and gravity, as long as the efforts are within their limits; the
	// travel is the sum of the periods' mean rates.
	constexpr double frame = 0.04;
	for (const std::string& arm : kArms)
	{
		SCOPED_TRACE(arm);
		robot::RobotOptions o = dynamicArm(arm);
		// The hold departs from the exact lag as the arm's M(q) and gravity
		// change within a period: O(h), up to 1 % of the command at 1 ms for
		// the Panda's light wrist, 0.1 % at 0.1 ms.
		o.dynamic_substep_s = 1e-4;
		robot::UrdfArm model(*o.chain, o.cameraMount(), o.dynamic_gravity_mps2);
		const int periods = static_cast<int>(std::lround(frame / o.dynamic_substep_s));
		std::mt19937 rng(5);
		double worst_rate = 0, worst_travel = 0;
		for (int trial = 0; trial < 20; ++trial)
		{
			const JointVectorX q0 = interiorJoints(o.limits, rng);
			const JointVectorX c = 0.1 * test::randomWithin(JointVectorX(-o.dq_max), JointVectorX(o.dq_max), rng);
			model.placeAtRest(q0);
			robot::HardStops stops;
			robot::StepReportX report;
			model.stepDynamic(o.drives(), o.limits, JointLimitPolicy::Stop, stops, c, frame, report);
			ASSERT_FALSE(report.anyHit());
			JointVectorX rate(o.joints()), travel(o.joints());
			for (int i = 0; i < o.joints(); ++i)
			{
				const double r = 1 - 2 * M_PI * o.dynamic_bandwidth_hz[i] * o.dynamic_substep_s;
				rate[i] = c[i] * (1 - std::pow(r, periods));
				double t = 0;
				for (int k = 0; k < periods; ++k) t += (1 - 0.5 * (std::pow(r, k) + std::pow(r, k + 1)));
				travel[i] = c[i] * o.dynamic_substep_s * t;
			}
			const double scale = c.cwiseAbs().maxCoeff();
			const double rate_error = (model.drivenVelocities() - rate).cwiseAbs().maxCoeff() / scale;
			const double travel_error = (model.drivenPositions() - q0 - travel).cwiseAbs().maxCoeff() / (scale * frame);
			EXPECT_LT(rate_error, 2e-3) << "measured " << model.drivenVelocities().transpose() << "\nexpected "
										<< rate.transpose();
			EXPECT_LT(travel_error, 2e-3);
			worst_rate = std::max(worst_rate, rate_error);
			worst_travel = std::max(worst_travel, travel_error);
			// It lags: a fraction of the command, well short of all of it.
			EXPECT_LT(model.drivenVelocities().norm(), 0.95 * c.norm());
		}
		std::printf(
			"%s velocity loop vs the digital lag: max error %.2g of the command (rate), %.2g (travel)\n", arm.c_str(),
			worst_rate, worst_travel);
	}
}

TEST(ArmDynamics, HardStopsHoldUnderTheDynamics)
{
	// Long pushes in random directions at the speed limits reach the stops;
	// no frame ever leaves the limits. With stop the arm halts on the first
	// stop it meets, that joint exactly on it. With clamp a joint is held
	// there while pushed into it, but the drive may not hold it against the
	// others' reactions: it may leave the stop, never pass it.
	for (const auto policy : {JointLimitPolicy::Stop, JointLimitPolicy::Clamp})
	{
		SCOPED_TRACE(robot::toString(policy));
		robot::RobotOptions o = dynamicArm("panda");
		o.on_joint_limit = policy;
		const auto robot = robot::makeRobot(o);
		std::mt19937 rng(3);
		int hits = 0;
		JointVectorX command;
		for (int k = 0; k < 200; ++k)
		{
			if (k % 25 == 0) command = test::randomWithin(JointVectorX(-o.dq_max), JointVectorX(o.dq_max), rng);
			const robot::StepReportX report = robot->step(command, 0.04);
			const JointVectorX& q = robot->jointPositions();
			ASSERT_TRUE(o.limits.contains(q)) << "frame " << k << ": q = " << q.transpose();
			if (!report.anyHit()) continue;
			++hits;
			if (policy == JointLimitPolicy::Stop)
			{
				for (int i = 0; i < o.joints(); ++i)
				{
					if (!report.hit(i)) continue;
					EXPECT_TRUE(q[i] == o.limits.q_min[i] || q[i] == o.limits.q_max[i]) << "joint " << i;
				}
				EXPECT_TRUE(robot->halted());
				const JointVectorX q_halted = q;
				robot->step(command, 0.04);
				EXPECT_EQ(robot->jointPositions(), q_halted);
				robot->setJointPositions(interiorJoints(o.limits, rng));
			}
			else
				EXPECT_FALSE(robot->halted());
		}
		EXPECT_GE(hits, 3) << "the test must actually reach the stops";
	}
}

TEST(ArmDynamics, ArmWithoutInertialsOrDriveLimitsIsRefused)
{
	robot::RobotOptions o;
	o.model = robot::RobotModel::Urdf;
	o.adoptChain(std::make_shared<const robot::UrdfChain>(
		robot::loadUrdfChain(TFSERVO_SOURCE_DIR "/tests/data/urdf/mixed7.urdf", "base_link", "camera_link")));
	EXPECT_NE(robot::missingInertial(*o.chain).find("<link name=\"upper_arm\">"), std::string::npos)
		<< robot::missingInertial(*o.chain);
	o.limits.q_min[4] = -M_PI;	// the continuous joint
	o.limits.q_max[4] = M_PI;
	EXPECT_NO_THROW(robot::makeRobot(o));  // ideal: kinematics only
	o.servo = ServoModel::Dynamic;
	EXPECT_THROW(robot::makeRobot(o), std::invalid_argument);

	robot::RobotOptions panda = dynamicArm("panda");
	EXPECT_EQ(robot::missingInertial(*panda.chain), "");
	panda.dynamic_effort_max[2] = std::numeric_limits<double>::infinity();
	EXPECT_THROW(robot::makeRobot(panda), std::invalid_argument);
}
