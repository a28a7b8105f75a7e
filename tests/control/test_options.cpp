/// [controller] and [kalman]: the issue's key names, validation errors that
/// name the key, and a bit-exact save -> load round trip.

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/Loadable.h>
#include <tfservo/control/ControllerSchema.h>

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cstring>
#include <sstream>
#include <string>
#include <utility>

using namespace tfservo;
using namespace tfservo::control;
using ControllerSection = config::Loadable<ControllerOptions>;
using KalmanOptions = config::Loadable<KalmanParams>;

namespace
{
const char* kIssueExample = R"([controller]
lambda = 0.5
interaction = desired        ; desired | current | mean
depth_m = 2.0                ; depth Z the controller assumes for a point (paper: 2 m, true ~1 m)
depth_source = config        ; config | true
secondary = thresholds       ; none | position | velocity | thresholds
beta = 0.4
alpha = 1.0                  ; joint-velocity specification, eq. (10)
rho = 0.1                    ; activation thresholds, eq. (15), 0 < rho < 1/2
singularity_K = 0            ; eq. (22); 0 turns singularity avoidance off
singularity_epsilon = 0.1    ; eq. (21)
target_motion = none         ; none | kalman
)";

ControllerSection load(const std::string& text)
{
	mrpt::config::CConfigFileMemory mem(text);
	ControllerSection o;
	o.loadFromConfigFile(mem, "controller");
	return o;
}

/// The text a run writes back and reloads. (A CConfigFileMemory that was
/// written to keeps MRPT's padding in its key names until it is reparsed.)
std::string written(const mrpt::config::CLoadableOptions& o, const std::string& section)
{
	mrpt::config::CConfigFileMemory mem;
	o.saveToConfigFile(mem, section);
	return mem.getContent();
}

std::string badKey(const std::string& line)
{
	try
	{
		load("[controller]\n" + line + "\n");
	}
	catch (const config::ConfigError& e)
	{
		return e.key();
	}
	return "<no error>";
}
}  // namespace

TEST(ControllerOptions, ReadsTheIssueExample)
{
	const ControllerOptions p = load(kIssueExample);
	EXPECT_EQ(p.lambda, 0.5);
	EXPECT_EQ(p.interaction, InteractionMode::Desired);
	EXPECT_EQ(p.depth_m, 2.0);
	EXPECT_EQ(p.depth_source, DepthSource::Config);
	EXPECT_EQ(p.secondary.joint, JointCost::Thresholds);
	EXPECT_EQ(p.secondary.beta, 0.4);
	EXPECT_EQ(p.secondary.alpha, 1.0);
	EXPECT_EQ(p.secondary.rho, 0.1);
	EXPECT_EQ(p.secondary.singularity_K, 0.0);
	EXPECT_EQ(p.secondary.singularity_epsilon, 0.1);
	EXPECT_EQ(p.target_motion, TargetMotion::None);

	const ControllerOptions q = load(
		"[controller]\ninteraction = mean\ndepth_source = true\nsecondary = "
		"velocity\ntarget_motion = kalman\ngain = adaptive\n");
	EXPECT_EQ(q.interaction, InteractionMode::Mean);
	EXPECT_EQ(q.depth_source, DepthSource::True);
	EXPECT_EQ(q.secondary.joint, JointCost::Velocity);
	EXPECT_EQ(q.target_motion, TargetMotion::Kalman);
	EXPECT_EQ(q.gain, GainMode::Adaptive);
}

TEST(ControllerOptions, BadValuesNameTheirKey)
{
	EXPECT_EQ(badKey("lambda = 0"), "lambda");
	EXPECT_EQ(badKey("lambda = -1"), "lambda");
	EXPECT_EQ(badKey("lambda = fast"), "lambda");
	EXPECT_EQ(badKey("rho = 0.5"), "rho");
	EXPECT_EQ(badKey("rho = 0"), "rho");
	EXPECT_EQ(badKey("beta = -0.1"), "beta");
	EXPECT_EQ(badKey("alpha = 0"), "alpha");
	EXPECT_EQ(badKey("singularity_K = -1"), "singularity_K");
	EXPECT_EQ(badKey("singularity_epsilon = 0"), "singularity_epsilon");
	EXPECT_EQ(badKey("depth_m = 0"), "depth_m");
	EXPECT_EQ(badKey("interaction = both"), "interaction");
	EXPECT_EQ(badKey("depth_source = guess"), "depth_source");
	EXPECT_EQ(badKey("secondary = joint"), "secondary");
	EXPECT_EQ(badKey("target_motion = yes"), "target_motion");
	EXPECT_EQ(badKey("gain = big"), "gain");
	EXPECT_EQ(badKey("rank_threshold = 1"), "rank_threshold");
	EXPECT_EQ(badKey("lambda_at_zero = 0.1"), "lambda_at_zero");  // < at_infinity
	EXPECT_EQ(badKey("lamda = 0.5"), "lamda");	// unknown key
	// The strategies after the paper.
	EXPECT_EQ(badKey("projection = wide"), "projection");
	EXPECT_EQ(badKey("large_e0 = -0.1"), "large_e0");
	EXPECT_EQ(badKey("large_e1 = 0.05"), "large_e1");  // <= large_e0 = 0.1
	EXPECT_EQ(badKey("large_e0 = 0.8"), "large_e1");  // large_e1 = 0.7 <= large_e0
	EXPECT_EQ(badKey("marey_rho = 0.5"), "marey_rho");
	EXPECT_EQ(badKey("marey_rho1 = 0"), "marey_rho1");
	EXPECT_EQ(badKey("marey_rho1 = 1.01"), "marey_rho1");
	EXPECT_EQ(badKey("marey_lambda_tune = 1.5"), "marey_lambda_tune");
	EXPECT_EQ(badKey("limits = hard"), "limits");
	EXPECT_EQ(badKey("sns_ddq_max = [1 1 1 180 180 0]"), "sns_ddq_max");
	EXPECT_EQ(badKey("sns_ddq_max = [1 1 1 180 180]"), "sns_ddq_max");
	EXPECT_EQ(badKey("sns_margin = 0.5"), "sns_margin");
	EXPECT_EQ(badKey("limits = sns\nprojection = large"), "limits");
	EXPECT_EQ(badKey("limits = sns\nsecondary = marey"), "limits");
}

