/// What the modules above robot ask of a robot's kind (RobotOptions'
/// questions, so that none of them tests `model`), each answer against an
/// independent reference: the paper's Table 1 and its printed positions, the
/// robot's own Simbody model, the URDF files.

#include <tfservo/config/Loadable.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/robot/RobotSchema.h>
#include <tfservo/test/random_joints.h>

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

using namespace tfservo;

namespace
{
robot::RobotOptions load(const std::string& body)
{
	mrpt::config::CConfigFileMemory ini("[robot]\n" + body);
	config::Loadable<robot::RobotOptions> o;
	o.loadFromConfigFile(ini, "robot");
	return o;
}

robot::RobotOptions arm(const std::string& file) { return load("model = urdf\nurdf_file = " + file + "\n"); }

/// The test arm with a rail (prismatic q1) and a continuous wrist_roll (q5),
/// given limits as a run must.
robot::RobotOptions mixed7()
{
	return load("model = urdf\nurdf_file = " TFSERVO_SOURCE_DIR
				"/tests/data/urdf/mixed7.urdf\n"
				"q_min = [-0.4 -143 -114 -160 -180 -114 -171]\nq_max = [0.6 143 85 160 180 114 171]\n");
}

double deg(double d) { return d * M_PI / 180; }

/// The model's det J at q.
double modelDeterminant(robot::Robot& r, const JointVectorX& q)
{
	r.setJointPositions(q);
	return r.kinematics(SingularityMeasure::Det, false).det_J;
}
}  // namespace

TEST(RobotQuestions, TheGantryIsThePapersRobotAndAnArmIsItsFile)
{
	const robot::RobotOptions gantry;
	EXPECT_EQ(gantry.description(), "Afma6 gantry");
	EXPECT_FALSE(gantry.fromUrdf());
	EXPECT_FALSE(gantry.recordedName());

	const robot::RobotOptions ur5e = arm("ur5e.urdf");
	EXPECT_TRUE(ur5e.fromUrdf());
	// As the INI names it, not where it was found.
	EXPECT_EQ(ur5e.recordedName(), std::optional<std::string>("ur5e.urdf"));
	EXPECT_TRUE(std::filesystem::equivalent(ur5e.urdf_path, TFSERVO_SOURCE_DIR "/share/tfservo/robots/ur5e.urdf"));
	EXPECT_EQ(ur5e.description(), ur5e.urdf_path + ", base_link -> camera_link, 6 joints");
	const robot::RobotOptions panda = arm("panda.urdf");
	EXPECT_EQ(panda.description(), panda.urdf_path + ", base_link -> camera_link, 7 joints");
}

TEST(RobotQuestions, DisplayTextIsThePapersForTheGantryAndJointByJointOtherwise)
{
	// docs/paper.md's final position of the Table 1 run, printed as the paper does.
	JointVectorX q(6);
	q << 0.6012, -0.2409, -0.3962, deg(-2.2), deg(8.4), deg(-43.1);
	EXPECT_EQ(robot::RobotOptions().displayText(q), "601 -241 -396 mm, -2 8 -43 deg");
	// A run that ended before its first frame has no final position.
	EXPECT_EQ(robot::RobotOptions().displayText(JointVectorX()), "");

	JointVectorX a(6);
	a << deg(10), deg(-20.4), deg(30.6), 0, deg(179.6), deg(0.4);
	EXPECT_EQ(arm("ur5e.urdf").displayText(a), "10 deg -20 deg 31 deg 0 deg 180 deg 0 deg");
	// mixed7's first joint is a rail (prismatic): mm.
	JointVectorX m = JointVectorX::Zero(7);
	m[0] = 0.2504;
	m[1] = deg(12);
	EXPECT_EQ(mixed7().displayText(m), "250 mm 12 deg 0 deg 0 deg 0 deg 0 deg 0 deg");
}

TEST(RobotQuestions, ASquareJacobianIsTheModelsOwn)
{
	for (const auto& [options, square] :
		 {std::pair{robot::RobotOptions(), true}, std::pair{arm("ur5e.urdf"), true},
		  std::pair{arm("panda.urdf"), false}, std::pair{mixed7(), false}})
	{
		const auto r = robot::makeRobot(options);
		const auto J = r->kinematics(SingularityMeasure::Manipulability, false).J;
		EXPECT_EQ(J.rows() == J.cols(), square) << options.description();
		EXPECT_EQ(options.jacobianIsSquare(), square) << options.description();
	}
}

