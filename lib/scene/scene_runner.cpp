#include "lib/scene/scene_runner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "contact/lcp_solver_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/core/errors.hpp"
#include "lib/ground/ground_motion_tabulated_acceleration.hpp"
#include "lib/ground/record_scaling.hpp"
#include "lib/ground/response_spectrum.hpp"
#include "lib/model/base_reactions.hpp"
#include "lib/scene/step_size_check.hpp"

namespace abut::inline scene {

namespace {

// Translation rows (3 x n: ux, uy, uz) of an attachment point, sparse.
SparseRowMatrix translationRows(const ReducedModel& model, const Domain& domain, const AttachPoint& p,
                                const Vec3& normal, const std::vector<Vec3>& tangents, const std::string& field) {
  const int n = model.size();
  std::vector<Triplet> t;
  const auto copy = [&t](int to, const SparseRowMatrix& from, int row) {
    for (SparseRowMatrix::InnerIterator it(from, row); it; ++it) t.emplace_back(to, static_cast<int>(it.col()), it.value());
  };
  SparseRowMatrix rows(3, n);
  if (p.node) {
    const SparseRowMatrix nr = model.nodeRowsSparse(*p.node);
    const int ndof = domain.node(*p.node).ndof;
    for (Dof d : {Dof::kUx, Dof::kUy, Dof::kUz}) {
      const int i = dofIndex(ndof, d);
      if (i >= 0) copy(static_cast<int>(d), nr, i);
    }
    rows.setFromTriplets(t.begin(), t.end());
    return rows;
  }
  if (!p.slab) throw InputError("<api>", field, "(none)", "a node or a slab point");
  auto horizontal = [](const Vec3& v) { return std::abs(v.z()) <= 1e-12 * v.norm(); };
  bool ok = horizontal(normal);
  for (const auto& tg : tangents) ok = ok && horizontal(tg);
  if (!ok)
    throw InputError("<api>", field, "slab point",
                     "horizontal normal and tangents at a rigid-slab point (the slab carries ux, uy, rz only)");
  const SparseRowMatrix sr = model.slabPointRowsSparse(*p.slab, p.point);
  copy(0, sr, 0);
  copy(1, sr, 1);
  rows.setFromTriplets(t.begin(), t.end());
  return rows;
}

// The row w^T D (n) of a 3 x n difference of translation rows, sparse (exact
// zeros dropped), summed over the components in the order x, y, z.
SparseVector directionRow(const SparseRowMatrix& D, const Vec3& w) {
  std::vector<std::pair<int, double>> e;
  for (int k = 0; k < 3; ++k)
    if (w[k] != 0.0)
      for (SparseRowMatrix::InnerIterator it(D, k); it; ++it) e.emplace_back(static_cast<int>(it.col()), w[k] * it.value());
  std::stable_sort(e.begin(), e.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  SparseVector row(D.cols());
  row.reserve(static_cast<Eigen::Index>(e.size()));
  for (std::size_t i = 0; i < e.size();) {
    double v = 0.0;
    const int c = e[i].first;
    for (; i < e.size() && e[i].first == c; ++i) v += e[i].second;
    if (v != 0.0) row.insertBack(c) = v;
  }
  return row;
}

// The storey shear rows of a structure's storey (x and y, 1 x n each): minus the end
// forces, at their lower node, of the elements whose span crosses the height z_cut
// (the storey's mid-height), as the base shear takes minus the support reactions.
void SetStoreyShearRows(const Domain& domain, const ReducedModel& model, const std::vector<ElementId>& elements,
                        double z_cut, SparseVector& shear_x, SparseVector& shear_y) {
  for (const ElementId e : elements) {
    const auto& nodes = domain.element(e).nodes();
    std::size_t lower = 0;
    double z_min = 1e300, z_max = -1e300;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const double z = domain.node(nodes[k]).coordinates.z();
      if (z < z_min) z_min = z, lower = k;
      z_max = std::max(z_max, z);
    }
    if (!(z_min < z_cut && z_cut < z_max)) continue;
    const SparseRowMatrix f = elementEndForceRows(domain, model, e);
    const int nd = domain.element(e).dofsPerNode();
    const auto at = [&](Dof d) {
      const int i = dofIndex(nd, d);
      return i >= 0 ? SparseVector(f.row(static_cast<Eigen::Index>(lower) * nd + i).transpose()) : SparseVector(f.cols());
    };
    shear_x -= at(Dof::kUx);
    shear_y -= at(Dof::kUy);
  }
}

// Counts contact episodes, contact time and the impulse of each pair's normal force
// (trapezoidal over the committed steps, sub-steps included), and notes when its
// law first broke, from the committed steps.
class PairTracker final : public Recorder {
 public:
  explicit PairTracker(std::vector<int> columns)
      : columns_(std::move(columns)),
        in_(columns_.size(), false),
        impacts_(columns_.size(), 0),
        time_(columns_.size(), 0.0),
        impulse_(columns_.size(), 0.0),
        last_force_(columns_.size(), 0.0),
        fracture_time_(columns_.size(), std::nan("")) {}
  void Record(const StepSample& s) override {
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      const double force = s.r && s.r->size() > columns_[j] ? std::max(0.0, (*s.r)(columns_[j])) : 0.0;
      const bool c = force > 0.0;
      if (in_[j]) time_[j] += s.t - last_t_;
      if (c && !in_[j]) ++impacts_[j];
      impulse_[j] += 0.5 * (last_force_[j] + force) * (s.t - last_t_);
      in_[j] = c;
      last_force_[j] = force;
      if (s.contact_status && j < s.contact_status->size() && std::isnan(fracture_time_[j]) &&
          (*s.contact_status)[j].normal == contact::NormalState::kBroken)
        fracture_time_[j] = s.t;
    }
    last_t_ = s.t;
  }
  int impacts(std::size_t j) const { return impacts_[j]; }
  double contactTime(std::size_t j) const { return time_[j]; }
  double impulse(std::size_t j) const { return impulse_[j]; }
  double fractureTime(std::size_t j) const { return fracture_time_[j]; }

