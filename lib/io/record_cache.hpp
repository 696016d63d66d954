#pragma once
// The samples of ground-motion record files, read once: a study's runs use the same
// few records again and again (records x scales x gaps), and parsing a 4000-value
// AT2 file costs more than a tenth of a small scene's run. Entries are keyed by the
// file's path, size and modification time, so a changed file is read again. One
// cache per thread (lib/batch gives each worker its own): no locking.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace abut::inline io {

// A record as written in its file: the sampling step and the values in the file's units.
struct RecordSamples {
  double dt = 0.0;
  std::vector<double> values;
};

class RecordCache {
 public:
  explicit RecordCache(std::size_t capacity = 64) : capacity_(capacity) {}
  // The samples of `path`, from `parse` the first time (its InputError passes through).
  const RecordSamples& Samples(const std::string& path, const std::function<RecordSamples()>& parse);
  [[nodiscard]] std::size_t reads() const { return reads_; }

 private:
  using Key = std::tuple<std::string, std::uintmax_t, std::filesystem::file_time_type>;
  std::size_t capacity_;
  std::map<Key, RecordSamples> entries_;
  std::size_t reads_ = 0;
};

}  // namespace abut::io
