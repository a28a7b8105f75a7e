/// The joint-space keys of [controller] (sns_ddq_max,
/// moveit_joint_limit_margins) are obeyed on every robot, one number per
/// joint in that joint's unit:
/// - SNS's acceleration bound: from rest every frame's command changes by at
///   most ddq_max T per joint (the bound's definition), where the default
///   bound lets the first command go far beyond it;
/// - MoveIt's margins: margins of the whole range halt every joint at the
///   first frame (a moving joint always heads into one), margins of 0 halt
///   none;
/// - the values are read in each joint's unit (deg/s^2, m/s^2), their count
///   is the robot's, and a campaign's variant that changes the robot reads
///   them in the new robot's joints.

#include <tfservo/config/ConfigError.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>
#include <mrpt/system/COutputLogger.h>

#include <string>
#include <vector>

using namespace tfservo;
using experiment::ExperimentConfig;

namespace
{
std::string armIni(const std::string& arm)
{
	return std::string(TFSERVO_SOURCE_DIR) + "/ini/robot/" + arm + "_point.ini";
}

/// The commanded rates of the first `frames` frames of a run of `c`.
std::vector<JointVectorX> commands(const ExperimentConfig& c, int frames)
{
	mrpt::system::COutputLogger log("test");
	log.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	experiment::ExperimentSession session(c, "", nullptr, log);
	std::vector<JointVectorX> qdot;
	for (int k = 0; k < frames && session.step(); ++k) qdot.push_back(session.lastFrame().frame.qdot);
	return qdot;
}

/// The file's text for a joint vector of `n` copies of `v`.
std::string repeated(double v, int n)
{
	std::string t = "[";
	for (int i = 0; i < n; ++i) t += (i ? " " : "") + config::formatDouble(v);
	return t + "]";
}

struct Robot
{
	std::string name, ini;
	/// A bound per joint in the file's units (m/s^2 or deg/s^2).
	std::string ddq_max;
};

const std::vector<Robot> kRobots = {
	{"afma6", tfservo::test::paperIni("table1_thresholds"), "[0.001 0.002 0.003 0.1 0.2 0.3]"},
	{"ur5e", armIni("ur5e"), "[0.1 0.2 0.3 0.4 0.5 0.6]"},
	{"panda", armIni("panda"), "[0.1 0.2 0.3 0.4 0.5 0.6 0.7]"},
};
}  // namespace

TEST(JointKeys, SnsAccelerationBoundHoldsOnEveryRobot)
{
	for (const Robot& r : kRobots)
	{
		SCOPED_TRACE(r.name);
		const std::vector<std::string> sns = {"features.source=projection", "controller.limits=sns"};
		std::vector<std::string> bounded = sns;
		bounded.push_back("controller.sns_ddq_max=" + r.ddq_max);
		const ExperimentConfig c = ExperimentConfig::load(r.ini, bounded);
		const JointVectorX& a = c.controller.sns.ddq_max;
		const double T = c.experiment.frame_period_s;
		const auto q = commands(c, 10);
		ASSERT_EQ(q.size(), 10u);
		JointVectorX previous = JointVectorX::Zero(c.robot.joints());
		for (std::size_t k = 0; k < q.size(); ++k)
		{
			for (int i = 0; i < c.robot.joints(); ++i)
				EXPECT_LE(std::abs(q[k][i] - previous[i]), a[i] * T * (1 + 1e-12)) << "frame " << k << " joint " << i;
			previous = q[k];
		}
		// The default bound is the one a user's value replaces: the first
		// command under it is beyond the user's.
		const auto free = commands(ExperimentConfig::load(r.ini, sns), 1);
		ASSERT_EQ(free.size(), 1u);
		EXPECT_GT((free[0].cwiseAbs() - a * T).maxCoeff(), 0.0);
	}
}

