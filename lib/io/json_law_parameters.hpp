#pragma once
// JsonLawParameters: the parameters of one law read from a JSON object (a scene
// file's "normal_law" / "tangential_law" without its "type").
#include <nlohmann/json.hpp>

#include "materials/law_parameters.hpp"

namespace abut::inline io {

class JsonLawParameters final : public materials::LawParameters {
 public:
  // `params` must be a JSON object or null (no parameters); else InputError.
  JsonLawParameters(const nlohmann::json& params, std::string source, std::string prefix, std::string law);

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

 private:
  nlohmann::json params_;
};

}  // namespace abut::io
