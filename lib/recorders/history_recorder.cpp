#include "lib/recorders/history_recorder.hpp"

#include <charconv>
#include <cmath>
#include <ostream>
#include <string>
#include <system_error>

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
  for (const auto& q : quantities_) values_.push_back(q.value(sample));
}

std::vector<double> HistoryRecorder::column(const std::string& name) const {
  for (std::size_t i = 0; i < quantities_.size(); ++i)
    if (quantities_[i].name == name) {
      std::vector<double> c;
      c.reserve(times_.size());
      for (std::size_t k = 0; k < times_.size(); ++k) c.push_back(value(k, i));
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
  // Formatted in place into one buffer, written a megabyte at a time. The numbers go
  // through std::to_chars, which prints exactly what printf's %.6f / %.9g would
  // (the C locale) at a fraction of fmt's cost per value: the format string of
  // fmt::format_to was parsed again for every value, half of a small scene's process.
  constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  static constexpr std::size_t kMaxNumber = 32;  // "-1.23456789e-308" and more fit
  std::string buffer;
  buffer.reserve(kFlushBytes + 2 * kMaxNumber * (quantities_.size() + 1));
  buffer += "t [s]";
  for (const auto& q : quantities_) {
    buffer += ',';
    buffer += csvField(q.name + " [" + q.unit + "]");
  }
  buffer += '\n';
  const auto append = [&buffer](double v, std::chars_format format, int precision) {
    char digits[kMaxNumber];
    const auto [end, ec] = std::to_chars(digits, digits + kMaxNumber, v, format, precision);
    ABUT_ASSERT(ec == std::errc(), "history value {} does not fit {} characters", v, kMaxNumber);
    buffer.append(digits, end);
  };
  const std::size_t n = quantities_.size();
  for (std::size_t k = 0; k < times_.size(); ++k) {
    append(times_[k], std::chars_format::fixed, 6);
    for (std::size_t i = 0; i < n; ++i) {
      buffer += ',';
      append(values_[k * n + i], std::chars_format::general, 9);
    }
    buffer += '\n';
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace abut::recorders