TEST(ControllerOptions, StrategiesAreSelectedByKeysAlone)
{
	const ControllerOptions d = load("[controller]\n");
	// The defaults are today's loop.
	EXPECT_EQ(d.projection, Projection::Classic);
	EXPECT_EQ(d.limits, LimitMode::Soft);
	EXPECT_EQ(d.large.e0, 0.1);
	EXPECT_EQ(d.large.e1, 0.7);
	EXPECT_EQ(d.marey.rho, 0.1);
	EXPECT_EQ(d.marey.rho1, 0.3);
	EXPECT_EQ(d.marey.lambda_tune, 0.7);
	EXPECT_EQ(d.sns.ddq_max, (Vector6d() << 1, 1, 1, M_PI, M_PI, M_PI).finished());

	const ControllerOptions p = load(
		"[controller]\nprojection = large\nlarge_e0 = 0\nlarge_e1 = 0.3\nsecondary = marey\nmarey_rho = 0.2\n"
		"marey_rho1 = 1\nmarey_lambda_tune = 0\n");
	EXPECT_EQ(p.projection, Projection::Large);
	EXPECT_EQ(p.large.e0, 0.0);
	EXPECT_EQ(p.large.e1, 0.3);
	EXPECT_EQ(p.secondary.joint, JointCost::None);
	EXPECT_EQ(p.velocity_term, VelocityTerm::Marey);
	EXPECT_EQ(p.marey.rho, 0.2);
	EXPECT_EQ(p.marey.rho1, 1.0);
	EXPECT_EQ(p.marey.lambda_tune, 0.0);

	const ControllerOptions s = load("[controller]\nlimits = sns\nsns_ddq_max = [2 2 2 90 90 90]\nsns_margin = 0.01\n");
	EXPECT_EQ(s.limits, LimitMode::Sns);
	EXPECT_EQ(s.sns.ddq_max, (Vector6d() << 2, 2, 2, M_PI / 2, M_PI / 2, M_PI / 2).finished());
	EXPECT_EQ(s.sns.margin, 0.01);
}

TEST(ControllerOptions, SecondaryNamesACostOrAVelocityTermWithItsWords)
{
	const std::pair<std::string, JointLimitAvoidance> words[] = {
		{"none", {JointCost::None, VelocityTerm::None}},
		{"position", {JointCost::Position, VelocityTerm::None}},
		{"velocity", {JointCost::Velocity, VelocityTerm::None}},
		{"thresholds", {JointCost::Thresholds, VelocityTerm::None}},
		{"marey", {JointCost::None, VelocityTerm::Marey}}};
	for (const auto& [word, avoidance] : words)
	{
		const ControllerOptions p = load("[controller]\nsecondary = " + word + "\n");
		EXPECT_EQ(p.secondary.joint, avoidance.cost) << word;
		EXPECT_EQ(p.velocity_term, avoidance.term) << word;
		// Written back, and named in logs and reports, by the same word.
		EXPECT_EQ(controllerSchema().value(p, "secondary"), word);
		EXPECT_EQ(strategyName(p), word);
	}
	try
	{
		load("[controller]\nsecondary = cost\n");
		ADD_FAILURE() << "secondary = cost accepted";
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.key(), "secondary");
		EXPECT_EQ(e.expected(), "one of none | position | velocity | thresholds | marey");
	}
}

