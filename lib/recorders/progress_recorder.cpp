#include "lib/recorders/progress_recorder.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <ostream>

#include "lib/core/errors.hpp"

namespace abut::inline recorders {

ProgressRecorder::ProgressRecorder(std::ostream& out, const Options& options) : out_(out), options_(options) {
  if (!(options_.duration > 0.0) || !std::isfinite(options_.duration))
    throw InputError("<api>", "ProgressRecorder.duration", fmt::format("{}", options_.duration), "a duration > 0 [s]");
  if (options_.width < 1 || options_.width > 200)
    throw InputError("<api>", "ProgressRecorder.width", fmt::format("{}", options_.width), "1 to 200 characters");
}

void ProgressRecorder::Record(const StepSample& sample) {
  if (finished_) return;
  const double fraction = std::clamp(sample.t / options_.duration, 0.0, 1.0);
  const int percent = static_cast<int>(std::floor(100.0 * fraction + 1e-9));
  if (percent > last_percent_) Draw(sample.t, percent);
}

void ProgressRecorder::Finish() {
  if (finished_) return;
  if (last_percent_ < 100) Draw(options_.duration, 100);
  out_ << "\n";
  out_.flush();
  finished_ = true;
}

void ProgressRecorder::Draw(double t, int percent) {
  const int filled = (percent * options_.width) / 100;
  out_ << '\r' << options_.label << (options_.label.empty() ? "" : " ") << '[' << std::string(filled, '#')
       << std::string(options_.width - filled, '-') << "] "
       << fmt::format("{:3d}%  t = {:.3f} / {:.3f} s", percent, t, options_.duration);
  out_.flush();
  last_percent_ = percent;
  ++draws_;
}

bool showProgressOnStderr() {
  if (::isatty(STDERR_FILENO) == 0) return false;
  for (const char* var : {"CI", "GITHUB_ACTIONS", "GITLAB_CI", "BUILDKITE", "JENKINS_URL", "TF_BUILD"}) {
    const char* v = std::getenv(var);
    if (v != nullptr && *v != '\0') return false;
  }
  return true;
}

}  // namespace abut::recorders
