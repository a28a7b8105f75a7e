/// What every command shares: a bad command line (TCLAP's own errors) is
/// one line with the --help hint, exit code 2 and nothing created; and
/// tfservo-gantry's input files, read as tfservo-run's are (an unknown
/// section is refused).

#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace
{
using namespace tfservo;
using test::quote;
using test::shell;

/// Exit code 2, one line holding `expected`, and an empty current folder.
void expectBadInput(const std::string& exe, const std::string& args, const std::string& expected)
{
	const test::fs::path dir = test::scratch("commands_bad");
	test::fs::remove_all(dir);
	test::fs::create_directories(dir);
	const auto r = shell("cd " + quote(dir.string()) + " && " + exe + " " + args);
	EXPECT_EQ(r.exit_code, 2) << exe << " " << args << "\n" << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << exe << " " << args << "\n" << r.err;
	EXPECT_NE(r.err.find(expected), std::string::npos) << exe << " " << args << "\n" << r.err;
	EXPECT_TRUE(r.out.empty()) << r.out;
	EXPECT_TRUE(test::fs::is_empty(dir)) << exe << " " << args;
}

const std::vector<std::string>& commands()
{
	static const std::vector<std::string> exes = {
		TFSERVO_RUN_EXE, TFSERVO_CAMPAIGN_EXE, TFSERVO_PLOT_EXE, TFSERVO_TARGET_EXE, TFSERVO_GANTRY_EXE};
	return exes;
}

std::string name(const std::string& exe) { return test::fs::path(exe).filename().string(); }

TEST(Commands, UsageErrorsAreOneLineWithTheHelpHint)
{
	// Before: TCLAP's five lines (the error, a usage, the hint) and exit 1.
	for (const std::string& exe : commands())
	{
		// All but tfservo-target take a file first (an unknown option
		// first is taken for it).
		const std::string file = exe == TFSERVO_TARGET_EXE ? "" : "x.ini ";
		expectBadInput(
			exe, file + "--frobnicate",
			name(exe) + ": --frobnicate: Couldn't find match for argument (see " + name(exe) + " --help)");
		expectBadInput(
			exe, "x.ini y.ini z.ini", ".ini: Couldn't find match for argument (see " + name(exe) + " --help)");
	}
	// A value missing after the option that needs it, and a second value.
	expectBadInput(
		TFSERVO_TARGET_EXE, "--id",
		"tfservo-target: -i (--id): Missing a value for this argument! (see tfservo-target --help)");
	expectBadInput(TFSERVO_GANTRY_EXE, "a.ini b.ini", "(see tfservo-gantry --help)");
	for (const std::string& exe : commands()) EXPECT_EQ(shell(exe + " --help").exit_code, 0) << exe;
}

TEST(Commands, GantryRefusesAnUnknownSection)
{
	// Before: a misspelt [robot] read as the defaults, exit code 0.
	const test::fs::path ini = test::scratch("gantry_robots.ini");
	std::ofstream(ini) << "[robots]\nq_init = [0 0 0 0 10 0]\n";
	expectBadInput(
		TFSERVO_GANTRY_EXE, quote(ini.string()),
		ini.string() + ": [robots]: expected a known section (did you mean [robot]?)");
	// An experiment file is read for its [robot].
	const auto r = shell(std::string(TFSERVO_GANTRY_EXE) + " " + quote(test::paperIni("table1_position")));
	EXPECT_EQ(r.exit_code, 0) << r.err;
	EXPECT_NE(
		r.out.find("q (mm mm mm deg deg deg) = [740.000 -241.000 -495.000 22.000 3.000 -45.000]"), std::string::npos)
		<< r.out;
}

}  // namespace
