#include "lib/core/parameter_set.hpp"

#include <fmt/format.h>

namespace abut {

ParameterSet::ParameterSet(std::string source, std::string prefix, std::string owner)
    : Parameters(std::move(source), std::move(prefix), std::move(owner)) {}

ParameterSet& ParameterSet::Set(const std::string& key, Value value) {
  values_[key] = std::move(value);
  return *this;
}

ParameterSet ParameterSet::forOwner(const std::string& owner) const {
  ParameterSet p(source(), prefix(), owner);
  p.values_ = values_;
  return p;
}

std::vector<std::string> ParameterSet::keys() const {
  std::vector<std::string> k;
  for (const auto& [key, value] : values_) k.push_back(key);
  return k;
}

std::string ParameterSet::text(const std::string& key) const {
  struct Text {
    std::string operator()(double x) const { return fmt::format("{}", x); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return s.size() > 200 ? s.substr(0, 200) + "..." : s; }
    std::string operator()(const std::vector<std::array<double, 2>>& v) const {
      return fmt::format("a list of {} pairs", v.size());
    }
    std::string operator()(const std::vector<double>& v) const { return fmt::format("a list of {} numbers", v.size()); }
    std::string operator()(const std::vector<std::string>& v) const {
      return fmt::format("a list of {} strings", v.size());
    }
  };
  return std::visit(Text{}, values_.at(key));
}

bool ParameterSet::isNumber(const std::string& key) const { return std::holds_alternative<double>(values_.at(key)); }
double ParameterSet::toNumber(const std::string& key) const { return std::get<double>(values_.at(key)); }
bool ParameterSet::isBoolean(const std::string& key) const { return std::holds_alternative<bool>(values_.at(key)); }
bool ParameterSet::toBoolean(const std::string& key) const { return std::get<bool>(values_.at(key)); }
bool ParameterSet::isString(const std::string& key) const {
  return std::holds_alternative<std::string>(values_.at(key));
}
std::string ParameterSet::toString(const std::string& key) const { return std::get<std::string>(values_.at(key)); }
bool ParameterSet::toPairs(const std::string& key, std::vector<std::array<double, 2>>& out) const {
  const auto* v = std::get_if<std::vector<std::array<double, 2>>>(&values_.at(key));
  if (v == nullptr) return false;
  out = *v;
  return true;
}
bool ParameterSet::toNumbers(const std::string& key, std::vector<double>& out) const {
  const auto* v = std::get_if<std::vector<double>>(&values_.at(key));
  if (v == nullptr) return false;
  out = *v;
  return true;
}
bool ParameterSet::toStrings(const std::string& key, std::vector<std::string>& out) const {
  const auto* v = std::get_if<std::vector<std::string>>(&values_.at(key));
  if (v == nullptr) return false;
  out = *v;
  return true;
}

}  // namespace abut
