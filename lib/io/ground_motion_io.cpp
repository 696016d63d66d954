#include "lib/io/ground_motion_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/io/input_file.hpp"

namespace abut::inline io {

namespace {

std::vector<std::string> ReadLines(const std::string& path) {
  std::string text = ReadInputFile(path);
  std::erase(text, '\r');
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

bool isSampleStep(double dt) { return dt >= kMinSampleStep && dt <= kMaxSampleStep; }
const std::string kSampleStepExpected = fmt::format("a sampling step in [{:g}, {:g}] s", kMinSampleStep, kMaxSampleStep);

// Parses a whole token as a double (C locale strtod: accepts "-.64E-02", "0.0063").
bool parseDouble(const std::string& token, double& x) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  x = std::strtod(begin, &end);
  return end == begin + token.size() && !token.empty() && errno != ERANGE && std::isfinite(x);
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream is(line);
  std::vector<std::string> out;
  for (std::string t; is >> t;) out.push_back(t);
  return out;
}

bool isComment(const std::string& line) {
  const auto pos = line.find_first_not_of(" \t");
  return pos == std::string::npos || line[pos] == '#' || line[pos] == '%' || line[pos] == '!';
}

std::string fileName(const std::string& path) {
  const auto pos = path.find_last_of('/');
  return pos == std::string::npos ? path : path.substr(pos + 1);
}

TabulatedAcceleration::Options motionOptions(const std::string& path, const AccelerationFileOptions& o) {
  if (!(o.g > 0.0) || !std::isfinite(o.g)) throw InputError(path, "g", fmt::format("{}", o.g), "a finite g > 0 [m/s^2]");
  if (!std::isfinite(o.scale)) throw InputError(path, "scale", fmt::format("{}", o.scale), "a finite factor");
  TabulatedAcceleration::Options t;
  t.scale = (o.in_g ? o.g : 1.0) * o.scale;
  t.leading_zero = o.leading_zero;
  t.name = o.name.empty() ? fileName(path) : o.name;
  return t;
}

}  // namespace

std::shared_ptr<TabulatedAcceleration> ReadAt2(const std::string& path, const AccelerationFileOptions& options,
                                               RecordCache* cache) {
  const auto motion_options = motionOptions(path, options);
  RecordSamples parsed;
  const RecordSamples& samples =
      cache != nullptr ? cache->Samples(path, [&] { return ParseAt2File(path); }) : (parsed = ParseAt2File(path));
  return std::make_shared<TabulatedAcceleration>(samples.dt, samples.values, motion_options);
}

RecordSamples ParseAt2File(const std::string& path) {
  const std::vector<std::string> lines = ReadLines(path);
  static const std::regex header(R"(NPTS\s*=\s*(\d+)\s*,\s*DT\s*=\s*([0-9.Ee+-]+))", std::regex::icase);
  std::size_t header_line = lines.size();
  long npts = 0;
  double dt = 0.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (std::regex_search(lines[i], m, header)) {
      header_line = i;
      errno = 0;
      npts = std::strtol(m[1].str().c_str(), nullptr, 10);
      if (errno == ERANGE) npts = 0;
      if (!parseDouble(m[2].str(), dt) || !isSampleStep(dt))
        throw InputError::atLine(path, static_cast<int>(i + 1),
                                 fmt::format("DT = '{}' is not {}", m[2].str(), kSampleStepExpected));
      if (npts <= 0)
        throw InputError::atLine(path, static_cast<int>(i + 1), fmt::format("NPTS = {} is not a count > 0", m[1].str()));
      break;
    }
  }
  if (header_line == lines.size())
    throw InputError(path, "NPTS/DT header", "not found", "a header line like 'NPTS=  4000, DT=   .0100 SEC'");

