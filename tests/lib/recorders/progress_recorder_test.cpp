// ProgressRecorder (lib/recorders/progress_recorder.hpp): one draw per percent of
// simulated time, a final 100 % and a newline; nothing else on the stream.
#include "lib/recorders/progress_recorder.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "lib/core/errors.hpp"

namespace abut {
namespace progress_recorder_test {

TEST(ProgressRecorder, DrawsEachPercentOnceAndEndsTheLine) {
  std::ostringstream out;
  ProgressRecorder bar(out, {2.0, 10, "scene"});
  StepSample s;
  for (int k = 0; k <= 2000; ++k) {  // dt = 1 ms over 2 s: 2001 samples
    s.t = 1e-3 * k;
    bar.Record(s);
  }
  bar.Finish();
  EXPECT_EQ(bar.draws(), 101);  // 0 %, 1 %, ..., 100 %
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 101);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("scene [#####-----]  50%  t = 1.000 / 2.000 s"), std::string::npos) << text;
  EXPECT_NE(text.find("[##########] 100%"), std::string::npos);
}

TEST(ProgressRecorder, FinishCompletesAShortenedRunOnce) {
  std::ostringstream out;
  ProgressRecorder bar(out, {1.0, 4, ""});
  StepSample s;
  s.t = 0.5;
  bar.Record(s);
  bar.Finish();
  bar.Finish();
  EXPECT_EQ(bar.draws(), 2);
  EXPECT_NE(out.str().find("[####] 100%"), std::string::npos);
}

TEST(ProgressRecorder, RejectsBadOptions) {
  std::ostringstream out;
  EXPECT_THROW(ProgressRecorder(out, {0.0, 10, ""}), InputError);
  EXPECT_THROW(ProgressRecorder(out, {1.0, 0, ""}), InputError);
}

}  // namespace progress_recorder_test
}  // namespace abut
