// The progress line of a study (lib/batch/study_progress.hpp): counts, the time
// left, redrawn in place on a terminal, a line per interval in logs.
#include "lib/batch/study_progress.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <thread>

namespace abut {
namespace study_progress_test {

TEST(StudyProgress, DurationsReadAsAnEngineerWritesThem) {
  EXPECT_EQ(durationText(0.4), "0 s");
  EXPECT_EQ(durationText(45), "45 s");
  EXPECT_EQ(durationText(200), "3 m 20 s");
  EXPECT_EQ(durationText(7500), "2 h 05 m");
  EXPECT_EQ(durationText(-3), "0 s");
}

TEST(StudyProgress, CountsFailuresAndEstimatesTheTimeLeft) {
  std::ostringstream out;
  StudyProgress p(out, 4, false, std::chrono::seconds(3600));
  EXPECT_EQ(p.line(), "0/4 runs, 0 failed");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  p.Done(true);
  p.Done(false);
  EXPECT_EQ(p.line().substr(0, 18), "2/4 runs, 1 failed");
  EXPECT_NE(p.line().find("s left"), std::string::npos);  // two runs took ~20 ms: ~0 s left
  EXPECT_EQ(out.str(), "");                                // no line before the interval in a log
  p.Done(true);
  p.Done(true);
  p.Finish();
  EXPECT_EQ(out.str().substr(0, 33), "study: 4/4 runs, 1 failed, in 0 s");
}

TEST(StudyProgress, ATerminalLineIsRedrawnInPlace) {
  std::ostringstream out;
  StudyProgress p(out, 2, true);
  p.Done(true);
  p.Done(true);  // the last one is always drawn
  p.Finish();
  const std::string s = out.str();
  EXPECT_EQ(s.find('\n'), s.size() - 1);  // one line, ended when done
  EXPECT_NE(s.find("\r\033[K2/2 runs, 0 failed"), std::string::npos);
}

}  // namespace study_progress_test
}  // namespace abut
