#include "lib/studies/gap_sweep.hpp"

#include <Eigen/QR>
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

// The roof rows (Ux, Uy, Rz; 3 x n) as PreparedScene records them: the master of
// the structure's highest slab, else its highest node.
Matrix roofRows(const ReducedModel& model, const Domain& domain, StructureId s) {
  std::optional<NodeId> top;
  double z = -1e300;
  for (int k = 0; k < domain.numSlabs(); ++k)
    if (domain.slabStructure(SlabId(k)) == s && domain.slab(SlabId(k)).masterPoint().z() > z) {
      z = domain.slab(SlabId(k)).masterPoint().z();
      top = domain.slab(SlabId(k)).masterNode();
    }
  if (!top)
    for (int k = 0; k < domain.numNodes(); ++k) {
      const auto& node = domain.node(NodeId(k));
      if (node.structure == s && node.coordinates.z() >= z) z = node.coordinates.z(), top = NodeId(k);
    }
  Matrix roof = Matrix::Zero(3, model.size());
  if (!top) return roof;
  const Matrix nr = model.nodeRows(*top);
  const int ndof = domain.node(*top).ndof;
  int r = 0;
  for (Dof d : {Dof::kUx, Dof::kUy, Dof::kRz}) {
    const int i = DofIndex(ndof, d);
    if (i >= 0) roof.row(r) = nr.row(i);
    ++r;
  }
  return roof;
}

// Coefficients c with row = c . (Ux, Uy, Rz) of the roof, when the row (restricted
// to the structure's DOFs) lies in the span of the roof rows.
std::optional<Vec3> roofCombination(const Matrix& roof, const Vector& row, DofRange range) {
  const Matrix R = roof.middleCols(range.offset, range.count).transpose();  // count x 3
  const Vector b = row.segment(range.offset, range.count);
  const Vector c = R.colPivHouseholderQr().solve(b);
  // A consistent system is solved to round-off; a point off the roof leaves a
  // residual of the order of |b|.
  if ((R * c - b).norm() > 1e-9 * std::max(1.0, b.norm())) return std::nullopt;
  return Vec3(c(0), c(1), c(2));
}

// Damping ratio of mode i (ascending omega) of a structure.
double modeDamping(const DampingModel& damping, int mode, double omega) {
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
  return {modes.periods(best), modeDamping(scene.damping, best, modes.omega(best))};
}

