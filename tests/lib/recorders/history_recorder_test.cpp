// HistoryRecorder (lib/recorders/history_recorder.hpp): the CSV header names each
// column and its unit, quoting (RFC 4180) a name that holds a comma or a quote, as
// a pair name may.
#include "lib/recorders/history_recorder.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace abut {
namespace {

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

}  // namespace
}  // namespace abut
