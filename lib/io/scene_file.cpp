// Scene files: the top level, interfaces, ground motions, analysis and output
// (docs/scene-format.md). The model part (structures) is lib/io/scene_file_model.cpp.
#include "lib/io/scene_file.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <fmt/format.h>

#include "contact/lcp_solver_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "lib/ground/ground_motion_tabulated_acceleration.hpp"
#include "lib/ground/record_scaling.hpp"
#include "lib/io/ground_motion_io.hpp"
#include "lib/io/json_parameters.hpp"
#include "lib/io/law_spec.hpp"
#include "lib/io/scene_file_model.hpp"
#include "lib/scene/run_size.hpp"

namespace abut::inline io {

using nlohmann::json;
using scene_file::ModelNames;

namespace {

const json kEmptyArray = json::array();

// ------------------------------------------------------------------ units

void ReadUnits(ObjectReader& root) {
  ObjectReader u = root.object("units");
  const std::pair<const char*, const char*> fixed[] = {{"force", "kN"}, {"length", "m"}, {"time", "s"}, {"mass", "t"}};
  for (const auto& [key, unit] : fixed) {
    const std::string expected =
        fmt::format("\"{}\" (abut works in kN, m, s and t = kN s^2/m only; convert the data)", unit);
    const json& j = u.required(key, expected);
    u.Check(j.is_string() && j.get<std::string>() == unit, key, expected);
  }
  u.Finish();
}

// ------------------------------------------------------------------ interfaces

AttachPoint ReadAttachPoint(ObjectReader& r, const ModelNames& names) {
  if (r.has("node") == r.has("slab"))
    FailAt(r.source(), r.pointer(), r.value(), "{\"node\": id} or {\"slab\": id, \"point\": [x, y, z]}");
  AttachPoint p;
  if (r.has("node")) {
    p = AttachPoint::atNode(scene_file::nodeAt(r.required("node", "a node id"), names, r.source(), r.pointer("node")));
  } else {
    const json& s = r.required("slab", "a slab id");
    const std::string id = stringAt(s, r.source(), r.pointer("slab"));
    const auto it = names.slabs.find(id);
    if (it == names.slabs.end()) r.Fail("slab", "the id of a slab defined in \"structures\"");
    p = AttachPoint::onSlab(it->second, r.point("point"));
  }
  r.Finish();
  return p;
}

bool isUnit(const Vec3& v) { return std::abs(v.norm() - 1.0) <= 1e-9; }

PairSpec ReadPair(ObjectReader& r, const ModelNames& names) {
  PairSpec p;
  p.name = r.string("name", "");
  {
    ObjectReader a = r.object("a");
    p.a = ReadAttachPoint(a, names);
    ObjectReader b = r.object("b");
    p.b = ReadAttachPoint(b, names);
  }
  p.normal = r.vec3("normal");
  r.Check(isUnit(p.normal), "normal", "a unit vector (|n| = 1 within 1e-9), from a towards b");
  const json& tangents = r.array("tangents", kEmptyArray);
  if (tangents.size() > 2) r.Fail("tangents", "at most 2 tangent vectors");
  for (std::size_t k = 0; k < tangents.size(); ++k) {
    const std::string ptr = childPointer(r.pointer("tangents"), k);
    const Vec3 t = vec3At(tangents[k], r.source(), ptr);
    if (!isUnit(t) || std::abs(t.dot(p.normal)) > 1e-9)
      FailAt(r.source(), ptr, tangents[k], "a unit vector orthogonal to the normal (within 1e-9)");
    if (k == 1 && std::abs(t.dot(p.tangents[0])) > 1e-9)
      FailAt(r.source(), ptr, tangents[k], "a unit vector orthogonal to the first tangent");
    p.tangents.push_back(t);
  }
  p.gap = r.number("gap");
  const json& normal_law = r.required("normal_law", "a normal law {\"type\": name, parameters...}");
  p.normal_law = createLawFromSpec(materials::NormalLawRegistry::instance(), normal_law, r.source(),
                                                                         r.pointer("normal_law") + "/");
  if (!p.tangents.empty()) {
    const json& law = r.required("tangential_law", "a tangential law {\"type\": name, ...} (the pair has tangents)");
    p.tangential_law = createLawFromSpec(materials::TangentialLawRegistry::instance(), law, r.source(),
                                                                                   r.pointer("tangential_law") + "/");
    if (p.tangential_law->numTangents() != static_cast<int>(p.tangents.size()))
      r.Fail("tangential_law", fmt::format("a law for {} tangent(s), as many as \"tangents\" (coulomb: \"tangents\": {})",
                                           p.tangents.size(), p.tangents.size()));
    if (p.normal_law->allowsTension() && p.tangential_law->coefficient() > 0.0)
      r.Fail("tangential_law", "no friction (f = 0) with a normal law allowing tension (\"tension\": true): a pulling "
                               "normal force has no Coulomb cone");
  } else if (r.has("tangential_law")) {
    r.Fail("tangential_law", "no tangential law: the pair has no \"tangents\" (frictionless)");
  }
  r.Finish();
  return p;
}

// Pair names share the id space of the model's names (docs/scene-format.md); they
// are claimed beside `names`, not in a copy of them (a study parses thousands of
// scenes on one model).
void ReadInterfaces(ObjectReader& root, const ModelNames& names, Scene& scene) {
  std::map<std::string, std::string> pair_names;  // name -> the pointer that defined it
  const json& interfaces = root.array("interfaces", kEmptyArray);
  for (std::size_t i = 0; i < interfaces.size(); ++i) {
    ObjectReader r(interfaces[i], root.source(), childPointer(root.pointer("interfaces"), i));
    InterfaceSpec spec;
    spec.name = r.string("name", fmt::format("interface{}", i + 1));
    const json& pairs = r.array("pairs");
    if (pairs.empty()) r.Fail("pairs", "at least one pair");
    for (std::size_t j = 0; j < pairs.size(); ++j) {
      ObjectReader pr(pairs[j], root.source(), childPointer(r.pointer("pairs"), j));
      PairSpec p = ReadPair(pr, names);
      // The runner's default name for an unnamed pair.
      const std::string name = p.name.empty() ? fmt::format("{}/{}", spec.name, j + 1) : p.name;
      const std::string pointer = childPointer(pr.pointer(), "name");
      if (const auto model_id = names.ids.find(name); model_id != names.ids.end())
        scene_file::FailIdTaken(name, root.source(), pointer, model_id->second);
      if (const auto [it, added] = pair_names.emplace(name, pointer); !added)
        scene_file::FailIdTaken(name, root.source(), pointer, it->second);
      spec.pairs.push_back(std::move(p));
    }
    r.Finish();
    scene.interfaces.push_back(std::move(spec));
  }
}

// ------------------------------------------------------------------ ground motions

Vec3 ReadDirection(ObjectReader& r) {
  const json& d = r.required("direction", "\"x\", \"y\", \"xy\" or a vector [dx, dy, dz]");
  if (d.is_string()) {
    const std::string s = d.get<std::string>();
    if (s == "x") return Vec3::UnitX();
    if (s == "y") return Vec3::UnitY();
    if (s == "xy") return Vec3(1.0, 1.0, 0.0);
  } else if (d.is_array()) {
    const Vec3 v = r.vec3("direction");
    if (v.norm() > 0.0) return v;
  }
  r.Fail("direction", "\"x\", \"y\", \"xy\" or a non-zero vector [dx, dy, dz] (not normalised)");
}

std::filesystem::path ResolveFile(ObjectReader& r, const std::filesystem::path& folder) {
  const std::string name = r.string("file");
  std::filesystem::path p(name);
  if (p.is_relative()) p = folder / p;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    r.Fail("file", fmt::format("an existing record file (relative names resolve against the scene's folder; "
                               "looked for {})",
                               p.lexically_normal().string()));
  return p;
}

void ReadFileOptions(ObjectReader& r, AccelerationFileOptions& o, const std::string& default_name) {
  o.g = r.number("g", o.g);
  r.Check(o.g > 0.0, "g", "the acceleration of gravity per g > 0 [m/s^2]");
  o.scale = r.number("scale", o.scale);
  o.leading_zero = r.boolean("leading_zero", o.leading_zero);
  o.name = r.string("name", default_name);
}

// "scale_to": {"pga": A} or {"sa": A, "period": T | {"structure": S, "mode": k},
// "damping": zeta} [m/s^2, s]: the target the record is scaled to (lib/ground/record_scaling.hpp).
IntensityTarget ReadScaleTo(ObjectReader& r, const ModelNames& names) {
  if (r.has("scale")) r.Fail("scale", "either \"scale\" or \"scale_to\", not both");
  ObjectReader t = r.object("scale_to");
  if (t.has("pga") == t.has("sa"))
    FailAt(t.source(), t.pointer(), t.value(),
           "{\"pga\": A} or {\"sa\": A, \"period\": T, \"damping\": zeta}: a target in m/s^2");
  IntensityTarget target;
  if (t.has("pga")) {
    target.measure = IntensityTarget::Measure::kPga;
    target.value = t.number("pga");
    t.Check(target.value > 0.0, "pga", "a target peak ground acceleration > 0 [m/s^2]");
  } else {
    target.measure = IntensityTarget::Measure::kSa;
    target.value = t.number("sa");
    t.Check(target.value > 0.0, "sa", "a target pseudo-acceleration Sa(T, zeta) > 0 [m/s^2]");
    const json& period = t.required("period", "the period T > 0 [s] of the target Sa, or {\"structure\": S, \"mode\": k}");
    if (period.is_object()) {
      ObjectReader p = t.object("period");
      target.structure = p.string("structure");
      p.Check(names.structures.count(target.structure) > 0, "structure", "the name of a structure of the scene");
      target.mode = p.integer("mode", 1);
      p.Check(target.mode >= 1, "mode", "a mode number >= 1 (1: the structure's fundamental period)");
      p.Finish("\"structure\" and \"mode\"");
    } else {
      target.period = t.number("period");
      t.Check(target.period > 0.0, "period", "the period T > 0 [s] of the target Sa, or {\"structure\": S, \"mode\": k}");
    }
    target.damping = t.number("damping", target.damping);
    t.Check(target.damping >= 0.0 && target.damping < 1.0, "damping", "a damping ratio in [0, 1) (default 0.05)");
  }
  t.Finish("\"pga\", or \"sa\" with \"period\" and \"damping\"");
  return target;
}

GroundExcitation ReadGroundMotion(ObjectReader& r, const ModelNames& names, const std::filesystem::path& folder,
                                  RecordCache* records) {
  const std::string type = r.choice("type", {"decaying_sine", "at2", "plain", "table"});
  std::shared_ptr<const GroundMotion> motion;
  std::shared_ptr<TabulatedAcceleration> record;  // a recorded (tabulated) motion
  std::string file;
  if (type == "decaying_sine") {
    if (r.has("scale_to")) r.Fail("scale_to", "a recorded motion (at2, plain, table) to scale; not decaying_sine");
    AnalyticDecayingSine::Options o;
    o.u0 = r.number("u0", o.u0);
    o.decay = r.number("decay", o.decay);
    r.Check(o.decay >= 0.0, "decay", "a decay rate >= 0 [1/s]");
    o.omega = r.number("omega", o.omega);
    r.Check(o.omega > 0.0, "omega", "a circular frequency > 0 [rad/s]");
    o.duration = r.number("duration", o.duration);
    r.Check(o.duration > 0.0, "duration", "a nominal duration > 0 [s]");
    o.name = r.string("name", o.name);
    motion = std::make_shared<AnalyticDecayingSine>(o);
  } else if (type == "at2" || type == "plain") {
    const std::filesystem::path path = ResolveFile(r, folder);
    const std::string file_field = r.pointer("file");
    const json& file_value = r.value().at("file");
    file = path.lexically_normal().string();
    if (type == "at2") {
      AccelerationFileOptions o;
      ReadFileOptions(r, o, path.filename().string());
      record = GuardInput(r.source(), file_field, file_value, [&] { return ReadAt2(path.string(), o, records); });
    } else {
      PlainFileOptions o;
      o.in_g = r.boolean("in_g", false);
      if (r.has("dt")) {
        o.dt = r.number("dt");
        r.Check(*o.dt >= kMinSampleStep && *o.dt <= kMaxSampleStep, "dt",
                fmt::format("the sampling step in [{:g}, {:g}] s of a one-column file", kMinSampleStep,
                            kMaxSampleStep));
      }
      ReadFileOptions(r, o, path.filename().string());
      record = GuardInput(r.source(), file_field, file_value, [&] { return ReadPlainMotion(path.string(), o); });
    }
  } else {  // table
    TabulatedAcceleration::Options o;
    if (r.has("scale") && r.has("scale_to")) r.Fail("scale", "either \"scale\" or \"scale_to\", not both");
    o.scale = r.number("scale", 1.0);
    o.leading_zero = r.boolean("leading_zero", false);
    o.name = r.string("name", "table");
    const std::vector<double> values = r.numbers("values");
    r.Check(!values.empty(), "values", "at least one acceleration sample [m/s^2 before scaling]");
    if (r.has("dt") == r.has("times")) r.Fail("dt", "either \"dt\" (equally spaced samples) or \"times\"");
    if (r.has("dt")) {
      const double dt = r.number("dt");
      r.Check(dt >= kMinSampleStep && dt <= kMaxSampleStep, "dt",
              fmt::format("a sampling step in [{:g}, {:g}] s", kMinSampleStep, kMaxSampleStep));
      record = GuardInput(r.source(), r.pointer("values"), r.value().at("values"),
                          [&] { return std::make_shared<TabulatedAcceleration>(dt, values, o); });
    } else {
      const std::vector<double> times = r.numbers("times", static_cast<int>(values.size()));
      for (std::size_t i = 0; i < times.size(); ++i)
        if (times[i] < 0.0 || times[i] > kMaxRecordTime || (i > 0 && !(times[i] >= times[i - 1] + kMinSampleStep)))
          FailAt(r.source(), childPointer(r.pointer("times"), i), r.value().at("times")[i],
                 fmt::format("a time in [0, {:g}] s at least {:g} s after the previous one", kMaxRecordTime,
                             kMinSampleStep));
      record = GuardInput(r.source(), r.pointer("times"), r.value().at("times"),
                          [&] { return std::make_shared<TabulatedAcceleration>(times, values, o); });
    }
  }
  std::shared_ptr<const RecordScaling> scaling;
  std::shared_ptr<const IntensityTarget> deferred;
  if (record && r.has("scale_to")) {
    const IntensityTarget target = ReadScaleTo(r, names);
    if (!target.structure.empty()) {
      deferred = std::make_shared<const IntensityTarget>(target);  // scaled once the period is known
    } else {
      const double intensity = intensityOf(*record, target);
      if (!(intensity > 0.0) || !std::isfinite(target.value / intensity))
        r.Fail("scale_to", fmt::format("a record whose {} is > 0 (this one's is {:g} m/s^2: it cannot be scaled)",
                                       measureName(target.measure), intensity));
      const ScaledRecord scaled = scaledToTarget(*record, target);
      record = scaled.motion;
      scaling = std::make_shared<const RecordScaling>(scaled.scaling);
    }
  }
  if (record) motion = record;
  const Vec3 direction = ReadDirection(r);
  r.Finish();
  GroundExcitation excitation = makeExcitation(motion, direction);
  excitation.file = file;
  excitation.scaling = std::move(scaling);
  excitation.deferred_target = std::move(deferred);
  return excitation;
}

// ------------------------------------------------------------------ analysis, output

// A factory's options: kept as a ParameterSet and checked now by creating the
// product once, so that a bad option is reported when the file is read.
template <class Make>
ParameterSet ReadFactoryOptions(ObjectReader& a, const std::string& key, Make make) {
  const json& options = a.required(key, "an object of options");
  ParameterSet set = toParameterSet(options, a.source(), a.pointer(key) + "/");
  (void)make(set);
  return set;
}

void ReadContactOptions(ObjectReader& r, contact::ContactProblem::Options& o) {
  o.screen_pairs = r.boolean("screen_pairs", o.screen_pairs);
  o.check_p_matrix = r.boolean("check_p_matrix", o.check_p_matrix);
  o.continue_on_non_p = r.boolean("continue_on_non_p", o.continue_on_non_p);
  o.p_exact_max = r.integer("p_exact_max", o.p_exact_max);
  r.Check(o.p_exact_max >= 0 && o.p_exact_max <= 20, "p_exact_max", "an integer in [0, 20]");
  o.status_tolerance = r.number("status_tolerance", o.status_tolerance);
  r.Check(o.status_tolerance >= 0.0, "status_tolerance", "a slip tolerance >= 0 [m]");
  o.warm_start = r.boolean("warm_start", o.warm_start);
  o.reuse_active_set = r.boolean("reuse_active_set", o.reuse_active_set);
  o.fallback.enabled = r.boolean("lcp_fallback", o.fallback.enabled);
  o.fallback.enumeration_max_order = r.integer("enumeration_max_order", o.fallback.enumeration_max_order);
  r.Check(o.fallback.enumeration_max_order >= 0 && o.fallback.enumeration_max_order <= 20, "enumeration_max_order",
          "an integer in [0, 20]");
  r.Finish();
}

void ReadAnalysis(ObjectReader& a, AnalysisSpec& spec) {
  spec.integrator = a.choice("integrator", integrators::integratorNames(), spec.integrator);
  if (a.has("integrator_options"))
    spec.integrator_options = ReadFactoryOptions(
        a, "integrator_options", [&](const ParameterSet& o) { return integrators::makeIntegrator(spec.integrator, o); });
  TransientOptions& t = spec.transient;
  const std::string control = a.choice("step_control", {"accept", "locate", "adaptive"}, "accept");
  t.step_control = control == "accept" ? StepControl::kAccept
                   : control == "locate" ? StepControl::kLocate
                                         : StepControl::kAdaptive;
  // adaptive: "dt_max" names the largest step (the ladder's top), "dt" is taken as it when dt_max is absent.
  const char* dt_key = t.step_control == StepControl::kAdaptive && a.has("dt_max") ? "dt_max" : "dt";
  t.dt = a.number(dt_key);
  a.Check(t.dt > 0.0, dt_key, "a time step > 0 [s]");
  t.duration = a.number("duration");
  a.Check(t.duration > 0.0, "duration", "a duration > 0 [s]");
  a.Check(t.dt <= t.duration, dt_key, "a time step no longer than the duration");
  if (t.step_control == StepControl::kAdaptive) {
    t.tolerance = a.number("tolerance", t.tolerance);
    a.Check(t.tolerance > 0.0 && t.tolerance < 1.0, "tolerance", "a relative accuracy in (0, 1)");
    t.dt_min = a.number("dt_min", t.dt / 1024.0);
    a.Check(t.dt_min > 0.0 && t.dt_min <= t.dt, "dt_min", "a smallest step in (0, dt_max] [s]");
    t.safety = a.number("safety", t.safety);
    a.Check(t.safety > 0.0 && t.safety <= 1.0, "safety", "a step-size safety factor in (0, 1]");
    t.displacement_floor = a.number("displacement_floor", t.displacement_floor);
    a.Check(t.displacement_floor > 0.0, "displacement_floor", "a displacement scale > 0 [m]");
    t.velocity_floor = a.number("velocity_floor", t.velocity_floor);
    a.Check(t.velocity_floor > 0.0, "velocity_floor", "a velocity scale > 0 [m/s]");
  }
  if (t.step_control == StepControl::kAdaptive)
    a.Check(integrators::makeIntegrator(spec.integrator, spec.integrator_options)->estimatesLocalError(), "step_control",
            fmt::format("\"accept\" or \"locate\" with integrator \"{}\": adaptive steps need a local error "
                        "estimate (houbolt, newmark with beta != 1/6, generalized-alpha)",
                        spec.integrator));
  t.event_tolerance = a.number("event_tolerance", t.event_tolerance);
  a.Check(t.event_tolerance > 0.0, "event_tolerance", "an event-time tolerance > 0 [s]");
  t.event_dead_band = a.number("event_dead_band", t.event_dead_band);
  a.Check(t.event_dead_band >= 0.0, "event_dead_band", "a length >= 0 [m]");
  t.min_substep_fraction = a.number("min_substep_fraction", t.min_substep_fraction);
  a.Check(t.min_substep_fraction >= 0.0 && t.min_substep_fraction < 0.5, "min_substep_fraction",
          "a fraction of dt in [0, 0.5)");
  t.max_events_per_step = a.integer("max_events_per_step", t.max_events_per_step);
  a.Check(t.max_events_per_step >= 1, "max_events_per_step", "an integer >= 1");
  t.max_steps = a.integer("max_steps", static_cast<int>(t.max_steps));
  a.Check(t.max_steps >= 1, "max_steps", "a step limit >= 1 (at most 1e9)");
  t.divergence_limit = a.number("divergence_limit", t.divergence_limit);
  a.Check(t.divergence_limit > 0.0, "divergence_limit", "a displacement limit > 0 [m, rad]");
  t.split_on_lcp_failure = a.boolean("split_on_lcp_failure", t.split_on_lcp_failure);
  t.max_lcp_step_splits = a.integer("max_lcp_step_splits", t.max_lcp_step_splits);
  a.Check(t.max_lcp_step_splits >= 0, "max_lcp_step_splits", "an integer >= 0");
  spec.lcp_solver = a.choice("lcp_solver", contact::lcpSolverNames(), spec.lcp_solver);
  if (a.has("lcp_solver_options"))
    spec.lcp_solver_options = ReadFactoryOptions(
        a, "lcp_solver_options", [&](const ParameterSet& o) { return contact::makeLcpSolver(spec.lcp_solver, o); });
  spec.max_law_segments = a.integer("max_law_segments", spec.max_law_segments);
  a.Check(spec.max_law_segments >= 1, "max_law_segments", "a limit >= 1 on the segments of a normal law");
  if (a.has("contact")) {
    ObjectReader c = a.object("contact");
    ReadContactOptions(c, spec.contact);
  }
  a.Finish();
}

void ReadOutput(ObjectReader& o, OutputSpec& spec) {
  spec.record_history = o.boolean("history", spec.record_history);
  spec.storey_peaks = o.boolean("storeys", spec.storey_peaks);
  const bool sampled = spec.peaks == PeakEstimate::kSampled;
  spec.peaks = o.choice("peaks", {"interpolated", "sampled"}, sampled ? "sampled" : "interpolated") == "sampled"
                   ? PeakEstimate::kSampled
                   : PeakEstimate::kInterpolated;
  spec.history_interval = o.number("history_interval", spec.history_interval);
  o.Check(spec.history_interval >= 0.0, "history_interval", "a sampling interval >= 0 [s] (0 = every step)");
  spec.max_history_values = o.number("max_history_values", spec.max_history_values);
  o.Check(spec.max_history_values >= 1.0, "max_history_values", "a limit >= 1 on history rows x columns");
  o.Finish();
}

// The run's size against its limits, before anything runs (lib/scene/run_size.hpp).
void CheckRunSize(const json& document, const std::string& source, const Scene& scene, int structures) {
  const TransientOptions& t = scene.analysis.transient;
  // The value as written (the default when the field is absent).
  const auto at = [&](const std::string& pointer, double fallback) {
    const json::json_pointer p(pointer);
    return document.contains(p) ? document.at(p) : json(fallback);
  };
  if (!(nominalSteps(t) <= static_cast<double>(t.max_steps))) {
    // Name the field that is out of all proportion: a duration beyond an hour, else dt.
    const std::string field = t.duration > 3600.0 ? "/analysis/duration" : "/analysis/dt";
    FailAt(source, field, at(field, 0.0),
           fmt::format("at most {} steps of dt over the duration (dt = {:g} s, duration = {:g} s give {:.3g}); "
                       "raise the limit with \"max_steps\" in \"analysis\" or abut run --max-steps",
                       t.max_steps, t.dt, t.duration, nominalSteps(t)));
  }
  for (std::size_t i = 0; i < scene.interfaces.size(); ++i)
    for (std::size_t j = 0; j < scene.interfaces[i].pairs.size(); ++j) {
      const int segments = scene.interfaces[i].pairs[j].normal_law->piecewise().numKinks();
      if (segments > scene.analysis.max_law_segments) {
        const std::string field = fmt::format("/interfaces/{}/pairs/{}/normal_law", i, j);
        FailAt(source, field, document.at(json::json_pointer(field)),
               fmt::format("a normal law of at most {} segments (this one has {}: each is an unknown of the "
                           "per-step LCP); raise the limit with \"max_law_segments\" in \"analysis\" or abut run "
                           "--max-law-segments",
                           scene.analysis.max_law_segments, segments));
      }
    }
  const OutputSpec& o = scene.output;
  // adaptive steps have no grid: the rows are the first steps at or after each multiple of the interval.
  if (o.record_history && t.step_control != StepControl::kAdaptive && !evenHistoryInterval(o.history_interval, t.dt))
    FailAt(source, "/output/history_interval", at("/output/history_interval", o.history_interval),
           fmt::format("0, at most dt or a whole multiple of dt = {:g} s (else the rows are unevenly spaced)", t.dt));
  if (!(historyValues(scene, t.dt, structures) <= o.max_history_values))
    FailAt(source, "/output/history_interval", at("/output/history_interval", o.history_interval),
           fmt::format("a history of at most {:g} values (this one has {:g} rows x {:g} columns); sample less "
                       "often, set \"history\": false, or raise \"max_history_values\" in \"output\" or abut run "
                       "--max-history-values",
                       o.max_history_values, historyRows(scene, t.dt), historyColumns(scene, structures)));
}

void ReadAssembly(ObjectReader& r, const ModelNames& names, AssemblyOptions& o) {
  o.condense_massless = r.boolean("condense_massless", o.condense_massless);
  o.check_definiteness = r.boolean("check_definiteness", o.check_definiteness);
  o.compute_critical_load_factor = r.boolean("compute_critical_load_factor", o.compute_critical_load_factor);
  const json& retain = r.array("retain", kEmptyArray);
  for (std::size_t k = 0; k < retain.size(); ++k) {
    ObjectReader d(retain[k], r.source(), childPointer(r.pointer("retain"), k));
    const NodeId node = scene_file::nodeAt(d.required("node", "a node id"), names, d.source(), d.pointer("node"));
    const std::string dof = d.choice("dof", {"ux", "uy", "uz", "rx", "ry", "rz"});
    Dof which = Dof::kUx;
    for (int i = 0; i < 6; ++i)
      if (dofName(dofAt(6, i)) == dof) which = dofAt(6, i);
    o.retain.emplace_back(node, which);
    d.Finish();
  }
  r.Finish();
}

}  // namespace

// ------------------------------------------------------------------ entry points

void ApplySceneOverrides(json& document, const SceneOverrides& overrides, const std::string& source) {
  for (const auto& o : overrides) {
    json::json_pointer ptr;
    try {
      ptr = json::json_pointer(o.pointer);
    } catch (const json::exception&) {
      throw InputError(source, o.pointer, shortDump(o.value), "an override at a valid JSON pointer (\"/a/0/b\")");
    }
    if (ptr.empty()) throw InputError(source, o.pointer, shortDump(o.value), "an override below the document root");
    const json::json_pointer parent = ptr.parent_pointer();
    if (!document.contains(parent))
      throw InputError(source, o.pointer, shortDump(o.value), "an override whose parent exists in the document");
    const json& p = document.at(parent);
    if (p.is_array()) {
      const std::string last = ptr.back();
      const bool index = !last.empty() && last.find_first_not_of("0123456789") == std::string::npos;
      if (!index || std::stoul(last) >= p.size())
        throw InputError(source, o.pointer, shortDump(o.value), "an override of an existing array item");
    } else if (!p.is_object()) {
      throw InputError(source, o.pointer, shortDump(o.value), "an override inside an object or array");
    }
    document[ptr] = o.value;
  }
}

namespace {

// ParseScene, reading the model ("sections", "structures") unless `model` gives its
// names (the domain is then left empty); `names_out` receives the model's names
// as read, before the interfaces claim their pair names.
Scene ParseDocument(const json& document, const std::string& source, const std::filesystem::path& folder,
                    const ModelNames* model, ModelNames* names_out, RecordCache* records) {
  ObjectReader root(document, source, "");
  {
    const std::string expected = fmt::format("\"{}\" (the scene-file format identifier)", kSceneFormat);
    const json& f = root.required("format", expected);
    root.Check(f.is_string() && f.get<std::string>() == kSceneFormat, "format", expected);
  }
  ReadUnits(root);
  Scene scene;
  scene.name = root.string("name", std::filesystem::path(source).stem().string());
  if (const json* d = root.optional("description"))
    if (!d->is_string()) root.Fail("description", "a string (free text)");

  ModelNames read;
  if (model != nullptr) {
    (void)root.optional("sections");  // the caller vouches they equal the model's
    (void)root.optional("structures");
  } else {
    read = scene_file::ReadModel(root, scene);
    if (names_out != nullptr) *names_out = read;
  }
  const ModelNames& names = model != nullptr ? *model : read;
  // The structures' own "damping" (read with the model) overrides the global one.
  if (root.has("damping")) {
    ObjectReader d = root.object("damping");
    scene.damping = scene_file::ReadDamping(d);
  }
  scene.pdelta = root.boolean("pdelta", true);
  if (root.has("assembly")) {
    ObjectReader a = root.object("assembly");
    ReadAssembly(a, names, scene.assembly);
  }
  ReadInterfaces(root, names, scene);
  scene.coupled = root.boolean("coupled", true);

  const json& ground = root.array("ground_motions");
  if (ground.empty()) root.Fail("ground_motions", "at least one ground motion");
  for (std::size_t k = 0; k < ground.size(); ++k) {
    ObjectReader g(ground[k], source, childPointer(root.pointer("ground_motions"), k));
    scene.ground.push_back(ReadGroundMotion(g, names, folder, records));
  }
  {
    ObjectReader a = root.object("analysis");
    ReadAnalysis(a, scene.analysis);
  }
  if (root.has("output")) {
    ObjectReader o = root.object("output");
    ReadOutput(o, scene.output);
  }
  root.Finish();
  CheckRunSize(document, source, scene,
               model != nullptr ? static_cast<int>(model->structures.size()) : scene.domain.numStructures());
  return scene;
}

}  // namespace

Scene ParseScene(const json& document, const std::string& source, const std::filesystem::path& folder) {
  return ParseDocument(document, source, folder, nullptr, nullptr, nullptr);
}

ParsedScene ParseSceneKeepingModel(const json& document, const std::string& source,
                                   const std::filesystem::path& folder, RecordCache* records) {
  auto names = std::make_shared<ModelNames>();
  Scene scene = ParseDocument(document, source, folder, nullptr, names.get(), records);
  return {std::move(scene), std::move(names)};
}

Scene ParseSceneOnModel(const json& document, const std::string& source, const std::filesystem::path& folder,
                        const ModelNames& model, RecordCache* records) {
  return ParseDocument(document, source, folder, &model, nullptr, records);
}

Scene ReadSceneFile(const std::string& path, const SceneOverrides& overrides) {
  json document = LoadJsonFile(path);
  ApplySceneOverrides(document, overrides, path);
  const std::filesystem::path folder = std::filesystem::absolute(std::filesystem::path(path)).parent_path();
  return ParseScene(document, path, folder);
}

}  // namespace abut::io

