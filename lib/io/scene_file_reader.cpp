#include "lib/io/scene_file_reader.hpp"

#include "lib/io/input_file.hpp"
#include "lib/io/json_excerpt.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline io {

using nlohmann::json;

std::string childPointer(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return pointer + "/" + escaped;
}

std::string childPointer(const std::string& pointer, std::size_t index) { return fmt::format("{}/{}", pointer, index); }

std::string shortDump(const json& value, std::size_t max_chars) { return jsonExcerpt(value, max_chars); }

void FailAt(const std::string& source, const std::string& pointer, const json& value, const std::string& expected) {
  throw InputError(source, pointer.empty() ? "/" : pointer, shortDump(value), expected);
}

// ------------------------------------------------------------------ parsing

namespace {

// Tracks the JSON pointer of the parser's position to report repeated keys.
constexpr std::size_t kMaxJsonDepth = 64;

struct Frame {
  bool is_array = false;
  long index = -1;  // array: index of the current item
  std::string key;  // object: the current key
  std::set<std::string> keys;
};

std::string pointerOf(const std::vector<Frame>& stack, std::size_t depth) {
  std::string p;
  for (std::size_t i = 0; i < depth; ++i)
    p = stack[i].is_array ? childPointer(p, static_cast<std::size_t>(stack[i].index)) : childPointer(p, stack[i].key);
  return p;
}

// The pointer of the item the parser is reading (the next item of an array, the
// value of the last key of an object).
std::string currentPointer(const std::vector<Frame>& stack) {
  if (stack.empty()) return "";
  const std::string p = pointerOf(stack, stack.size() - 1);
  const Frame& top = stack.back();
  if (top.is_array) return childPointer(p, static_cast<std::size_t>(top.index + 1));
  return top.key.empty() ? p : childPointer(p, top.key);
}

}  // namespace

json parseJsonText(const std::string& text, const std::string& source) {
  std::vector<Frame> stack;
  auto item = [&stack]() {
    if (!stack.empty() && stack.back().is_array) ++stack.back().index;
  };
  // Refused here, so that nothing after the parser (a copy, a comparison, a
  // message) can recurse on a value nested deeper than any scene needs.
  auto open = [&](bool is_array) {
    if (stack.size() >= kMaxJsonDepth)
      throw InputError(source, currentPointer(stack), fmt::format("nesting deeper than {}", kMaxJsonDepth),
                       fmt::format("JSON nested at most {} levels deep (a scene needs fewer than 10)", kMaxJsonDepth));
    item();
    stack.push_back(Frame{is_array, -1, {}, {}});
  };
  json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        open(false);
        break;
      case json::parse_event_t::array_start:
        open(true);
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw InputError(source, childPointer(pointerOf(stack, stack.size() - 1), f.key), jsonExcerpt(json(f.key)),
                           "each key at most once in an object (this one is repeated)");
        break;
      }
      case json::parse_event_t::value:
        item();
        break;
    }
    return true;
  };
  try {
    return json::parse(text, callback, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::exception& e) {
    // parse_error ("[json.exception.parse_error.101] parse error at line 3, column 5: ...") and
    // out_of_range (406: a number like 1e400 that overflows a double) alike: the
    // pointer is where the parser stopped (the item being read).
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    const std::string pointer = currentPointer(stack);
    const auto* parse = dynamic_cast<const json::parse_error*>(&e);
    std::string value = parse != nullptr ? fmt::format("byte {}", parse->byte) : std::string("a number");
    // out_of_range 406 reads "number overflow parsing '1e400'": the token is the value.
    const auto open_quote = what.find("parsing '"), close_quote = what.rfind('\'');
    if (parse == nullptr && open_quote != std::string::npos && close_quote > open_quote + 9)
      value = what.substr(open_quote + 9, std::min<std::size_t>(close_quote - open_quote - 9, 64));
    throw InputError(source, pointer.empty() ? "/" : pointer, value,
                     parse != nullptr ? "valid JSON: " + what : "a number within the range of a double (" + what + ")");
  }
}

json LoadJsonFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "(file)", path, "an existing, readable JSON file");
  return parseJsonText(ReadInputFile(path), path);
}

// ------------------------------------------------------------------ ObjectReader

ObjectReader::ObjectReader(const json& value, std::string source, std::string pointer)
    : value_(value), source_(std::move(source)), pointer_(std::move(pointer)) {
  if (!value_.is_object()) FailAt(source_, pointer_, value_, "a JSON object {...}");
}

void ObjectReader::Fail(const std::string& key, const std::string& expected) const {
  if (!has(key)) throw InputError(source_, pointer(key), "(missing)", expected);
  FailAt(source_, pointer(key), value_.at(key), expected);
}

const json& ObjectReader::required(const std::string& key, const std::string& expected) {
  if (!has(key)) Fail(key, expected + " (the field is required)");
  used_.insert(key);
  return value_.at(key);
}

