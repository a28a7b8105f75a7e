#include "tfservo/record/JsonLines.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tfservo::record
{
namespace
{
std::runtime_error failure(const std::string& path, const std::string& what)
{
	return std::runtime_error(path + ": " + what + " (" + std::strerror(errno) + ")");
}

/// The size of the file's complete lines: up to its last newline.
off_t completeSize(int fd)
{
	struct stat st;
	if (fstat(fd, &st) != 0) return -1;
	off_t end = st.st_size;
	char c = 0;
	while (end > 0 && pread(fd, &c, 1, end - 1) == 1 && c != '\n') --end;
	return end;
}

/// flock(2) on `fd` for a scope. Writers of other processes may share the
/// file (tfservo.run_planned's runs): their appends hold it shared, the cut
/// of a torn line exclusive, so that no cut takes a line appended meanwhile.
/// Best effort: a file system without locks leaves the writes unlocked.
class FileLock
{
   public:
	FileLock(int fd, int operation) : fd_(fd)
	{
		while (flock(fd_, operation) != 0 && errno == EINTR)
		{}
	}
	~FileLock() { flock(fd_, LOCK_UN); }
	FileLock(const FileLock&) = delete;
	FileLock& operator=(const FileLock&) = delete;

   private:
	int fd_;
};
}  // namespace

JsonLinesWriter::JsonLinesWriter(const std::string& path, bool truncate) : path_(path)
{
	fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW | (truncate ? O_TRUNC : 0), 0644);
	if (fd_ < 0) throw failure(path, "cannot open for appending");
	{
		const FileLock exclusive(fd_, LOCK_EX);
		struct stat st;
		const off_t complete = completeSize(fd_);
		if (complete < 0 || fstat(fd_, &st) != 0 || (complete < st.st_size && ftruncate(fd_, complete) != 0))
		{
			const auto e = failure(path, "cannot cut off a torn last line");
			::close(fd_);
			throw e;
		}
	}
	// Until the thread is parked on wake_, its start-up may hold the
	// allocator's locks (AddressSanitizer's has no fork handler): a fork
	// then would leave the child waiting on them forever.
	std::unique_lock<std::mutex> lock(mutex_);
	sync_ = std::thread([this] { syncLoop(); });
	wake_.wait(lock, [this] { return waiting_; });
}

JsonLinesWriter::~JsonLinesWriter()
{
	stopSync();
	if (fd_ >= 0) ::close(fd_);
}

void JsonLinesWriter::append(const std::string& line)
{
	const std::string text = line + "\n";
	std::lock_guard<std::mutex> lock(mutex_);
	if (!error_.empty()) throw std::runtime_error(error_);
	const FileLock shared(fd_, LOCK_SH);
	// O_APPEND puts it at the end. A short write (a full disk, a size
	// limit) sets no errno: the rest is written again, which completes the
	// line or fails with the real reason (a torn line is cut off on reopening).
	for (std::size_t done = 0; done < text.size();)
	{
		const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
		if (n < 0 && errno == EINTR) continue;
		if (n <= 0) throw failure(path_, "write error");
		done += static_cast<std::size_t>(n);
	}
	++written_;
	wake_.notify_all();
}

void JsonLinesWriter::close()
{
	stopSync();
	const int fd = fd_;
	fd_ = -1;
	if (fd >= 0 && (::fsync(fd) != 0 || ::close(fd) != 0)) throw failure(path_, "write error");
	if (!error_.empty()) throw std::runtime_error(error_);
}

void JsonLinesWriter::syncLoop()
{
	std::unique_lock<std::mutex> lock(mutex_);
	waiting_ = true;
	wake_.notify_all();
	while (true)
	{
		wake_.wait(lock, [this] { return closing_ || written_ > synced_; });
		if (closing_) return;
		const std::uint64_t target = written_;
		lock.unlock();
		const bool ok = ::fdatasync(fd_) == 0;
		const std::string why = ok ? "" : std::strerror(errno);
		lock.lock();
		if (!ok && error_.empty()) error_ = path_ + ": write error (" + why + ")";
		synced_ = target;
	}
}

void JsonLinesWriter::stopSync()
{
	if (!sync_.joinable()) return;
	{
		std::lock_guard<std::mutex> lock(mutex_);
		closing_ = true;
	}
	wake_.notify_all();
	sync_.join();
}

std::vector<std::string> readCompleteLines(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	std::ostringstream s;
	s << in.rdbuf();
	const std::string text = s.str();
	std::vector<std::string> lines;
	std::size_t begin = 0;
	for (std::size_t nl; (nl = text.find('\n', begin)) != std::string::npos; begin = nl + 1)
		if (nl > begin) lines.push_back(text.substr(begin, nl - begin));
	return lines;
}

}  // namespace tfservo::record
