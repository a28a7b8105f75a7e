/// summary.json of a run: valid UTF-8 JSON whatever bytes its description
/// holds, read back by nlohmann; the campaign's record of a run (status,
/// frames, margins, error) is what the summary says.

#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/RunSummary.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace tfservo;

namespace
{
experiment::RunSummary someSummary()
{
	experiment::RunSummary s;
	s.name = "s";
	s.status = RunStatus::JointLimit;
	s.frames = 17;
	s.final_err_px = 1.0 / 3.0;
	s.q_init = (Vector6d() << 0.74, -0.241, -0.495, 0.4, 0.05, -0.8).finished();
	s.joints_at_limit = {1, 3};
	s.min_limit_margin = -0.0125;
	s.mean_err_moving_px = std::nan("");
	s.wall_time_s = 0.25;
	return s;
}
}  // namespace

TEST(Summary, IsValidJsonWhateverTheDescriptionHolds)
{
	experiment::ExperimentConfig c = experiment::ExperimentConfig::load(test::paperIni("table1_none"));
	// Control characters, a quote, a backslash, and invalid UTF-8: a lone
	// continuation byte, a lead byte cut short, 0xff.
	c.experiment.description = "a\tb\x01\x1f \"q\" \\ \x80 \xc3( \xff end";
	const auto path = test::scratch("summary_bytes.json");
	experiment::writeSummary(someSummary(), c, path.string());

	const auto j = nlohmann::json::parse(test::readFile(path));
	// One U+FFFD for each invalid sequence, the rest as it was.
	EXPECT_EQ(j["description"].get<std::string>(), "a\tb\x01\x1f \"q\" \\ \xef\xbf\xbd \xef\xbf\xbd( \xef\xbf\xbd end");
	EXPECT_EQ(j["status"], "joint_limit");
	EXPECT_EQ(j["frames"], 17);
	EXPECT_EQ(j["final_err_px"].get<double>(), 1.0 / 3.0);
	EXPECT_EQ(j["q_init"]["si"][1].get<double>(), -0.241);
	EXPECT_NEAR(j["q_init"]["mm_deg"][0].get<double>(), 740.0, 1e-9);
	EXPECT_EQ(j["joints_at_limit"], nlohmann::json::array({1, 3}));
	EXPECT_TRUE(j["mean_err_moving_px"].is_null());
}

TEST(Summary, IsTheCampaignRecordOfTheRun)
{
	const experiment::ExperimentConfig c = experiment::ExperimentConfig::load(test::paperIni("table1_none"));
	const auto dir = test::scratch("record_run");
	test::fs::create_directories(dir);
	experiment::writeSummary(someSummary(), c, (dir / "summary.json").string());
	const experiment::RunSummary r = experiment::readSummary(dir / "summary.json");
	EXPECT_EQ(r.status, RunStatus::JointLimit);
	EXPECT_EQ(r.frames, 17);
	EXPECT_EQ(r.final_err_px, 1.0 / 3.0);
	EXPECT_EQ(r.min_limit_margin, -0.0125);
	EXPECT_EQ(r.wall_time_s, 0.25);
	EXPECT_EQ(r.error, "");

	const auto failed = test::scratch("record_failed");
	experiment::writeErrorSummary(failed, "f", "[controller] rho = '0.7': expected \"a number\"");
	const experiment::RunSummary e = experiment::readSummary(failed / "summary.json");
	EXPECT_EQ(e.status, RunStatus::Error);
	EXPECT_EQ(e.error, "[controller] rho = '0.7': expected \"a number\"");
	EXPECT_EQ(e.frames, 0);
	EXPECT_TRUE(std::isnan(e.final_err_px));

	// No summary, or not JSON: an error record, not an exception.
	EXPECT_EQ(experiment::readSummary(test::scratch("nowhere/summary.json")).status, RunStatus::Error);
	std::ofstream(test::scratch("half.json")) << "{\n  \"status\": \"conv";
	EXPECT_EQ(experiment::readSummary(test::scratch("half.json")).status, RunStatus::Error);
}
