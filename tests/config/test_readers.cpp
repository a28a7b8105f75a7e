/// INI readers: exact number round trips, inline comments, every value
/// read written so that it reads back the same, vector lengths, ranges and
/// choices, and the closest-name suggestion for typos.

#include <tfservo/config/ConfigText.h>
#include <tfservo/config/readers.h>
#include <tfservo/core/text.h>

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

using namespace tfservo::config;

namespace
{
mrpt::config::CConfigFileMemory ini(const std::string& body) { return mrpt::config::CConfigFileMemory("[s]\n" + body); }

template <class F>
std::string errorKey(F&& f)
{
	try
	{
		f();
	}
	catch (const ConfigError& e)
	{
		return e.key();
	}
	return "<no error>";
}
}  // namespace

TEST(Readers, FormatDoubleRoundTripsExactly)
{
	std::mt19937_64 rng(1);
	for (int k = 0; k < 100000; ++k)
	{
		double v;
		const std::uint64_t bits = rng();
		std::memcpy(&v, &bits, sizeof v);
		if (!std::isfinite(v)) continue;
		EXPECT_EQ(std::strtod(formatDouble(v).c_str(), nullptr), v);
	}
	EXPECT_EQ(formatDouble(760), "760");
	EXPECT_EQ(formatDouble(0.1), "0.1");
}

TEST(Readers, DegreesRoundTripExactly)
{
	std::mt19937 rng(2);
	std::uniform_real_distribution<double> deg(-360, 360);
	for (int k = 0; k < 100000; ++k)
	{
		const double rad = radiansFromDegrees(deg(rng));
		EXPECT_EQ(radiansFromDegrees(degreesFromRadians(rad)), rad);
	}
	for (const double deg : {22.0, 30.0, -45.0, 164.35, 89.64, -73.05, 0.1})
		EXPECT_EQ(formatDouble(degreesFromRadians(radiansFromDegrees(deg))), formatDouble(deg));
}

TEST(Readers, InlineCommentsAndBrackets)
{
	const auto c =
		ini("a = 1.5 ; m\nb = [1, 2 3]  # three\nc = 2 // mrpt style\nd = yes\n"
			"m = [1 2; 3 4] ; rows\n");
	EXPECT_EQ(readString(c, "s", "m", ""), "[1 2; 3 4]");
	EXPECT_EQ(readVector(c, "s", "m", {}, 4), (std::vector<double>{1, 2, 3, 4}));
	EXPECT_EQ(readDouble(c, "s", "a", 0), 1.5);
	EXPECT_EQ(readVector(c, "s", "b", {}, 3), (std::vector<double>{1, 2, 3}));
	EXPECT_EQ(readInt(c, "s", "c", 0), 2);
	EXPECT_TRUE(readBool(c, "s", "d", false));
	EXPECT_EQ(readDouble(c, "s", "missing", 4.25), 4.25);
}

TEST(Readers, BadValuesAreErrorsOnTheirKey)
{
	const auto c = ini("v = [1 2]\nx = 1.5abc\nr = 0.6\nn = 2.5\nw = maybe\nk = up\ne =\n");
	EXPECT_EQ(errorKey([&] { readVector(c, "s", "v", {0, 0, 0}, 3); }), "v");
	EXPECT_EQ(errorKey([&] { readDouble(c, "s", "x", 0); }), "x");
	EXPECT_EQ(errorKey([&] { readDouble(c, "s", "r", 0, Range::open(0, 0.5)); }), "r");
	EXPECT_EQ(errorKey([&] { readInt(c, "s", "n", 0); }), "n");
	EXPECT_EQ(errorKey([&] { readBool(c, "s", "w", false); }), "w");
	EXPECT_EQ(errorKey([&] { readChoice(c, "s", "k", "a", {"a", "b"}); }), "k");
	EXPECT_EQ(errorKey([&] { readDouble(c, "s", "e", 0); }), "e");
}

