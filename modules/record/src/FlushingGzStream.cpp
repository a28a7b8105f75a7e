#include <tfservo/record/FlushingGzStream.h>
#include <zlib.h>

#include <stdexcept>

namespace tfservo::record
{
FlushingGzStream::FlushingGzStream(const std::string& path, int compression_level)
	: path_(path)
{
	const std::string mode = "wb" + std::to_string(compression_level);
	gz_ = gzopen(path.c_str(), mode.c_str());
	if (!gz_) throw std::runtime_error(path + ": cannot open for writing");
}

FlushingGzStream::~FlushingGzStream() { close(); }

void FlushingGzStream::flush()
{
	if (gz_ && gzflush(static_cast<gzFile>(gz_), Z_SYNC_FLUSH) != Z_OK)
		throw std::runtime_error(path_ + ": write error");
}

void FlushingGzStream::close()
{
	if (!gz_) return;
	gzclose(static_cast<gzFile>(gz_));
	gz_ = nullptr;
}

size_t FlushingGzStream::Write(const void* buffer, size_t count)
{
	if (!gz_) throw std::runtime_error(path_ + ": stream closed");
	const int n = gzwrite(
		static_cast<gzFile>(gz_), buffer, static_cast<unsigned>(count));
	if (n <= 0 && count > 0) throw std::runtime_error(path_ + ": write error");
	written_ += static_cast<uint64_t>(n);
	return static_cast<size_t>(n);
}

size_t FlushingGzStream::Read(void*, size_t)
{
	throw std::logic_error("FlushingGzStream is write-only");
}

uint64_t FlushingGzStream::Seek(int64_t, CStream::TSeekOrigin)
{
	throw std::logic_error("FlushingGzStream cannot seek");
}

uint64_t FlushingGzStream::getTotalBytesCount() const { return written_; }
uint64_t FlushingGzStream::getPosition() const { return written_; }
std::string FlushingGzStream::getStreamDescription() const
{
	return "FlushingGzStream(" + path_ + ")";
}

}  // namespace tfservo::record
