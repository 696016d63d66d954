#include "lib/studies/adaptive_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <utility>

#include "lib/core/errors.hpp"

namespace abut::inline studies {

AdaptiveToleranceResult RunAdaptiveToTolerance(const PeakFunction& peaks, const std::vector<std::string>& names,
                                               const AdaptiveToleranceOptions& o, const ScaleFunction& scale_of) {
  const std::string src = "<api> AdaptiveToleranceOptions";
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0))
    throw InputError(src, "tolerance", fmt::format("{}", o.tolerance), "a relative accuracy in (0, 1)");
  if (!(o.refinement > 1.0) || !std::isfinite(o.refinement))
    throw InputError(src, "refinement", fmt::format("{}", o.refinement), "a tolerance ratio > 1");
  if (o.max_refinements < 1) throw InputError(src, "max_refinements", fmt::format("{}", o.max_refinements), ">= 1");
  if (!(o.absolute_floor >= 0.0)) throw InputError(src, "absolute_floor", fmt::format("{}", o.absolute_floor), ">= 0");
  const auto checked = [&](std::vector<double> q) {
    if (q.size() != names.size())
      throw InputError(src, "peaks", fmt::format("{} values", q.size()), fmt::format("{} (names)", names.size()));
    return q;
  };
  AdaptiveToleranceResult res;
  res.names = names;
  double tol = o.tolerance;
  std::vector<double> coarse = checked(peaks(tol));
  res.tolerances.push_back(tol);
  for (int k = 1; k <= o.max_refinements; ++k) {
    tol /= o.refinement;
    const std::vector<double> fine = checked(peaks(tol));
    res.tolerances.push_back(tol);
    PeakErrorEstimate e = estimatePeakErrors(coarse, fine, o.refinement - 1.0, o.absolute_floor, scale_of, src);
    res.peaks = fine;
    res.scales = std::move(e.scales);
    res.estimated_error = std::move(e.estimated_error);
    res.max_estimated_error = e.max_estimated_error;
    if (res.max_estimated_error <= o.tolerance) {
      res.converged = true;
      return res;
    }
    coarse = fine;
  }
  return res;
}

AdaptiveToleranceResult RunSceneAdaptiveToTolerance(Scene& scene, const AdaptiveToleranceOptions& options,
                                                    SceneResult* result) {
  if (scene.analysis.transient.step_control != StepControl::kAdaptive)
    throw InputError("<api>", "scene.analysis.step_control", "not adaptive",
                     "\"adaptive\" for RunSceneAdaptiveToTolerance");
  const PreparedScene prepared(scene);
  std::vector<std::string> names;
  std::vector<PeakKind> kinds;
  SceneResult last;
  std::vector<long> steps;
  std::vector<double> dt_max;
  const double dt0 = scene.analysis.transient.dt;
  const double dt_min0 = scene.analysis.transient.dt_min > 0.0 ? scene.analysis.transient.dt_min : dt0 / 1024.0;
  const auto peaks = [&](double tol) {
    // Refinement k: TOL / r^k, and the ladder's ends dt_max, dt_min scaled by r^(-k/2)
    // like the steps the controller settles on, so that also where dt_max caps the
    // steps (a smooth stretch) every step of the finer run is the coarse one halved (r = 4).
    const double k = std::log(options.tolerance / tol) / std::log(options.refinement);
    const double shrink = std::pow(options.refinement, -0.5 * k);
    scene.analysis.transient.tolerance = tol;
    scene.analysis.transient.dt = dt0 * shrink;
    scene.analysis.transient.dt_min = dt_min0 * shrink;
    dt_max.push_back(scene.analysis.transient.dt);
    last = prepared.Run();
    steps.push_back(last.stats.steps + last.stats.substeps + last.stats.rejected_steps);
    const bool name_them = names.empty();
    return scenePeaks(last, name_them ? &names : nullptr, name_them ? &kinds : nullptr);
  };
  // The first run names the peaks (RunAdaptiveToTolerance needs them before it runs).
  std::vector<double> first = peaks(options.tolerance);
  const std::vector<std::string> fixed_names = names;
  bool first_pending = true;
  const auto reuse_first = [&](double tol) {
    if (first_pending) {
      first_pending = false;
      return first;
    }
    return peaks(tol);
  };
  AdaptiveToleranceResult res = RunAdaptiveToTolerance(
      reuse_first, fixed_names, options, [&kinds](const std::vector<double>& q) { return errorScales(kinds, q); });
  res.steps = steps;
  res.dt_max = dt_max;
  if (result) *result = std::move(last);  // the last run is the finest, the one reported
  return res;
}

}  // namespace abut::studies
