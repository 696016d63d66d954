#include "materials/law_parameters.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

LawParameters::LawParameters(std::string source, std::string prefix, std::string law)
    : source_(std::move(source)), prefix_(std::move(prefix)), law_(std::move(law)) {}

void LawParameters::fail(const std::string& key, const std::string& value, const std::string& expected) const {
  throw InputError(source_, field(key), value, expected);
}

void LawParameters::markRead(const std::string& key) {
  if (!has(key)) fail(key, "(missing)", fmt::format("a value: it is required by law '{}'", law_));
  read_.insert(key);
}

double LawParameters::number(const std::string& key) {
  markRead(key);
  if (!isNumber(key)) fail(key, text(key), "a number");
  const double x = toNumber(key);
  if (!std::isfinite(x)) fail(key, text(key), "a finite number");
  return x;
}

double LawParameters::number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

int LawParameters::integer(const std::string& key) {
  markRead(key);
  if (!isNumber(key)) fail(key, text(key), "an integer");
  const double x = toNumber(key);
  if (!(std::abs(x) <= 1e9) || x != std::floor(x)) fail(key, text(key), "an integer");
  return static_cast<int>(x);
}

int LawParameters::integer(const std::string& key, int fallback) { return has(key) ? integer(key) : fallback; }

bool LawParameters::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  markRead(key);
  if (!isBoolean(key)) fail(key, text(key), "true or false");
  return toBoolean(key);
}

std::string LawParameters::choice(const std::string& key, const std::vector<std::string>& choices,
                                  const std::string& fallback) {
  if (!has(key)) return fallback;
  markRead(key);
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  if (isString(key)) {
    const std::string s = toString(key);
    for (const auto& c : choices)
      if (s == c) return s;
  }
  fail(key, text(key), "one of " + list);
}

std::vector<std::array<double, 2>> LawParameters::pairs(const std::string& key, const std::string& expected) {
  markRead(key);
  std::vector<std::array<double, 2>> out;
  if (!toPairs(key, out)) fail(key, text(key), expected);
  return out;
}

void LawParameters::RejectUnread() const {
  for (const auto& key : keys())
    if (read_.count(key) == 0) fail(key, text(key), fmt::format("no such parameter for law '{}'", law_));
}

}  // namespace abut::materials
