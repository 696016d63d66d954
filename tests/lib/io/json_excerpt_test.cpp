// jsonExcerpt: values in error messages are cut in length and depth, so that a
// huge or deeply nested value cannot crash or flood the message.
#include "lib/io/json_excerpt.hpp"

#include <gtest/gtest.h>

#include <string>

namespace abut::io {
namespace json_excerpt_test {

using nlohmann::json;

TEST(JsonExcerpt, ShortValuesAreWrittenAsCompactJson) {
  EXPECT_EQ(jsonExcerpt(json::parse(R"([1, 1, 0])")), "[1,1,0]");
  EXPECT_EQ(jsonExcerpt(json::parse(R"({"a": "b", "c": [true, null]})")), R"({"a":"b","c":[true,null]})");
  EXPECT_EQ(jsonExcerpt(json(2.5)), "2.5");
}

TEST(JsonExcerpt, LongValuesAreCutToTheLimit) {
  const std::string s = jsonExcerpt(json(std::string(10000, 'x')), 50);
  EXPECT_EQ(s.size(), 53u);  // 50 characters and "..."
  EXPECT_EQ(s.substr(50), "...");
  json big = json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  EXPECT_LE(jsonExcerpt(big).size(), 203u);
}

TEST(JsonExcerpt, DeepNestingIsCutNotRecursedInto) {
  // 100000 levels: nlohmann's dump() overflows the stack on this (the crash the
  // fuzzer found); the excerpt stops after a few levels.
  const std::string text = std::string(100000, '[') + std::string(100000, ']');
  const json deep = json::parse(text);
  const std::string s = jsonExcerpt(deep);
  EXPECT_EQ(s, "[[[[[[[[[...]]]]]]]]]");
}

TEST(JsonExcerpt, InvalidUtf8IsReplacedNotThrown) {
  const json bad = std::string("a\xff" "b");
  EXPECT_NO_THROW((void)jsonExcerpt(bad));
}

}  // namespace json_excerpt_test
}  // namespace abut::io
