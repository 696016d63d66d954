#pragma once
// Parameters: the named parameters a factory of a registry (lib/core/registry.hpp)
// reads, independent of where they come from: a JSON object of a scene file
// (lib/io/json_parameters.hpp), a ParameterSet built in C++ or from command-line
// flags (lib/core/parameter_set.hpp), or a user's own source.
//
// The typed accessors check every value and remember which keys were read, so that
// the registry can reject keys no factory read (typos). Errors are InputError on
// field prefix() + key, naming source(), the value as text and what was expected
// ("... required by <owner>", "no such parameter for <owner>", owner e.g. "law 'hertz'").
#include <array>
#include <set>
#include <string>
#include <vector>

namespace abut {

class Parameters {
 public:
  Parameters(std::string source, std::string prefix, std::string owner);
  virtual ~Parameters() = default;

  [[nodiscard]] virtual bool has(const std::string& key) const = 0;

  // A required finite number / an optional one with a default.
  double number(const std::string& key);
  double number(const std::string& key, double fallback);
  // A required / optional integer (an integral number of magnitude <= 1e9).
  int integer(const std::string& key);
  int integer(const std::string& key, int fallback);
  bool boolean(const std::string& key, bool fallback);
  // An optional string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback);
  // A required list of number pairs [[x, y], ...]; `expected` describes it in errors.
  std::vector<std::array<double, 2>> pairs(const std::string& key, const std::string& expected);
  // A required non-empty string.
  std::string string(const std::string& key);
  // A required list of finite numbers; `size` >= 0 demands that many.
  std::vector<double> numbers(const std::string& key, int size = -1);
  // A required list of `size` non-empty strings (e.g. node ids); `expected` describes it.
  std::vector<std::string> strings(const std::string& key, int size, const std::string& expected);

  // InputError on `key` (with its value) unless `ok`.
  void Check(bool ok, const std::string& key, const std::string& expected) const;
  // Throws InputError naming the first key that was not read.
  void RejectUnread() const;
  [[noreturn]] void Fail(const std::string& key, const std::string& value, const std::string& expected) const;

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::string& prefix() const { return prefix_; }
  [[nodiscard]] const std::string& owner() const { return owner_; }
  [[nodiscard]] std::string field(const std::string& key) const { return prefix_ + key; }

 protected:
  // What a source provides; each is called only for a key that `has`.
  [[nodiscard]] virtual std::vector<std::string> keys() const = 0;
  [[nodiscard]] virtual std::string text(const std::string& key) const = 0;  // the value as written, cut short
  [[nodiscard]] virtual bool isNumber(const std::string& key) const = 0;
  [[nodiscard]] virtual double toNumber(const std::string& key) const = 0;
  [[nodiscard]] virtual bool isBoolean(const std::string& key) const = 0;
  [[nodiscard]] virtual bool toBoolean(const std::string& key) const = 0;
  [[nodiscard]] virtual bool isString(const std::string& key) const = 0;
  [[nodiscard]] virtual std::string toString(const std::string& key) const = 0;
  // False when the value is not a list of number pairs / numbers / strings.
  [[nodiscard]] virtual bool toPairs(const std::string& key, std::vector<std::array<double, 2>>& out) const = 0;
  [[nodiscard]] virtual bool toNumbers(const std::string& key, std::vector<double>& out) const = 0;
  [[nodiscard]] virtual bool toStrings(const std::string& key, std::vector<std::string>& out) const = 0;

 private:
  void MarkRead(const std::string& key);
  std::string source_, prefix_, owner_;
  std::set<std::string> read_;
};

}  // namespace abut
