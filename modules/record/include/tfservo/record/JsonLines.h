#pragma once
/// An append-only JSON Lines file (one document a line, such as a campaign's
/// runs.jsonl) that a kill at any moment leaves readable: each line goes to
/// the file whole, with one write() of the line and its newline (another
/// for its rest only after a short write, the disk full), as soon as it is
/// appended, so a killed process loses no line it appended (the kernel has
/// it); at most the line being written when the machine itself stops is
/// torn, and readers skip a last line without its newline.
///
/// Durability against a power cut comes from fsync, which costs milliseconds
/// a call on a virtual disk (3.6 ms measured here, more than a summary-only
/// run): a background thread fsyncs the file whenever lines were written
/// since its last fsync (group commit), so append() never waits for the
/// disk and every line is on the disk a few milliseconds after it was
/// written; close() waits for the last fsync.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace tfservo::record
{
class JsonLinesWriter
{
   public:
	/// Opens `path` for appending, creating it; `truncate` empties it first.
	/// A torn last line (no final newline, from a kill) is cut off, so that
	/// the next line starts a line of its own. Throws std::runtime_error
	/// naming `path` when it cannot be opened. Returns once the fsync thread
	/// waits for its first line, so that a fork() after it (a campaign's
	/// workers) never copies a lock the starting thread holds.
	JsonLinesWriter(const std::string& path, bool truncate);
	/// Closes without throwing (call close() to learn of a failure).
	~JsonLinesWriter();
	JsonLinesWriter(const JsonLinesWriter&) = delete;
	JsonLinesWriter& operator=(const JsonLinesWriter&) = delete;

	/// Writes `line` (one JSON document without a newline) and its newline;
	/// throws std::runtime_error naming the file when the write or an
	/// earlier fsync failed.
	void append(const std::string& line);
	/// Waits until every appended line is fsync'd, then closes; throws
	/// std::runtime_error naming the file on any failure.
	void close();

	const std::string& path() const { return path_; }

   private:
	void syncLoop();
	void stopSync();

	std::string path_;
	int fd_ = -1;
	std::mutex mutex_;
	std::condition_variable wake_;
	std::uint64_t written_ = 0;	 ///< lines written
	std::uint64_t synced_ = 0;	///< lines known to be on the disk
	bool closing_ = false;
	bool waiting_ = false;	///< the sync thread has started and waits
	std::string error_;	 ///< the first failure of the sync thread
	std::thread sync_;
};

/// The complete lines of a JSON Lines file, without their newlines, in
/// file order; a last line without its newline (torn) is left out, and so
/// are empty lines. A missing file has no lines.
std::vector<std::string> readCompleteLines(const std::string& path);

}  // namespace tfservo::record
