/// tfservo-run as a user runs it: bad input gives exit code 2, one line
/// naming the file, section and key, and no output folder; effective.ini
/// reproduces a run bit for bit; the rawlog opens in MRPT's rawlog-edit and
/// reads back to the trace's values; a run killed with SIGKILL leaves every
/// complete frame readable.

#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/serialization/CArchive.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <tfservo/core/joints.h>
#include <tfservo/record/RawlogWriter.h>
#include <tfservo/record/TraceReader.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "apps_test_util.h"

using namespace tfservo;
using test::fs::path;

namespace
{
using test::quote;
using test::shell;
using Result = test::CommandResult;

Result tfservoRun(const std::string& args) { return shell(std::string(TFSERVO_RUN_EXE) + " " + args); }

void expectBadInput(const std::string& args, const std::string& expected, const path& out)
{
	const Result r = tfservoRun(args + " --out " + quote(out.string()));
	EXPECT_EQ(r.exit_code, 2) << args << "\n"
							  << r.err;
	EXPECT_NE(r.err.find(expected), std::string::npos)
		<< args << "\nexpected: " << expected << "\ngot: " << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_FALSE(test::fs::exists(out)) << "output folder created for " << args;
}
}  // namespace

TEST(RunCli, BadIniFilesAreRejectedWithExitCode2)
{
	const path dir = path(TFSERVO_SOURCE_DIR) / "tests/data/bad-ini";
	std::ifstream expectations(dir / "EXPECTED.txt");
	int cases = 0;
	for (std::string line; std::getline(expectations, line);)
	{
		if (line.empty() || line[0] == '#') continue;
		const auto bar = line.find(" | ");
		ASSERT_NE(bar, std::string::npos) << line;
		const std::string file = line.substr(0, bar);
		const std::string expected = line.substr(bar + 3);
		SCOPED_TRACE(file);
		const path ini = dir / file;
		ASSERT_TRUE(test::fs::exists(ini));
		// The message names the file and then the section and key.
		expectBadInput(quote(ini.string()), ini.string() + ": ", test::scratch("bad_" + file));
		expectBadInput(quote(ini.string()), expected, test::scratch("bad_" + file));
		++cases;
	}
	EXPECT_GE(cases, 20);
}

TEST(RunCli, MissingUnreadableAndBadOverridesAreRejected)
{
	const std::string good = quote(test::paperIni("table1_thresholds"));
	expectBadInput("/nonexistent/x.ini", "/nonexistent/x.ini: expected an existing INI file", test::scratch("bad_missing"));
	const path folder = test::scratch("a_folder.ini");
	test::fs::create_directories(folder);
	expectBadInput(quote(folder.string()), "expected a regular INI file", test::scratch("bad_folder"));
	if (geteuid() != 0)	 // root reads any file
	{
		const path locked = test::scratch("locked.ini");
		std::ofstream(locked) << "[experiment]\nname = x\n";
		test::fs::permissions(locked, test::fs::perms::none);
		expectBadInput(quote(locked.string()), "readable", test::scratch("bad_locked"));
	}
	expectBadInput(good + " --set controllerlambda=3", "--set: 'controllerlambda=3': expected section.key=value", test::scratch("bad_set1"));
	expectBadInput(good + " --set controller.lamda=0.3", "(--set controller.lamda=0.3): [controller] lamda", test::scratch("bad_set2"));
	expectBadInput(good + " --set robot.servo=fast", "(--set robot.servo=fast): [robot] servo = 'fast': expected one of ideal | dynamic", test::scratch("bad_set3"));
	expectBadInput(good + " --verbosity LOUD", "--verbosity: 'LOUD': expected DEBUG | INFO | WARN | ERROR", test::scratch("bad_verbosity"));
	expectBadInput(good + " --gui --gui-speed -1", "--gui-speed: '-1': expected a speed >= 0", test::scratch("bad_gui_speed"));
	// --gui without a display: refused before anything is created.
	const path no_display = test::scratch("bad_gui_display");
	const Result gui = shell(
		"env -u DISPLAY " + std::string(TFSERVO_RUN_EXE) + " " + good + " --gui --out " + quote(no_display.string()));
	EXPECT_EQ(gui.exit_code, 2) << gui.err;
	EXPECT_NE(gui.err.find("--gui: expected a display (DISPLAY is not set"), std::string::npos) << gui.err;
	EXPECT_FALSE(test::fs::exists(no_display));
	const Result unknown = tfservoRun(good + " --frobnicate");
	EXPECT_EQ(unknown.exit_code, 2);
	EXPECT_EQ(tfservoRun("--help").exit_code, 0);
}

