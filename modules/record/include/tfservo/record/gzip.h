#pragma once
/// Gzip in memory, for a file written whole (a run's .3Dscene). MRPT's
/// compress_gz_data_block goes through a /tmp file named by the current
/// second, which two processes compressing in that second share.

#include <cstddef>
#include <string>

namespace tfservo::record
{
/// `size` bytes at `data` as one gzip member, zlib's `level` (1 fast, 9
/// small); throws std::runtime_error when zlib fails.
std::string gzipped(const void* data, std::size_t size, int level);

}  // namespace tfservo::record
