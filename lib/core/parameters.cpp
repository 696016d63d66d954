#include "lib/core/parameters.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut {

Parameters::Parameters(std::string source, std::string prefix, std::string owner)
    : source_(std::move(source)), prefix_(std::move(prefix)), owner_(std::move(owner)) {}

void Parameters::Fail(const std::string& key, const std::string& value, const std::string& expected) const {
  throw InputError(source_, field(key), value, expected);
}

void Parameters::MarkRead(const std::string& key) {
  if (!has(key)) Fail(key, "(missing)", "a value: it is required by " + owner_);
  read_.insert(key);
}

double Parameters::number(const std::string& key) {
  MarkRead(key);
  if (!isNumber(key)) Fail(key, text(key), "a number");
  const double x = toNumber(key);
  if (!std::isfinite(x)) Fail(key, text(key), "a finite number");
  return x;
}

double Parameters::number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

int Parameters::integer(const std::string& key) {
  MarkRead(key);
  if (!isNumber(key)) Fail(key, text(key), "an integer");
  const double x = toNumber(key);
  if (!(std::abs(x) <= 1e9) || x != std::floor(x)) Fail(key, text(key), "an integer");
  return static_cast<int>(x);
}

int Parameters::integer(const std::string& key, int fallback) { return has(key) ? integer(key) : fallback; }

bool Parameters::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  MarkRead(key);
  if (!isBoolean(key)) Fail(key, text(key), "true or false");
  return toBoolean(key);
}

std::string Parameters::choice(const std::string& key, const std::vector<std::string>& choices,
                                  const std::string& fallback) {
  if (!has(key)) return fallback;
  MarkRead(key);
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  if (isString(key)) {
    const std::string s = toString(key);
    for (const auto& c : choices)
      if (s == c) return s;
  }
  Fail(key, text(key), "one of " + list);
}

std::vector<std::array<double, 2>> Parameters::pairs(const std::string& key, const std::string& expected) {
  MarkRead(key);
  std::vector<std::array<double, 2>> out;
  if (!toPairs(key, out)) Fail(key, text(key), expected);
  return out;
}

std::string Parameters::string(const std::string& key) {
  MarkRead(key);
  if (!isString(key) || toString(key).empty()) Fail(key, text(key), "a non-empty string");
  return toString(key);
}

std::vector<double> Parameters::numbers(const std::string& key, int size) {
  MarkRead(key);
  const std::string expected =
      size >= 0 ? fmt::format("an array of {} finite numbers", size) : std::string("an array of finite numbers");
  std::vector<double> out;
  if (!toNumbers(key, out) || (size >= 0 && static_cast<int>(out.size()) != size)) Fail(key, text(key), expected);
  for (double x : out)
    if (!std::isfinite(x)) Fail(key, text(key), expected);
  return out;
}

std::vector<std::string> Parameters::strings(const std::string& key, int size, const std::string& expected) {
  MarkRead(key);
  std::vector<std::string> out;
  if (!toStrings(key, out) || static_cast<int>(out.size()) != size) Fail(key, text(key), expected);
  for (const auto& s : out)
    if (s.empty()) Fail(key, text(key), expected);
  return out;
}

void Parameters::Check(bool ok, const std::string& key, const std::string& expected) const {
  if (!ok) Fail(key, has(key) ? text(key) : "(missing)", expected);
}

void Parameters::RejectUnread() const {
  for (const auto& key : keys())
    if (read_.count(key) == 0) Fail(key, text(key), "no such parameter for " + owner_);
}

}  // namespace abut
