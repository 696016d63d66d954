#include "lib/io/json_law_parameters.hpp"

#include <fmt/format.h>

#include "lib/core/errors.hpp"
#include "lib/io/json_excerpt.hpp"

namespace abut::inline io {

using nlohmann::json;

JsonLawParameters::JsonLawParameters(const json& params, std::string source, std::string prefix, std::string law)
    : LawParameters(std::move(source), std::move(prefix), std::move(law)),
      params_(params.is_null() ? json::object() : params) {
  if (!params_.is_object())
    throw InputError(this->source(), this->prefix().empty() ? "parameters" : this->prefix(), jsonExcerpt(params_),
                     fmt::format("a JSON object with the parameters of law '{}'", this->law()));
}

std::vector<std::string> JsonLawParameters::keys() const {
  std::vector<std::string> k;
  for (const auto& [key, value] : params_.items()) k.push_back(key);
  return k;
}

std::string JsonLawParameters::text(const std::string& key) const { return jsonExcerpt(params_.at(key)); }

bool JsonLawParameters::toPairs(const std::string& key, std::vector<std::array<double, 2>>& out) const {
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

}  // namespace abut::io
