#include "lib/io/record_cache.hpp"

namespace abut::inline io {

const RecordSamples& RecordCache::Samples(const std::string& path, const std::function<RecordSamples()>& parse) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const auto time = ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(path, ec);
  if (ec) {  // not a readable regular file: let the parser say why, every time
    static thread_local RecordSamples unreadable;
    unreadable = parse();
    return unreadable;
  }
  const Key key{path, size, time};
  if (const auto it = entries_.find(key); it != entries_.end()) return it->second;
  if (entries_.size() >= capacity_) entries_.clear();  // a study uses a handful of records
  ++reads_;
  return entries_.emplace(key, parse()).first->second;
}

}  // namespace abut::io
