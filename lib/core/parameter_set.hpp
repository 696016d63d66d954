#pragma once
// ParameterSet: Parameters held as values, for C++ model scripts, command-line
// flags and specs that keep a factory's parameters until the factory runs
// (e.g. a scene's integrator, created once per run).
//
//   ParameterSet p("my_model", "/analysis/integrator_options/", "integrator 'newmark'");
//   p.Set("beta", 0.25).Set("gamma", 0.5);
//
// A registry creates from a copy (forOwner), so a stored set is never marked read.
#include <map>
#include <string>
#include <variant>

#include "lib/core/parameters.hpp"

namespace abut {

class ParameterSet final : public Parameters {
 public:
  using Value = std::variant<double, bool, std::string, std::vector<std::array<double, 2>>, std::vector<double>,
                             std::vector<std::string>>;

  explicit ParameterSet(std::string source = "<api>", std::string prefix = "", std::string owner = "the factory");

  ParameterSet& Set(const std::string& key, Value value);
  // The same values for another owner (a registry sets the name of what it creates).
  [[nodiscard]] ParameterSet forOwner(const std::string& owner) const;
  [[nodiscard]] bool empty() const { return values_.empty(); }
  [[nodiscard]] const std::map<std::string, Value>& values() const { return values_; }

  [[nodiscard]] bool has(const std::string& key) const override { return values_.count(key) > 0; }

 protected:
  [[nodiscard]] std::vector<std::string> keys() const override;
  [[nodiscard]] std::string text(const std::string& key) const override;
  [[nodiscard]] bool isNumber(const std::string& key) const override;
  [[nodiscard]] double toNumber(const std::string& key) const override;
  [[nodiscard]] bool isBoolean(const std::string& key) const override;
  [[nodiscard]] bool toBoolean(const std::string& key) const override;
  [[nodiscard]] bool isString(const std::string& key) const override;
  [[nodiscard]] std::string toString(const std::string& key) const override;
  [[nodiscard]] bool toPairs(const std::string& key, std::vector<std::array<double, 2>>& out) const override;
  [[nodiscard]] bool toNumbers(const std::string& key, std::vector<double>& out) const override;
  [[nodiscard]] bool toStrings(const std::string& key, std::vector<std::string>& out) const override;

 private:
  std::map<std::string, Value> values_;
};

}  // namespace abut