TEST(ControllerOptions, SaveLoadRoundTripIsBitExact)
{
	ControllerSection o;
	ControllerOptions& p = o;
	p.lambda = 0.1 + 0.2;
	p.gain = GainMode::Adaptive;
	p.lambda_at_zero = 4.0 / 3.0;
	p.lambda_at_infinity = 1.0 / 7.0;
	p.lambda_slope_at_zero = 33.3;
	p.interaction = InteractionMode::Mean;
	p.depth_m = 1.0 / 3.0;
	p.depth_source = DepthSource::True;
	p.secondary.joint = JointCost::Velocity;
	p.secondary.beta = 0.4000000000000001;
	p.secondary.alpha = 2.0 / 3.0;
	p.secondary.rho = 0.1 + 1e-17;
	p.secondary.singularity_K = 5e-4;
	p.secondary.singularity_epsilon = M_PI / 31;
	p.target_motion = TargetMotion::Kalman;
	p.rank_threshold = 1.2345e-7;
	p.projection = Projection::Large;
	p.large.e0 = 1.0 / 30;
	p.large.e1 = 2.0 / 3;
	p.marey.rho = 0.1 + 0.2;
	p.marey.rho1 = 1.0 / 3;
	p.marey.lambda_tune = 0.7000000000000001;
	p.sns.ddq_max << 0.1, 0.2, 0.3, M_PI / 7, 1.0 / 3, 2.5;
	p.sns.margin = 1.0 / 7e5;
	ControllerSection back;
	const mrpt::config::CConfigFileMemory mem(written(o, "controller"));
	back.loadFromConfigFile(mem, "controller");
	const ControllerOptions& b = back;
	EXPECT_EQ(b.lambda, p.lambda);
	EXPECT_EQ(b.gain, p.gain);
	EXPECT_EQ(b.lambda_at_zero, p.lambda_at_zero);
	EXPECT_EQ(b.lambda_at_infinity, p.lambda_at_infinity);
	EXPECT_EQ(b.lambda_slope_at_zero, p.lambda_slope_at_zero);
	EXPECT_EQ(b.interaction, p.interaction);
	EXPECT_EQ(b.depth_m, p.depth_m);
	EXPECT_EQ(b.depth_source, p.depth_source);
	EXPECT_EQ(b.secondary.joint, p.secondary.joint);
	EXPECT_EQ(b.secondary.beta, p.secondary.beta);
	EXPECT_EQ(b.secondary.alpha, p.secondary.alpha);
	EXPECT_EQ(b.secondary.rho, p.secondary.rho);
	EXPECT_EQ(b.secondary.singularity_K, p.secondary.singularity_K);
	EXPECT_EQ(b.secondary.singularity_epsilon, p.secondary.singularity_epsilon);
	EXPECT_EQ(b.target_motion, p.target_motion);
	EXPECT_EQ(b.rank_threshold, p.rank_threshold);
	EXPECT_EQ(b.projection, p.projection);
	EXPECT_EQ(b.large.e0, p.large.e0);
	EXPECT_EQ(b.large.e1, p.large.e1);
	EXPECT_EQ(b.marey.rho, p.marey.rho);
	EXPECT_EQ(b.marey.rho1, p.marey.rho1);
	EXPECT_EQ(b.marey.lambda_tune, p.marey.lambda_tune);
	EXPECT_EQ(b.limits, p.limits);
	EXPECT_EQ(b.sns.ddq_max, p.sns.ddq_max);
	EXPECT_EQ(b.sns.margin, p.sns.margin);

	std::ostringstream dump;
	back.dumpToTextStream(dump);
	EXPECT_NE(dump.str().find("singularity_epsilon"), std::string::npos);
}

TEST(KalmanOptions, ValidationAndRoundTrip)
{
	KalmanOptions o;
	o.markov_time_s = 1.0 / 3.0;
	o.process_noise = 0.1 + 0.2;
	o.measurement_noise = 2.0 / 3.0 * 1e-3;
	o.initial_acceleration_std = 0.7;
	const mrpt::config::CConfigFileMemory mem(written(o, "kalman"));
	KalmanOptions back;
	back.loadFromConfigFile(mem, "kalman");
	EXPECT_EQ(back.markov_time_s, o.markov_time_s);
	EXPECT_EQ(back.process_noise, o.process_noise);
	EXPECT_EQ(back.measurement_noise, o.measurement_noise);
	EXPECT_EQ(back.initial_acceleration_std, o.initial_acceleration_std);

	for (const char* line :
		 {"markov_time_s = 0", "process_noise = -1", "measurement_noise = 0", "initial_acceleration_std = -2",
		  "noise = 1"})
	{
		mrpt::config::CConfigFileMemory bad(std::string("[kalman]\n") + line + "\n");
		KalmanOptions k;
		try
		{
			k.loadFromConfigFile(bad, "kalman");
			ADD_FAILURE() << "accepted " << line;
		}
		catch (const config::ConfigError& e)
		{
			EXPECT_EQ(std::string(line).find(e.key()), 0u) << line;
		}
	}
}
