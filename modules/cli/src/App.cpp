#include "tfservo/cli/App.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/core/text.h>

#include <cstddef>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "CommandLine.h"

namespace tfservo::cli
{
namespace
{
/// TCLAP's errors as every other bad input is told: one line, here with
/// the --help hint, instead of its error, short usage and hint (5 lines).
class OneLineErrors : public TCLAP::StdOutput
{
   public:
	void failure(TCLAP::CmdLineInterface& cmd, TCLAP::ArgException& e) override
	{
		const std::string program = std::filesystem::path(cmd.getProgramName()).filename().string();
		// what() is "<argument> -- <error>"; the argument is "undefined"
		// for an error of the whole line (e.g. too many arguments).
		const std::string what = e.what();
		const std::string arg = what.substr(0, what.find(" -- "));
		std::cerr << program << ": " << (arg == "undefined" ? "" : oneLine(arg) + ": ") << oneLine(e.error())
				  << " (see " << program << " --help)\n";
	}
};
}  // namespace

void parseCommandLine(TCLAP::CmdLine& cmd, int argc, const char** argv)
{
	// TCLAP, with ' ' as its delimiter, takes `--name value` only: a GNU
	// style `--name=value` becomes the two words (a value may itself start
	// with --, e.g. --slurm-sbatch-arg=--time=10), and "-j2" becomes "-j 2"
	// for every one-letter option that takes a value.
	std::vector<std::string> args;
	bool options = true;
	for (int i = 0; i < argc; ++i)
	{
		const std::string a = argv[i];
		if (a == "--") options = false;
		const auto eq = a.find('=');
		if (i > 0 && options && a.rfind("--", 0) == 0 && eq != std::string::npos && eq > 2)
		{
			args.push_back(a.substr(0, eq));
			args.push_back(a.substr(eq + 1));
			continue;
		}
		args.push_back(a);
		if (i == 0 || !options || a.size() <= 2 || a[0] != '-' || a[1] == '-') continue;
		for (const TCLAP::Arg* arg : cmd.getArgList())
			if (arg->isValueRequired() && arg->getFlag() == a.substr(1, 1))
			{
				args.back().resize(2);
				args.push_back(a.substr(2));
				break;
			}
	}
	// MRPT's TCLAP prints the problem and returns false both for a bad
	// command line and for --help / --version.
	std::vector<const char*> words;
	for (const auto& a : args) words.push_back(a.c_str());
	// The output the CmdLine made for itself, it deletes only while unset.
	static OneLineErrors output;
	if (cmd.getOutput() != &output) delete cmd.getOutput();
	cmd.setOutput(&output);
	if (cmd.parse(static_cast<int>(words.size()), words.data())) return;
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

}  // namespace tfservo::cli