TEST(RunCli, EffectiveIniReproducesTheRunBitForBit)
{
	const path a = test::scratch("repro_a"), b = test::scratch("repro_b");
	const std::string common = " --quiet --set features.source=projection --set output.rawlog=false";
	ASSERT_EQ(tfservoRun(quote(test::paperIni("table1_thresholds")) + " --out " + quote(a.string()) + common).exit_code, 0);
	ASSERT_EQ(tfservoRun(quote((a / "effective.ini").string()) + " --out " + quote(b.string()) + " --quiet").exit_code, 0);
	const std::string trace_a = test::readFile(a / "trace.csv");
	EXPECT_GT(trace_a.size(), 10000u);
	EXPECT_EQ(trace_a, test::readFile(b / "trace.csv"));
	EXPECT_EQ(test::readFile(a / "effective.ini"), test::readFile(b / "effective.ini"));
}

TEST(RunCli, RawlogOpensInMrptToolsAndMatchesTheTrace)
{
	const path out = test::scratch("rawlog_run");
	const Result r = tfservoRun(
		quote(test::paperIni("table1_thresholds")) + " --quiet --out " + quote(out.string()) +
		" --set experiment.max_frames=25");
	ASSERT_EQ(r.exit_code, 0) << r.err;
	const path rawlog = out / "table1_thresholds.rawlog";
	const record::TraceReader trace((out / "trace.csv").string());
	ASSERT_EQ(trace.rows(), 25u);

	const auto objs = record::readRawlog(rawlog.string());
	ASSERT_EQ(objs.size(), 1 + 7 * trace.rows());  // comment + 7 per frame
	auto comment = std::dynamic_pointer_cast<mrpt::obs::CObservationComment>(objs[0]);
	ASSERT_TRUE(comment);
	EXPECT_EQ(comment->text, test::readFile(out / "effective.ini"));
	for (std::size_t k = 0; k < trace.rows(); ++k)
	{
		auto image = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(objs[1 + 7 * k]);
		ASSERT_TRUE(image);
		EXPECT_EQ(image->image.getWidth(), 640u);
		auto q = std::dynamic_pointer_cast<mrpt::obs::CObservationRawDAQ>(objs[3 + 7 * k]);
		ASSERT_TRUE(q);
		EXPECT_EQ(q->sensorLabel, "JOINT_Q");
		for (int i = 0; i < kJoints; ++i)
			EXPECT_EQ(q->AIN_double.at(i), trace.column("q" + std::to_string(i + 1))[k]);
	}

	const Result info = shell("rawlog-edit --info -i " + quote(rawlog.string()));
	ASSERT_EQ(info.exit_code, 0) << info.err;
	EXPECT_NE(info.out.find("Overall number of objects         : " + std::to_string(objs.size())), std::string::npos) << info.out;
	EXPECT_NE(info.out.find("CAMERA_POSE /     25"), std::string::npos) << info.out;
	const Result stamps = shell("rawlog-edit --list-timestamps -i " + quote(rawlog.string()) + " --text-file-output " + quote((out / "stamps.txt").string()));
	ASSERT_EQ(stamps.exit_code, 0) << stamps.err;
	const std::string listed = test::readFile(out / "stamps.txt");
	EXPECT_EQ(static_cast<std::size_t>(std::count(listed.begin(), listed.end(), '\n')), objs.size());
}

TEST(RunCli, KilledRunLeavesEveryCompleteFrameReadable)
{
	const path out = test::scratch("killed_run");
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	if (child == 0)
	{
		const std::string ini = test::paperIni("table1_position");
		execl(TFSERVO_RUN_EXE, TFSERVO_RUN_EXE, ini.c_str(), "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
		_exit(127);
	}
	// Let it record a few dozen frames, then kill it without warning.
	const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
	while (std::chrono::steady_clock::now() < deadline)
	{
		std::this_thread::sleep_for(std::chrono::milliseconds(50));
		if (test::fs::exists(out / "trace.csv") && record::TraceReader((out / "trace.csv").string()).rows() > 40) break;
	}
	kill(child, SIGKILL);
	int status = 0;
	waitpid(child, &status, 0);
	ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";

	const record::TraceReader trace((out / "trace.csv").string());
	const auto objs = record::readRawlog((out / "table1_position.rawlog").string());
	const std::size_t frames = (objs.size() - 1) / 7;
	EXPECT_GT(frames, 30u);
	EXPECT_LE(frames, trace.rows() + 1);
	EXPECT_FALSE(test::fs::exists(out / "summary.json"));
	for (std::size_t k = 0; k < std::min(frames, trace.rows()); ++k)
	{
		auto q = std::dynamic_pointer_cast<mrpt::obs::CObservationRawDAQ>(objs[3 + 7 * k]);
		ASSERT_TRUE(q) << "frame " << k;
		EXPECT_EQ(q->AIN_double.at(0), trace.column("q1")[k]);
	}
}

TEST(RunCli, ShippedExperimentsRunByNameFromAnyFolder)
{
	const path out = test::scratch("by_name");
	const Result r = shell(
		"cd / && " + std::string(TFSERVO_RUN_EXE) +
		" paper/table1_none.ini --quiet --set features.source=projection --out " +
		quote(out.string()));
	EXPECT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(nlohmann::json::parse(test::readFile(out / "summary.json"))["status"], "joint_limit");
}
