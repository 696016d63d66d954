#include "lib/studies/step_doubling.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <utility>

#include "lib/core/errors.hpp"

namespace abut::inline studies {

std::vector<double> errorScales(const std::vector<PeakKind>& kinds, const std::vector<double>& peaks) {
  ABUT_ASSERT(kinds.size() == peaks.size(), "{} kinds for {} peaks", kinds.size(), peaks.size());
  double shear = 0.0, torque = 0.0, normal = 0.0;
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    double& s = kinds[i] == PeakKind::kShear ? shear : kinds[i] == PeakKind::kTorque ? torque : normal;
    s = std::max(s, std::abs(peaks[i]));
  }
  torque = std::max(torque, shear * kTorqueArm);
  std::vector<double> scales;
  for (const PeakKind k : kinds) scales.push_back(k == PeakKind::kShear ? shear : k == PeakKind::kTorque ? torque : normal);
  return scales;
}

PeakErrorEstimate estimatePeakErrors(const std::vector<double>& coarse, const std::vector<double>& fine,
                                     double factor, double absolute_floor, const ScaleFunction& scale_of,
                                     const std::string& source) {
  PeakErrorEstimate e;
  if (scale_of) {
    e.scales = scale_of(fine);
    if (e.scales.size() != fine.size())
      throw InputError(source, "scales", fmt::format("{} values", e.scales.size()), fmt::format("{} (peaks)", fine.size()));
  } else {
    for (const double q : fine) e.scales.push_back(std::abs(q));
  }
  e.estimated_error.assign(fine.size(), 0.0);
  for (std::size_t i = 0; i < fine.size(); ++i)
    if (e.scales[i] > absolute_floor) e.estimated_error[i] = std::abs(fine[i] - coarse[i]) / factor / e.scales[i];
  if (!fine.empty()) e.max_estimated_error = *std::max_element(e.estimated_error.begin(), e.estimated_error.end());
  return e;
}

StepDoublingResult RunToTolerance(const PeakFunction& peaks, const std::vector<std::string>& names,
                                  const StepDoublingOptions& o, const ScaleFunction& scale_of) {
  const std::string src = "<api> StepDoublingOptions";
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0))
    throw InputError(src, "tolerance", fmt::format("{}", o.tolerance), "a relative accuracy in (0, 1)");
  if (!(o.initial_dt > 0.0) || !std::isfinite(o.initial_dt))
    throw InputError(src, "initial_dt", fmt::format("{}", o.initial_dt), "a step > 0 [s]");
  if (o.order < 1) throw InputError(src, "order", fmt::format("{}", o.order), ">= 1");
  if (o.max_halvings < 1) throw InputError(src, "max_halvings", fmt::format("{}", o.max_halvings), ">= 1");
  if (o.min_runs < 2) throw InputError(src, "min_runs", fmt::format("{}", o.min_runs), ">= 2");
  if (!(o.absolute_floor >= 0.0)) throw InputError(src, "absolute_floor", fmt::format("{}", o.absolute_floor), ">= 0");

  const double factor = std::pow(2.0, o.order) - 1.0;
  StepDoublingResult res;
  res.names = names;
  std::vector<double> coarse = peaks(o.initial_dt), previous_estimate;
  if (coarse.size() != names.size())
    throw InputError(src, "peaks", fmt::format("{} values", coarse.size()), fmt::format("{} (names)", names.size()));
  res.dts.push_back(o.initial_dt);
  double h = o.initial_dt;
  for (int k = 1; k <= o.max_halvings; ++k) {
    h *= 0.5;
    const std::vector<double> fine = peaks(h);
    if (fine.size() != names.size())
      throw InputError(src, "peaks", fmt::format("{} values", fine.size()), fmt::format("{} (names)", names.size()));
    res.dts.push_back(h);
    PeakErrorEstimate e = estimatePeakErrors(coarse, fine, factor, o.absolute_floor, scale_of, src);
    const std::vector<double>& est = e.estimated_error;
    const double worst = e.max_estimated_error;
    res.dt = h;
    res.peaks = fine;
    res.scales = std::move(e.scales);
    res.estimated_error = est;
    res.max_estimated_error = worst;
    // In the asymptotic range every estimate drops by ~2^p per halving; with
    // min_runs >= 3 the previous estimate must confirm it (dropped by >= 1.5x or
    // itself within the tolerance), so that a lucky small difference of a coarse,
    // non-asymptotic pair of runs does not stop the search.
    bool asymptotic = true;
    if (o.min_runs >= 3 && !previous_estimate.empty())
      for (std::size_t i = 0; i < est.size(); ++i)
        asymptotic = asymptotic && (previous_estimate[i] <= o.tolerance || previous_estimate[i] >= 1.5 * est[i]);
    const bool enough_runs = static_cast<int>(res.dts.size()) >= o.min_runs;
    if (enough_runs && asymptotic && worst <= o.tolerance) {
      res.converged = true;
      return res;
    }
    previous_estimate = est;
    coarse = fine;
  }
  return res;
}

std::vector<double> scenePeaks(const SceneResult& r, std::vector<std::string>* names, std::vector<PeakKind>* kinds) {
  std::vector<double> q;
  for (const auto& s : r.structures) {
    for (const Envelope* e : {&s.Hx, &s.Hy, &s.Mz}) {
      q.push_back(e->peak);
      if (names) names->push_back(e->name.empty() ? s.name : e->name);
      if (kinds) kinds->push_back(e == &s.Mz ? PeakKind::kTorque : PeakKind::kShear);
    }
  }
  for (const auto& p : r.pairs) {
    q.push_back(p.N.peak);
    if (names) names->push_back(pairColumnName("N", p.name));
    if (kinds) kinds->push_back(PeakKind::kNormalForce);
  }
  return q;
}

StepDoublingResult RunSceneToTolerance(Scene& scene, const StepDoublingOptions& options, SceneResult* result) {
  const PreparedScene prepared(scene);
  std::vector<std::string> names;
  std::vector<PeakKind> kinds;
  SceneResult last;
  std::vector<double> first;  // the naming run, reused as RunToTolerance's first
  const auto peaks = [&](double dt) {
    if (!first.empty() && dt == options.initial_dt) return first;
    scene.analysis.transient.dt = dt;
    last = prepared.Run();
    const bool name_them = names.empty();
    return scenePeaks(last, name_them ? &names : nullptr, name_them ? &kinds : nullptr);
  };
  // One run names the peaks; RunToTolerance repeats it as its first run.
  first = peaks(options.initial_dt);
  const std::vector<std::string> fixed_names = names;
  StepDoublingResult res = RunToTolerance(peaks, fixed_names, options,
                                          [&kinds](const std::vector<double>& q) { return errorScales(kinds, q); });
  scene.analysis.transient.dt = res.dt;
  if (result) *result = std::move(last);  // the last run is the finest, the one reported
  return res;
}

}  // namespace abut::studies