 private:
  std::vector<int> columns_;
  std::vector<bool> in_;
  std::vector<int> impacts_;
  std::vector<double> time_, impulse_, last_force_, fracture_time_;
  double last_t_ = 0.0;
};

}  // namespace

std::string pairColumnName(const std::string& quantity, const std::string& pair) { return quantity + " " + pair; }

const StructureResult& SceneResult::structure(const std::string& name) const {
  for (const auto& s : structures)
    if (s.name == name) return s;
  throw InputError("<api>", "structure", name, "the name of a structure of the scene");
}

PreparedScene::PreparedScene(const Scene& scene) : scene_(scene) {
  AssemblyOptions assembly = scene.assembly;
  assembly.include_geometric = scene.pdelta;
  model_ = assemble(scene.domain, assembly);
  SetDamping(model_, scene.damping);
  for (const auto& [name, damping] : scene.structure_damping)
    SetDamping(model_, scene.domain.findStructure(name), damping);
  K_eff_ = model_.effectiveStiffness();
  const int n = model_.size();
  for (std::size_t i = 0; i < scene.interfaces.size(); ++i) {
    const auto& iface = scene.interfaces[i];
    for (std::size_t j = 0; j < iface.pairs.size(); ++j) {
      const auto& p = iface.pairs[j];
      const std::string field = fmt::format("interfaces[{}].pairs[{}]", i, j);
      if (std::abs(p.normal.norm() - 1.0) > 1e-9)
        throw InputError("<api>", field + ".normal", fmt::format("{}", p.normal.norm()), "a unit vector");
      const SparseRowMatrix ra = translationRows(model_, scene.domain, p.a, p.normal, p.tangents, field + ".a");
      const SparseRowMatrix rb = translationRows(model_, scene.domain, p.b, p.normal, p.tangents, field + ".b");
      const SparseRowMatrix D = ra - rb;
      PairRows rows{p.name.empty() ? fmt::format("{}/{}", iface.name, j + 1) : p.name, directionRow(D, p.normal),
                    SparseMatrix(n, static_cast<int>(p.tangents.size())), &p};
      std::vector<Triplet> bt;
      for (std::size_t k = 0; k < p.tangents.size(); ++k) {
        if (std::abs(p.tangents[k].dot(p.normal)) > 1e-9 || std::abs(p.tangents[k].norm() - 1.0) > 1e-9)
          throw InputError("<api>", fmt::format("{}.tangents[{}]", field, k), "not unit / not normal to n",
                           "unit tangents orthogonal to the normal");
        const SparseVector t = directionRow(D, p.tangents[k]);
        for (SparseVector::InnerIterator it(t); it; ++it)
          bt.emplace_back(static_cast<int>(it.index()), static_cast<int>(k), it.value());
      }
      rows.bT.setFromTriplets(bt.begin(), bt.end());
      rows_.push_back(std::move(rows));
    }
  }
  // B in the Interface's column order: [bN_1, bT_1, bN_2, bT_2, ...], from the
  // rows' nonzeros directly.
  int nc = 0;
  std::vector<Triplet> tb;
  for (const auto& r : rows_) {
    for (SparseVector::InnerIterator it(r.bN); it; ++it) tb.emplace_back(static_cast<int>(it.index()), nc, it.value());
    for (int k = 0; k < r.bT.cols(); ++k)
      for (SparseMatrix::InnerIterator it(r.bT, k); it; ++it) tb.emplace_back(it.row(), nc + 1 + k, it.value());
    nc += 1 + static_cast<int>(r.bT.cols());
  }
  B_.resize(n, nc);
  B_.setFromTriplets(tb.begin(), tb.end());
  base_rows_ = baseReactionRows(scene.domain, model_);
  // Roof: the master of the structure's highest slab, else its highest node (the
  // last one at that height); one pass over the slabs and one over the nodes.
  const std::size_t ns = model_.structures.size();
  std::vector<std::optional<NodeId>> top(ns);
  std::vector<double> top_z(ns, -1e300);
  std::vector<bool> on_slab(ns, false);
  for (int k = 0; k < scene.domain.numSlabs(); ++k) {
    const auto s = static_cast<std::size_t>(scene.domain.slabStructure(SlabId(k)).value);
    const auto& slab = scene.domain.slab(SlabId(k));
    if (slab.masterPoint().z() > top_z[s]) top_z[s] = slab.masterPoint().z(), top[s] = slab.masterNode(), on_slab[s] = true;
  }
  for (int k = 0; k < scene.domain.numNodes(); ++k) {
    const auto& node = scene.domain.node(NodeId(k));
    const auto s = static_cast<std::size_t>(node.structure.value);
    if (!on_slab[s] && node.coordinates.z() >= top_z[s]) top_z[s] = node.coordinates.z(), top[s] = NodeId(k);
  }
  for (std::size_t s = 0; s < ns; ++s) {
    std::vector<Triplet> t;
    if (top[s]) {
      const SparseRowMatrix nr = model_.nodeRowsSparse(*top[s]);
      const int ndof = scene.domain.node(*top[s]).ndof;
      int r = 0;
      for (Dof d : {Dof::kUx, Dof::kUy, Dof::kRz}) {
        const int i = dofIndex(ndof, d);
        if (i >= 0)
          for (SparseRowMatrix::InnerIterator it(nr, i); it; ++it) t.emplace_back(r, static_cast<int>(it.col()), it.value());
        ++r;
      }
    }
    SparseRowMatrix roof(3, n);
    roof.setFromTriplets(t.begin(), t.end());
    roof_rows_.push_back(std::move(roof));
  }
  // Storeys: each structure's slabs by height, the base its lowest node.
  std::vector<double> base_z(ns, 1e300);
  for (int k = 0; k < scene.domain.numNodes(); ++k) {
    const auto& node = scene.domain.node(NodeId(k));
    const auto s = static_cast<std::size_t>(node.structure.value);
    base_z[s] = std::min(base_z[s], node.coordinates.z());
  }
  std::vector<std::vector<std::pair<double, NodeId>>> levels(ns);
  for (int k = 0; k < scene.domain.numSlabs(); ++k) {
    const auto& slab = scene.domain.slab(SlabId(k));
    levels[static_cast<std::size_t>(scene.domain.slabStructure(SlabId(k)).value)].emplace_back(slab.masterPoint().z(),
                                                                                             slab.masterNode());
  }
  std::vector<std::vector<ElementId>> elements_of(ns);
  for (int e = 0; e < scene.domain.numElements(); ++e)
    elements_of[static_cast<std::size_t>(scene.domain.elementStructure(ElementId(e)).value)].push_back(ElementId(e));
  std::vector<std::vector<StoreyRows>> storey_rows(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    std::sort(levels[s].begin(), levels[s].end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    SparseVector below_x(n), below_y(n);
    double below_z = base_z[s];
    for (const auto& [z, master] : levels[s]) {
      const SparseRowMatrix rows = model_.nodeRowsSparse(master);
      const int ndof = scene.domain.node(master).ndof;
      const auto row = [&](Dof d) {
        const int i = dofIndex(ndof, d);
        return i >= 0 ? SparseVector(rows.row(i).transpose()) : SparseVector(n);
      };
      const int level = static_cast<int>(storey_rows[s].size()) + 1;
      StoreyRows st{z, z - below_z, {}, {}, row(Dof::kUx), row(Dof::kUy), SparseVector(n), SparseVector(n), {}};
      SetStoreyShearRows(scene.domain, model_, elements_of[s], 0.5 * (below_z + z), st.shear_x, st.shear_y);
      int q = 0;
      for (const char* quantity : {"drift_x", "drift_y", "acc_x", "acc_y", "shear_x", "shear_y"})
        st.names[q++] = fmt::format("{}.storey{}.{}", model_.structures[s].name, level, quantity);
      if (!(st.height > 0.0))
        throw InputError("<api>", fmt::format("structure '{}'", model_.structures[s].name), fmt::format("{}", z),
                         "slabs at distinct heights above the structure's base (storey peaks)");
      st.drift_x = (st.ux - below_x) / st.height;
      st.drift_y = (st.uy - below_y) / st.height;
      below_x = st.ux, below_y = st.uy, below_z = z;
      storey_rows[s].push_back(std::move(st));
    }
  }
  storey_rows_ = std::make_shared<const std::vector<std::vector<StoreyRows>>>(std::move(storey_rows));
  for (const auto& rs : model_.structures) periods_.push_back(ModalAnalysis(model_, rs.id).periods);
  step_scales_ = std::make_shared<const StepSizeScales>(stepSizeScalesOf(*this, periods_));
  ResolveGround();
}

PreparedScene::PreparedScene(const PreparedScene& same_structures, const Scene& scene)
    : scene_(scene),
      model_(same_structures.model_),
      K_eff_(same_structures.K_eff_),
      rows_(same_structures.rows_),
      B_(same_structures.B_),
      base_rows_(same_structures.base_rows_),
      roof_rows_(same_structures.roof_rows_),
      storey_rows_(same_structures.storey_rows_),
      periods_(same_structures.periods_) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < scene.interfaces.size(); ++i) {
    const auto& iface = scene.interfaces[i];
    for (std::size_t j = 0; j < iface.pairs.size(); ++j, ++k) {
      const PairSpec& p = iface.pairs[j];
      ABUT_ASSERT(k < rows_.size(), "PreparedScene: the scene has more pairs than the prepared one");
      const PairSpec& q = *rows_[k].spec;
      const auto same_point = [](const AttachPoint& x, const AttachPoint& y) {
        return x.node == y.node && x.slab == y.slab && x.point == y.point;
      };
      ABUT_ASSERT(same_point(p.a, q.a) && same_point(p.b, q.b) && p.normal == q.normal && p.tangents == q.tangents,
                  "PreparedScene: the scene's interface geometry differs from the prepared one");
      rows_[k].name = p.name.empty() ? fmt::format("{}/{}", iface.name, j + 1) : p.name;
      rows_[k].spec = &p;
    }
  }
  ABUT_ASSERT(k == rows_.size(), "PreparedScene: the scene has fewer pairs than the prepared one");
  step_scales_ = std::make_shared<const StepSizeScales>(stepSizeScalesOf(*this, periods_));
  ResolveGround();
}

