#include "lib/batch/study_progress.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>

namespace abut::inline batch {

std::string durationText(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} m {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} m", s / 3600, (s % 3600) / 60);
}

StudyProgress::StudyProgress(std::ostream& out, std::int64_t total, bool terminal, std::chrono::seconds log_interval)
    : out_(out), total_(total), terminal_(terminal), log_interval_(log_interval), start_(Clock::now()), last_(start_) {}

std::string StudyProgress::line() const {
  std::string text = fmt::format("{}/{} runs, {} failed", done_, total_, failed_);
  if (done_ > 0 && done_ < total_) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    text += fmt::format(", {} left", durationText(elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_)));
  }
  return text;
}

void StudyProgress::Done(bool ok) {
  ++done_;
  failed_ += ok ? 0 : 1;
  const auto now = Clock::now();
  if (terminal_) {
    if (now - last_ < std::chrono::milliseconds(200) && done_ < total_) return;
    out_ << "\r\033[K" << line() << std::flush;
  } else {
    if (now - last_ < log_interval_) return;
    out_ << "study: " << line() << "\n" << std::flush;
  }
  last_ = now;
}

void StudyProgress::Finish() {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (terminal_) out_ << "\r\033[K";
  else out_ << "study: ";
  out_ << fmt::format("{}/{} runs, {} failed, in {}\n", done_, total_, failed_, durationText(elapsed)) << std::flush;
}

}  // namespace abut::batch
