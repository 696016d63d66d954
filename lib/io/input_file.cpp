#include "lib/io/input_file.hpp"

#include <fmt/format.h>
#include <fstream>

#include "lib/core/errors.hpp"

namespace abut::inline io {

std::string ReadInputFile(const std::string& path, std::uintmax_t max_bytes, const std::string& raise) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "(file)", path, "an existing, readable file");
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(path, "(file)", fmt::format("more than {} bytes", max_bytes),
                       fmt::format("a file of at most {} bytes ({:g} MiB){}", max_bytes, static_cast<double>(max_bytes) / (1 << 20),
                                   raise.empty() ? std::string() : " (raise the limit with " + raise + ")"));
  }
  if (in.bad()) throw InputError(path, "(file)", path, "a readable file (a read error occurred)");
  return text;
}

}  // namespace abut::io
