/// tfservo-run as a user runs it: bad input (the files of tests/data/bad-ini,
/// bad overrides, bad output folders) gives exit code 2, one line naming
/// the file, section and key, and no output folder; effective.ini
/// reproduces a run bit for bit; the rawlog opens in MRPT's rawlog-edit and
/// reads back to the trace's values; a run killed with SIGKILL leaves every
/// complete frame readable; a reused output folder keeps no file of an
/// earlier run and no link is written through; a failed write (a file-size
/// limit, a full disk) is a failed run, exit code 1, status error, and so is
/// a run that ends in error; an arm's effective.ini reproduces its run, a
/// long run's scene does not grow with it, a mesh that cannot be read is a
/// box and a warning.

#include <tfservo/core/joints.h>
#include <tfservo/experiment/OutputFolder.h>
#include <tfservo/experiment/SignalStop.h>
#include <tfservo/record/RawlogWriter.h>
#include <tfservo/record/TraceReader.h>
#include <tfservo/robot/GantryOptions.h>
#include <tfservo/test/faults.h>
#include <tfservo/test/sanitized.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/serialization/CArchive.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

using namespace tfservo;
using test::fs::path;

namespace
{
using test::quote;
using test::shell;
using Result = test::CommandResult;

Result tfservoRun(const std::string& args) { return shell(std::string(TFSERVO_RUN_EXE) + " " + args); }

/// Exit code 2, one line holding every `expected` text in order, and no
/// output folder.
void expectBadInput(const std::string& args, const std::vector<std::string>& expected, const path& out)
{
	const Result r = tfservoRun(args + " --out " + quote(out.string()));
	EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
	std::size_t at = 0;
	for (const std::string& e : expected)
	{
		at = r.err.find(e, at);
		EXPECT_NE(at, std::string::npos) << args << "\nexpected: " << e << "\ngot: " << r.err;
	}
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_FALSE(test::fs::exists(out)) << "output folder created for " << args;
}

void expectBadInput(const std::string& args, const std::string& expected, const path& out)
{
	expectBadInput(args, std::vector<std::string>{expected}, out);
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
		// The message names the file, then the section and key.
		expectBadInput(quote(ini.string()), {ini.string() + ": ", expected}, test::scratch("bad_" + file));
		++cases;
	}
	EXPECT_GE(cases, 57);
}

TEST(RunCli, MissingUnreadableAndBadOverridesAreRejected)
{
	const std::string good = quote(test::paperIni("table1_thresholds"));
	expectBadInput(
		"/nonexistent/x.ini", "/nonexistent/x.ini: expected an existing INI file", test::scratch("bad_missing"));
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
	expectBadInput(
		good + " --set controllerlambda=3", "--set: 'controllerlambda=3': expected section.key=value",
		test::scratch("bad_set1"));
	expectBadInput(
		good + " --set controller.lamda=0.3", "(--set controller.lamda=0.3): [controller] lamda",
		test::scratch("bad_set2"));
	expectBadInput(
		good + " --set robot.servo=fast",
		"(--set robot.servo=fast): [robot] servo = 'fast': expected one of ideal | dynamic", test::scratch("bad_set3"));
	// The last --set of a key is the one in effect, and the one blamed.
	expectBadInput(
		good + " --set experiment.max_frames=3 --set experiment.max_frames=1e12",
		"(--set experiment.max_frames=1e12): [experiment] max_frames = '1e12'", test::scratch("bad_set_last"));
	expectBadInput(
		good + " --verbosity LOUD", "--verbosity: 'LOUD': expected DEBUG | INFO | WARN | ERROR",
		test::scratch("bad_verbosity"));
	// An unknown section of an override blames the override, not the file.
	expectBadInput(
		good + " --set foo.bar=1", "table1_thresholds.ini (--set foo.bar=1): [foo]: expected a known section",
		test::scratch("bad_set4"));
	// A value goes into effective.ini: one line of literal UTF-8 text.
	expectBadInput(
		good + " --set " + quote("experiment.description=two\nlines"),
		"--set: 'experiment.description=two\\nlines': expected one line of text without control characters",
		test::scratch("bad_set5"));
	expectBadInput(
		good + " --set " + quote("experiment.description=caf\xe9"),
		"--set: 'experiment.description=caf\\xE9': expected UTF-8 text", test::scratch("bad_set6"));
	expectBadInput(
		good + " --set 'experiment.name=${HOME}'",
		"--set: 'experiment.name=${HOME}': expected a literal value, not MRPT's ${...} substitution",
		test::scratch("bad_set7"));
	expectBadInput(
		good + " --gui --gui-speed -1", "--gui-speed: '-1': expected a speed >= 0", test::scratch("bad_gui_speed"));
	// --gui without a display: refused before anything is created.
	const path no_display = test::scratch("bad_gui_display");
	const Result gui = shell(
		"env -u DISPLAY " + std::string(TFSERVO_RUN_EXE) + " " + good + " --gui --out " + quote(no_display.string()));
	EXPECT_EQ(gui.exit_code, 2) << gui.err;
	EXPECT_NE(gui.err.find("--gui: expected a display (DISPLAY is not set"), std::string::npos) << gui.err;
	EXPECT_FALSE(test::fs::exists(no_display));
	// A display no X server answers at (before: GTK's error, then a run
	// with status interrupted and exit code 0).
	if (!test::fs::exists("/tmp/.X11-unix/X4711"))
	{
		const Result unreachable = shell(
			"DISPLAY=:4711 " + std::string(TFSERVO_RUN_EXE) + " " + good + " --gui --out " +
			quote(no_display.string()));
		EXPECT_EQ(unreachable.exit_code, 2) << unreachable.err;
		EXPECT_EQ(
			unreachable.err,
			"tfservo-run: --gui: expected a display (DISPLAY=:4711 does not open within 2 s: no X server "
			"answers there or it refuses this user; headless use xvfb-run)\n");
		EXPECT_FALSE(test::fs::exists(no_display));
	}
	const Result unknown = tfservoRun(good + " --frobnicate");
	EXPECT_EQ(unknown.exit_code, 2);
	EXPECT_EQ(tfservoRun("--help").exit_code, 0);
}