TEST(JointKeys, MoveitMarginsHaltAtTheFirstFrameOnEveryRobot)
{
	for (const Robot& r : kRobots)
	{
		SCOPED_TRACE(r.name);
		const ExperimentConfig base = ExperimentConfig::load(r.ini);
		const int n = base.robot.joints();
		std::string whole_range = "[";
		for (int i = 0; i < n; ++i)
		{
			const double range = base.robot.units.isPrismatic(i) ? base.robot.limits.range()[i]
																 : degreesFromRadians(base.robot.limits.range()[i]);
			whole_range += (i ? " " : "") + config::formatDouble(range);
		}
		whole_range += "]";
		const std::vector<std::string> moveit = {"features.source=projection", "controller.limits=moveit_servo"};
		auto with = [&](const std::string& margins) {
			std::vector<std::string> o = moveit;
			o.push_back("controller.moveit_joint_limit_margins=" + margins);
			return ExperimentConfig::load(r.ini, o);
		};
		const auto halted = commands(with(whole_range), 1);
		const auto free = commands(with(repeated(0, n)), 1);
		ASSERT_EQ(halted.size(), 1u);
		ASSERT_EQ(free.size(), 1u);
		EXPECT_EQ(halted[0], JointVectorX::Zero(n));
		EXPECT_GT(free[0].cwiseAbs().maxCoeff(), 0.0);
	}
}

TEST(JointKeys, ValuesAreOnePerJointInItsUnit)
{
	const ExperimentConfig gantry =
		ExperimentConfig::load(kRobots[0].ini, {"controller.sns_ddq_max=" + kRobots[0].ddq_max});
	const JointVectorX& g = gantry.controller.sns.ddq_max;
	ASSERT_EQ(g.size(), 6);
	EXPECT_EQ(g[2], 0.003);	 // m/s^2
	EXPECT_EQ(g[5], radiansFromDegrees(0.3));  // deg/s^2 in the file
	const ExperimentConfig panda = ExperimentConfig::load(armIni("panda"));
	ASSERT_EQ(panda.controller.sns.ddq_max.size(), 7);
	EXPECT_EQ(panda.controller.sns.ddq_max, JointVectorX::Constant(7, M_PI));
	EXPECT_EQ(panda.controller.moveit_joint_limit_margins, JointVectorX::Constant(7, 0.1));

	auto message = [](const std::string& ini, const std::string& set) -> std::string {
		try
		{
			ExperimentConfig::load(ini, {set});
		}
		catch (const config::ConfigError& e)
		{
			return e.what();
		}
		return "accepted";
	};
	EXPECT_NE(
		message(kRobots[0].ini, "controller.sns_ddq_max=" + kRobots[2].ddq_max)
			.find("[controller] sns_ddq_max = '[0.1 0.2 0.3 0.4 0.5 0.6 0.7]': expected 6 positive numbers (m/s^2 "
				  "m/s^2 m/s^2 deg/s^2 deg/s^2 deg/s^2)"),
		std::string::npos);
	EXPECT_NE(
		message(armIni("panda"), "controller.moveit_joint_limit_margins=[0.1 0.1 0.1 0.1 0.1 0.1]")
			.find("expected 7 non-negative numbers (deg deg deg deg deg deg deg)"),
		std::string::npos);
}

TEST(JointKeys, AVariantOfAnotherRobotReadsThemInItsJoints)
{
	// A campaign's variant re-reads only the sections its overrides name;
	// [controller]'s joint keys follow [robot].
	const std::vector<std::string> to_ur5e = {"robot.urdf_file=ur5e.urdf", "robot.q_init=[0 -90 90 -90 -90 0]"};
	const experiment::ExperimentVariants variants(armIni("panda"), {});
	const ExperimentConfig v = variants.variant(to_ur5e);
	const ExperimentConfig whole = ExperimentConfig::load(armIni("panda"), to_ur5e);
	ASSERT_EQ(whole.robot.joints(), 6);
	ASSERT_EQ(v.controller.sns.ddq_max.size(), 6);
	EXPECT_EQ(v.controller.sns.ddq_max, whole.controller.sns.ddq_max);
	EXPECT_EQ(v.controller.moveit_joint_limit_margins, whole.controller.moveit_joint_limit_margins);
	EXPECT_EQ(variants.effectiveIni(v, to_ur5e), whole.effectiveIni());
}
