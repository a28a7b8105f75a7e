/// The starts of [random.NAME] (RandomStarts.h): uniform ones are the draws
/// of every earlier tfservo, near_limits ones put joints where the task
/// drives them into a limit, near_singularity ones sit by the singular set
/// (q5 = 90 deg on the gantry, the measure's low quantile on an arm), a
/// drawn target is seen whole anywhere in the image, and keys that do not
/// fit the base are refused naming them.

#include <tfservo/campaign/CampaignPlan.h>
#include <tfservo/campaign/RandomStarts.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/test/scratch.h>
#include <tfservo/vision/projection.h>

#include <gtest/gtest.h>

#include <random>

using namespace tfservo;
using campaign::StartKind;
using campaign::StartOptions;

namespace
{
experiment::ExperimentConfig base(const std::string& ini)
{
	return experiment::ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/" + ini, {"features.source=projection", "output.rawlog=false"});
}

std::vector<campaign::Start> draw(const StartOptions& o, const experiment::ExperimentConfig& c)
{
	return campaign::drawStarts(o, c, "test.ini", "random.test");
}

StartOptions options(StartKind kind, int count)
{
	StartOptions o;
	o.kind = kind;
	o.count = count;
	return o;
}

/// The joints whose distance to a limit is at most `fraction` of the range.
std::vector<int> jointsWithin(const JointLimitsX& lim, const JointVectorX& q, double fraction)
{
	std::vector<int> near;
	for (Eigen::Index a = 0; a < q.size(); ++a)
		if (std::min(q[a] - lim.q_min[a], lim.q_max[a] - q[a]) <= fraction * lim.range()[a])
			near.push_back(static_cast<int>(a));
	return near;
}

/// Where `frames` frames without avoidance take the robot from `start`.
JointVectorX qAfter(experiment::ExperimentConfig c, const campaign::Start& start, int frames)
{
	c.robot.q_init = start.q;
	if (start.target_pose) c.target.pose = *start.target_pose;
	c.controller.secondary.joint = control::JointCost::None;
	mrpt::system::COutputLogger log;
	experiment::ExperimentSession session(c, "", nullptr, log);
	for (int k = 0; k <= frames; ++k) session.step();
	return session.lastFrame().frame.q;
}

void expectRefused(const StartOptions& o, const experiment::ExperimentConfig& c, const char* key, const char* says)
{
	try
	{
		draw(o, c);
		ADD_FAILURE() << key << ": accepted";
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.file(), "test.ini");
		EXPECT_EQ(e.section(), "random.test");
		EXPECT_EQ(e.key(), key);
		EXPECT_NE(e.expected().find(says), std::string::npos) << e.what();
	}
}
}  // namespace

TEST(RandomStarts, UniformStartsAreTheDrawsOfEarlierVersions)
{
	// The draw tfservo has always made: mt19937(seed), joint by joint,
	// uniform in [q_min + m range, q_max - m range].
	const auto c = base("paper-guessed/table1_thresholds.ini");
	StartOptions o = options(StartKind::Uniform, 50);
	o.seed = 7;
	o.margin = 0.1;
	std::mt19937 rng(7);
	const JointLimitsX& lim = c.robot.limits;
	for (const auto& s : draw(o, c))
	{
		ASSERT_FALSE(s.target_pose);
		for (int a = 0; a < 6; ++a)
			EXPECT_EQ(
				s.q[a], std::uniform_real_distribution<double>(
							lim.q_min[a] + 0.1 * lim.range()[a], lim.q_max[a] - 0.1 * lim.range()[a])(rng));
	}
}

TEST(RandomStarts, NearLimitsJointsStartWhereTheTaskDrivesThemIntoALimit)
{
	const auto c = base("paper-guessed/table1_thresholds.ini");
	StartOptions o = options(StartKind::NearLimits, 40);
	o.target_in_view_margin_px = 40;
	const double rho = c.controller.secondary.rho;
	const JointLimitsX& lim = c.robot.limits;
	for (const auto& s : draw(o, c))
	{
		ASSERT_TRUE(lim.contains(s.q));
		const auto near = jointsWithin(lim, s.q, rho);
		ASSERT_GE(near.size(), 2u);
		// Without avoidance, two frames on, at least two of them are nearer
		// their limit than at the start.
		const JointVectorX q2 = qAfter(c, s, 2);
		int closing = 0;
		for (const int a : near)
		{
			const bool low = s.q[a] - lim.q_min[a] < lim.q_max[a] - s.q[a];
			closing += low ? q2[a] < s.q[a] : q2[a] > s.q[a];
		}
		EXPECT_GE(closing, 2);
	}
	o.near_limits_joints = 4;
	for (const auto& s : draw(o, c)) EXPECT_GE(jointsWithin(lim, s.q, rho).size(), 4u);
}

