#pragma once
/// Files that a reader never sees half written (summary.json, campaign.csv,
/// report.md, effective.ini, PNG images, the figures' data): the text goes
/// to PATH.tmp, then PATH.tmp is renamed to PATH. The rename replaces a
/// symlink at PATH, never writes through it.

#include <string>
#include <string_view>

namespace tfservo::record
{
/// How far a write goes before writeFileAtomically returns.
enum class Durability
{
	Written,  ///< checked through close: the system has the whole text
	/// also fsync'd, file and folder: on disk even if the machine stops
	/// next; for the files that are a run's result (summary.json,
	/// campaign.csv)
	Synced
};

/// Writes `text` to `path` through `path`.tmp and a rename; every step is
/// checked (write, fsync, close, rename) and a failure throws
/// std::runtime_error "PATH: write error (why)", leaving the old file, if
/// any, as it was and no temporary file behind.
void writeFileAtomically(const std::string& path, const std::string& text, Durability durability = Durability::Written);

/// A file written piece by piece that a reader sees whole or not at all,
/// for texts too big to hold in memory (a campaign's reports): the pieces
/// go to `path`.tmp through a buffer, commit() renames it to `path` as
/// writeFileAtomically does; destroyed uncommitted, it removes `path`.tmp.
/// Every failure throws std::runtime_error "PATH: write error (why)".
class AtomicFile
{
   public:
	explicit AtomicFile(std::string path, Durability durability = Durability::Written);
	~AtomicFile();
	AtomicFile(const AtomicFile&) = delete;
	AtomicFile& operator=(const AtomicFile&) = delete;

	AtomicFile& operator<<(std::string_view text);
	void commit();

   private:
	void writeOut(std::string_view text);
	[[noreturn]] void fail(const char* what);

	std::string path_, tmp_;
	Durability durability_;
	int fd_ = -1;
	bool pending_ = true;  ///< `path`.tmp is ours to remove
	std::string buffer_;
};

/// The one-line reason of the last failed system call (strerror(errno)).
std::string systemError();

}  // namespace tfservo::record