namespace abut::inline io {

InputError sceneFileError(const InputError& error, const std::string& path) {
  std::string pointer = "/";
  const std::string& field = error.field();
  std::smatch m;
  static const std::regex structure(R"(^structure '(.*)'$)"), item(R"(\[(\d+)\])");
  if (std::regex_match(field, m, structure)) {
    try {  // the document read again: this is the error path only
      const json document = LoadJsonFile(path);
      const json& all = document.at("structures");
      for (std::size_t k = 0; k < all.size(); ++k)
        if (all[k].is_object() && all[k].value("name", std::string()) == m[1].str()) pointer = childPointer("/structures", k);
    } catch (const std::exception&) {
    }
  } else if (field.rfind("interfaces[", 0) == 0 || field.rfind("ground_motions[", 0) == 0 ||
             field.rfind("analysis.", 0) == 0) {
    pointer = "/" + std::regex_replace(field, item, "/$1");
    std::replace(pointer.begin(), pointer.end(), '.', '/');
  }
  // The lower layer's expectation: its message after "; expected " (its source,
  // "<api>", means nothing to the user of a file).
  const std::string what = error.what();
  const auto at = what.find("; expected ");
  const std::string expected = at == std::string::npos ? what : what.substr(at + 11);
  return InputError(path, pointer, error.value(), fmt::format("{} ({})", expected, field));
}

}  // namespace abut::io
