#include "lib/studies/gap_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "lib/core/errors.hpp"
#include "lib/model/modal_analysis.hpp"

namespace abut::inline studies {

namespace {

constexpr const char* kApi = "<api>";

// The structure an attachment point moves with.
StructureId structureOf(const Domain& d, const AttachPoint& p) {
  if (p.node) return d.node(*p.node).structure;
  ABUT_ASSERT(p.slab.has_value(), "an attachment point is a node or a slab point");
  return d.slabStructure(*p.slab);
}

// Records, for every pair, each side's displacement along the normal at its own
// attachment point, u_a(t) = n . u_a(t) and u_b(t) = n . u_b(t), at every committed
// step: bN = n . (rows_a - rows_b) and the two points are on different structures,
// so bN's block on A's DOFs is n . rows_a and its block on B's DOFs is -n . rows_b.
// Any floor, any point: no roof history is needed.
class PairSideRecorder final : public Recorder {
 public:
  void Add(SparseVector a, SparseVector b) {
    a_.push_back(std::move(a)), b_.push_back(std::move(b));
    peak_a_.push_back(0.0), peak_b_.push_back(0.0), approach_.push_back(-1e300), time_.push_back(0.0);
  }
  void Record(const StepSample& s) override {
    for (std::size_t j = 0; j < a_.size(); ++j) {
      const double ua = a_[j].dot(*s.u), ub = b_[j].dot(*s.u);
      peak_a_[j] = std::max(peak_a_[j], std::abs(ua));
      peak_b_[j] = std::max(peak_b_[j], std::abs(ub));
      if (ua - ub > approach_[j]) approach_[j] = ua - ub, time_[j] = s.t;
    }
  }
  double peakA(std::size_t j) const { return peak_a_[j]; }
  double peakB(std::size_t j) const { return peak_b_[j]; }
  double approach(std::size_t j) const { return approach_[j]; }
  double time(std::size_t j) const { return time_[j]; }

 private:
  std::vector<SparseVector> a_, b_;
  std::vector<double> peak_a_, peak_b_, approach_, time_;
};

// The entries of a sparse row inside a DOF range, times `sign`.
SparseVector restricted(const SparseVector& row, DofRange range, double sign) {
  SparseVector r(row.size());
  for (SparseVector::InnerIterator it(row); it; ++it)
    if (it.index() >= range.offset && it.index() < range.offset + range.count) r.insertBack(it.index()) = sign * it.value();
  return r;
}

// Damping ratio of mode i (ascending omega) of a structure: its own damping if
// the scene gives it one, else the scene's.
double modeDamping(const Scene& scene, const std::string& structure, int mode, double omega) {
  const auto own = scene.structure_damping.find(structure);
  const DampingModel& damping = own != scene.structure_damping.end() ? own->second : scene.damping;
  if (const auto* m = std::get_if<ModalDamping>(&damping)) {
    if (m->ratios.size() == 1) return m->ratios[0];
    return m->ratios.at(static_cast<std::size_t>(mode));
  }
  return std::get<RayleighDamping>(damping).ratioAt(omega);
}

struct DominantMode {
  double period, zeta;
};

// The mode of structure s alone with the largest effective mass along the
// horizontal direction n.
DominantMode dominantMode(const Scene& scene, const ReducedModel& model, StructureId s, const Vec3& n) {
  const ModalResult modes = ModalAnalysis(model, s);
  int best = 0;
  double best_mass = -1.0;
  for (int i = 0; i < modes.participation.rows(); ++i) {
    const double gamma = n.x() * modes.participation(i, 0) + n.y() * modes.participation(i, 1);
    if (gamma * gamma > best_mass) best_mass = gamma * gamma, best = i;
  }
  return {modes.periods(best), modeDamping(scene, model.structure(s).name, best, modes.omega(best))};
}

// Restores the gaps and output settings of a scene on scope exit.
class SceneGuard {
 public:
  explicit SceneGuard(Scene& scene) : scene_(scene), output_(scene.output) {
    for (const auto& i : scene.interfaces)
      for (const auto& p : i.pairs) gaps_.push_back(p.gap);
  }
  ~SceneGuard() {
    std::size_t k = 0;
    for (auto& i : scene_.interfaces)
      for (auto& p : i.pairs) p.gap = gaps_[k++];
    scene_.output = output_;
  }
  SceneGuard(const SceneGuard&) = delete;
  SceneGuard& operator=(const SceneGuard&) = delete;