void PreparedScene::ResolveGround() {
  ground_ = scene_.ground;
  for (std::size_t k = 0; k < ground_.size(); ++k) {
    GroundExcitation& g = ground_[k];
    if (!g.deferred_target) continue;
    IntensityTarget target = *g.deferred_target;
    const std::string field = fmt::format("ground_motions[{}].scale_to.period", k);
    std::size_t s = 0;
    while (s < model_.structures.size() && model_.structures[s].name != target.structure) ++s;
    if (s == model_.structures.size())
      throw InputError("<api>", field + ".structure", target.structure, "the name of a structure of the scene");
    if (target.mode > periods_[s].size())
      throw InputError("<api>", field + ".mode", fmt::format("{}", target.mode),
                       fmt::format("a mode of structure '{}', which has {}", target.structure, periods_[s].size()));
    target.period = periods_[s](target.mode - 1);
    const auto* record = dynamic_cast<const TabulatedAcceleration*>(g.motion.get());
    ABUT_ASSERT(record != nullptr, "PreparedScene: a deferred scaling target on a motion that is not a record");
    const double intensity = intensityOf(*record, target);
    if (!(intensity > 0.0) || !std::isfinite(target.value / intensity))
      throw InputError("<api>", fmt::format("ground_motions[{}].scale_to", k), fmt::format("{:g}", intensity),
                       fmt::format("a record whose Sa at T = {:g} s (mode {} of '{}') is > 0", target.period,
                                   target.mode, target.structure));
    ScaledRecord scaled = scaledToTarget(*record, target);
    g.motion = scaled.motion;
    g.scaling = std::make_shared<const RecordScaling>(scaled.scaling);
    g.deferred_target = nullptr;
  }
}

