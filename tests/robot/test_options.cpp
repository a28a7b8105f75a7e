/// [robot] options: defaults are the paper's Table 1 and the Afma6, a saved
/// section reloads bit for bit, and bad values are errors naming the key.

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/Loadable.h>
#include <tfservo/robot/RobotSchema.h>

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

using namespace tfservo;
using GantryOptions = config::Loadable<robot::RobotOptions>;

namespace
{
GantryOptions load(const std::string& body)
{
	mrpt::config::CConfigFileMemory ini("[robot]\n" + body);
	GantryOptions o;
	o.loadFromConfigFile(ini, "robot");
	return o;
}

/// Loads `body`, expects a ConfigError on `key` whose message contains
/// `expected_text`.
void expectError(const std::string& body, const std::string& key, const std::string& expected_text)
{
	try
	{
		load(body);
		ADD_FAILURE() << "no error for: " << body;
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.section(), "robot");
		EXPECT_EQ(e.key(), key) << e.what();
		EXPECT_NE(std::string(e.what()).find(expected_text), std::string::npos) << e.what();
	}
}
}  // namespace

TEST(RobotOptions, DefaultsAreTable1InSI)
{
	const GantryOptions o;
	EXPECT_DOUBLE_EQ(o.limits.q_max[0], 0.750);
	EXPECT_DOUBLE_EQ(o.limits.q_min[4], -5 * M_PI / 180);
	EXPECT_DOUBLE_EQ(o.q_init[3], 22 * M_PI / 180);
	EXPECT_DOUBLE_EQ(o.dq_max[5], 30 * M_PI / 180);
	EXPECT_EQ(o.on_joint_limit, robot::JointLimitPolicy::Stop);
	EXPECT_EQ(o.servo, robot::ServoModel::Ideal);
}

TEST(RobotOptions, FileValuesAreReadInPaperUnits)
{
	const GantryOptions o = load(
		"q_init = [0.741 0.634 0.170 -145 90 83] ; Table 2\n"
		"servo = dynamic\non_joint_limit = clamp\n");
	EXPECT_DOUBLE_EQ(o.q_init[0], 0.741);
	EXPECT_DOUBLE_EQ(o.q_init[4], M_PI / 2);
	EXPECT_EQ(o.servo, robot::ServoModel::Dynamic);
	EXPECT_EQ(o.on_joint_limit, robot::JointLimitPolicy::Clamp);
}

TEST(RobotOptions, SavedSectionReloadsBitForBit)
{
	GantryOptions o = load(
		"q_init = [0.1234567 -0.3 0.2 33.3333 17.77 -89.99]\n"
		"camera_mount_rxyz_deg = [164.35 89.64 -73.05]\n");
	mrpt::config::CConfigFileMemory saved;
	o.saveToConfigFile(saved, "robot");
	GantryOptions back;
	back.loadFromConfigFile(saved, "robot");
	for (int i = 0; i < robot::kGantryJoints; ++i)
	{
		EXPECT_EQ(back.q_init[i], o.q_init[i]);
		EXPECT_EQ(back.limits.q_min[i], o.limits.q_min[i]);
		EXPECT_EQ(back.limits.q_max[i], o.limits.q_max[i]);
		EXPECT_EQ(back.dq_max[i], o.dq_max[i]);
	}
	EXPECT_EQ(back.camera_mount_rxyz_rad, o.camera_mount_rxyz_rad);
	EXPECT_EQ(back.gantry().geometry().eMc.matrix(), o.gantry().geometry().eMc.matrix());
}

TEST(RobotOptions, BadValuesNameTheKeyAndTheExpectation)
{
	expectError("q_min = [-0.74 -0.75 -0.496 -171 -5]\n", "q_min", "6 numbers");
	expectError("q_max = [0.75 0.64 0.5 162 141 90 1]\n", "q_max", "6 numbers");
	expectError("q_init = [0.74 -0.241 oops 22 3 -45]\n", "q_init", "6 numbers");
	expectError("q_min = [0.8 -0.75 -0.496 -171 -5 -90]\n", "q_max", "q_max > q_min");
	expectError("q_init = [0.760 -0.241 -0.495 22 3 -45]\n", "q_init", "axis 1 = 760 mm outside [-740 mm, 750 mm]");
	expectError("servo = fast\n", "servo", "ideal | dynamic");
	expectError("on_joint_limit = bounce\n", "on_joint_limit", "stop | clamp");
	expectError("dq_max = [0.3 0.3 0 30 30 30]\n", "dq_max", "positive");
	expectError("coupling_56 = abc\n", "coupling_56", "a number in (-1, 1)");
	expectError("q_inti = [0 0 0 0 0 0]\n", "q_inti", "did you mean 'q_init'");
	// Ranges that keep the dynamic servo's arithmetic defined: the substeps
	// of a frame an int (before: 1e-300 ran as one substep per frame), and
	// Simbody's inertias finite (before: its exception, in the run).
	expectError("dynamic_substep_s = 1e-300\n", "dynamic_substep_s", "expected a number in [1e-06, 0.1]");
	expectError(
		"dynamic_gravity_mps2 = [0 0 1e308]\n", "dynamic_gravity_mps2", "3 numbers in [-1000, 1000] (m/s^2, 100 g)");
	expectError("dynamic_body_radius_m = 1e-300\n", "dynamic_body_radius_m", "a number in [0.001, 10]");
	expectError("wrist_offset_m = 1e300\n", "wrist_offset_m", "a number in [-10, 10]");
}

TEST(RobotOptions, ErrorNamesTheFile)
{
	mrpt::config::CConfigFileMemory ini("[robot]\nservo = x\n");
	GantryOptions o;
	try
	{
		o.loadFromConfigFile(ini, "robot");
		FAIL();
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(std::string(e.what()), "<memory>: [robot] servo = 'x': expected one of ideal | dynamic");
	}
}