TEST(RunCli, SnsRunsEndWhateverTheirBoundsAre)
{
	// Valid values that made SNS's braking speed count forever (a vanishing
	// acceleration bound; a range of 1e30 m): every run ends, each frame's
	// command within the speed limits (the trace is complete).
	for (const std::string set :
		 {"'--set=controller.sns_ddq_max=[1e-29 1 1 180 180 180]'",
		  "'--set=robot.q_max=[1e30 1e30 1e30 180 180 180]' '--set=robot.q_min=[-1e30 -1e30 -1e30 -180 -180 -180]'"})
	{
		const path out = test::scratch("sns_ends");
		const Result r = shell(
			"timeout -k 5 120 " + std::string(TFSERVO_RUN_EXE) + " " + quote(test::paperIni("table1_thresholds")) +
			" --quiet --set controller.limits=sns --set features.source=projection --set experiment.max_frames=200 " +
			set + " --out " + quote(out.string()));
		ASSERT_EQ(r.exit_code, 0) << set << "\n" << r.err;	// 124, 137: it did not end
		const auto summary = nlohmann::json::parse(test::readFile(out / "summary.json"));
		EXPECT_NE(summary["status"], "error") << set;
		EXPECT_EQ(record::TraceReader((out / "trace.csv").string()).rows(), summary["frames"].get<std::size_t>());
	}
}

TEST(RunCli, EffectiveIniReproducesTheRunBitForBit)
{
	const path a = test::scratch("repro_a"), b = test::scratch("repro_b");
	const std::string common = " --quiet --set features.source=projection --set output.rawlog=false";
	ASSERT_EQ(
		tfservoRun(quote(test::paperIni("table1_thresholds")) + " --out " + quote(a.string()) + common).exit_code, 0);
	ASSERT_EQ(
		tfservoRun(quote((a / "effective.ini").string()) + " --out " + quote(b.string()) + " --quiet").exit_code, 0);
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
		for (int i = 0; i < robot::kGantryJoints; ++i)
			EXPECT_EQ(q->AIN_double.at(i), trace.column("q" + std::to_string(i + 1))[k]);
	}

	const Result info = shell("rawlog-edit --info -i " + quote(rawlog.string()));
	ASSERT_EQ(info.exit_code, 0) << info.err;
	EXPECT_NE(info.out.find("Overall number of objects         : " + std::to_string(objs.size())), std::string::npos)
		<< info.out;
	EXPECT_NE(info.out.find("CAMERA_POSE /     25"), std::string::npos) << info.out;
	const Result stamps = shell(
		"rawlog-edit --list-timestamps -i " + quote(rawlog.string()) + " --text-file-output " +
		quote((out / "stamps.txt").string()));
	ASSERT_EQ(stamps.exit_code, 0) << stamps.err;
	const std::string listed = test::readFile(out / "stamps.txt");
	EXPECT_EQ(static_cast<std::size_t>(std::count(listed.begin(), listed.end(), '\n')), objs.size());
}