 private:
  Scene& scene_;
  OutputSpec output_;
  std::vector<double> gaps_;
};

}  // namespace

BasePeaks basePeaksOf(const StructureResult& s) { return {s.name, s.Hx.peak, s.Hy.peak, s.Mz.peak}; }

std::vector<BasePeaks> basePeaksOf(const SceneResult& r) {
  std::vector<BasePeaks> v;
  for (const auto& s : r.structures) v.push_back(basePeaksOf(s));
  return v;
}

std::optional<double> influenceCoefficient(double coupled, double uncoupled, double scale) {
  if (!(std::abs(uncoupled) > kZeroPeakRelative * std::abs(scale))) return std::nullopt;
  return (coupled - uncoupled) / uncoupled;
}

BaseInfluence influenceCoefficients(const BasePeaks& c, const BasePeaks& u) {
  const double scale = std::max(std::abs(u.Hx), std::abs(u.Hy));  // [kN]; x 1 m for Mz
  return {c.structure, influenceCoefficient(c.Hx, u.Hx, scale), influenceCoefficient(c.Hy, u.Hy, scale),
          influenceCoefficient(c.Mz, u.Mz, scale)};
}

bool GapSweepPoint::contact() const {
  return std::any_of(impacts.begin(), impacts.end(), [](int i) { return i > 0; });
}

std::vector<PairSeparation> UncoupledSeparation(const PreparedScene& prepared, SceneResult* uncoupled) {
  const Scene& scene = prepared.scene();
  const ReducedModel& model = prepared.model();
  PairSideRecorder sides;
  std::vector<std::pair<StructureId, StructureId>> structures;
  for (const auto& rows : prepared.pairRows()) {
    const PairSpec& spec = *rows.spec;
    const StructureId sa = structureOf(scene.domain, spec.a), sb = structureOf(scene.domain, spec.b);
    if (sa == sb)
      throw InputError(kApi, "pairs/" + rows.name, "both points on one structure",
                       "a pair joining two different structures");
    sides.Add(restricted(rows.bN, model.structure(sa).range, 1.0), restricted(rows.bN, model.structure(sb).range, -1.0));
    structures.emplace_back(sa, sb);
  }
  SceneResult run = prepared.Run(false, &sides);
  std::vector<PairSeparation> out;
  for (std::size_t j = 0; j < structures.size(); ++j) {
    const auto& rows = prepared.pairRows()[j];
    const auto [sa, sb] = structures[j];
    PairSeparation p;
    p.pair = rows.name;
    p.structure_a = model.structure(sa).name;
    p.structure_b = model.structure(sb).name;
    p.u_a = sides.peakA(j), p.u_b = sides.peakB(j);
    p.max_approach = sides.approach(j), p.time = sides.time(j);
    const DominantMode ma = dominantMode(scene, model, sa, rows.spec->normal);
    const DominantMode mb = dominantMode(scene, model, sb, rows.spec->normal);
    p.T_a = ma.period, p.zeta_a = ma.zeta, p.T_b = mb.period, p.zeta_b = mb.zeta;
    p.rules = requiredSeparation({p.u_a, p.u_b, p.T_a, p.T_b, p.zeta_a, p.zeta_b});
    out.push_back(p);
  }
  if (uncoupled) *uncoupled = std::move(run);
  return out;
}

GapSweepResult RunGapSweep(Scene& scene, const std::vector<double>& gaps) {
  std::size_t npairs = 0;
  for (const auto& i : scene.interfaces) npairs += i.pairs.size();
  if (npairs == 0) throw InputError(kApi, "interfaces", "(no pairs)", "a scene with at least one interface pair");
  if (gaps.empty()) throw InputError(kApi, "gaps", "(none)", "at least one gap");
  SceneGuard guard(scene);
  const PreparedScene prepared(scene);

  GapSweepResult result;
  scene.output.record_history = false;  // the pair sides are recorded at every step on their own
  SceneResult u;
  result.separation = UncoupledSeparation(prepared, &u);
  result.uncoupled = basePeaksOf(u);
  for (const auto& p : result.separation) {
    result.exact = std::max(result.exact, p.exact());
    result.abs = std::max(result.abs, p.rules.abs);
    result.srss = std::max(result.srss, p.rules.srss);
    result.ddc = std::max(result.ddc, p.rules.ddc);
  }

  for (double g : gaps) {
    for (auto& i : scene.interfaces)
      for (auto& p : i.pairs) p.gap = g;
    const SceneResult c = prepared.Run(true);
    if (result.points.empty()) result.warnings = c.warnings;  // the same dt for every gap
    GapSweepPoint point;
    point.gap = g;
    point.peaks = basePeaksOf(c);
    for (std::size_t s = 0; s < point.peaks.size(); ++s)
      point.influence.push_back(influenceCoefficients(point.peaks[s], result.uncoupled[s]));
    for (const auto& pr : c.pairs) {
      point.impacts.push_back(pr.impacts);
      point.peak_normal.push_back(pr.N.peak);
      point.contact_time.push_back(pr.contact_time);
    }
    result.points.push_back(std::move(point));
  }
  // Scan from the largest gap down while there is no contact.
  std::vector<std::size_t> order(result.points.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return result.points[a].gap > result.points[b].gap; });
  for (std::size_t k : order) {
    if (result.points[k].contact()) break;
    result.smallest_gap_without_contact = result.points[k].gap;
  }
  return result;
}

std::vector<double> parseGapRange(const std::string& text, const std::string& source, const std::string& field) {
  const std::string expected = "FROM:TO:STEP in metres, e.g. 0:0.03:0.001 (FROM <= TO, STEP > 0)";
  double v[3];
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t colon = text.find(':', start);
    if ((k < 2) != (colon != std::string::npos)) throw InputError(source, field, text, expected);
    const std::string item = text.substr(start, k < 2 ? colon - start : std::string::npos);
    std::size_t used = 0;
    try {
      v[k] = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(v[k])) throw InputError(source, field, text, expected);
    start = colon + 1;
  }
  const double from = v[0], to = v[1], step = v[2];
  if (!(step > 0.0) || to < from) throw InputError(source, field, text, expected);
  const double n = std::floor((to - from) / step + 1e-9);
  if (n >= 10000.0) throw InputError(source, field, text, "at most 10000 gaps");
  std::vector<double> gaps;
  for (int k = 0; k <= static_cast<int>(n); ++k) gaps.push_back(from + k * step);
  return gaps;
}

}  // namespace abut::studies
