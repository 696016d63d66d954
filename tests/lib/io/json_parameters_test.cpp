// JsonParameters and toParameterSet: a JSON object of a scene file read through the
// Parameters interface (lib/core/parameters.hpp), errors naming the file and the
// JSON pointer of the value.
#include "lib/io/json_parameters.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "lib/core/errors.hpp"
#include "lib/core/parameters.hpp"

namespace abut::io {
namespace json_parameters_test {

using nlohmann::json;

TEST(JsonParameters, ReadsEveryKindAndRejectsWhatWasNotRead) {
  const json o = json::parse(R"({"k": 2.5, "n": 3, "on": true, "mode": "fast", "points": [[0, 0], [1, 2]], "typo": 1})");
  JsonParameters p(o, "scene.json", "/law/", "law 'x'");
  Parameters& base = p;
  EXPECT_EQ(base.number("k"), 2.5);
  EXPECT_EQ(base.integer("n"), 3);
  EXPECT_TRUE(base.boolean("on", false));
  EXPECT_EQ(base.choice("mode", {"slow", "fast"}, "slow"), "fast");
  EXPECT_EQ(base.pairs("points", "pairs")[1][1], 2.0);
  try {
    base.RejectUnread();
    FAIL() << "the unread key was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/law/typo");
    EXPECT_EQ(e.source(), "scene.json");
  }
}

// The field of the InputError `f` throws ("" if none).
template <class F>
std::string errorField(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(JsonParameters, StringsAndLists) {
  const json o = json::parse(R"({"id": "c1", "empty": "", "k": [1, 2.5, 3], "mixed": [1, "x"], "nodes": ["a", "b"],
                                 "blank": ["a", ""], "three": ["a", "b", "c"]})");
  JsonParameters p(o, "scene.json", "/e/", "element 'x'");
  EXPECT_EQ(p.string("id"), "c1");
  EXPECT_EQ(p.numbers("k"), (std::vector<double>{1, 2.5, 3}));
  EXPECT_EQ(p.numbers("k", 3), (std::vector<double>{1, 2.5, 3}));
  EXPECT_EQ(p.strings("nodes", 2, "two ids"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(errorField([&] { p.string("empty"); }), "/e/empty");
  EXPECT_EQ(errorField([&] { p.string("k"); }), "/e/k");
  EXPECT_EQ(errorField([&] { p.numbers("k", 2); }), "/e/k");  // wrong count
  EXPECT_EQ(errorField([&] { p.numbers("mixed"); }), "/e/mixed");
  EXPECT_EQ(errorField([&] { p.numbers("id"); }), "/e/id");
  EXPECT_EQ(errorField([&] { p.strings("blank", 2, "two ids"); }), "/e/blank");
  EXPECT_EQ(errorField([&] { p.strings("three", 2, "two ids"); }), "/e/three");
  EXPECT_EQ(errorField([&] { p.strings("mixed", 2, "two ids"); }), "/e/mixed");
  EXPECT_EQ(errorField([&] { p.numbers("absent"); }), "/e/absent");
}

TEST(ParameterSetLists, ReadLikeJson) {
  ParameterSet s("api", "/e/", "element 'x'");
  s.Set("k", std::vector<double>{1, 2}).Set("nodes", std::vector<std::string>{"a", "b"}).Set("id", std::string("c"));
  EXPECT_EQ(s.numbers("k", 2), (std::vector<double>{1, 2}));
  EXPECT_EQ(s.strings("nodes", 2, "two ids"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(errorField([&] { s.numbers("nodes"); }), "/e/nodes");
  EXPECT_EQ(errorField([&] { s.strings("k", 2, "two ids"); }), "/e/k");
  s.Set("inf", std::vector<double>{1, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(errorField([&] { s.numbers("inf"); }), "/e/inf");
}

TEST(JsonParameters, ANonObjectIsBadInput) {
  EXPECT_THROW(JsonParameters(json::array({1, 2}), "s.json", "/law/", "law 'x'"), InputError);
  EXPECT_NO_THROW(JsonParameters(json(nullptr), "s.json", "/law/", "law 'x'"));  // null: no parameters
}

TEST(ToParameterSet, KeepsValuesAndNamesTheFieldOfABadOne) {
  const ParameterSet s = toParameterSet(json::parse(R"({"beta": 0.25, "lump": false, "name": "a"})"), "s.json",
                                        "/analysis/integrator_options/");
  EXPECT_EQ(std::get<double>(s.values().at("beta")), 0.25);
  EXPECT_EQ(std::get<bool>(s.values().at("lump")), false);
  EXPECT_EQ(s.prefix(), "/analysis/integrator_options/");
  try {
    (void)toParameterSet(json::parse(R"({"beta": {"nested": 1}})"), "s.json", "/analysis/integrator_options/");
    FAIL() << "an object value was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/analysis/integrator_options/beta");
  }
}

}  // namespace json_parameters_test
}  // namespace abut::io