TEST(RunCli, ASecondWriterIntoTheSameFolderIsRefusedBeforeItWrites)
{
	// One run that goes on (no convergence below 1e-9 px), then a second
	// into its folder: exit 2 naming the holder's pid, nothing of the first
	// run touched; the first ends on SIGTERM with a complete record.
	const path out = test::scratch("two_writers");
	const pid_t first = fork();
	ASSERT_GE(first, 0);
	if (first == 0)
	{
		const std::string ini = test::paperIni("table1_thresholds");
		execl(
			TFSERVO_RUN_EXE, TFSERVO_RUN_EXE, ini.c_str(), "--quiet", "--no-images", "--set",
			"experiment.stop_error_px=1e-9", "--set", "experiment.max_frames=100000", "--out", out.c_str(),
			static_cast<char*>(nullptr));
		_exit(127);
	}
	ASSERT_TRUE(test::waitUntil(
		[&] { return test::traceRowsSoFar(out / "trace.csv") > 20; }, std::chrono::seconds(30),
		std::chrono::milliseconds(20)));
	const std::string effective = test::readFile(out / "effective.ini");
	const Result second = tfservoRun(
		quote(test::paperIni("table1_none")) + " --quiet --set features.source=projection --out " +
		quote(out.string()));
	EXPECT_EQ(second.exit_code, 2) << second.err;
	EXPECT_NE(second.err.find("process " + std::to_string(first) + " holds"), std::string::npos) << second.err;
	EXPECT_EQ(std::count(second.err.begin(), second.err.end(), '\n'), 1) << second.err;
	EXPECT_EQ(test::readFile(out / "effective.ini"), effective) << "the second writer touched the first's files";
	kill(first, SIGTERM);
	int status = 0;
	waitpid(first, &status, 0);
	ASSERT_TRUE(WIFEXITED(status));
	EXPECT_EQ(WEXITSTATUS(status), 0);
	const auto summary = nlohmann::json::parse(test::readFile(out / "summary.json"));
	EXPECT_EQ(summary["status"], "interrupted");
	EXPECT_EQ(summary["name"], "table1_thresholds");
	EXPECT_EQ(record::TraceReader((out / "trace.csv").string()).rows(), summary["frames"].get<std::size_t>());
	// Once the first has ended, the folder is free again.
	EXPECT_EQ(
		tfservoRun(
			quote(test::paperIni("table1_none")) + " --quiet --set features.source=projection --out " +
			quote(out.string()))
			.exit_code,
		0);
}

