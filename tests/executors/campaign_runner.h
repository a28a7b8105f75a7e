#pragma once
/// tfservo-campaign run from the tests, in the foreground or the background.

#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace tfservo::test
{
/// tfservo-campaign FILE --out OUT EXTRA, its output captured.
inline CommandResult runCampaignCommand(const fs::path& file, const fs::path& out, const std::string& extra = "")
{
	return shell(
		std::string(TFSERVO_CAMPAIGN_EXE) + " " + quote(file.string()) + " --out " + quote(out.string()) + " " + extra);
}

/// tfservo-campaign FILE --out OUT -j 2 --quiet started in the background
/// (to be signalled); its pid.
inline pid_t startCampaign(const fs::path& file, const fs::path& out)
{
	const pid_t pid = fork();
	if (pid == 0)
	{
		execl(
			TFSERVO_CAMPAIGN_EXE, TFSERVO_CAMPAIGN_EXE, file.c_str(), "--out", out.c_str(), "-j", "2", "--quiet",
			static_cast<char*>(nullptr));
		_exit(127);
	}
	return pid;
}

/// startCampaign, then `signal` to it once `ready()` holds (within 60 s)
/// and `settle` has passed; its waitpid status, -1 if it did not start.
template <class Ready>
int signalledCampaign(
	const fs::path& file, const fs::path& out, Ready ready, int signal,
	std::chrono::milliseconds settle = std::chrono::milliseconds(0))
{
	const pid_t pid = startCampaign(file, out);
	if (pid < 0) return -1;
	waitUntil(ready, std::chrono::seconds(60), std::chrono::milliseconds(5));
	std::this_thread::sleep_for(settle);
	kill(pid, signal);
	int status = 0;
	waitpid(pid, &status, 0);
	return status;
}

/// Random starts need a target placed in each start's camera frame, as
/// ini/paper-guessed's (ini/campaigns/random_starts.ini says why).
inline std::string base(const std::string& experiment)
{
	return std::string(TFSERVO_SOURCE_DIR) + "/ini/paper-guessed/" + experiment + ".ini";
}

/// campaign.csv without its wall_time_s column, by run name.
inline std::map<std::string, std::vector<std::string>> results(const fs::path& csv)
{
	std::map<std::string, std::vector<std::string>> rows;
	for (auto cells : csvRows(csv))
	{
		EXPECT_EQ(cells.size(), 9u);
		cells.erase(cells.begin() + 7);
		const std::string name = cells.at(0);
		EXPECT_FALSE(rows.count(name)) << "duplicate row " << name;
		rows[name] = cells;
	}
	return rows;
}

inline std::vector<std::string> lines(const fs::path& file)
{
	std::vector<std::string> v;
	std::ifstream in(file);
	for (std::string line; std::getline(in, line);) v.push_back(line);
	return v;
}

/// Two methods x 4 paired starts, exact projection.
inline std::string pairedBody(const std::string& outputs, const std::string& set = "features.source=projection")
{
	return "run_outputs = " + outputs + "\n[random.m]\nbase = " + base("table1_thresholds") +
		   "\ncount = 4\nseed = 2\nset = [" + set + "]\ncontroller.secondary = none thresholds\n";
}

}  // namespace tfservo::test