TEST(RandomStarts, NearLimitsStartsFailMoreOftenWithoutAvoidance)
{
	// The point of near_limits (the paper's starts are near 3 or 4 limits):
	// without avoidance far more runs end at a hard stop than from uniform
	// starts (docs/strategies.md: 99 % of uniform starts solved).
	auto c = base("paper-guessed/table1_thresholds.ini");
	c.controller.secondary.joint = control::JointCost::None;
	auto solved = [&](StartKind kind) {
		StartOptions o = options(kind, 100);
		o.target_in_view_margin_px = 40;
		int n = 0;
		for (const auto& s : draw(o, c))
		{
			auto run = c;
			run.robot.q_init = s.q;
			run.target.pose = *s.target_pose;
			mrpt::system::COutputLogger log;
			n += experiment::Experiment(run).run("", nullptr, log).status == RunStatus::Converged;
		}
		return n;
	};
	const int uniform = solved(StartKind::Uniform), near = solved(StartKind::NearLimits);
	EXPECT_GE(uniform, 90);
	EXPECT_LE(near, 70);
}

TEST(RandomStarts, NearSingularityOnTheGantryIsTheBandAroundQ5At90Degrees)
{
	const auto c = base("paper-guessed/table1_thresholds.ini");
	StartOptions o = options(StartKind::NearSingularity, 200);
	o.singularity_band = radiansFromDegrees(3);
	const JointLimitsX& lim = c.robot.limits;
	auto robot = robot::makeRobot(c.robot);
	std::vector<double> near_det, uniform_det;
	for (const auto& s : draw(o, c))
	{
		EXPECT_LE(std::abs(s.q[4] - M_PI / 2), radiansFromDegrees(3));
		for (int a = 0; a < 6; ++a)
			if (a != 4)
			{
				EXPECT_GE(lim.margin(s.q)[a], 0.05 - 1e-12) << a;
			}
		robot->setJointPositions(s.q);
		near_det.push_back(std::abs(robot->kinematics(SingularityMeasure::Det, false).det_J));
	}
	for (const auto& s : draw(options(StartKind::Uniform, 200), c))
	{
		robot->setJointPositions(s.q);
		uniform_det.push_back(std::abs(robot->kinematics(SingularityMeasure::Det, false).det_J));
	}
	// det J of the Afma6 is proportional to cos q5: 3 deg from 90 deg it is
	// at most sin(3 deg) = 5 % of its largest value.
	const double largest = *std::max_element(uniform_det.begin(), uniform_det.end());
	EXPECT_LE(*std::max_element(near_det.begin(), near_det.end()), 0.0524 * largest);
}

TEST(RandomStarts, NearSingularityByQuantileKeepsTheLowestMeasures)
{
	// The Panda: its manipulability at the starts is at most the 5 %
	// quantile over uniform starts, estimated here from a stream of our own:
	// about 5 % of those are below the starts' largest measure.
	const auto c = base("robot/panda_point.ini");
	const auto starts = draw(options(StartKind::NearSingularity, 100), c);
	auto robot = robot::makeRobot(c.robot);
	auto measure = [&](const JointVectorX& q) {
		robot->setJointPositions(q);
		return robot->kinematics(SingularityMeasure::Manipulability, false).singularity;
	};
	double largest = 0;
	for (const auto& s : starts) largest = std::max(largest, measure(s.q));
	StartOptions other = options(StartKind::Uniform, 4000);
	other.seed = 99;
	int below = 0;
	for (const auto& s : draw(other, c)) below += measure(s.q) <= largest;
	// Binomial(4000, 0.05): sd 14, the threshold itself estimated from 10^4.
	EXPECT_NEAR(below, 200, 60);
}

TEST(RandomStarts, TheTargetIsSeenWholeAnywhereInTheImage)
{
	for (const char* ini : {"paper-guessed/table1_thresholds.ini", "strategies/corners_classic_thresholds.ini"})
	{
		const auto c = base(ini);
		StartOptions o = options(StartKind::Uniform, 1000);
		o.target_in_view_margin_px = 40;
		const vision::Intrinsics& K = c.camera.intrinsics;
		double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
		for (const auto& s : draw(o, c))
		{
			ASSERT_TRUE(s.target_pose);
			EXPECT_EQ(s.target_pose->tail<4>(), c.target.pose.tail<4>());  // depth and orientation kept
			const auto m = vision::projectPoint(vision::poseFromXyzYpr(*s.target_pose), c.target.size_m, K);
			ASSERT_TRUE(m.found);
			for (const auto& corner : m.corners)
			{
				const Eigen::Vector2d px = K.pixel(corner);
				EXPECT_GE(std::min(px.x() + 0.5, K.width - 0.5 - px.x()), 40 - 1e-9);
				EXPECT_GE(std::min(px.y() + 0.5, K.height - 0.5 - px.y()), 40 - 1e-9);
			}
			const Eigen::Vector2d centre = K.pixel(m.s.head<2>());
			u_lo = std::min(u_lo, centre.x()), u_hi = std::max(u_hi, centre.x());
			v_lo = std::min(v_lo, centre.y()), v_hi = std::max(v_hi, centre.y());
		}
		// Spread over the image, not on the optical axis: 1000 uniform draws
		// come within 5 % of each end of the range the centre may take (the
		// margin and half the tag, fronto-parallel, from the edges).
		const double half_tag = c.target.size_m / 2 * K.fx / c.target.pose[2];
		const double u_min = 39.5 + half_tag, u_max = K.width - 40.5 - half_tag;
		const double v_min = 39.5 + half_tag, v_max = K.height - 40.5 - half_tag;
		EXPECT_LT(u_lo, u_min + 0.05 * (u_max - u_min)) << ini;
		EXPECT_GT(u_hi, u_max - 0.05 * (u_max - u_min)) << ini;
		EXPECT_LT(v_lo, v_min + 0.05 * (v_max - v_min)) << ini;
		EXPECT_GT(v_hi, v_max - 0.05 * (v_max - v_min)) << ini;
		// The target's stream is its own: q is drawn as without it.
		StartOptions no_target = o;
		no_target.target_in_view_margin_px = std::nan("");
		EXPECT_EQ(draw(no_target, c)[999].q, draw(o, c)[999].q);
	}
}

