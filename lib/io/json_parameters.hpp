#pragma once
// JsonParameters: the parameters of one factory (a law, an integrator, an LCP
// solver) read from a JSON object of a scene file, e.g. a "normal_law" without its
// "type" or "integrator_options"; toParameterSet keeps such an object for later.
#include <nlohmann/json.hpp>

#include "lib/core/parameter_set.hpp"
#include "lib/core/parameters.hpp"

namespace abut::inline io {

class JsonParameters final : public Parameters {
 public:
  // `params` must be a JSON object or null (no parameters); else InputError.
  // `owner` names the product in messages, e.g. "law 'hertz'".
  JsonParameters(const nlohmann::json& params, std::string source, std::string prefix, std::string owner);

  [[nodiscard]] bool has(const std::string& key) const override { return params_.contains(key); }

 protected:
  [[nodiscard]] std::vector<std::string> keys() const override;
  [[nodiscard]] std::string text(const std::string& key) const override;
  [[nodiscard]] bool isNumber(const std::string& key) const override { return params_.at(key).is_number(); }
  [[nodiscard]] double toNumber(const std::string& key) const override { return params_.at(key).get<double>(); }
  [[nodiscard]] bool isBoolean(const std::string& key) const override { return params_.at(key).is_boolean(); }
  [[nodiscard]] bool toBoolean(const std::string& key) const override { return params_.at(key).get<bool>(); }
  [[nodiscard]] bool isString(const std::string& key) const override { return params_.at(key).is_string(); }
  [[nodiscard]] std::string toString(const std::string& key) const override {
    return params_.at(key).get<std::string>();
  }
  [[nodiscard]] bool toPairs(const std::string& key, std::vector<std::array<double, 2>>& out) const override;
  [[nodiscard]] bool toNumbers(const std::string& key, std::vector<double>& out) const override;
  [[nodiscard]] bool toStrings(const std::string& key, std::vector<std::string>& out) const override;

 private:
  nlohmann::json params_;
};

// The object's values as a ParameterSet (numbers, booleans, strings, lists of
// number pairs); `params` must be an object or null, every value one of those kinds,
// else InputError on its field prefix + key.
[[nodiscard]] ParameterSet toParameterSet(const nlohmann::json& params, const std::string& source,
                                          const std::string& prefix);

}  // namespace abut::io
