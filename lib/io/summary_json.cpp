#include "lib/io/summary_json.hpp"

#include <cmath>

#include "lib/ground/record_scaling.hpp"

namespace abut::inline io {

using nlohmann::json;

namespace {
json Number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
}  // namespace

json envelopeJson(const Envelope& e) {
  return {{"peak", Number(e.peak)}, {"time", Number(e.time)}, {"max", Number(e.max)}, {"min", Number(e.min)}};
}

json groundMotionJson(const GroundMotionResult& g) {
  json j = {{"name", g.name},
            {"direction", {Number(g.direction.x()), Number(g.direction.y()), Number(g.direction.z())}},
            {"pga", g.pga ? Number(*g.pga) : json(nullptr)}};
  if (!g.file.empty()) j["file"] = g.file;
  if (g.scaling) {
    const RecordScaling& s = *g.scaling;
    json target = {{"measure", measureName(s.target.measure)}, {"value", Number(s.target.value)}};
    if (s.target.measure == IntensityTarget::Measure::kSa) {
      target["period"] = Number(s.target.period);
      target["damping"] = Number(s.target.damping);
      if (!s.target.structure.empty()) {
        target["structure"] = s.target.structure;
        target["mode"] = s.target.mode;
      }
    }
    j["scaling"] = {{"target", target},
                    {"factor", Number(s.factor)},
                    {"unscaled", Number(s.unscaled)},
                    {"achieved", Number(s.achieved)}};
  }
  return j;
}

json summaryJson(const SceneResult& r) {
  json structures = json::object();
  for (const auto& s : r.structures) {
    json periods = json::array();
    for (int i = 0; i < s.periods.size(); ++i) periods.push_back(Number(s.periods(i)));
    structures[s.name] = {{"Hx", envelopeJson(s.Hx)},
                          {"Hy", envelopeJson(s.Hy)},
                          {"Mz", envelopeJson(s.Mz)},
                          {"Ux", envelopeJson(s.Ux)},
                          {"Uy", envelopeJson(s.Uy)},
                          {"Rz", envelopeJson(s.Rz)},
                          {"periods", periods},
                          {"centre", {Number(s.centre.x()), Number(s.centre.y()), Number(s.centre.z())}},
                          {"mass", Number(s.mass)}};
    if (!s.storeys.empty()) {
      json storeys = json::array();
      for (const auto& st : s.storeys)
        storeys.push_back({{"level", st.level},
                           {"z", Number(st.z)},
                           {"height", Number(st.height)},
                           {"drift_x", envelopeJson(st.drift_x)},
                           {"drift_y", envelopeJson(st.drift_y)},
                           {"acc_x", envelopeJson(st.acc_x)},
                           {"acc_y", envelopeJson(st.acc_y)},
                           {"shear_x", envelopeJson(st.shear_x)},
                           {"shear_y", envelopeJson(st.shear_y)}});
      structures[s.name]["storeys"] = storeys;
    }
  }
  json pairs = json::object();
  for (const auto& p : r.pairs)
    pairs[p.name] = {{"gap", Number(p.gap)},
                     {"N", envelopeJson(p.N)},
                     {"T", envelopeJson(p.T)},
                     {"penetration", envelopeJson(p.penetration)},
                     {"impacts", p.impacts},
                     {"contact_time", Number(p.contact_time)},
                     {"impulse", Number(p.impulse)},
                     {"fracture_time", Number(p.fracture_time)}};
  const TransientStatistics& st = r.stats;
  json rescued = json::object();
  for (int k = 0; k < contact::LcpRescueCounts::kMethods; ++k)
    rescued[contact::LcpRescueCounts::name(k)] = st.lcp_rescues.by_method[static_cast<std::size_t>(k)];
  json ground = json::array();
  for (const auto& g : r.ground_motions) ground.push_back(groundMotionJson(g));
  json statistics = {{"steps", st.steps},
                     {"substeps", st.substeps},
                     {"trial_steps", st.trial_steps},
                     {"lcp_solves", st.lcp_solves},
                     {"lcp_iterations", st.lcp_iterations},
                     {"lcp_fallback", {{"rescued_by", rescued}, {"rescued", st.lcp_rescues.total()},
                                       {"step_splits", st.lcp_step_splits}}},
                     {"factorizations", st.factorizations}};
  if (st.adaptive)
    statistics["adaptive"] = {{"steps_taken", st.steps + st.substeps},
                              {"rejected_steps", st.rejected_steps},
                              {"steps_over_tolerance", st.steps_over_tolerance},
                              {"smallest_dt", Number(st.smallest_step)},
                              {"largest_dt", Number(st.largest_step)}};
  return {{"scene", r.scene},
          {"integrator", r.integrator},
          {"dt", Number(r.dt)},
          {"coupled", r.coupled},
          {"units", {{"force", "kN"}, {"length", "m"}, {"time", "s"}, {"moment", "kNm"}, {"rotation", "rad"}}},
          {"structures", structures},
          {"pairs", pairs},
          {"ground_motions", ground},
          {"statistics", statistics},
          {"cpu_seconds", Number(r.cpu_seconds)},
          {"warnings", r.warnings}};
}

}  // namespace abut::io
