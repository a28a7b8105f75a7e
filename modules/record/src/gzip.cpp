#include "tfservo/record/gzip.h"

#include <zlib.h>

#include <limits>
#include <stdexcept>

namespace tfservo::record
{
std::string gzipped(const void* data, std::size_t size, int level)
{
	if (size > std::numeric_limits<uInt>::max())
		throw std::runtime_error("gzip: " + std::to_string(size) + " bytes are more than one zlib call takes");
	z_stream z{};
	// 15 + 16: the largest window, with a gzip header and trailer.
	if (deflateInit2(&z, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
		throw std::runtime_error(std::string("gzip: ") + (z.msg ? z.msg : "deflateInit2 failed"));
	std::string out(deflateBound(&z, static_cast<uLong>(size)), '\0');
	z.next_in = static_cast<Bytef*>(const_cast<void*>(data));
	z.avail_in = static_cast<uInt>(size);
	z.next_out = reinterpret_cast<Bytef*>(out.data());
	z.avail_out = static_cast<uInt>(out.size());
	const int status = deflate(&z, Z_FINISH);
	const std::size_t produced = z.total_out;
	deflateEnd(&z);
	if (status != Z_STREAM_END) throw std::runtime_error("gzip: deflate failed (" + std::to_string(status) + ")");
	out.resize(produced);
	return out;
}

}  // namespace tfservo::record
