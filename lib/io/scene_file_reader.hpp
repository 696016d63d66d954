#pragma once
// Checked reading of JSON input files (scene files): every error is an
// InputError naming the file, the JSON pointer (RFC 6901) of the offending
// field, its value and what was expected, e.g.
//
//   scene.json: field '/interfaces/0/pairs/1/normal_law/points' has value
//   '[[0.001,0],[0.002,5]]'; expected a first point exactly (0, 0)
//
// LoadJsonFile() parses a file and rejects duplicate keys (the JSON library
// would silently keep the last one). ObjectReader reads one JSON object: typed
// accessors for required and optional fields mark the keys they consume, and
// Finish() rejects the first key nobody consumed (a typo is an error, never
// silently ignored). Array items and nested objects get their own pointers:
// childPointer(childPointer("/structures", 0), "nodes") = "/structures/0/nodes".
//
// Units are not converted here: the scene format fixes kN, m, s, t
// (docs/scene-format.md).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/core/types.hpp"

namespace abut::inline io {

// [m] the largest coordinate a point may have: 1000 km, far beyond any city.
inline constexpr double kMaxCoordinate = 1e6;

// pointer + "/" + key with '~' -> "~0" and '/' -> "~1" (RFC 6901).
std::string childPointer(const std::string& pointer, const std::string& key);
std::string childPointer(const std::string& pointer, std::size_t index);

// The value as compact JSON text for a message, shortened past `max_chars`.
std::string shortDump(const nlohmann::json& value, std::size_t max_chars = 96);

// Throws InputError(source, pointer, shortDump(value), expected).
[[noreturn]] void FailAt(const std::string& source, const std::string& pointer, const nlohmann::json& value,
                         const std::string& expected);

// Reads and parses a JSON file. InputError(path, ...) when the file cannot be
// read, is not valid JSON (the position is in the message) or repeats a key in
// one object (the pointer of the repeated key).
nlohmann::json LoadJsonFile(const std::string& path);
// The same for text already in memory; `source` names it in messages.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

class ObjectReader {
 public:
  // `value` must be a JSON object (else InputError at `pointer`). It must outlive
  // the reader.
  ObjectReader(const nlohmann::json& value, std::string source, std::string pointer);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::string& pointer() const { return pointer_; }
  [[nodiscard]] std::string pointer(const std::string& key) const { return childPointer(pointer_, key); }
  [[nodiscard]] bool has(const std::string& key) const { return value_.contains(key); }
  [[nodiscard]] const nlohmann::json& value() const { return value_; }

  // Any JSON value; `expected` describes it in the message when it is missing.
  const nlohmann::json& required(const std::string& key, const std::string& expected);
  // nullptr when absent.
  const nlohmann::json* optional(const std::string& key);

  double number(const std::string& key);                   // a finite number
  double number(const std::string& key, double fallback);  // optional
  int integer(const std::string& key);
  int integer(const std::string& key, int fallback);
  bool boolean(const std::string& key);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key);  // non-empty
  std::string string(const std::string& key, const std::string& fallback);
  // One of `choices` (required / optional).
  std::string choice(const std::string& key, const std::vector<std::string>& choices);
  std::string choice(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback);
  // [x, y, z] of finite numbers.
  Vec3 vec3(const std::string& key);
  // A point [x, y, z] [m], each coordinate within +-kMaxCoordinate (a coordinate
  // of 1e308 makes the base torque about it infinite).
  Vec3 point(const std::string& key);
  // An array of finite numbers; `size` >= 0 demands that many.
  std::vector<double> numbers(const std::string& key, int size = -1);
  // A JSON array (possibly empty) / an optional one (empty when absent).
  const nlohmann::json& array(const std::string& key);
  const nlohmann::json& array(const std::string& key, const nlohmann::json& empty_fallback);
  // A nested object.
  ObjectReader object(const std::string& key);

  // Throws InputError at pointer(key) with the key's value ("(missing)" if absent).
  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const;
  // Fail(key, expected) unless ok.
  void Check(bool ok, const std::string& key, const std::string& expected) const {
    if (!ok) Fail(key, expected);
  }

  // Throws InputError naming the first key that no accessor consumed; `expected`
  // says what the object holds instead.
  void Finish(const std::string& expected = "no such field here (unknown fields are rejected; see "
                                            "docs/scene-format.md)") const;

 private:
  const nlohmann::json& value_;
  std::string source_, pointer_;
  std::set<std::string> used_;
};

// Helpers for array items (not object members).
double numberAt(const nlohmann::json& value, const std::string& source, const std::string& pointer);
std::string stringAt(const nlohmann::json& value, const std::string& source, const std::string& pointer);
Vec3 vec3At(const nlohmann::json& value, const std::string& source, const std::string& pointer);

}  // namespace abut::io

namespace abut::inline io {

// Runs f(); an InputError from a lower layer (source "<api>" or any source but
// `source`) becomes InputError(source, pointer, shortDump(value), "<what the
// lower layer said>"), so that errors the model classes detect still name the
// file and the field.
template <class F>
auto GuardInput(const std::string& source, const std::string& pointer, const nlohmann::json& value, F&& f)
    -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    if (e.source() == source) throw;
    // "<api>: " names no file: the message then starts at the field.
    std::string what = e.what();
    if (e.source() == "<api>") what = what.substr(7);
    FailAt(source, pointer, value, "a value the model accepts: " + what);
  }
}

}  // namespace abut::io
