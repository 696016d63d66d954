#include "lib/scene/step_size_check.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "integrators/accuracy.hpp"

namespace abut::inline scene {

namespace {

constexpr double kTwoPi = 6.283185307179586;

std::string milliseconds(double t) { return fmt::format("{:.3g} ms", 1e3 * t); }

}  // namespace

StepSizeScales stepSizeScalesOf(const PreparedScene& prepared, const std::vector<Vector>& periods) {
  StepSizeScales s;
  const ReducedModel& model = prepared.model();
  for (std::size_t i = 0; i < model.structures.size() && i < periods.size(); ++i)
    if (periods[i].size() > 0) s.modes.push_back({model.structures[i].name, periods[i].minCoeff()});
  if (prepared.pairRows().empty()) return s;
  // M is block diagonal (no mass couples two structures), so M^-1 b_N needs the
  // blocks of the pair's two structures only: O(pairs x n_s^2), not O(pairs x n).
  // A block that is not positive definite (massless DOFs kept) gives no finite
  // apparent mass: its pairs are skipped, never guessed.
  const std::size_t ns = model.structures.size();
  std::vector<int> structure_of(static_cast<std::size_t>(model.size()), -1);
  std::vector<Eigen::LDLT<Matrix>> blocks(ns);
  std::vector<bool> definite(ns, false);
  for (std::size_t i = 0; i < ns; ++i) {
    const DofRange r = model.structures[i].range;
    for (int k = 0; k < r.count; ++k) structure_of[static_cast<std::size_t>(r.offset + k)] = static_cast<int>(i);
  }
  const auto block = [&](std::size_t i) -> const Eigen::LDLT<Matrix>* {
    if (blocks[i].rows() == 0 && model.structures[i].range.count > 0) {
      blocks[i].compute(model.block(model.M, model.structures[i].id));
      definite[i] = blocks[i].info() == Eigen::Success && blocks[i].isPositive() && blocks[i].vectorD().minCoeff() > 0.0;
    }
    return definite[i] ? &blocks[i] : nullptr;
  };
  for (const auto& rows : prepared.pairRows()) {
    const double k = rows.spec->normal_law->piecewise().maxAbsSlope();
    double mobility = 0.0;  // 1 / m_eff = b_N^T M^-1 b_N [1/t]
    bool ok = k > 0.0;
    std::vector<int> touched;
    for (SparseVector::InnerIterator it(rows.bN); it; ++it) {
      const int st = structure_of[static_cast<std::size_t>(it.index())];
      if (std::find(touched.begin(), touched.end(), st) == touched.end()) touched.push_back(st);
    }
    for (const int st : touched) {
      const auto* ldlt = st >= 0 ? block(static_cast<std::size_t>(st)) : nullptr;
      if (!ldlt) {
        ok = false;
        break;
      }
      const DofRange r = model.structures[static_cast<std::size_t>(st)].range;
      Vector b = Vector::Zero(r.count);
      for (SparseVector::InnerIterator it(rows.bN); it; ++it)
        if (it.index() >= r.offset && it.index() < r.offset + r.count) b(it.index() - r.offset) = it.value();
      mobility += b.dot(ldlt->solve(b));
    }
    if (!ok || !std::isfinite(mobility) || !(mobility > 0.0)) continue;
    const double m_eff = 1.0 / mobility;
    s.contact.push_back({rows.name, m_eff, k, kTwoPi * std::sqrt(m_eff / k)});
  }
  return s;
}

std::vector<std::string> stepSizeWarnings(const StepSizeScales& scales, const AnalysisSpec& analysis, bool coupled) {
  const double dt = analysis.transient.dt;
  const std::string& integrator = analysis.integrator;
  std::vector<std::string> warnings;
  const std::string advice = "or run with --tolerance TOL (step doubling) for an error estimate";
  if (coupled && !scales.contact.empty()) {
    const ContactPeriod* worst = nullptr;
    int coarse = 0;
    for (const auto& c : scales.contact) {
      if (dt > c.period / kStepsPerPeriod) ++coarse;
      if (!worst || c.period < worst->period) worst = &c;
    }
    if (coarse > 0)
      warnings.push_back(fmt::format(
          "dt = {} is coarse for the contacts: {} of {} pairs have a contact period 2 pi sqrt(m_eff/k) shorter than "
          "{:g} dt, the shortest pair '{}' {} (m_eff {:.4g} t, k {:.4g} kN/m); their peak forces may be far off: use "
          "dt <= {}, {}",
          milliseconds(dt), coarse, scales.contact.size(), kStepsPerPeriod, worst->pair, milliseconds(worst->period),
          worst->m_eff, worst->k, milliseconds(worst->period / kStepsPerPeriod), advice));
  }
  const ShortestMode* worst = nullptr;
  for (const auto& m : scales.modes)
    if (!worst || m.period < worst->period) worst = &m;
  if (worst && dt > worst->period / kStepsPerPeriod) {
    std::string accuracy;
    try {
      const auto a = integrators::analyzeAccuracy(integrator, dt / worst->period, analysis.integrator_options);
      accuracy = a.oscillatory ? fmt::format(" ({} at dt/T = {:.3g}: period elongation {:.3g} %, amplitude decay "
                                             "{:.3g} % per cycle)",
                                             integrator, dt / worst->period, 100.0 * a.period_elongation,
                                             100.0 * a.amplitude_decay)
                               : fmt::format(" ({} at dt/T = {:.3g}: that mode is not resolved at all)", integrator,
                                             dt / worst->period);
    } catch (const std::exception&) {
      accuracy.clear();  // an integrator the accuracy analysis does not know: no figures
    }
    warnings.push_back(fmt::format("dt = {} is coarse for the shortest mode: structure '{}' has T_min = {} < {:g} dt{}; "
                                   "use dt <= {}, {}",
                                   milliseconds(dt), worst->structure, milliseconds(worst->period), kStepsPerPeriod,
                                   accuracy, milliseconds(worst->period / kStepsPerPeriod), advice));
  }
  return warnings;
}

}  // namespace abut::scene
