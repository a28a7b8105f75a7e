#include "tfservo/experiment/OutputFolder.h"

#include <tfservo/config/ConfigText.h>
#include <tfservo/config/readers.h>
#include <tfservo/experiment/ExperimentOptions.h>

#include <fcntl.h>
#include <linux/magic.h>
#include <sys/statfs.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

namespace tfservo::experiment
{
namespace fs = std::filesystem;

void checkOutputFolder(const std::string& dir, const std::string& option)
{
	const auto bad = [&](const std::string& expected) { throw config::ConfigError(option, "", "", dir, expected); };
	const auto writable = [&](const fs::path& p) {
		if (access(p.c_str(), W_OK | X_OK) != 0)
			bad("a place this user can write (" + p.string() + ": " + std::strerror(errno) + ")");
		// Root passes access() there, and the kernel's own files refuse
		// what a run writes only once it runs.
		struct statfs fs_info = {};
		if (statfs(p.c_str(), &fs_info) == 0)
			for (const auto& [magic, name] : {std::pair{PROC_SUPER_MAGIC, "procfs"}, {SYSFS_MAGIC, "sysfs"}})
				if (fs_info.f_type == static_cast<decltype(fs_info.f_type)>(magic))
					bad("a folder on a disk (" + p.string() + " is on " + name + ")");
	};
	if (dir.empty()) bad("a folder");
	if (dir.size() >= PATH_MAX) bad("a path shorter than " + std::to_string(PATH_MAX) + " bytes");
	for (const fs::path& part : fs::path(dir))
		if (part.string().size() > NAME_MAX)
			bad("names of at most " + std::to_string(NAME_MAX) + " bytes (one has " +
				std::to_string(part.string().size()) + ")");
	std::error_code ec;
	if (fs::is_symlink(fs::symlink_status(dir, ec)) && !fs::exists(dir, ec))
		bad("a folder (it is a symlink to nothing: " + fs::read_symlink(dir, ec).string() + ")");
	if (fs::exists(dir, ec))
	{
		if (!fs::is_directory(dir, ec)) bad("a folder (it is a file)");
		writable(dir);
		return;
	}
	// The missing part is created from the deepest folder that exists.
	fs::path ancestor = fs::absolute(dir, ec).parent_path();
	while (!fs::exists(ancestor, ec) && ancestor != ancestor.parent_path()) ancestor = ancestor.parent_path();
	if (!fs::is_directory(ancestor, ec)) bad("a path through folders (" + ancestor.string() + " is a file)");
	writable(ancestor);
}

std::vector<std::string> runOutputs(const std::string& name)
{
	return {"effective.ini",  "effective.ini.tmp", "trace.csv",		  "summary.json",		 "summary.json.tmp",
			name + ".rawlog", name + "_Images",	   name + ".3Dscene", name + ".3Dscene.tmp", "plots"};
}

void prepareRunFolder(const std::string& dir, const std::string& name)
{
	const fs::path folder(dir);
	fs::create_directories(folder);
	std::vector<std::string> names = {name};
	// The earlier run's own name, from its effective.ini (only a valid name:
	// it is joined to the folder's path).
	try
	{
		const auto earlier =
			config::rawValue(config::ConfigText::fromFile((folder / "effective.ini").string()), "experiment", "name");
		if (earlier && isValidName(*earlier) && *earlier != name) names.push_back(*earlier);
	}
	catch (const config::ConfigError&)
	{
		// No earlier run there, or not one tfservo can read: nothing more to remove.
	}
	for (const std::string& n : names)
		for (const std::string& entry : runOutputs(n)) fs::remove_all(folder / entry);	// a link itself, not its target
}

OutputLock::OutputLock(const std::string& dir, const std::string& option)
{
	std::error_code ec;
	fs::create_directories(dir, ec);
	const std::string path = (fs::path(dir) / kFile).string();
	// O_NOFOLLOW: a symlink planted at the lock's name is refused, not followed.
	fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
	if (fd_ < 0)
		throw config::ConfigError(
			option, "", "", dir,
			std::string("a folder whose lock file can be opened (") + path + ": " + std::strerror(errno) + ")");
	// A POSIX record lock, not flock: it belongs to this process alone, so the
	// runs and workers a campaign forks do not keep it after the campaign
	// dies (their own death comes a moment later), and F_GETLK names the
	// holder.
	struct flock whole = {};
	whole.l_type = F_WRLCK;
	whole.l_whence = SEEK_SET;
	if (fcntl(fd_, F_SETLK, &whole) == 0) return;
	struct flock holder = whole;
	const bool known = fcntl(fd_, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
	::close(fd_);
	fd_ = -1;
	throw config::ConfigError(
		option, "", "", dir,
		"a folder no other run or campaign is writing (process " + (known ? std::to_string(holder.l_pid) : "?") +
			" holds " + path + "; wait for it to end, or choose another " + option + ")");
}

OutputLock::~OutputLock()
{
	if (fd_ >= 0) ::close(fd_);	 // releases the lock
}

}  // namespace tfservo::experiment
