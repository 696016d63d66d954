#pragma once
// The progress of a study: runs done, failed, and the estimated time left (the
// mean wall time per finished run so far times the runs left, divided among the
// workers by the measured rate). On a terminal one line redrawn in place (at
// most five times a second); otherwise (logs, CI) a line per minute and one at
// the end.
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace abut::inline batch {

class StudyProgress {
 public:
  // `total` runs to do now (resumed ones not counted), `terminal`: redraw in place.
  StudyProgress(std::ostream& out, std::int64_t total, bool terminal,
                std::chrono::seconds log_interval = std::chrono::seconds(60));
  void Done(bool ok);
  void Finish();

  // "12/200 runs, 1 failed, 3 m 20 s left" (public for tests).
  [[nodiscard]] std::string line() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  std::int64_t total_, done_ = 0, failed_ = 0;
  bool terminal_;
  std::chrono::seconds log_interval_;
  Clock::time_point start_, last_;
};

// "45 s", "3 m 20 s", "2 h 05 m".
[[nodiscard]] std::string durationText(double seconds);

}  // namespace abut::batch
