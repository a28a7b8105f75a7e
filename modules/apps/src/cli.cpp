#include <tfservo/apps/cli.h>
#include <tfservo/config/ConfigError.h>

#include <iostream>
#include <string>
#include <vector>

namespace tfservo::apps
{
std::string shellWord(const std::string& s)
{
	const bool plain = !s.empty() && s.find_first_not_of(
										 "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%") ==
										 std::string::npos;
	if (plain) return s;
	std::string q = "'";
	for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
	return q + "'";
}

const char* version() { return TFSERVO_VERSION; }

void parseCommandLine(TCLAP::CmdLine& cmd, int argc, const char** argv)
{
	// TCLAP, with ' ' as its delimiter, takes `--name value` only: a GNU
	// style `--name=value` becomes the two words (a value may itself start
	// with --, e.g. --slurm-sbatch-arg=--time=10).
	std::vector<std::string> args;
	for (int i = 0; i < argc; ++i)
	{
		const std::string a = argv[i];
		const auto eq = a.find('=');
		if (i > 0 && a.rfind("--", 0) == 0 && eq != std::string::npos && eq > 2)
		{
			args.push_back(a.substr(0, eq));
			args.push_back(a.substr(eq + 1));
		}
		else
			args.push_back(a);
	}
	// MRPT's TCLAP prints the problem and returns false both for a bad
	// command line and for --help / --version.
	std::vector<const char*> words;
	for (const auto& a : args) words.push_back(a.c_str());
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
		std::cerr << program << ": error: " << e.what() << "\n";
		return 1;
	}
}

}  // namespace tfservo::apps