TEST(RobotQuestions, TheGantrysClosedFormDeterminantIsCosQ5AndTheModels)
{
	// Another geometry and mount than Table 1's: cos q5 whatever they are.
	const robot::RobotOptions o = load(
		"wrist_offset_m = 0.1\ncoupling_56 = 0.05\ncamera_mount_rxyz_deg = [10 -20 30]\ncamera_mount_t_m = [0.1 0 "
		"0.2]\n");
	const auto r = robot::makeRobot(o);
	std::mt19937 rng(7);
	for (int k = 0; k < 50; ++k)
	{
		const JointVectorX q = test::randomJoints(robot::JointLimits(o.limits), rng);
		const auto closed = o.closedFormDeterminant(q);
		ASSERT_TRUE(closed);
		EXPECT_EQ(closed->formula, "cos q5");
		EXPECT_EQ(closed->value, std::cos(q[4]));
		EXPECT_NEAR(closed->value, modelDeterminant(*r, q), 1e-9);
	}
	JointVectorX q6 = JointVectorX::Zero(6), q7 = JointVectorX::Zero(7);
	EXPECT_FALSE(arm("ur5e.urdf").closedFormDeterminant(q6));
	EXPECT_FALSE(arm("panda.urdf").closedFormDeterminant(q7));
}

TEST(RobotQuestions, TheSingularJointValueMakesTheModelSingularWhateverTheOthers)
{
	const robot::RobotOptions o;
	const auto singular = o.singularJoint();
	ASSERT_TRUE(singular);
	EXPECT_EQ(singular->joint, 4);	// q5
	EXPECT_EQ(singular->q, M_PI / 2);
	const auto r = robot::makeRobot(o);
	std::mt19937 rng(3);
	for (int k = 0; k < 50; ++k)
	{
		JointVectorX q = test::randomJoints(robot::JointLimits(o.limits), rng);
		q[singular->joint] = singular->q;
		EXPECT_NEAR(modelDeterminant(*r, q), 0, 1e-12);
		// 5 deg off it, det J = cos 85 deg.
		q[singular->joint] = singular->q - deg(5);
		EXPECT_NEAR(std::abs(modelDeterminant(*r, q)), std::sin(deg(5)), 1e-9);
	}
	EXPECT_FALSE(arm("ur5e.urdf").singularJoint());
	EXPECT_FALSE(arm("panda.urdf").singularJoint());
}

TEST(RobotQuestions, TheWorkspaceBoxIsWhereTheSlidesMoveTheCamera)
{
	const robot::RobotOptions o;
	// Table 1 of the paper (m): the slides' limits, and the activation
	// thresholds at rho = 0.1 (601 501 400 / -591 -611 -396 mm).
	const auto box = o.workspaceBox();
	ASSERT_TRUE(box);
	EXPECT_EQ(box->min(), Eigen::Vector3d(-0.740, -0.750, -0.496));
	EXPECT_EQ(box->max(), Eigen::Vector3d(0.750, 0.640, 0.500));
	const auto activation = o.workspaceBox(0.1);
	ASSERT_TRUE(activation);
	EXPECT_LT((activation->min() - Eigen::Vector3d(-0.591, -0.611, -0.396)).cwiseAbs().maxCoeff(), 1e-3);
	EXPECT_LT((activation->max() - Eigen::Vector3d(0.601, 0.501, 0.400)).cwiseAbs().maxCoeff(), 1e-3);
	// The file's limits, not Table 1's.
	const auto moved = load("q_min = [-0.5 -0.4 -0.498 -171 -5 -90]\n").workspaceBox();
	ASSERT_TRUE(moved);
	EXPECT_EQ(moved->min(), Eigen::Vector3d(-0.5, -0.4, -0.498));

	// A box of the base frame: q1..q3 move the camera along its x, y, z.
	const auto r = robot::makeRobot(o);
	std::mt19937 rng(11);
	for (int k = 0; k < 20; ++k)
	{
		JointVectorX q = test::randomJoints(robot::JointLimits(o.limits), rng);
		q.head<3>() = box->min();
		r->setJointPositions(q);
		const Eigen::Isometry3d at_min = r->kinematics(SingularityMeasure::Det, false).fMc;
		q.head<3>() = box->max();
		r->setJointPositions(q);
		const Eigen::Isometry3d at_max = r->kinematics(SingularityMeasure::Det, false).fMc;
		EXPECT_LT((at_max.translation() - at_min.translation() - box->sizes()).cwiseAbs().maxCoeff(), 1e-12);
		EXPECT_LT((at_max.linear() - at_min.linear()).cwiseAbs().maxCoeff(), 1e-12);
	}
	EXPECT_FALSE(arm("ur5e.urdf").workspaceBox());
	EXPECT_FALSE(arm("panda.urdf").workspaceBox(0.1));
}
