/// The conditions of a real cell in the closed loop: a command that acts
/// latency_frames frames after it was computed (the trace's rates, shifted,
/// are the robot's motion), images lost at frame_drop_rate (a binomial
/// count, seeded), and values that cannot work refused naming their key.

#include <tfservo/config/ConfigError.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace tfservo;

namespace
{
experiment::ExperimentConfig noAvoidance(std::vector<std::string> more = {})
{
	// Away from every limit and rate bound: the robot applies its command
	// exactly, q(k+1) = q(k) + T qdot.
	std::vector<std::string> overrides{
		"features.source=projection", "output.rawlog=false", "robot.q_init=[0 0 0 0 30 0]"};
	overrides.insert(overrides.end(), more.begin(), more.end());
	return experiment::ExperimentConfig::load(
		std::string(TFSERVO_SOURCE_DIR) + "/ini/paper-guessed/table1_none.ini", overrides);
}

/// Every frame's record (q, the computed qdot, whether the target was seen).
std::vector<FrameRecord> frames(const experiment::ExperimentConfig& c)
{
	mrpt::system::COutputLogger log;
	experiment::ExperimentSession session(c, "", nullptr, log);
	std::vector<FrameRecord> out;
	while (session.step()) out.push_back(session.lastFrame().frame);
	out.push_back(session.lastFrame().frame);
	return out;
}

std::string refusal(const std::vector<std::string>& overrides)
{
	try
	{
		noAvoidance(overrides);
	}
	catch (const config::ConfigError& e)
	{
		EXPECT_EQ(e.section(), "experiment");
		return e.key() + ": " + e.expected();
	}
	return "accepted";
}
}  // namespace

TEST(Perturbations, LatencyDelaysTheAppliedRatesByExactlyItsFrames)
{
	for (const int d : {0, 1, 4})
	{
		const auto c = noAvoidance({"experiment.latency_frames=" + std::to_string(d)});
		const auto f = frames(c);
		ASSERT_GT(f.size(), 100u);
		const double T = c.experiment.frame_period_s;
		for (std::size_t k = 0; k + 1 < f.size(); ++k)
			for (int j = 0; j < 6; ++j)
			{
				const double applied = (f[k + 1].q[j] - f[k].q[j]) / T;
				const double sent = k >= static_cast<std::size_t>(d) ? f[k - static_cast<std::size_t>(d)].qdot[j] : 0.0;
				ASSERT_NEAR(applied, sent, 1e-12) << "latency " << d << ", frame " << k << ", joint " << j + 1;
			}
	}
}

TEST(Perturbations, FramesAreDroppedAtTheirRateReproducibly)
{
	// 1,000 frames that do not converge; a lost target never ends the run.
	const std::vector<std::string> long_run{
		"experiment.frame_drop_rate=0.2", "experiment.max_frames=1000", "experiment.stop_error_px=1e-12",
		"experiment.lost_frames_max=1000"};
	auto lost = [](const std::vector<FrameRecord>& f) {
		std::vector<bool> v;
		for (const auto& r : f) v.push_back(!r.found);
		return v;
	};
	const auto f = frames(noAvoidance(long_run));
	ASSERT_EQ(f.size(), 1000u);
	const auto dropped = lost(f);
	const auto n = std::count(dropped.begin(), dropped.end(), true);
	// Binomial(1000, 0.2): mean 200, sd 12.6; 4 sd.
	EXPECT_NEAR(static_cast<double>(n), 200.0, 51.0);
	// A dropped frame sends no command.
	for (const auto& r : f)
		if (!r.found)
		{
			EXPECT_EQ(r.qdot.norm(), 0.0) << r.k;
		}
	EXPECT_EQ(lost(frames(noAvoidance(long_run))), dropped);  // the seed fixes them
	auto other = long_run;
	other.push_back("experiment.seed=2");
	EXPECT_NE(lost(frames(noAvoidance(other))), dropped);
}

TEST(Perturbations, ValuesThatCannotWorkAreRefusedNamingTheirKey)
{
	EXPECT_EQ(
		refusal({"experiment.latency_frames=3000"}),
		"latency_frames: fewer frames than max_frames = 3000 (no command would ever act)");
	EXPECT_NE(refusal({"experiment.latency_frames=-1"}).find("latency_frames: an integer in [0"), std::string::npos);
	EXPECT_EQ(refusal({"experiment.frame_drop_rate=1"}), "frame_drop_rate: a number in [0, 1)");
	EXPECT_EQ(refusal({"experiment.frame_drop_rate=-0.1"}), "frame_drop_rate: a number in [0, 1)");
	EXPECT_EQ(refusal({"experiment.latency_frames=2", "experiment.frame_drop_rate=0.5"}), "accepted");
}