TEST(RunCli, KilledRunLeavesEveryCompleteFrameReadable)
{
	const path out = test::scratch("killed_run");
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	if (child == 0)
	{
		const std::string ini = test::paperIni("table1_position");
		execl(
			TFSERVO_RUN_EXE, TFSERVO_RUN_EXE, ini.c_str(), "--quiet", "--out", out.c_str(),
			static_cast<char*>(nullptr));
		_exit(127);
	}
	// Let it record a few dozen frames, then kill it without warning.
	test::waitUntil(
		[&] { return test::traceRowsSoFar(out / "trace.csv") > 40; }, std::chrono::seconds(30),
		std::chrono::milliseconds(50));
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

TEST(RunCli, InterruptedRunEndsWithACompleteSummary)
{
	const path out = test::scratch("interrupted_run");
	const pid_t child = fork();
	ASSERT_GE(child, 0);
	if (child == 0)
	{
		const std::string ini = test::paperIni("table1_position");
		execl(
			TFSERVO_RUN_EXE, TFSERVO_RUN_EXE, ini.c_str(), "--quiet", "--no-images", "--out", out.c_str(),
			static_cast<char*>(nullptr));
		_exit(127);
	}
	test::waitUntil(
		[&] { return test::traceRowsSoFar(out / "trace.csv") > 20; }, std::chrono::seconds(30),
		std::chrono::milliseconds(50));
	kill(child, SIGTERM);
	int status = 0;
	waitpid(child, &status, 0);
	ASSERT_TRUE(WIFEXITED(status));
	EXPECT_EQ(WEXITSTATUS(status), 0);
	const auto j = nlohmann::json::parse(test::readFile(out / "summary.json"));
	EXPECT_EQ(j["status"], "interrupted");
	EXPECT_EQ(j["frames"].get<std::size_t>(), record::TraceReader((out / "trace.csv").string()).rows());
}

/// tfservo-run of table1_position with frames of several seconds each (an
/// 8000 x 6000 noisy image searched whole for its tag, no image recorded),
/// into `out`, started in the background; its pid once its first frame is
/// recorded (the second is under way), -1 if it never is.
pid_t startSlowRun(const path& out)
{
	const pid_t child = fork();
	if (child == 0)
	{
		// A test that ends early (a timeout) must not leave the run holding
		// ctest's output pipe.
		prctl(PR_SET_PDEATHSIG, SIGKILL);
		const std::string ini = test::paperIni("table1_position");
		execl(
			TFSERVO_RUN_EXE, TFSERVO_RUN_EXE, ini.c_str(), "--quiet", "--no-images", "--set",
			"camera.resolution=[8000 6000]", "--set", "camera.fx=10000", "--set", "camera.fy=10000", "--set",
			"camera.cx=4000", "--set", "camera.cy=3000", "--set", "camera.noise_std=2", "--set",
			"features.roi_margin_px=0", "--out", out.c_str(), static_cast<char*>(nullptr));
		_exit(127);
	}
	const bool started = test::waitUntil(
		[&] { return test::traceRowsSoFar(out / "trace.csv") >= 1; }, std::chrono::seconds(120),
		std::chrono::milliseconds(10));
	if (!started)
	{
		kill(child, SIGKILL);
		waitpid(child, nullptr, 0);
		return -1;
	}
	return child;
}

/// The signals `signals` to `pid`, 50 ms further apart than one stop; the seconds from the first
/// until the process has ended, and its exit code (-1: killed by a signal).
std::pair<double, int> stopAndTime(pid_t pid, int signals)
{
	const auto start = std::chrono::steady_clock::now();
	for (int i = 0; i < signals; ++i)
	{
		if (i > 0)
			std::this_thread::sleep_for(tfservo::experiment::SignalStop::kSameStop + std::chrono::milliseconds(50));
		kill(pid, SIGTERM);
	}
	int status = 0;
	waitpid(pid, &status, 0);
	const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
	return {seconds, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

TEST(RunCli, AStopEndsEvenASlowFrameWithinASecond)
{
	if (test::kSanitized) GTEST_SKIP() << "a wall-time bound: tested in the Release build";
	// Before: the stop flag was read between frames only, and a frame here
	// takes seconds. Now a stop not answered within 0.5 s, or a second
	// signal at once, ends the run with the summary of its complete frames.
	for (const int signals : {1, 2})
	{
		const path out = test::scratch("slow_run" + std::to_string(signals));
		const pid_t child = startSlowRun(out);
		ASSERT_GT(child, 0) << "the slow run never recorded a frame";
		const auto [seconds, code] = stopAndTime(child, signals);
		EXPECT_LT(seconds, signals == 1 ? 1.5 : 0.5) << signals << " signal(s)";
		EXPECT_EQ(code, 0);
		const auto j = nlohmann::json::parse(test::readFile(out / "summary.json"));
		EXPECT_EQ(j["status"], "interrupted");
		EXPECT_EQ(j["name"], "table1_position");
		const std::size_t rows = record::TraceReader((out / "trace.csv").string()).rows();
		EXPECT_GE(j["frames"].get<std::size_t>(), 1u);
		EXPECT_LE(j["frames"].get<std::size_t>(), rows);
		EXPECT_FALSE(test::fs::exists(out / "summary.json.tmp"));
	}
}

TEST(RunCli, ShippedExperimentsRunByNameFromAnyFolder)
{
	const path out = test::scratch("by_name");
	const Result r = shell(
		"cd / && " + std::string(TFSERVO_RUN_EXE) +
		" paper/table1_none.ini --quiet --set features.source=projection --out " + quote(out.string()));
	EXPECT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(nlohmann::json::parse(test::readFile(out / "summary.json"))["status"], "joint_limit");
}

TEST(RunCli, ByteOrderMarkedFileRuns)
{
	const path ini = test::scratch("bom.ini");
	std::ofstream(ini) << "\xEF\xBB\xBF[experiment]\nname = bom\nmax_frames = 2\n[features]\nsource = projection\n";
	const path out = test::scratch("bom_run");
	const Result r = tfservoRun(quote(ini.string()) + " --quiet --out " + quote(out.string()));
	EXPECT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(nlohmann::json::parse(test::readFile(out / "summary.json"))["frames"], 2);
}

TEST(RunCli, BadOutputFoldersAreRejectedBeforeAnythingIsCreated)
{
	const std::string good = quote(test::paperIni("table1_thresholds"));
	const auto reject = [&](const path& out, const std::string& expected) {
		const Result r = tfservoRun(good + " --quiet --out " + quote(out.string()));
		EXPECT_EQ(r.exit_code, 2) << out << "\n" << r.err;
		// A value past 200 bytes is quoted by its first 200 and its size.
		const std::string& p = out.string();
		const std::string shown =
			p.size() <= 200 ? p : p.substr(0, 200) + "... (" + std::to_string(p.size()) + " bytes)";
		EXPECT_EQ(r.err, "tfservo-run: --out: '" + shown + "': expected " + expected + "\n");
	};
	const path file = test::scratch("a_file");
	std::ofstream(file) << "x";
	reject(file, "a folder (it is a file)");
	reject(file / "sub", "a path through folders (" + file.string() + " is a file)");
	const path dangling = test::scratch("dangling");
	test::fs::create_symlink(test::scratch("nothing_here"), dangling);
	reject(dangling, "a folder (it is a symlink to nothing: " + test::scratch("nothing_here").string() + ")");
	EXPECT_FALSE(test::fs::exists(test::scratch("nothing_here")));
	const path long_name = test::scratch(std::string(300, 'n'));
	reject(long_name, "names of at most 255 bytes (one has 300)");

	// A place this user cannot write: a read-only mount (root writes any
	// folder), else a folder without write permission.
	test::SmallDisk read_only(test::scratch("read_only"), 64 * 1024, true);
	const path locked = test::scratch("locked");
	if (!read_only.mounted())
	{
		test::fs::create_directories(locked);
		test::fs::permissions(locked, test::fs::perms::owner_read | test::fs::perms::owner_exec);
	}
	const path place = read_only.mounted() ? read_only.path() : locked;
	reject(
		place / "run", "a place this user can write (" + place.string() + ": " +
						   (read_only.mounted() ? "Read-only file system" : "Permission denied") + ")");
	reject(
		place, "a place this user can write (" + place.string() + ": " +
				   (read_only.mounted() ? "Read-only file system" : "Permission denied") + ")");
	EXPECT_TRUE(test::fs::is_empty(place));

	// The kernel's own files: root passes the write probe there (before:
	// exit code 1 once the run wrote); others cannot write them at all.
	for (const path kernel : {"/proc/tfservo_run", "/sys/tfservo_run"})
	{
		const Result r = tfservoRun(good + " --quiet --out " + quote(kernel.string()));
		EXPECT_EQ(r.exit_code, 2) << kernel << "\n" << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		const std::string fs = kernel.parent_path() == "/proc" ? "procfs" : "sysfs";
		if (geteuid() == 0)
		{
			EXPECT_EQ(
				r.err, "tfservo-run: --out: '" + kernel.string() + "': expected a folder on a disk (" +
						   kernel.parent_path().string() + " is on " + fs + ")\n");
		}
		EXPECT_FALSE(test::fs::exists(kernel));
	}
}

TEST(RunCli, AReusedFolderHoldsOnlyThisRunsFilesAndNoLinkIsFollowed)
{
	const std::string ini = quote(test::paperIni("table1_thresholds"));
	const std::string fast = " --quiet --set features.source=projection --set experiment.max_frames=5";
	const path out = test::scratch("reused");
	ASSERT_EQ(
		tfservoRun(ini + fast + " --set experiment.name=old --set output.images=external --out " + quote(out.string()))
			.exit_code,
		0);
	ASSERT_TRUE(test::fs::exists(out / "old.rawlog"));
	ASSERT_TRUE(test::fs::exists(out / "old.3Dscene"));
	// A user's file, and trace.csv made a link to a file elsewhere.
	std::ofstream(out / "notes.txt") << "mine";
	const path victim = test::scratch("victim.txt");
	std::ofstream(victim) << "keep";
	for (const char* f : {"trace.csv", "summary.json"})
	{
		test::fs::remove(out / f);
		test::fs::create_symlink(victim, out / f);
	}

	const Result r =
		tfservoRun(ini + fast + " --set experiment.name=new --set output.rawlog=false --out " + quote(out.string()));
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(test::readFile(victim), "keep");
	EXPECT_FALSE(test::fs::is_symlink(out / "trace.csv"));
	EXPECT_FALSE(test::fs::is_symlink(out / "summary.json"));
	EXPECT_EQ(record::TraceReader((out / "trace.csv").string()).rows(), 5u);
	// The earlier run's files are gone, the user's file is kept.
	EXPECT_FALSE(test::fs::exists(out / "old.rawlog"));
	EXPECT_FALSE(test::fs::exists(out / "old_Images"));
	EXPECT_FALSE(test::fs::exists(out / "old.3Dscene"));
	EXPECT_EQ(test::readFile(out / "notes.txt"), "mine");
	EXPECT_EQ(nlohmann::json::parse(test::readFile(out / "summary.json"))["name"], "new");
}

namespace
{
/// One line on stderr, exit code 1, and a summary.json with status error
/// whose error holds `expected`.
void expectFailedRun(const Result& r, const path& out, const std::string& expected)
{
	EXPECT_EQ(r.exit_code, 1) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_NE(r.err.find("tfservo-run: error: "), std::string::npos) << r.err;
	EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
	ASSERT_TRUE(test::fs::exists(out / "summary.json"));
	const auto j = nlohmann::json::parse(test::readFile(out / "summary.json"));
	EXPECT_EQ(j["status"], "error");
	EXPECT_NE(j["error"].get<std::string>().find(expected), std::string::npos) << j["error"];
	EXPECT_GT(j["frames"].get<int>(), 0);
}
}  // namespace

TEST(RunCli, AFailedWriteEndsTheRunWithStatusError)
{
	const std::string ini = quote(test::paperIni("table1_thresholds")) + " --quiet --set features.source=projection";
	// Files may not grow past 64 kB: trace.csv does within the run (about
	// 600 bytes a frame); then the rawlog (images none).
	{
		const path out = test::scratch("limited_trace");
		const test::FileSizeLimit limit(64 * 1024);
		const Result r = tfservoRun(ini + " --set output.rawlog=false --out " + quote(out.string()));
		expectFailedRun(r, out, (out / "trace.csv").string() + ": write error (File too large)");
	}
	{
		const path out = test::scratch("limited_rawlog");
		const test::FileSizeLimit limit(64 * 1024);
		const Result r =
			tfservoRun(ini + " --set output.csv=false --set output.images=none --out " + quote(out.string()));
		expectFailedRun(r, out, (out / "table1_thresholds.rawlog").string() + ": write error (File too large)");
	}
}

TEST(RunCli, AFullDiskIsAFailedRunNeverAComplete)
{
	// The disk fills while the run records (a rendered image is 300 kB):
	// whatever write meets it, the run fails and says which file.
	{
		test::SmallDisk disk(test::scratch("full_disk"), 1024 * 1024);
		if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
		const path out = disk.path() / "run";
		const Result r =
			tfservoRun(quote(test::paperIni("table1_thresholds")) + " --quiet --out " + quote(out.string()));
		EXPECT_EQ(r.exit_code, 1) << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_NE(r.err.find(out.string() + "/"), std::string::npos) << r.err;
		EXPECT_NE(r.err.find(": write error (No space left on device)"), std::string::npos) << r.err;
		if (test::fs::exists(out / "summary.json"))
		{
			EXPECT_EQ(nlohmann::json::parse(test::readFile(out / "summary.json"))["status"], "error");
		}
	}
	// The disk fills exactly at summary.json: the run recorded every frame
	// but did not complete (before: "converged", exit code 0). No 3D scene:
	// it is written just before the summary.
	const std::string ini =
		quote(test::paperIni("table1_thresholds")) +
		" --quiet --set features.source=projection --set output.rawlog=false --set output.scene3d=false "
		"--set experiment.max_frames=5";
	const path sized = test::scratch("sized_run");
	ASSERT_EQ(tfservoRun(ini + " --out " + quote(sized.string())).exit_code, 0);
	const auto pages = [](const path& p) { return (test::fs::file_size(p) + 4095) / 4096; };
	// The lock file holds its writer's pid: a page too.
	const std::size_t needed =
		pages(sized / experiment::OutputLock::kFile) + pages(sized / "effective.ini") + pages(sized / "trace.csv");
	test::SmallDisk disk(test::scratch("just_full"), needed * 4096);
	const path out = disk.path() / "run";
	const Result r = tfservoRun(ini + " --out " + quote(out.string()));
	EXPECT_EQ(r.exit_code, 1) << r.err;
	EXPECT_EQ(
		r.err, "tfservo-run: error: " + (out / "summary.json").string() + ": write error (No space left on device)\n");
	EXPECT_EQ(record::TraceReader((out / "trace.csv").string()).rows(), 5u);
	EXPECT_FALSE(test::fs::exists(out / "summary.json"));
	EXPECT_FALSE(test::fs::exists(out / "summary.json.tmp"));
}

TEST(RunCli, ARunThatEndsInErrorExitsWith1)
{
	// The encoders' noise overflows the controller's input: the run ends
	// with status error and its reason (before: exit code 0).
	const path out = test::scratch("encoder_overflow");
	const Result r = tfservoRun(
		quote(test::paperIni("table1_thresholds")) +
		" --quiet --set features.source=projection '--set=robot.joint_encoder_noise=[1e308 0 0 0 0 0]' --out " +
		quote(out.string()));
	const auto j = nlohmann::json::parse(test::readFile(out / "summary.json"));
	ASSERT_EQ(j["status"], "error") << r.err;
	expectFailedRun(r, out, j["error"].get<std::string>());
	EXPECT_EQ(record::TraceReader((out / "trace.csv").string()).rows(), j["frames"].get<std::size_t>());
}

TEST(RunCli, ALongRunsSceneDoesNotGrowWithItsFrames)
{
	// The 3D scene reserved its path for max_frames: 2^31 - 1 of them was a
	// bad_alloc (exit code 1) before the first frame. It keeps at most
	// RunScene::kMaxPathPoints now; the run converges as it does with 1500.
	const path out = test::scratch("long_scene");
	const Result r = tfservoRun(
		quote(test::paperIni("table1_thresholds")) +
		" --quiet --set features.source=projection --set output.rawlog=false --set experiment.max_frames=2147483647 "
		"--out " +
		quote(out.string()));
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_EQ(nlohmann::json::parse(test::readFile(out / "summary.json"))["status"], "converged");
	EXPECT_GT(test::fs::file_size(out / "table1_thresholds.3Dscene"), 1000u);
}

namespace
{
/// A folder holding arm.urdf, panda.urdf edited by `edit`, and run.ini,
/// ini/robot/panda_point.ini on it (exact projection, 60 frames).
path userArm(const std::string& name, const std::function<void(std::string&)>& edit)
{
	const path dir = test::scratch(name);
	test::fs::create_directories(dir);
	std::string urdf = test::readFile(path(TFSERVO_SOURCE_DIR) / "share/tfservo/robots/panda.urdf");
	edit(urdf);
	std::ofstream(dir / "arm.urdf") << urdf;
	std::string ini = test::readFile(path(TFSERVO_SOURCE_DIR) / "ini/robot/panda_point.ini");
	const std::string shipped = "urdf_file = panda.urdf", source = "source = image";
	ini.replace(ini.find(shipped), shipped.size(), "urdf_file = arm.urdf");
	ini.replace(ini.find(source), source.size(), "source = projection");
	ini.replace(ini.find("max_frames = 1500"), 17, "max_frames = 60");
	std::ofstream(dir / "run.ini") << ini;
	return dir;
}

void replaceOnce(std::string& text, const std::string& from, const std::string& to)
{
	const auto at = text.find(from);
	ASSERT_NE(at, std::string::npos) << from;
	text.replace(at, from.size(), to);
}
}  // namespace

TEST(RunCli, AnArmsEffectiveIniReproducesTheRunBitForBit)
{
	// A shipped arm (its radian limits were written in degrees that read
	// back an ulp away: the runs differed), then a file of the user's beside
	// its INI (effective.ini named it relative to a folder it is not in),
	// whose joint1 gives no speed limit, as velocity 0 or -1: refused without
	// dq_max (before: 0 ran unlimited and wrote dq_max = inf, which no file
	// reads; -1 was refused even with dq_max), run with it.
	const path shipped = test::scratch("arm_repro");
	ASSERT_EQ(
		tfservoRun(
			quote(std::string(TFSERVO_SOURCE_DIR) + "/ini/robot/panda_point.ini") +
			" --quiet --set features.source=projection --set experiment.max_frames=60 --out " + quote(shipped.string()))
			.exit_code,
		0);
	std::vector<path> runs{shipped};
	for (const std::string velocity : {"0", "-1"})
	{
		const path dir = userArm("arm_no_speed" + velocity, [&](std::string& urdf) {
			replaceOnce(urdf, "velocity=\"2.175\"", "velocity=\"" + velocity + "\"");
		});
		expectBadInput(
			quote((dir / "run.ini").string()),
			{"[robot] dq_max = ", "<joint name=\"joint1\"> of ", "gives velocity " + velocity,
			 "so dq_max in [robot] must give one"},
			dir / "refused");
		const path out = dir / "out";
		const Result r = tfservoRun(
			quote((dir / "run.ini").string()) + " --quiet '--set=robot.dq_max=[100 100 100 100 120 120 120]' --out " +
			quote(out.string()));
		ASSERT_EQ(r.exit_code, 0) << r.err;
		runs.push_back(out);
	}
	for (const path& a : runs)
	{
		SCOPED_TRACE(a.string());
		const path b = a.string() + "_again";
		const Result r = tfservoRun(quote((a / "effective.ini").string()) + " --quiet --out " + quote(b.string()));
		ASSERT_EQ(r.exit_code, 0) << r.err;
		EXPECT_EQ(test::readFile(a / "trace.csv"), test::readFile(b / "trace.csv"));
		EXPECT_EQ(test::readFile(a / "effective.ini"), test::readFile(b / "effective.ini"));
	}
}

TEST(RunCli, UnreadableMeshesAreBoxesWithAWarning)
{
	// A mesh inside the URDF's folder that Assimp cannot read (before: the
	// run failed when its .3Dscene was saved, exit code 1 and MRPT's call
	// stack as the message).
	const path dir = userArm("arm_broken_mesh", [](std::string& urdf) {
		replaceOnce(
			urdf, "<link name=\"link3\">",
			"<link name=\"link3\"><visual><geometry><mesh filename=\"meshes/broken.stl\"/></geometry></visual>");
	});
	test::fs::create_directories(dir / "meshes");
	std::ofstream(dir / "meshes" / "broken.stl") << "these bytes are no mesh\n";
	const path out = dir / "out";
	const Result r = tfservoRun(
		quote((dir / "run.ini").string()) + " --set output.rawlog=false --verbosity WARN --out " + quote(out.string()));
	ASSERT_EQ(r.exit_code, 0) << r.err;
	EXPECT_NE(nlohmann::json::parse(test::readFile(out / "summary.json"))["status"], "error");
	EXPECT_TRUE(test::fs::exists(out / "panda_point.3Dscene"));
	// MRPT's logger prints warnings on stdout: one line for the mesh.
	std::istringstream lines(r.out);
	int mentions = 0;
	for (std::string line; std::getline(lines, line);) mentions += line.find("broken.stl") != std::string::npos;
	EXPECT_EQ(mentions, 1) << r.out;
	const std::size_t warning = r.out.find("<link name=\"link3\"> mesh 'meshes/broken.stl' (");
	ASSERT_NE(warning, std::string::npos) << r.out;
	EXPECT_LT(r.out.find("; drawn as a box of 0.05 m", warning), r.out.find('\n', warning)) << r.out;
	EXPECT_EQ(r.err, "");
}
