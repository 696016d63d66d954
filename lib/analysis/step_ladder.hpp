#pragma once
// StepLadder: the step sizes of adaptive time stepping and the controller that
// moves between them (TransientAnalysis with StepControl::kAdaptive).
//
// The steps are restricted to the rungs h_k = dt_max / 2^k, k = 0 .. K, with K the
// largest k such that h_k >= dt_min (dt_min > dt_max / 2^K / 2): every rung is one
// K_hat, factorised once and reused from the cache of EffectiveStiffness.
//
// The error ratio of a step is eta = |e|_inf / (tol U h / T): the local error
// estimate e of the integrator against the tolerance share of the step, U the
// displacement scale (the largest |u_i| so far), T the duration. The local errors
// of a run then add up to at most tol U over the whole run (error per unit step),
// so the global error of a stable scheme scales with tol. A step with eta <= 1 is
// accepted; for a second-order scheme eta ~ h^2, so the step that would just meet
// the tolerance is h sqrt(1/eta) and the controller aims at safety times it:
//   accept:  up one rung (h doubled) when safety^2 / eta >= 4 (growth bounded to a
//            factor 2 per step), down as many rungs as the target needs when it is
//            below h, else stay;
//   reject:  down at least one rung, as many as the target needs; a step on the
//            lowest rung (dt_min) is accepted whatever eta (counted by the analysis).
#include <vector>

namespace abut::inline analysis {

struct StepLadderOptions {
  double dt_max = 5e-3;   // [s] > 0, the top rung
  double dt_min = 5e-6;   // [s] in (0, dt_max], the lowest rung is the smallest h_k >= dt_min
  double safety = 0.8;    // in (0, 1]
  int order = 2;          // global order p of the scheme: eta ~ h^p
};

class StepLadder final {
 public:
  // Throws InputError for bad options.
  explicit StepLadder(const StepLadderOptions& options);

  int rungs() const { return lowest_ + 1; }
  int lowest() const { return lowest_; }
  double step(int rung) const;  // h_k = dt_max / 2^k
  // The rung after an accepted step on `rung` with error ratio eta (>= 0).
  int afterAccepted(int rung, double eta) const;
  // The rung to retry a rejected step on `rung` (eta > 1; rung < lowest()).
  int afterRejected(int rung, double eta) const;
  const StepLadderOptions& options() const { return options_; }

 private:
  // The number of halvings from h to the target safety h eta^(-1/p) (>= 0).
  int halvings(double eta) const;

  StepLadderOptions options_;
  int lowest_ = 0;
  // The controller's decisions as thresholds on eta, so that a step costs
  // comparisons, not a pow() and a log2(): grow when eta <= grow_below_ =
  // (safety / 2)^p; k halvings when eta <= halvings_below_[k] = (safety 2^k)^p
  // (the smallest such k; with the relative slack 2^(1e-12) of the rounded log2).
  double grow_below_ = 0.0;
  std::vector<double> halvings_below_;
};

}  // namespace abut::analysis
