/// Programs started from an argument vector (experiment::runProgram): each
/// word reaches the program as it is, no shell reads it, how the program
/// ended is told; and the figures' text (experiment::gnuplotString) reaches
/// gnuplot's SVG as it is, or in printable's form for what is no printable
/// UTF-8, whatever it holds, without running anything.

#include <tfservo/core/text.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/experiment/Program.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

using namespace tfservo;
using experiment::runProgram;
namespace fs = std::filesystem;

namespace
{
/// Text a shell or gnuplot would read as something else, with the commands
/// it holds touching `canary`.
std::vector<std::string> hostileTexts(const fs::path& canary)
{
	const std::string c = canary.string();
	return {
		"`touch " + c + "`",
		"$(touch " + c + ")",
		"system(\"touch " + c + "\")",
		"'; system('touch " + c + "') #",
		"\" . system(\"touch " + c + "\") . \"",
		"@GPVAL_PWD and @ARG0",
		"it's 'quoted'",
		"'''begins with quotes, holds ''two'' and ends with one'",
		"''",
		"ends in a backslash \\",
		"\\n is no newline, \\\\ two backslashes",
		"a\nline break\r\tand controls \x01\x7f",
		"not UTF-8: \xff\xfe, cut \xc3",
		"é € 😀",
		"100 %s %d%%",
		"<b>&amp;</b>",
		";"};
}

/// The text of each <text> element of an SVG, its character references read.
std::vector<std::string> svgTexts(const fs::path& svg)
{
	const std::string s = test::readFile(svg);
	std::vector<std::string> texts;
	static const std::regex element("<text>([^<]*)</text>");
	for (std::sregex_iterator m(s.begin(), s.end(), element), end; m != end; ++m)
	{
		std::string t = (*m)[1].str();
		for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
				 {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}})
			for (std::size_t at = 0; (at = t.find(from, at)) != std::string::npos; at += to.size())
				t.replace(at, from.size(), to);
		texts.push_back(t);
	}
	return texts;
}
}  // namespace

TEST(Program, WordsReachTheProgramAsTheyAre)
{
	const fs::path canary = test::scratch("program_canary");
	std::vector<std::string> words = hostileTexts(canary);
	words.insert(words.end(), {"", " ", "*", "-n", "a b", "; touch " + canary.string()});
	std::vector<std::string> argv = {"printf", "%s\\0"};
	argv.insert(argv.end(), words.begin(), words.end());
	const experiment::ProgramResult r = runProgram(argv);
	EXPECT_EQ(r.exit_code, 0) << r.output;
	std::vector<std::string> received;
	for (std::size_t begin = 0, end; (end = r.output.find('\0', begin)) != std::string::npos; begin = end + 1)
		received.push_back(r.output.substr(begin, end - begin));
	EXPECT_EQ(received, words);
	EXPECT_FALSE(fs::exists(canary));
}

TEST(Program, HowItEndedAndWhereItRan)
{
	EXPECT_EQ(runProgram({"false"}).exit_code, 1);
	EXPECT_EQ(
		runProgram({"python3", "-c", "import os, signal; os.kill(os.getpid(), signal.SIGKILL)"}).exit_code, 128 + 9);

	const auto missing = runProgram({"tfservo-no-such-program", "x"});
	EXPECT_EQ(missing.exit_code, 127);
	EXPECT_EQ(missing.output, "cannot start tfservo-no-such-program: No such file or directory");

	const fs::path dir = test::scratch("program_cwd");
	fs::create_directories(dir);
	const auto here = runProgram({"pwd", "-P"}, dir.string());
	EXPECT_EQ(here.exit_code, 0);
	EXPECT_EQ(here.output, fs::canonical(dir).string() + "\n");
	const auto nowhere = runProgram({"pwd"}, (dir / "none").string());
	EXPECT_EQ(nowhere.exit_code, 127);
	EXPECT_NE(nowhere.output.find(" in " + (dir / "none").string() + ": No such file or directory"), std::string::npos)
		<< nowhere.output;

	// Into a file: stdout and stderr, in order; a link there is refused.
	const fs::path log = dir / "log.txt";
	const auto logged = runProgram(
		{"python3", "-c", "import sys; print('out', flush=True); print('err', file=sys.stderr)"}, "", log.string());
	EXPECT_EQ(logged.exit_code, 0);
	EXPECT_EQ(logged.output, "");
	EXPECT_EQ(test::readFile(log), "out\nerr\n");
	fs::create_symlink(log, dir / "link.txt");
	EXPECT_THROW(runProgram({"true"}, "", (dir / "link.txt").string()), std::runtime_error);
	EXPECT_EQ(test::readFile(log), "out\nerr\n");
}

TEST(Figures, AnyTextIsDrawnAsItIsAndRunsNothing)
{
	const fs::path canary = test::scratch("figures_canary");
	const fs::path dir = test::scratch("figures_text");
	std::vector<experiment::Figure> figures;
	const std::vector<std::string> texts = hostileTexts(canary);
	for (std::size_t i = 0; i < texts.size(); ++i)
	{
		const std::string q = experiment::gnuplotString(texts[i]);
		figures.push_back(
			{"f" + std::to_string(i),
			 "set termoption noenhanced\nset title " + q + "\nset xlabel " + q + "\nplot x title " + q});
	}
	// A file name with quotes and substitutions is one file of that name
	// (gnuplot runs in `dir`, where the command would touch).
	const std::string name = "'it's `touch canary` $(touch canary)";
	figures.push_back({name, "plot x"});
	try
	{
		experiment::drawFigures(dir.string(), "", figures);
	}
	catch (const experiment::PlotError& e)
	{
		FAIL() << e.what() << "\n" << test::readFile(dir / "gnuplot.log");
	}
	EXPECT_FALSE(fs::exists(canary));
	EXPECT_FALSE(fs::exists(dir / "canary"));
	EXPECT_TRUE(fs::is_regular_file(dir / (name + ".svg")));
	for (std::size_t i = 0; i < texts.size(); ++i)
	{
		SCOPED_TRACE(printable(texts[i]));
		const fs::path svg = dir / ("f" + std::to_string(i) + ".svg");
		EXPECT_EQ(firstInvalidUtf8(test::readFile(svg)), std::string::npos);
		std::size_t found = 0;
		for (const auto& t : svgTexts(svg)) found += t == printable(texts[i]);
		EXPECT_EQ(found, 3u) << "the title, the axis label and the key";
	}
}