  std::vector<double> values;
  // NPTS is not trusted for the allocation (1e14 would throw bad_alloc): the file
  // cannot hold more values than half its lines' characters.
  std::size_t chars = 0;
  for (std::size_t i = header_line + 1; i < lines.size(); ++i) chars += lines[i].size() + 1;
  values.reserve(std::min(static_cast<std::size_t>(npts), chars / 2 + 1));
  std::size_t last_data_line = header_line;
  for (std::size_t i = header_line + 1; i < lines.size(); ++i) {
    const auto toks = tokens(lines[i]);
    if (toks.empty()) continue;
    last_data_line = i;
    for (const auto& tok : toks) {
      double x;
      if (!parseDouble(tok, x))
        throw InputError::atLine(path, static_cast<int>(i + 1), fmt::format("non-numeric value '{}'", tok));
      if (static_cast<long>(values.size()) == npts)
        throw InputError::atLine(path, static_cast<int>(i + 1),
                                 fmt::format("more values than NPTS = {} (header line {})", npts, header_line + 1));
      values.push_back(x);
    }
  }
  if (static_cast<long>(values.size()) < npts)
    throw InputError::atLine(path, static_cast<int>(last_data_line + 1),
                             fmt::format("truncated: {} values read, NPTS = {} (header line {})", values.size(), npts,
                                         header_line + 1));
  return {dt, std::move(values)};
}

std::shared_ptr<TabulatedAcceleration> ReadPlainMotion(const std::string& path, const PlainFileOptions& options) {
  const auto motion_options = motionOptions(path, options);
  if (options.dt && !isSampleStep(*options.dt))
    throw InputError(path, "dt", fmt::format("{}", *options.dt), kSampleStepExpected);
  const std::vector<std::string> lines = ReadLines(path);
  std::vector<double> times, values;
  std::size_t data_rows = 0, two_column_rows = 0;
  bool increasing_first = true;
  double previous_first = -1.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (isComment(lines[i])) continue;
    const int line = static_cast<int>(i + 1);
    const auto toks = tokens(lines[i]);
    if (!options.dt && toks.size() != 2)
      throw InputError::atLine(path, line, fmt::format("{} columns where two (t a) were expected", toks.size()));
    std::vector<double> row;
    for (const auto& tok : toks) {
      double x;
      if (!parseDouble(tok, x)) throw InputError::atLine(path, line, fmt::format("non-numeric value '{}'", tok));
      row.push_back(x);
    }
    if (options.dt) {
      ++data_rows;
      if (row.size() == 2) {
        ++two_column_rows;
        increasing_first = increasing_first && row[0] > previous_first && row[0] >= 0.0;
        previous_first = row[0];
      }
      values.insert(values.end(), row.begin(), row.end());
    } else {
      if ((!times.empty() && !(row[0] >= times.back() + kMinSampleStep)) || row[0] < 0.0 || row[0] > kMaxRecordTime)
        throw InputError::atLine(path, line,
                                 fmt::format("time {} is not in [0, {:g}] s and at least {:g} s after the previous one",
                                             row[0], kMaxRecordTime, kMinSampleStep));
      times.push_back(row[0]);
      values.push_back(row[1]);
    }
  }
  if (values.empty()) throw InputError(path, "values", "none", "at least one sample");
  // With a dt the file is one column (several values a line allowed); a file of
  // "t a" rows (first column increasing on every line) would be read as
  // alternating times and accelerations: nonsense, so refused.
  if (options.dt && times.empty() && two_column_rows >= 3 && two_column_rows == data_rows && increasing_first)
    throw InputError(path, "dt", fmt::format("{}", *options.dt),
                     "no \"dt\" for a two-column \"t a\" file (every line has two values and the first "
                     "increases: the times would be read as accelerations); remove \"dt\" to read times and values");
  if (options.dt) return std::make_shared<TabulatedAcceleration>(*options.dt, std::move(values), motion_options);
  return std::make_shared<TabulatedAcceleration>(std::move(times), std::move(values), motion_options);
}

}  // namespace abut::io
