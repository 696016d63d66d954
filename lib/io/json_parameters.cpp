#include "lib/io/json_parameters.hpp"

#include <fmt/format.h>

#include "lib/core/errors.hpp"
#include "lib/io/json_excerpt.hpp"

namespace abut::inline io {

using nlohmann::json;

JsonParameters::JsonParameters(const json& params, std::string source, std::string prefix, std::string owner)
    : Parameters(std::move(source), std::move(prefix), std::move(owner)),
      params_(params.is_null() ? json::object() : params) {
  if (!params_.is_object())
    throw InputError(this->source(), this->prefix().empty() ? "parameters" : this->prefix(), jsonExcerpt(params_),
                     "a JSON object with the parameters of " + this->owner());
}

std::vector<std::string> JsonParameters::keys() const {
  std::vector<std::string> k;
  for (const auto& [key, value] : params_.items()) k.push_back(key);
  return k;
}

std::string JsonParameters::text(const std::string& key) const { return jsonExcerpt(params_.at(key)); }

bool JsonParameters::toPairs(const std::string& key, std::vector<std::array<double, 2>>& out) const {
  const json& list = params_.at(key);
  if (!list.is_array()) return false;
  out.clear();
  out.reserve(list.size());
  for (const json& q : list) {
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number()) return false;
    out.push_back({q[0].get<double>(), q[1].get<double>()});
  }
  return true;
}

bool JsonParameters::toNumbers(const std::string& key, std::vector<double>& out) const {
  const json& list = params_.at(key);
  if (!list.is_array()) return false;
  out.clear();
  for (const json& x : list) {
    if (!x.is_number()) return false;
    out.push_back(x.get<double>());
  }
  return true;
}

bool JsonParameters::toStrings(const std::string& key, std::vector<std::string>& out) const {
  const json& list = params_.at(key);
  if (!list.is_array()) return false;
  out.clear();
  for (const json& x : list) {
    if (!x.is_string()) return false;
    out.push_back(x.get<std::string>());
  }
  return true;
}

ParameterSet toParameterSet(const json& params, const std::string& source, const std::string& prefix) {
  ParameterSet set(source, prefix);
  if (params.is_null()) return set;
  if (!params.is_object())
    throw InputError(source, prefix.empty() ? "parameters" : prefix, jsonExcerpt(params), "a JSON object of options");
  JsonParameters reader(params, source, prefix, "these options");
  for (const auto& [key, value] : params.items()) {
    if (value.is_number()) {
      set.Set(key, reader.number(key));
    } else if (value.is_boolean()) {
      set.Set(key, value.get<bool>());
    } else if (value.is_string()) {
      set.Set(key, value.get<std::string>());
    } else {
      set.Set(key, reader.pairs(key, "a number, true or false, a string, or a list of [x, y] number pairs"));
    }
  }
  return set;
}

}  // namespace abut::io
