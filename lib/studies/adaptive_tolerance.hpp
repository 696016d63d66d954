#pragma once
// Adaptive stepping to a tolerance, with an error estimate per peak (`abut run
// --tolerance TOL`, the default method "adaptive"; step doubling,
// lib/studies/step_doubling.hpp, stays as the method "doubling" and as the check of
// this estimate).
//
// Two adaptive runs (StepControl::kAdaptive, lib/analysis/transient_analysis.hpp),
// at the local-error tolerance TOL and at TOL / r (r = refinement, default 4), and
// their per-peak difference. Why a third of it, at r = 4: the controller holds the
// error ratio eta ~ h^2 / TOL (both of its error measures) below 1, so the step it
// settles on is h ~ sqrt(TOL), and at TOL / 4 every step is one rung of the ladder
// lower (half as large, twice as many): step doubling of the adaptive step pattern.
// The schemes are second order, so a peak Q has Q(TOL) = Q* + c TOL + o(TOL) and
//
//     e(TOL / r) = Q(TOL / r) - Q*  ~  (Q(TOL / r) - Q(TOL)) / (r - 1)           (1)
//
// (the (Q(h/2) - Q(h)) / 3 of step doubling at r = 4). The scene's runs also scale
// the ladder's ends dt_max and dt_min by r^(-1/2) per refinement: where dt_max caps
// the steps (a smooth stretch; abut's scenes give a dt of 0.5 ms) a run at TOL / 4
// alone would repeat the coarse steps there and its difference would miss their
// error (measured on the two oscillators at dt_max 0.5 ms: the force estimate 4.7x
// optimistic), with the ends scaled every step is halved. The results reported are
// those of the finer run, the estimates (1) relative to the peak's scale S (the
// scene rule errorScales of step_doubling.hpp). When some estimate exceeds TOL the
// pair moves one refinement down (TOL / r against TOL / r^2, ...), at most
// max_refinements times; not reaching TOL is converged = false. In the usual case
// the two runs take about 1 + 2 = 3 times the steps of one adaptive run at TOL.
//
// Like step doubling's the estimate is asymptotic (it needs the step pattern of the
// coarse run to be in the range where the peaks converge at order 2; the events
// that end steps and the ladder's discrete rungs perturb it), so it is checked
// against the exact solution of the two pounding oscillators and against step
// doubling's estimate (tests/lib/studies/adaptive_tolerance_test.cpp).
#include <string>
#include <vector>

#include "lib/scene/scene.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/step_doubling.hpp"

namespace abut::inline studies {

struct AdaptiveToleranceOptions {
  double tolerance = 1e-3;       // requested relative accuracy of every peak, in (0, 1); the first run's
  double refinement = 4.0;       // r: tolerance ratio of successive runs, > 1 (4: the steps halve)
  int max_refinements = 12;      // give up (converged = false) after this many refinements, >= 1
  double absolute_floor = 1e-9;  // peaks whose scale S <= this are not checked (units of the peak)
};

struct AdaptiveToleranceResult {
  std::vector<std::string> names;       // one per peak
  std::vector<double> peaks;            // Q of the finest run (the reported one)
  std::vector<double> scales;           // S per peak
  std::vector<double> estimated_error;  // |e| / S of (1), per peak (0 for those whose scale is below the floor)
  double max_estimated_error = 0.0;
  std::vector<double> tolerances;       // every run's local-error tolerance, coarse to fine
  std::vector<long> steps;              // steps taken (+ rejected) per run (RunSceneAdaptiveToTolerance)
  std::vector<double> dt_max;           // [s] the largest step of each run (RunSceneAdaptiveToTolerance)
  bool converged = false;               // the tolerance was reached within max_refinements
};

// peaks(tol) runs the adaptive analysis at local-error tolerance tol and returns the
// peaks (always as many as `names`); `scales` null: each peak its own scale. Throws
// InputError for bad options.
AdaptiveToleranceResult RunAdaptiveToTolerance(const PeakFunction& peaks, const std::vector<std::string>& names,
                                               const AdaptiveToleranceOptions& options,
                                               const ScaleFunction& scales = nullptr);

// The scene's analysis must be kAdaptive (its dt the largest step); its tolerance,
// dt and dt_min are overwritten with the finest run's. `result` (optional) receives the SceneResult
// of that run.
AdaptiveToleranceResult RunSceneAdaptiveToTolerance(Scene& scene, const AdaptiveToleranceOptions& options,
                                                    SceneResult* result = nullptr);

}  // namespace abut::studies
