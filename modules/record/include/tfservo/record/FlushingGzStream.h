#pragma once
/// A gzip output stream for MRPT serialization that can be flushed to a
/// decodable point (Z_SYNC_FLUSH) after every frame, so that a run killed at
/// any moment leaves a rawlog whose complete frames all read back.
/// mrpt::io::CFileGZOutputStream has no flush.

#include <mrpt/io/CStream.h>

#include <string>

namespace tfservo::record
{
class FlushingGzStream : public mrpt::io::CStream
{
   public:
	/// Opens (truncates) `path`; throws std::runtime_error naming it on
	/// failure, a symlink at `path` included.
	explicit FlushingGzStream(const std::string& path, int compression_level = 1);
	~FlushingGzStream() override;
	FlushingGzStream(const FlushingGzStream&) = delete;
	FlushingGzStream& operator=(const FlushingGzStream&) = delete;

	/// Everything written so far becomes decodable on disk. Every write,
	/// flush and close is checked: a failure throws "PATH: write error (why)".
	void flush();
	void close();

	size_t Write(const void* buffer, size_t count) override;
	size_t Read(void*, size_t) override;
	uint64_t Seek(int64_t, CStream::TSeekOrigin) override;
	uint64_t getTotalBytesCount() const override;
	uint64_t getPosition() const override;
	std::string getStreamDescription() const override;

   private:
	[[noreturn]] void fail() const;

	void* gz_ = nullptr;  // gzFile, kept opaque so users need no zlib.h
	std::string path_;
	uint64_t written_ = 0;
};

}  // namespace tfservo::record