TEST(Readers, RangeDescriptionSaysWhatIsExpected)
{
	const auto c = ini("rho = 0.6\n");
	try
	{
		readDouble(c, "s", "rho", 0.1, Range::open(0, 0.5));
		FAIL();
	}
	catch (const ConfigError& e)
	{
		EXPECT_EQ(e.found(), "0.6");
		EXPECT_EQ(e.expected(), "a number in (0, 0.5)");
	}
}

TEST(Readers, UnknownKeySuggestsTheClosestName)
{
	const auto c = ini("lamda = 0.5\n");
	try
	{
		requireKnownKeys(c, "s", {"lambda", "beta", "alpha"});
		FAIL();
	}
	catch (const ConfigError& e)
	{
		EXPECT_EQ(e.key(), "lamda");
		EXPECT_NE(e.expected().find("did you mean 'lambda'"), std::string::npos);
	}
	EXPECT_EQ(closestMatch("q_inti", {"q_min", "q_init", "q_max"}), "q_init");
}

TEST(Readers, WrittenValuesReadBack)
{
	mrpt::config::CConfigFileMemory c;
	const double v[3] = {0.1, -2.5e-7, 1e300};
	writeValue(c, "s", "a_rather_long_key_name_here", formatVector(v, 3), "units");
	EXPECT_EQ(readVector(c, "s", "a_rather_long_key_name_here", {}, 3), (std::vector<double>{0.1, -2.5e-7, 1e300}));
	// Text that MRPT's "//" comments would change (found by the fuzzer: an
	// empty description read back as its own comment).
	for (const std::string text : {"", "see http://example.org", "a/b", "x y"})
	{
		writeValue(c, "s", "text", text, "doc");
		const mrpt::config::CConfigFileMemory back(c.getContent());
		EXPECT_EQ(readString(back, "s", "text", "<none>"), text) << c.getContent();
	}
}

TEST(Readers, EveryValueReadIsWrittenSoThatItReadsBackTheSame)
{
	// Values made of every printable ASCII character and some UTF-8 ones, at
	// the start, in the middle and at the end, beside what the readers act
	// on ("//", a backslash, brackets, comments after the value): each line
	// the syntax check accepts gives a value (rawValue, as the schemas read
	// it), which writeValue writes with a comment and without; that text
	// passes the same check and reads back to the same value (effective.ini:
	// `tfservo-run effective.ini` reproduces the run).
	std::vector<std::string> characters;
	for (char c = 0x20; c < 0x7f; ++c) characters.emplace_back(1, c);
	for (const char* u : {"\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x98\x80", "\xC2\xA0"}) characters.emplace_back(u);
	const std::vector<std::string> sides = {"", "a", "a b", "//", "\\", "[", "]", "http://x", " //", "\\ "};
	const std::vector<std::string> ends = {"", " ; a comment", " # a comment", " // a comment"};
	std::size_t accepted = 0, refused = 0;
	for (const auto& c : characters)
		for (const auto& before : sides)
			for (const auto& after : sides)
				for (const auto& end : ends)
				{
					const std::string line = before + c + after + end;
					std::optional<std::string> value;
					try
					{
						value = rawValue(ConfigText::fromText("[s]\ntext = " + line + "\n", "in.ini"), "s", "text");
					}
					catch (const ConfigError&)
					{
						++refused;
						continue;
					}
					++accepted;
					ASSERT_TRUE(value) << line;
					for (const std::string comment : {"its doc", ""})
					{
						mrpt::config::CConfigFileMemory out;
						writeValue(out, "s", "text", *value, comment);
						try
						{
							const auto back = ConfigText::fromText(out.getContent(), "effective.ini");
							ASSERT_EQ(rawValue(back, "s", "text"), value) << tfservo::printable(out.getContent());
						}
						catch (const ConfigError& e)
						{
							FAIL() << "read '" << line << "' as '" << *value << "', wrote "
								   << tfservo::printable(out.getContent()) << ": " << e.what();
						}
					}
				}
	// Both kinds happen: the refused lines are the syntax's (a continuation).
	EXPECT_GT(accepted, 30000u);
	EXPECT_GT(refused, 100u);
}
