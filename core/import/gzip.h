// gzip in memory (zlib), for .nii.gz: the server may run on a read-only file
// system, so nothing goes through temporary files.
#pragma once

#include <cstddef>
#include <string>

namespace mirsplan {

// True when `bytes` starts with the gzip magic (1f 8b).
bool is_gzip(const std::string& bytes);

// The decompressed bytes of every member of the gzip stream. Throws
// AnatomyFileError when the stream is corrupt or truncated, or when it
// inflates to more than `max_bytes` (a zip bomb or a volume too large to plan
// with).
std::string gunzip(const std::string& bytes, std::size_t max_bytes);

}  // namespace mirsplan
