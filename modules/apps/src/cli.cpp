#include <tfservo/apps/cli.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>

#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

namespace tfservo::apps
{
const char* version() { return TFSERVO_VERSION; }

void parseCommandLine(TCLAP::CmdLine& cmd, int argc, const char** argv)
{
	// "-j2" as "-j 2", for every one-letter option that takes a value
	// (TCLAP wants the space).
	std::vector<std::string> args(argv, argv + argc);
	for (std::size_t i = 1; i < args.size(); ++i)
	{
		if (args[i] == "--") break;
		if (args[i].size() <= 2 || args[i][0] != '-' || args[i][1] == '-') continue;
		for (const TCLAP::Arg* arg : cmd.getArgList())
			if (arg->isValueRequired() && arg->getFlag() == args[i].substr(1, 1))
			{
				args.insert(args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args[i].substr(2));
				args[i].resize(2);
				++i;
				break;
			}
	}
	std::vector<const char*> split;
	for (const std::string& a : args) split.push_back(a.c_str());
	// MRPT's TCLAP prints the problem and returns false both for a bad
	// command line and for --help / --version.
	if (cmd.parse(static_cast<int>(split.size()), split.data())) return;
	for (int i = 1; i < argc; ++i)
	{
		const std::string a = argv[i];
		if (a == "-h" || a == "--help" || a == "--version") throw ExitRequest{0};
	}
	throw ExitRequest{2};
}

int guardedMain(const char* program, const std::function<int()>& body)
{
	try
	{
		return body();
	}
	catch (const ExitRequest& e)
	{
		return e.code;
	}
	catch (const config::ConfigError& e)
	{
		std::cerr << program << ": " << e.what() << "\n";
		return 2;
	}
	catch (const std::exception& e)
	{
		std::cerr << program << ": error: " << oneLine(e.what()) << "\n";
		return 1;
	}
}

}  // namespace tfservo::apps
