// JSON pointer patterns (lib/io/json_pointer_pattern.hpp): "*" expands to every
// array item in document order; anything missing is an InputError naming the
// source, field and pattern.
#include "lib/io/json_pointer_pattern.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"

namespace abut {
namespace json_pointer_pattern_test {

using nlohmann::json;

json testDocument() {
  return json::parse(R"({"interfaces": [{"pairs": [{"gap": 0}, {"gap": 1}]}, {"pairs": [{"gap": 2}]}],
                         "analysis": {"dt": 0.001}, "a~b/c": 7, "empty": []})");
}

std::vector<std::string> expanded(const std::string& pattern) {
  std::vector<std::string> out;
  for (const auto& p : expandPointerPattern(testDocument(), pattern, "study.json", "/axes/0/pointer"))
    out.push_back(p.to_string());
  return out;
}

TEST(JsonPointerPattern, StarsExpandToEveryItemInDocumentOrder) {
  EXPECT_EQ(expanded("/interfaces/*/pairs/*/gap"),
            (std::vector<std::string>{"/interfaces/0/pairs/0/gap", "/interfaces/0/pairs/1/gap",
                                      "/interfaces/1/pairs/0/gap"}));
  EXPECT_EQ(expanded("/interfaces/1/pairs/*/gap"), (std::vector<std::string>{"/interfaces/1/pairs/0/gap"}));
  EXPECT_EQ(expanded("/interfaces/*"), (std::vector<std::string>{"/interfaces/0", "/interfaces/1"}));
}

TEST(JsonPointerPattern, PlainPointersAndNewLastMembers) {
  EXPECT_EQ(expanded("/analysis/dt"), (std::vector<std::string>{"/analysis/dt"}));
  EXPECT_EQ(expanded("/analysis/duration"), (std::vector<std::string>{"/analysis/duration"}));  // a new member
  EXPECT_EQ(expanded("/a~0b~1c"), (std::vector<std::string>{"/a~0b~1c"}));                       // RFC 6901 escapes
  EXPECT_EQ(expanded(""), (std::vector<std::string>{""}));                                       // the whole document
}

TEST(JsonPointerPattern, MissingPartsNameTheSourceFieldAndWhere) {
  const auto message = [](const std::string& pattern) {
    try {
      (void)expanded(pattern);
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "study.json");
      EXPECT_EQ(e.field(), "/axes/0/pointer");
      EXPECT_EQ(e.value(), pattern);
      return std::string(e.what());
    }
    ADD_FAILURE() << pattern << " was accepted";
    return std::string();
  };
  EXPECT_NE(message("/interfaces/5/pairs").find("no item 5"), std::string::npos);
  EXPECT_NE(message("/analysis/*").find("'*' needs an array"), std::string::npos);
  EXPECT_NE(message("/empty/*").find("empty"), std::string::npos);
  EXPECT_NE(message("/nothing/here").find("no member 'nothing'"), std::string::npos);
  EXPECT_NE(message("/analysis/dt/x").find("number value"), std::string::npos);
  EXPECT_NE(message("/interfaces/x").find("indexed by a number"), std::string::npos);
  EXPECT_NE(message("/interfaces/01").find("indexed by a number"), std::string::npos);
  EXPECT_NE(message("analysis").find("starting with '/'"), std::string::npos);
  EXPECT_NE(message("/a~2").find("'~'"), std::string::npos);
}

}  // namespace json_pointer_pattern_test
}  // namespace abut