std::vector<double> combine(const std::vector<double>& ux, const std::vector<double>& uy,
                            const std::vector<double>& rz, const Vec3& c, double sign) {
  std::vector<double> r(ux.size());
  for (std::size_t k = 0; k < ux.size(); ++k) r[k] = sign * (c.x() * ux[k] + c.y() * uy[k] + c.z() * rz[k]);
  return r;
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

BasePeaks BasePeaksOf(const StructureResult& s) { return {s.name, s.Hx.peak, s.Hy.peak, s.Mz.peak}; }

std::vector<BasePeaks> BasePeaksOf(const SceneResult& r) {
  std::vector<BasePeaks> v;
  for (const auto& s : r.structures) v.push_back(BasePeaksOf(s));
  return v;
}

std::optional<double> InfluenceCoefficient(double coupled, double uncoupled, double scale) {
  if (!(std::abs(uncoupled) > kZeroPeakRelative * std::abs(scale))) return std::nullopt;
  return (coupled - uncoupled) / uncoupled;
}

BaseInfluence InfluenceCoefficients(const BasePeaks& c, const BasePeaks& u) {
  const double scale = std::max(std::abs(u.Hx), std::abs(u.Hy));  // [kN]; x 1 m for Mz
  return {c.structure, InfluenceCoefficient(c.Hx, u.Hx, scale), InfluenceCoefficient(c.Hy, u.Hy, scale),
          InfluenceCoefficient(c.Mz, u.Mz, scale)};
}

bool GapSweepPoint::contact() const {
  return std::any_of(impacts.begin(), impacts.end(), [](int i) { return i > 0; });
}

std::vector<PairSeparation> UncoupledSeparation(const PreparedScene& prepared, const SceneResult& uncoupled) {
  if (!uncoupled.history)
    throw InputError(kApi, "uncoupled.history", "(none)", "an uncoupled run with a recorded history");
  const Scene& scene = prepared.scene();
  const ReducedModel& model = prepared.model();
  const auto& h = *uncoupled.history;
  std::vector<PairSeparation> out;
  for (const auto& rows : prepared.pairRows()) {
    const PairSpec& spec = *rows.spec;
    const std::string field = "pairs/" + rows.name;
    const StructureId sa = structureOf(scene.domain, spec.a), sb = structureOf(scene.domain, spec.b);
    if (sa == sb)
      throw InputError(kApi, field, "both points on one structure", "a pair joining two different structures");
    const ReducedStructure& A = model.structure(sa);
    const ReducedStructure& B = model.structure(sb);
    // bN = n.(rows_a - rows_b): its A block is n.u_a, its B block -n.u_b.
    const auto ca = roofCombination(roofRows(model, scene.domain, sa), Vector(rows.bN), A.range);
    const auto cb = roofCombination(roofRows(model, scene.domain, sb), Vector(rows.bN), B.range);
    if (!ca || !cb)
      throw InputError(kApi, field, "a point that does not move with its structure's roof",
                       "attachment points on the roof (slab point or roof node) for the separation study");
    const auto ua = combine(h.column("Ux" + A.name), h.column("Uy" + A.name), h.column("Rz" + A.name), *ca, 1.0);
    const auto ub = combine(h.column("Ux" + B.name), h.column("Uy" + B.name), h.column("Rz" + B.name), *cb, -1.0);
    PairSeparation p;
    p.pair = rows.name;
    p.structure_a = A.name;
    p.structure_b = B.name;
    p.max_approach = -1e300;
    for (std::size_t k = 0; k < ua.size(); ++k) {
      p.u_a = std::max(p.u_a, std::abs(ua[k]));
      p.u_b = std::max(p.u_b, std::abs(ub[k]));
      if (ua[k] - ub[k] > p.max_approach) p.max_approach = ua[k] - ub[k], p.time = h.times()[k];
    }
    const DominantMode ma = dominantMode(scene, model, sa, spec.normal);
    const DominantMode mb = dominantMode(scene, model, sb, spec.normal);
    p.T_a = ma.period, p.zeta_a = ma.zeta, p.T_b = mb.period, p.zeta_b = mb.zeta;
    p.rules = RequiredSeparation({p.u_a, p.u_b, p.T_a, p.T_b, p.zeta_a, p.zeta_b});
    out.push_back(p);
  }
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
  scene.output.record_history = true;
  scene.output.history_interval = 0.0;  // every step: the exact peak of the approach
  const SceneResult u = prepared.Run(false);
  result.uncoupled = BasePeaksOf(u);
  result.separation = UncoupledSeparation(prepared, u);
  for (const auto& p : result.separation) {
    result.exact = std::max(result.exact, p.exact());
    result.abs = std::max(result.abs, p.rules.abs);
    result.srss = std::max(result.srss, p.rules.srss);
    result.ddc = std::max(result.ddc, p.rules.ddc);
  }

  scene.output.record_history = false;
  for (double g : gaps) {
    for (auto& i : scene.interfaces)
      for (auto& p : i.pairs) p.gap = g;
    const SceneResult c = prepared.Run(true);
    GapSweepPoint point;
    point.gap = g;
    point.peaks = BasePeaksOf(c);
    for (std::size_t s = 0; s < point.peaks.size(); ++s)
      point.influence.push_back(InfluenceCoefficients(point.peaks[s], result.uncoupled[s]));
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

std::vector<double> ParseGapRange(const std::string& text, const std::string& source, const std::string& field) {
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
