#pragma once
// Reading an input file (scene, ground-motion record, LCP) whole, with a size
// limit checked while reading: a file beyond the limit, or an endless one
// (/dev/urandom, a FIFO), is refused after `max_bytes` + 1 bytes, never read to
// the end or into unbounded memory.
//
// Errors: InputError(path, "(file)", ...) when the file cannot be opened or is
// larger than the limit; the message states the limit and `raise` (how to raise
// it, e.g. "--max-file-mb"), when there is a way.
#include <cstdint>
#include <string>

namespace abut::inline io {

// 256 MiB: scenes and records are kilobytes to a few megabytes; this only stops garbage.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{256} << 20;

std::string ReadInputFile(const std::string& path, std::uintmax_t max_bytes = kMaxInputFileBytes,
                          const std::string& raise = "");

}  // namespace abut::io
