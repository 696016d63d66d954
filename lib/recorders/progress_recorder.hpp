#pragma once
// ProgressRecorder: a progress bar for long runs, redrawn in place with '\r'
// whenever the simulated time passes another percent of the duration:
//
//   [##############----------------]  47%  t = 2.350 / 5.000 s
//
// It prints only what it is given (a stream); whether to show it at all is the
// caller's decision, normally showProgressOnStderr(): stderr is a terminal and
// no CI variable is set (CI, GITHUB_ACTIONS, GITLAB_CI, BUILDKITE, JENKINS_URL,
// TF_BUILD), so logs and pipes stay clean. Draws are driven by simulated time
// only (deterministic): at most 101 per run.
#include <iosfwd>
#include <string>

#include "lib/analysis/recorder.hpp"

namespace abut::inline recorders {

class ProgressRecorder final : public Recorder {
 public:
  struct Options {
    double duration = 1.0;  // [s] of simulated time, > 0
    int width = 30;         // bar characters, 1..200
    std::string label;      // printed before the bar (e.g. the scene name)
  };

  ProgressRecorder(std::ostream& out, const Options& options);

  void Record(const StepSample& sample) override;
  // Draws 100 % and ends the line.
  void Finish() override;

  [[nodiscard]] int draws() const { return draws_; }

 private:
  void Draw(double t, int percent);

  std::ostream& out_;
  Options options_;
  int last_percent_ = -1;
  int draws_ = 0;
  bool finished_ = false;
};

// True when stderr is a terminal and the environment does not name a CI system.
[[nodiscard]] bool showProgressOnStderr();

}  // namespace abut::recorders