TEST(RandomStarts, KeysThatDoNotFitTheBaseAreRefusedNamingThem)
{
	const auto gantry = base("paper-guessed/table1_thresholds.ini");
	StartOptions o = options(StartKind::NearLimits, 1);
	o.near_limits_joints = 7;
	expectRefused(o, gantry, "near_limits_joints", "at most the robot's 6 joints");

	o = options(StartKind::NearSingularity, 1);
	o.singularity_band = radiansFromDegrees(5);
	expectRefused(
		o, base("robot/panda_point.ini"), "singularity_band",
		"no band with model = urdf (its singular set has no closed form): singularity_quantile");
	o.singularity_quantile = 0.1;
	expectRefused(o, gantry, "singularity_band", "either it or singularity_quantile");
	auto short_q5 = gantry;
	short_q5.robot.limits.q_max[4] = radiansFromDegrees(60);
	o.singularity_quantile = std::nan("");
	expectRefused(o, short_q5, "singularity_band", "a band around q5 = 90 deg that meets q5's limits");

	o = options(StartKind::Uniform, 1);
	o.target_in_view_margin_px = 220;  // 480 px high: no room for 2 x 220 and the 64-px tag
	expectRefused(o, gantry, "target_in_view_margin_px", "fits inside of the 640x480 image");
	o.target_in_view_margin_px = 10;
	expectRefused(o, base("paper-guessed/line_none.ini"), "target_in_view_margin_px", "point or corners");
	expectRefused(o, base("paper/table1_none.ini"), "target_in_view_margin_px", "camera_init");
}

TEST(RandomStarts, ACampaignSectionPlansThemAndPairsItsGridPoints)
{
	const auto file = test::campaignFile(
		"starts_plan", "run_outputs = summary\n[random.near]\nbase = " + std::string(TFSERVO_SOURCE_DIR) +
						   "/ini/paper-guessed/table1_thresholds.ini\n"
						   "count = 5\nstarts = near_limits\ntarget_in_view_margin_px = 40\n"
						   "set = [features.source=projection]\ncontroller.secondary = none thresholds\n"
						   "[random.near_sns]\nbase = " +
						   std::string(TFSERVO_SOURCE_DIR) +
						   "/ini/paper-guessed/table1_thresholds.ini\n"
						   "count = 5\nstarts = near_limits\ntarget_in_view_margin_px = 40\n"
						   "set = [features.source=projection]\ncontroller.limits = sns\n");
	const auto plan = campaign::CampaignPlan::load(file.string());
	ASSERT_EQ(plan.runs.size(), 15u);
	// Another section of the same keys (another method) gets the same starts.
	for (int i = 0; i < 5; ++i)
	{
		const auto& a = plan.runs[static_cast<std::size_t>(i)];
		const auto& c = plan.runs[static_cast<std::size_t>(i + 10)];
		ASSERT_TRUE(c.config) << c.config_error;
		EXPECT_EQ(c.group, "random.near_sns");
		EXPECT_EQ(a.config->robot.q_init, c.config->robot.q_init);
		EXPECT_EQ(a.config->target.pose, c.config->target.pose);
	}
	for (int i = 0; i < 5; ++i)
	{
		const auto& a = plan.runs[static_cast<std::size_t>(i)];
		const auto& b = plan.runs[static_cast<std::size_t>(i + 5)];
		ASSERT_TRUE(a.config && b.config) << a.config_error << b.config_error;
		EXPECT_EQ(a.config->robot.q_init, b.config->robot.q_init);
		EXPECT_EQ(a.config->target.pose, b.config->target.pose);
		EXPECT_NE(a.config->target.pose, base("paper-guessed/table1_thresholds.ini").target.pose);
	}
	// A bad key stops the campaign naming it.
	const auto bad = test::campaignFile(
		"starts_bad", "[random.near]\nbase = " + std::string(TFSERVO_SOURCE_DIR) +
						  "/ini/paper-guessed/table1_thresholds.ini\ncount = 5\nstarts = near_walls\n");
	try
	{
		campaign::CampaignPlan::load(bad.string());
		ADD_FAILURE() << "accepted";
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.section(), "random.near");
		EXPECT_EQ(e.key(), "starts");
		EXPECT_NE(e.expected().find("uniform | near_limits | near_singularity"), std::string::npos) << e.what();
	}
}
