#include "apps/cli/arguments.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "lib/core/errors.hpp"

namespace abut::cli {

bool Arguments::Next() {
  if (next_ >= args_.size()) return false;
  current_ = next_++;
  return true;
}

const std::string& Arguments::current() const {
  ABUT_ASSERT(current_ < args_.size(), "current() before Next()");
  return args_[current_];
}

const std::string& Arguments::Value() {
  const std::string& option = current();
  if (next_ >= args_.size()) throw InputError(kCommandLine, option, "(missing)", "a value after " + option);
  current_ = next_++;
  return args_[current_];
}

bool Range::contains(double x) const {
  const bool above = min_open ? x > min : x >= min;
  const bool below = max_open ? x < max : x <= max;
  return above && below;
}

std::string Range::expectation(const std::string& unit) const {
  const bool lower = std::isfinite(min), upper = std::isfinite(max);
  std::string s = "a number";
  if (lower && upper)
    s += fmt::format(" in {}{:g}, {:g}{}", min_open ? '(' : '[', min, max, max_open ? ')' : ']');
  else if (lower)
    s += fmt::format(" {} {:g}", min_open ? ">" : ">=", min);
  else if (upper)
    s += fmt::format(" {} {:g}", max_open ? "<" : "<=", max);
  if (!unit.empty()) s += " [" + unit + "]";
  return s;
}

double parseNumber(const std::string& option, const std::string& text, const Range& range, const std::string& unit) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {  // no number at all, or out of double's range
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(x) || !range.contains(x))
    throw InputError(kCommandLine, option, text, range.expectation(unit));
  return x;
}

double parsePositive(const std::string& option, const std::string& text, const std::string& unit) {
  return parseNumber(option, text, kPositive, unit);
}

int parseInteger(const std::string& option, const std::string& text, int min) {
  int n = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, n);
  if (text.empty() || ec != std::errc() || ptr != end || n < min)
    throw InputError(kCommandLine, option, text, fmt::format("an integer >= {}", min));
  return n;
}

std::vector<double> parseNumberList(const std::string& option, const std::string& text, const Range& range,
                                    const std::string& unit) {
  if (text.empty())
    throw InputError(kCommandLine, option, text, "a comma-separated list of numbers X,X,...");
  std::vector<double> values;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = text.find(',', begin);
    values.push_back(parseNumber(option, text.substr(begin, comma - begin), range, unit));
    if (comma == std::string::npos) return values;
    begin = comma + 1;
  }
}

std::string parseChoice(const std::string& option, const std::string& text, const std::vector<std::string>& choices) {
  for (const auto& c : choices)
    if (text == c) return text;
  throw InputError(kCommandLine, option, text, fmt::format("one of {}", fmt::join(choices, ", ")));
}

}  // namespace abut::cli
