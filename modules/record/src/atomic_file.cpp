#include "tfservo/record/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

namespace tfservo::record
{
std::string systemError() { return std::strerror(errno); }

namespace
{
constexpr std::size_t kBufferBytes = 1 << 16;
}

AtomicFile::AtomicFile(std::string path, Durability durability)
	: path_(std::move(path)), tmp_(path_ + ".tmp"), durability_(durability)
{
	// A stale temporary file (or a symlink of that name) is removed, and the
	// new one must be ours: O_EXCL creates it, O_NOFOLLOW refuses a link.
	::unlink(tmp_.c_str());
	fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
	if (fd_ < 0) fail("cannot create a temporary file beside it");
	buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile()
{
	if (!pending_) return;
	if (fd_ >= 0) ::close(fd_);
	::unlink(tmp_.c_str());
}

void AtomicFile::fail(const char* what)
{
	const std::string why = systemError();
	if (fd_ >= 0) ::close(fd_);
	fd_ = -1;
	pending_ = false;
	::unlink(tmp_.c_str());
	throw std::runtime_error(path_ + ": " + what + " (" + why + ")");
}

void AtomicFile::writeOut(std::string_view text)
{
	for (std::size_t done = 0; done < text.size();)
	{
		const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
		if (n < 0 && errno == EINTR) continue;
		if (n <= 0) fail("write error");
		done += static_cast<std::size_t>(n);
	}
}

AtomicFile& AtomicFile::operator<<(std::string_view text)
{
	if (buffer_.size() + text.size() > kBufferBytes)
	{
		writeOut(buffer_);
		buffer_.clear();
	}
	if (text.size() > kBufferBytes)
		writeOut(text);
	else
		buffer_ += text;
	return *this;
}

void AtomicFile::commit()
{
	writeOut(buffer_);
	std::string().swap(buffer_);
	if (durability_ == Durability::Synced && ::fsync(fd_) != 0) fail("write error");
	const int fd = fd_;
	fd_ = -1;
	if (::close(fd) != 0) fail("write error");
	if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename the temporary file to it");
	pending_ = false;
	if (durability_ == Durability::Synced)
	{
		// The rename is on disk once the folder is.
		const std::string dir = std::filesystem::path(path_).parent_path().string();
		const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
		const bool synced = dfd >= 0 && ::fsync(dfd) == 0;
		const std::string why = systemError();
		if (dfd >= 0) ::close(dfd);
		if (!synced) throw std::runtime_error(path_ + ": write error (" + why + ", syncing its folder)");
	}
}

void writeFileAtomically(const std::string& path, const std::string& text, Durability durability)
{
	AtomicFile file(path, durability);
	file << text;
	file.commit();
}

}  // namespace tfservo::record