std::vector<std::string> PreparedScene::stepSizeWarningsFor(const AnalysisSpec& analysis, bool coupled) const {
  return stepSizeWarnings(*step_scales_, analysis, coupled && !rows_.empty());
}

SceneResult PreparedScene::Run(bool coupled, Recorder* extra) const {
  const int n = model_.size();
  const auto& spec = scene_.analysis;
  SceneResult result;
  result.scene = scene_.name;
  result.integrator = spec.integrator;
  result.dt = spec.transient.dt;
  result.coupled = coupled && !rows_.empty();
  result.warnings = stepSizeWarningsFor(spec, result.coupled);
  for (const auto& g : ground_) {
    GroundMotionResult& m = result.ground_motions.emplace_back();
    m.name = g.motion->name();
    m.file = g.file;
    m.direction = g.direction;
    if (const auto* record = dynamic_cast<const TabulatedAcceleration*>(g.motion.get()))
      m.pga = peakGroundAcceleration(*record);
    m.scaling = g.scaling;
  }

  // Interface: fresh law instances for every run (their states evolve).
  // One contact interface holds the pairs of every interface spec; its name is
  // theirs (messages name the pairs themselves).
  std::string iface_name;
  for (const auto& spec_i : scene_.interfaces) iface_name += (iface_name.empty() ? "" : "+") + spec_i.name;
  contact::Interface iface(iface_name.empty() ? "interfaces" : iface_name, n);
  for (const auto& r : rows_) {
    auto normal = r.spec->normal_law->clone();
    if (r.bT.cols() > 0) {
      if (!r.spec->tangential_law)
        throw InputError("<api>", r.name + ".tangential_law", "(none)", "a tangential law for a pair with tangents");
      iface.AddPair(r.name, r.bN, r.bT, r.spec->gap, std::move(normal), r.spec->tangential_law->clone());
    } else {
      iface.AddPair(r.name, r.bN, r.spec->gap, std::move(normal));
    }
  }
  const auto solver = contact::makeLcpSolver(spec.lcp_solver, spec.lcp_solver_options, "analysis.lcp_solver");
  std::unique_ptr<ContactCoupling> coupling;
  static const SparseMatrix no_columns;
  SparseMatrix B0(n, 0);
  if (result.coupled) coupling = std::make_unique<ContactCoupling>(iface, *solver, spec.contact);

  std::vector<DofBlock> blocks;
  for (const auto& s : model_.structures) blocks.push_back({s.range.offset, s.range.count, s.name});
  std::vector<GroundInput> ground;
  for (const auto& g : ground_) {
    Vector influence = Vector::Zero(n);
    if (g.direction.x() != 0.0) influence += g.direction.x() * model_.influenceVector(Dof::kUx);
    if (g.direction.y() != 0.0) influence += g.direction.y() * model_.influenceVector(Dof::kUy);
    if (g.direction.z() != 0.0) influence += g.direction.z() * model_.influenceVector(Dof::kUz);
    ground.push_back({[m = g.motion](double t) { return m->acceleration(t); }, influence});
  }

  // Quantities: roof displacements, base forces, pair forces and penetrations.
  std::vector<ResponseQuantity> q;
  for (std::size_t k = 0; k < ground.size(); ++k)
    q.push_back(ResponseQuantity::groundAcceleration(ground.size() == 1 ? "ag" : fmt::format("ag{}", k + 1),
                                                     static_cast<int>(k)));
  const char* roof_names[] = {"Ux", "Uy", "Rz"};
  const char* roof_units[] = {"m", "m", "rad"};
  const char* base_names[] = {"Hx", "Hy", "Mz"};
  const char* base_units[] = {"kN", "kN", "kNm"};
  for (std::size_t s = 0; s < model_.structures.size(); ++s)
    for (int i = 0; i < 3; ++i)
      q.push_back(ResponseQuantity::linear(roof_names[i] + model_.structures[s].name, roof_units[i],
                                           SparseVector(roof_rows_[s].row(i).transpose())));
  for (std::size_t s = 0; s < model_.structures.size(); ++s)
    for (int i = 0; i < 3; ++i)
      q.push_back(ResponseQuantity::linear(base_names[i] + model_.structures[s].name, base_units[i],
                                           SparseVector(base_rows_[s].row(i).transpose())));
  std::vector<int> normal_columns;
  for (int j = 0; j < iface.numPairs(); ++j) normal_columns.push_back(iface.column(PairId(j)));
  if (result.coupled) {
    const auto column = [&](const char* quantity, int j) { return pairColumnName(quantity, rows_[j].name); };
    for (int j = 0; j < iface.numPairs(); ++j)
      q.push_back(ResponseQuantity::interfaceForce(column("N", j), normal_columns[j]));
    for (int j = 0; j < iface.numPairs(); ++j) {
      if (iface.pair(PairId(j)).numTangents() > 0)
        q.push_back(ResponseQuantity::interfaceForce(column("T", j), normal_columns[j] + 1));
      else
        q.push_back({column("T", j), "kN", [](const StepSample&) { return 0.0; }});
    }
    for (int j = 0; j < iface.numPairs(); ++j)
      q.push_back(ResponseQuantity::interfaceKinematics(column("pen", j), normal_columns[j],
                                                        iface.pair(PairId(j)).gap()));
  }
  // The envelopes' quantities: q and, for the storey peaks, the storeys' (the
  // history keeps q's columns; q is copied only when there is a history).
  std::vector<ResponseQuantity> all;
  if (scene_.output.record_history) {
    result.history = std::make_unique<HistoryRecorder>(q, scene_.output.history_interval);
    all = q;
  } else {
    all = std::move(q);
  }
  if (scene_.output.storey_peaks) {
    Vector ground_x(ground_.size()), ground_y(ground_.size());
    for (std::size_t k = 0; k < ground_.size(); ++k)
      ground_x(static_cast<Eigen::Index>(k)) = ground_[k].direction.x(),
      ground_y(static_cast<Eigen::Index>(k)) = ground_[k].direction.y();
    const auto absolute = [](SparseVector row, Vector ground) {
      return [row = std::move(row), ground = std::move(ground)](const StepSample& s) {
        if (s.a == nullptr) return 0.0;
        return row.dot(*s.a) + (s.ground_acceleration != nullptr ? ground.dot(*s.ground_acceleration) : 0.0);
      };
    };
    for (const auto& structure : *storey_rows_)
      for (const auto& st : structure) {
        all.push_back(ResponseQuantity::linear(st.names[0], "-", st.drift_x));
        all.push_back(ResponseQuantity::linear(st.names[1], "-", st.drift_y));
        all.push_back({st.names[2], "m/s^2", absolute(st.ux, ground_x)});
        all.push_back({st.names[3], "m/s^2", absolute(st.uy, ground_y)});
        all.push_back(ResponseQuantity::linear(st.names[4], "kN", st.shear_x));
        all.push_back(ResponseQuantity::linear(st.names[5], "kN", st.shear_y));
      }
  }
  EnvelopeRecorder envelopes(std::move(all), scene_.output.peaks);
  PairTracker tracker(normal_columns);
  RecorderList recorders;
  recorders.Add(&envelopes);
  if (result.coupled) recorders.Add(&tracker);
  if (result.history) recorders.Add(result.history.get());
  if (extra != nullptr) recorders.Add(extra);

  auto integrator = integrators::makeIntegrator(spec.integrator, spec.integrator_options);
  const integrators::SecondOrderSystem system{&model_.M, &model_.C, &K_eff_};
  TransientAnalysis analysis(system, blocks, std::move(ground), result.coupled ? B_ : B0, coupling.get(),
                             *integrator, spec.transient);
  const auto start = std::chrono::steady_clock::now();
  result.stats = analysis.Run(recorders);
  result.cpu_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (std::size_t s = 0; s < model_.structures.size(); ++s) {
    const auto& rs = model_.structures[s];
    StructureResult sr;
    sr.name = rs.name;
    sr.Hx = envelopes["Hx" + rs.name];
    sr.Hy = envelopes["Hy" + rs.name];
    sr.Mz = envelopes["Mz" + rs.name];
    sr.Ux = envelopes["Ux" + rs.name];
    sr.Uy = envelopes["Uy" + rs.name];
    sr.Rz = envelopes["Rz" + rs.name];
    sr.centre = rs.centre;
    sr.mass = rs.total_mass;
    sr.periods = periods_[s];
    if (scene_.output.storey_peaks)
      for (std::size_t k = 0; k < (*storey_rows_)[s].size(); ++k) {
        const StoreyRows& rows = (*storey_rows_)[s][k];
        sr.storeys.push_back({static_cast<int>(k) + 1, rows.z, rows.height, envelopes[rows.names[0]],
                              envelopes[rows.names[1]], envelopes[rows.names[2]], envelopes[rows.names[3]],
                              envelopes[rows.names[4]], envelopes[rows.names[5]]});
      }
    result.structures.push_back(std::move(sr));
  }
  if (result.coupled)
    for (int j = 0; j < iface.numPairs(); ++j) {
      PairResult pr;
      pr.name = iface.pair(PairId(j)).name();
      pr.gap = iface.pair(PairId(j)).gap();
      pr.N = envelopes[pairColumnName("N", pr.name)];
      pr.T = envelopes[pairColumnName("T", pr.name)];
      pr.penetration = envelopes[pairColumnName("pen", pr.name)];
      pr.impacts = tracker.impacts(j);
      pr.contact_time = tracker.contactTime(j);
      pr.impulse = tracker.impulse(j);
      pr.fracture_time = tracker.fractureTime(j);
      result.pairs.push_back(std::move(pr));
    }
  // The displacements are checked every step (divergence_limit), but a quantity
  // derived from them can still overflow (a base torque about a point 1e300 m
  // away): a non-finite peak is a numerical failure, never a result.
  for (const Envelope& e : envelopes.envelopes())
    if (!std::isfinite(e.peak) || !std::isfinite(e.max) || !std::isfinite(e.min))
      throw NumericalError(fmt::format("scene '{}': the peak of {} is not finite ({}, reached at t = {:g} s); the "
                                       "model's numbers overflow (check masses, stiffnesses and coordinates)",
                                       scene_.name, e.name, e.peak, e.time));
  return result;
}

}  // namespace abut::scene
