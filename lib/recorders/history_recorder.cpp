#include "lib/recorders/history_recorder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <ostream>

#include "lib/core/errors.hpp"

namespace abut::inline recorders {

HistoryRecorder::HistoryRecorder(std::vector<ResponseQuantity> quantities, double interval)
    : quantities_(std::move(quantities)), interval_(interval) {
  if (!(interval_ >= 0.0)) throw InputError("<api>", "history interval", std::to_string(interval), ">= 0 [s]");
}

void HistoryRecorder::Record(const StepSample& sample) {
  if (!sample.on_grid) return;
  // Half a nanosecond of slack: grid times k dt are not exact multiples of interval.
  if (sample.t + 5e-10 < next_) return;
  next_ = (interval_ > 0.0) ? (std::floor((sample.t + 5e-10) / interval_) + 1.0) * interval_ : sample.t;
  times_.push_back(sample.t);
  std::vector<double> row;
  row.reserve(quantities_.size());
  for (const auto& q : quantities_) row.push_back(q.value(sample));
  rows_.push_back(std::move(row));
}

std::vector<double> HistoryRecorder::column(const std::string& name) const {
  for (std::size_t i = 0; i < quantities_.size(); ++i)
    if (quantities_[i].name == name) {
      std::vector<double> c;
      c.reserve(rows_.size());
      for (const auto& r : rows_) c.push_back(r[i]);
      return c;
    }
  throw InputError("<api>", "history column", name, "the name of a recorded quantity");
}

namespace {

// A header field as RFC 4180 wants it: quoted (quotes doubled) if it holds a
// comma, a quote or a line break, which a pair name may.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

void HistoryRecorder::WriteCsv(std::ostream& out) const {
  // Formatted in place into one buffer, written a megabyte at a time: a string and a
  // stream insertion per value were about half of a small scene's whole process.
  constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  fmt::memory_buffer buffer;
  const auto text = std::back_inserter(buffer);
  fmt::format_to(text, "t [s]");
  for (const auto& q : quantities_) fmt::format_to(text, ",{}", csvField(q.name + " [" + q.unit + "]"));
  buffer.push_back('\n');
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    fmt::format_to(text, "{:.6f}", times_[k]);
    for (double v : rows_[k]) fmt::format_to(text, ",{:.9g}", v);
    buffer.push_back('\n');
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace abut::recorders
