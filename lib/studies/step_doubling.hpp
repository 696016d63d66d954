#pragma once
// Step doubling: choose dt so that the peaks of a run reach a requested relative
// accuracy, and report the estimated error with the results.
//
// For a scheme of order p (Houbolt, Newmark average acceleration and
// generalized-alpha are second order: p = 2), a peak Q computed with step h has
// Q(h) = Q* + c h^p + o(h^p), so (Richardson)
//
//     e(h/2) = Q(h/2) - Q*  ~  (Q(h/2) - Q(h)) / (2^p - 1)            (1)
//
// RunToTolerance() runs dt0, dt0/2, dt0/4, ... and stops at the first h/2 whose
// estimated relative error |e(h/2)| / S is at most the tolerance for every peak,
// S the peak's scale (below); the results reported are those of the finer run Q(h/2) (not the
// extrapolated value: a peak of a run with impacts is not smooth enough in h for
// the extrapolation to be trusted beyond the estimate). The estimate (1) is
// asymptotic: it can be optimistic while h is coarse (the peaks' convergence in h
// is not yet monotone), so with `min_runs` >= 3 (default) at least three runs are
// made and the previous estimate must confirm the asymptotic range (it dropped by
// at least 1.5x to the current one, or was itself within the tolerance).
//
// The scale S of a peak: by default its own magnitude |Q(h/2)|. That chases
// round-off where a quantity is near zero beside large ones of its kind (a torque
// of 0.04 kNm beside shears of 500 kN has a relative error of order one whatever
// dt), so a caller may give the scales; peaks whose scale is at most
// `absolute_floor` are reported but not part of the criterion.
//
// RunSceneToTolerance() applies it to a Scene: the peaks are each structure's Hx,
// Hy, Mz and each pair's normal force (lib/scene/scene_runner.hpp), the step control and
// integrator are the scene's, and each error is measured against the scale of the
// peak's kind over the whole scene (errorScales):
//   Hx, Hy of every structure:  S_H = max |H| over all structures and both directions [kN]
//   Mz of every structure:      S_M = max(max |Mz| over all structures, S_H x 1 m) [kNm]
//   N of every pair:            S_N = max |N| over all pairs [kN]
// so a shear, torque or contact force is accurate to TOL of the largest one of
// its kind (the torque also to TOL of the largest shear times 1 m: a torque that
// vanishes by symmetry is as accurate as the shears make it).
#include <functional>
#include <string>
#include <vector>

#include "lib/scene/scene.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut::inline studies {

struct StepDoublingOptions {
  double tolerance = 1e-3;      // requested relative accuracy of every peak, in (0, 1)
  double initial_dt = 2e-3;     // [s] the coarsest step tried, > 0
  int order = 2;                // p of (1), >= 1
  int max_halvings = 12;        // give up (converged = false) after this many halvings, >= 1
  int min_runs = 3;             // >= 2; >= 3: the previous estimate must confirm (see above)
  double absolute_floor = 1e-9; // peaks whose scale S <= this are not checked (units of the peak)
};

// The scales S of a run's peaks (same order as the peaks), from the peaks of the finer run.
using ScaleFunction = std::function<std::vector<double>(const std::vector<double>& peaks)>;

enum class PeakKind { kShear, kTorque, kNormalForce };
constexpr double kTorqueArm = 1.0;  // [m] S_M >= S_H x kTorqueArm
// The scene rule above.
[[nodiscard]] std::vector<double> errorScales(const std::vector<PeakKind>& kinds, const std::vector<double>& peaks);

// The Richardson estimate of every peak from a coarse and a finer run (step doubling,
// and the adaptive runs of lib/studies/adaptive_tolerance.hpp): the scales S
// (scale_of(fine), or |fine| when null; InputError(source, "scales") for a wrong count)
// and |fine - coarse| / factor / S per peak, 0 where S <= absolute_floor.
struct PeakErrorEstimate {
  std::vector<double> scales;
  std::vector<double> estimated_error;
  double max_estimated_error = 0.0;
};
[[nodiscard]] PeakErrorEstimate estimatePeakErrors(const std::vector<double>& coarse, const std::vector<double>& fine,
                                                   double factor, double absolute_floor, const ScaleFunction& scale_of,
                                                   const std::string& source);

struct StepDoublingResult {
  double dt = 0.0;                      // the step of the reported peaks
  std::vector<std::string> names;       // one per peak
  std::vector<double> peaks;            // Q(dt)
  std::vector<double> scales;           // S per peak
  std::vector<double> estimated_error;  // |e| / S, per peak (0 for those whose scale is below the floor)
  double max_estimated_error = 0.0;
  std::vector<double> dts;              // every step run, coarse to fine
  bool converged = false;               // the tolerance was reached within max_halvings
};

// peaks(dt) runs the analysis with step dt and returns the peaks (always the same
// number, in the same order as `names`); `scales` null: each peak its own scale.
// Throws InputError for bad options.
using PeakFunction = std::function<std::vector<double>(double dt)>;
StepDoublingResult RunToTolerance(const PeakFunction& peaks, const std::vector<std::string>& names,
                                  const StepDoublingOptions& options, const ScaleFunction& scales = nullptr);

// The peaks of a scene run in the order above (each structure's Hx, Hy, Mz, then each
// pair's N), with their names and kinds appended to `names`, `kinds` when not null.
std::vector<double> scenePeaks(const SceneResult& r, std::vector<std::string>* names, std::vector<PeakKind>* kinds);

// The scene's analysis dt is overwritten with the step chosen; `result` (optional)
// receives the SceneResult of that run.
StepDoublingResult RunSceneToTolerance(Scene& scene, const StepDoublingOptions& options,
                                       SceneResult* result = nullptr);

}  // namespace abut::studies
