// HistoryRecorder (lib/recorders/history_recorder.hpp): the CSV header names each
// column and its unit, quoting (RFC 4180) a name that holds a comma or a quote, as
// a pair name may.
#include "lib/recorders/history_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace abut {
namespace history_recorder_test {

TEST(HistoryRecorder, HeaderQuotesNamesWithCommasOrQuotes) {
  HistoryRecorder h({ResponseQuantity::time(), {"N a,b", "kN", [](const StepSample&) { return 1.0; }},
                     {"T say \"x\"", "kN", [](const StepSample&) { return 2.0; }}},
                    0.0);
  StepSample s;
  h.Record(s);
  std::ostringstream csv;
  h.WriteCsv(csv);
  const std::string text = csv.str();
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header, "t [s],t [s],\"N a,b [kN]\",\"T say \"\"x\"\" [kN]\"");
  EXPECT_EQ(text.substr(text.find('\n') + 1), "0.000000,0,1,2\n");
}

// The numbers are written by std::to_chars (for speed): they must be exactly what
// printf's "%.6f" (time) and "%.9g" (values) print, which is what the files held
// before and what readers of history.csv were written against.
TEST(HistoryRecorder, NumbersArePrintfsSixFixedAndNineSignificantDigits) {
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-5, 1.5e-5, 123456789.0, 1234567890123.0, 9.9999999995e-5,
                                999999999.5, 5e-324, std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(), -2.5e-310, 0.002, 2045.658028};
  std::mt19937_64 random(20261220);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-320, 308);
  for (int k = 0; k < 2000; ++k) values.push_back(mantissa(random) * std::pow(10.0, exponent(random)));
  std::size_t i = 0;
  HistoryRecorder h({{"v", "-", [&](const StepSample&) { return values[i]; }}}, 0.0);
  std::vector<double> times;
  for (; i < values.size(); ++i) {
    StepSample s;
    s.t = 1e-3 * static_cast<double>(i) + 1.0 / 3.0;
    times.push_back(s.t);
    h.Record(s);
  }
  std::ostringstream csv;
  h.WriteCsv(csv);
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);  // header
  for (std::size_t k = 0; k < values.size(); ++k) {
    ASSERT_TRUE(std::getline(lines, line)) << k;
    char expected[128];
    std::snprintf(expected, sizeof expected, "%.6f,%.9g", times[k], values[k]);
    EXPECT_EQ(line, expected) << "value " << k;
  }
  EXPECT_FALSE(std::getline(lines, line));
}

}  // namespace history_recorder_test
}  // namespace abut