const json* ObjectReader::optional(const std::string& key) {
  if (!has(key)) return nullptr;
  used_.insert(key);
  return &value_.at(key);
}

double ObjectReader::number(const std::string& key) {
  const json& j = required(key, "a number");
  if (!j.is_number()) Fail(key, "a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) Fail(key, "a finite number");
  return x;
}

double ObjectReader::number(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

int ObjectReader::integer(const std::string& key) {
  const json& j = required(key, "an integer");
  if (!j.is_number()) Fail(key, "an integer");
  const double x = j.get<double>();
  if (!(std::abs(x) <= 1e9) || x != std::floor(x)) Fail(key, "an integer");
  return static_cast<int>(x);
}

int ObjectReader::integer(const std::string& key, int fallback) { return has(key) ? integer(key) : fallback; }

bool ObjectReader::boolean(const std::string& key) {
  const json& j = required(key, "true or false");
  if (!j.is_boolean()) Fail(key, "true or false");
  return j.get<bool>();
}

bool ObjectReader::boolean(const std::string& key, bool fallback) { return has(key) ? boolean(key) : fallback; }

std::string ObjectReader::string(const std::string& key) {
  const json& j = required(key, "a non-empty string");
  if (!j.is_string() || j.get<std::string>().empty()) Fail(key, "a non-empty string");
  return j.get<std::string>();
}

std::string ObjectReader::string(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : fallback;
}

namespace {
std::string choiceList(const std::vector<std::string>& choices) {
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i)
    list += (i == 0 ? "" : (i + 1 == choices.size() ? " or " : ", ")) + ("\"" + choices[i] + "\"");
  return list;
}
}  // namespace

std::string ObjectReader::choice(const std::string& key, const std::vector<std::string>& choices) {
  const std::string expected = "one of " + choiceList(choices);
  const json& j = required(key, expected);
  if (j.is_string())
    for (const auto& c : choices)
      if (j.get<std::string>() == c) return c;
  Fail(key, expected);
}

std::string ObjectReader::choice(const std::string& key, const std::vector<std::string>& choices,
                                 const std::string& fallback) {
  return has(key) ? choice(key, choices) : fallback;
}

Vec3 ObjectReader::vec3(const std::string& key) {
  const json& j = required(key, "a vector [x, y, z] of 3 finite numbers");
  return vec3At(j, source_, pointer(key));
}

Vec3 ObjectReader::point(const std::string& key) {
  const Vec3 p = vec3(key);
  for (int i = 0; i < 3; ++i)
    if (std::abs(p(i)) > kMaxCoordinate)
      FailAt(source_, childPointer(pointer(key), static_cast<std::size_t>(i)), value_.at(key)[static_cast<std::size_t>(i)],
             fmt::format("a coordinate within +-{:g} m", kMaxCoordinate));
  return p;
}

std::vector<double> ObjectReader::numbers(const std::string& key, int size) {
  const std::string expected =
      size >= 0 ? fmt::format("an array of {} finite numbers", size) : std::string("an array of finite numbers");
  const json& j = required(key, expected);
  if (!j.is_array() || (size >= 0 && static_cast<int>(j.size()) != size)) Fail(key, expected);
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(numberAt(j[i], source_, childPointer(pointer(key), i)));
  return out;
}

const json& ObjectReader::array(const std::string& key) {
  const json& j = required(key, "an array [...]");
  if (!j.is_array()) Fail(key, "an array [...]");
  return j;
}

const json& ObjectReader::array(const std::string& key, const json& empty_fallback) {
  return has(key) ? array(key) : empty_fallback;
}

ObjectReader ObjectReader::object(const std::string& key) {
  return ObjectReader(required(key, "a JSON object {...}"), source_, pointer(key));
}

void ObjectReader::Finish(const std::string& expected) const {
  for (const auto& [key, val] : value_.items()) {
    if (used_.count(key) == 0) FailAt(source_, pointer(key), val, expected);
  }
}

// ------------------------------------------------------------------ array items

double numberAt(const json& value, const std::string& source, const std::string& pointer) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) FailAt(source, pointer, value, "a finite number");
  return value.get<double>();
}

std::string stringAt(const json& value, const std::string& source, const std::string& pointer) {
  if (!value.is_string() || value.get<std::string>().empty()) FailAt(source, pointer, value, "a non-empty string");
  return value.get<std::string>();
}

Vec3 vec3At(const json& value, const std::string& source, const std::string& pointer) {
  if (!value.is_array() || value.size() != 3) FailAt(source, pointer, value, "a vector [x, y, z] of 3 finite numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) v(i) = numberAt(value[static_cast<std::size_t>(i)], source, childPointer(pointer, i));
  return v;
}

}  // namespace abut::io
