#include <tfservo/apps/cli.h>
#include <tfservo/config/ConfigError.h>

#include <iostream>
#include <string>

namespace tfservo::apps
{
const char* version() { return TFSERVO_VERSION; }

void parseCommandLine(TCLAP::CmdLine& cmd, int argc, const char** argv)
{
	// MRPT's TCLAP prints the problem and returns false both for a bad
	// command line and for --help / --version.
	if (cmd.parse(argc, argv)) return;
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
		std::cerr << program << ": error: " << e.what() << "\n";
		return 1;
	}
}

}  // namespace tfservo::apps
