// apps/cli/arguments.hpp: the cursor over a command's arguments and the value
// parsers, good values and bad ones with the whole message (source, option, value,
// expectation) checked.
#include "apps/cli/arguments.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "lib/core/errors.hpp"

namespace abut::cli {
namespace arguments_test {

// The message of the InputError `f` throws ("" if it throws none).
std::string InputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Arguments, WalksTheArgumentsAndHandsOutOptionValues) {
  const Args args = {"scene.json", "--dt", "0.001", "--json"};
  Arguments cursor(args);
  ASSERT_TRUE(cursor.Next());
  EXPECT_EQ(cursor.current(), "scene.json");
  ASSERT_TRUE(cursor.Next());
  EXPECT_EQ(cursor.current(), "--dt");
  EXPECT_EQ(cursor.Value(), "0.001");
  ASSERT_TRUE(cursor.Next());  // past the value
  EXPECT_EQ(cursor.current(), "--json");
  EXPECT_FALSE(cursor.Next());
}

TEST(Arguments, StartsAtTheFirstIndexGiven) {
  const Args args = {"liolios", "--out", "dir"};
  Arguments cursor(args, 1);
  ASSERT_TRUE(cursor.Next());
  EXPECT_EQ(cursor.current(), "--out");
  EXPECT_EQ(cursor.Value(), "dir");
  EXPECT_FALSE(cursor.Next());
  const Args none;
  EXPECT_FALSE(Arguments(none).Next());
}

TEST(Arguments, AMissingValueNamesTheOption) {
  const Args args = {"--out"};
  Arguments cursor(args);
  ASSERT_TRUE(cursor.Next());
  EXPECT_EQ(InputErrorOf([&] { (void)cursor.Value(); }),
            "<command line>: field '--out' has value '(missing)'; expected a value after --out");
}

TEST(parseNumber, ReadsTheWholeTextAsAFiniteNumber) {
  EXPECT_EQ(parseNumber("--x", "1.5"), 1.5);
  EXPECT_EQ(parseNumber("--x", "-2"), -2.0);
  EXPECT_EQ(parseNumber("--x", "1e-3"), 1e-3);
  EXPECT_EQ(parseNumber("--x", "0"), 0.0);
  for (const char* bad : {"", "abc", "1.5x", "0.1,0.2", "nan", "inf", "-inf", "1e999"})
    EXPECT_EQ(InputErrorOf([&] { (void)parseNumber("--x", bad); }),
              std::string("<command line>: field '--x' has value '") + bad + "'; expected a number")
        << bad;
}

TEST(parseNumber, ChecksTheRangeAndNamesItAndTheUnit) {
  const Range closed{.min = 0.0, .max = 1.0};
  EXPECT_EQ(parseNumber("--rho-inf", "0", closed), 0.0);
  EXPECT_EQ(parseNumber("--rho-inf", "1", closed), 1.0);
  EXPECT_EQ(InputErrorOf([&] { (void)parseNumber("--rho-inf", "1.01", closed); }),
            "<command line>: field '--rho-inf' has value '1.01'; expected a number in [0, 1]");
  const Range half_open{.min = 0.0, .max = 0.01, .min_open = true};
  EXPECT_EQ(parseNumber("--dt", "0.01", half_open, "s"), 0.01);
  for (const char* bad : {"0", "0.0100001", "-1"})
    EXPECT_EQ(InputErrorOf([&] { (void)parseNumber("--dt", bad, half_open, "s"); }),
              std::string("<command line>: field '--dt' has value '") + bad + "'; expected a number in (0, 0.01] [s]")
        << bad;
  const Range open{.min = 0.0, .max = 1.0, .min_open = true, .max_open = true};
  EXPECT_EQ(parseNumber("--tolerance", "0.5", open), 0.5);
  EXPECT_NE(InputErrorOf([&] { (void)parseNumber("--tolerance", "1", open); }).find("expected a number in (0, 1)"),
            std::string::npos);
}

TEST(Range, ExpectationSaysWhatIsAdmissible) {
  EXPECT_EQ(Range{}.expectation(), "a number");
  EXPECT_EQ(kPositive.expectation("s"), "a number > 0 [s]");
  EXPECT_EQ((Range{.min = 0.0}).expectation(), "a number >= 0");
  EXPECT_EQ((Range{.max = 2.5, .max_open = true}).expectation("m"), "a number < 2.5 [m]");
  EXPECT_EQ((Range{.max = 2.5}).expectation(), "a number <= 2.5");
  EXPECT_EQ((Range{.min = -1.0, .max = 1.0, .max_open = true}).expectation(), "a number in [-1, 1)");
  EXPECT_TRUE(kPositive.contains(1e-300));
  EXPECT_FALSE(kPositive.contains(0.0));
  EXPECT_TRUE(Range{}.contains(-1e300));
}

TEST(parsePositive, AcceptsOnlyNumbersAboveZero) {
  EXPECT_EQ(parsePositive("--duration", "2.5", "s"), 2.5);
  EXPECT_EQ(parsePositive("--duration", "1e-9", "s"), 1e-9);
  for (const char* bad : {"0", "-0.5", "", "x"})
    EXPECT_EQ(InputErrorOf([&] { (void)parsePositive("--duration", bad, "s"); }),
              std::string("<command line>: field '--duration' has value '") + bad + "'; expected a number > 0 [s]")
        << bad;
  EXPECT_NE(InputErrorOf([] { (void)parsePositive("--ratio", "0"); }).find("expected a number > 0"), std::string::npos);
}

TEST(parseInteger, ReadsAWholeDecimalIntegerAtLeastTheMinimum) {
  EXPECT_EQ(parseInteger("--max-halvings", "12", 1), 12);
  EXPECT_EQ(parseInteger("--max-halvings", "1", 1), 1);
  EXPECT_EQ(parseInteger("--n", "-3", -5), -3);
  for (const char* bad : {"0", "-1", "1.5", "2x", "abc", "", " 3", "99999999999999999999"})
    EXPECT_EQ(InputErrorOf([&] { (void)parseInteger("--max-halvings", bad, 1); }),
              std::string("<command line>: field '--max-halvings' has value '") + bad + "'; expected an integer >= 1")
        << bad;
}

TEST(parseNumberList, ReadsCommaSeparatedNumbersEachInTheRange) {
  EXPECT_EQ(parseNumberList("--dt-over-T", "0.01,0.1,1", kPositive), (std::vector<double>{0.01, 0.1, 1.0}));
  EXPECT_EQ(parseNumberList("--dt-over-T", "0.5", kPositive), (std::vector<double>{0.5}));
  EXPECT_EQ(parseNumberList("--x", "-1,2"), (std::vector<double>{-1.0, 2.0}));
  // The bad item is the value named.
  EXPECT_EQ(InputErrorOf([] { (void)parseNumberList("--dt-over-T", "0.1,-1,2", kPositive); }),
            "<command line>: field '--dt-over-T' has value '-1'; expected a number > 0");
  EXPECT_EQ(InputErrorOf([] { (void)parseNumberList("--dt-over-T", "0.1,abc", kPositive); }),
            "<command line>: field '--dt-over-T' has value 'abc'; expected a number > 0");
  // Empty items (a trailing or doubled comma) and an empty list are errors, not skipped.
  EXPECT_EQ(InputErrorOf([] { (void)parseNumberList("--dt-over-T", "0.1,", kPositive); }),
            "<command line>: field '--dt-over-T' has value ''; expected a number > 0");
  EXPECT_EQ(InputErrorOf([] { (void)parseNumberList("--dt-over-T", "0.1,,2", kPositive); }),
            "<command line>: field '--dt-over-T' has value ''; expected a number > 0");
  EXPECT_EQ(InputErrorOf([] { (void)parseNumberList("--dt-over-T", "", kPositive); }),
            "<command line>: field '--dt-over-T' has value ''; expected a comma-separated list of numbers X,X,...");
}

TEST(parseChoice, AcceptsOneOfTheChoicesAndListsThemOtherwise) {
  EXPECT_EQ(parseChoice("--step-control", "locate", {"accept", "locate"}), "locate");
  EXPECT_EQ(parseChoice("--step-control", "accept", {"accept", "locate"}), "accept");
  EXPECT_EQ(InputErrorOf([] { (void)parseChoice("--step-control", "halve", {"accept", "locate"}); }),
            "<command line>: field '--step-control' has value 'halve'; expected one of accept, locate");
  EXPECT_NE(InputErrorOf([] { (void)parseChoice("--step-control", "Accept", {"accept", "locate"}); }), "");  // exact
}

}  // namespace arguments_test
}  // namespace abut::cli
