#include "tfservo/experiment/OutputFolder.h"

#include <tfservo/config/ConfigText.h>
#include <tfservo/config/readers.h>
#include <tfservo/experiment/ExperimentOptions.h>

#include <fcntl.h>
#include <linux/magic.h>
#include <pthread.h>
#include <sys/statfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <utility>
#include <vector>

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

namespace
{
/// The lock files this process holds, closed in every process it forks
/// (pthread_atfork): a child's copy of a descriptor would keep the open
/// file's lock after this process ends (a campaign killed while its runs
/// are dying), and a child holds no output folder of its parent's.
std::mutex g_held_mutex;
std::vector<std::pair<const OutputLock*, int>>* g_held = nullptr;  ///< never freed: a fork may come at exit

void holdLock(const OutputLock* lock, int fd)
{
	static const bool handlers = [] {
		g_held = new std::vector<std::pair<const OutputLock*, int>>;
		pthread_atfork(
			[] { g_held_mutex.lock(); }, [] { g_held_mutex.unlock(); },
			[] {
				for (const auto& held : *g_held) ::close(held.second);
				g_held->clear();
				g_held_mutex.unlock();
			});
		return true;
	}();
	(void)handlers;
	const std::lock_guard<std::mutex> guard(g_held_mutex);
	g_held->emplace_back(lock, fd);
}

/// Closes `lock`'s file unless a fork closed it already (this process is
/// the child of the one that took it).
void releaseLock(const OutputLock* lock)
{
	const std::lock_guard<std::mutex> guard(g_held_mutex);
	for (auto held = g_held->begin(); held != g_held->end(); ++held)
		if (held->first == lock)
		{
			::close(held->second);
			g_held->erase(held);
			return;
		}
}

/// Who holds the lock on `fd`'s file: a POSIX lock's process (an earlier
/// tfservo's), else the pid its holder wrote in it; 0 when unknown.
long lockHolder(int fd)
{
	struct flock holder = {};
	holder.l_type = F_WRLCK;
	holder.l_whence = SEEK_SET;
	if (fcntl(fd, F_OFD_GETLK, &holder) == 0 && holder.l_type != F_UNLCK && holder.l_pid > 0) return holder.l_pid;
	char text[24] = {};
	if (pread(fd, text, sizeof(text) - 1, 0) <= 0) return 0;
	return std::max(0L, std::strtol(text, nullptr, 10));
}
}  // namespace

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
	// An open file description's lock (F_OFD_SETLK), not flock and not a
	// process's POSIX record lock: a second lock of this same process (two
	// Python sessions, a run inside a campaign's callback) conflicts with it,
	// and closing that second file does not drop this one's lock, as both do
	// with a POSIX lock; and it conflicts with the POSIX locks of an earlier
	// tfservo, which flock does not. The kernel releases it when the process
	// ends, however it ends.
	struct flock whole = {};
	whole.l_type = F_WRLCK;
	whole.l_whence = SEEK_SET;
	if (fcntl(fd_, F_OFD_SETLK, &whole) == 0)
	{
		// The pid, for the message of a writer refused: F_OFD_GETLK names no
		// process. A failure to write it (a full disk) only costs that.
		const std::string pid = std::to_string(getpid()) + "\n";
		if (ftruncate(fd_, 0) != 0 || pwrite(fd_, pid.data(), pid.size(), 0) < 0)
		{}
		holdLock(this, fd_);
		return;
	}
	const long holder = lockHolder(fd_);
	::close(fd_);
	fd_ = -1;
	throw config::ConfigError(
		option, "", "", dir,
		"a folder no other run or campaign is writing (process " + (holder > 0 ? std::to_string(holder) : "?") +
			" holds " + path + "; wait for it to end, or choose another " + option + ")");
}

OutputLock::~OutputLock()
{
	if (fd_ >= 0) releaseLock(this);  // closing the file releases the lock
}

}  // namespace tfservo::experiment
