// City block generator (apps/models/city_block.hpp) and the component-wise contact
// solution of large interfaces (lib/analysis/contact_coupling.hpp): the block has the
// stated size, and solving the LCP by connected components gives the same run
// as one ContactProblem over the whole interface. The structure of the per-step
// work is linear in the row: the interface rows are sparse (nnz(B) = the pairs'
// own nonzeros, a constant per pair), the rows' memory is O(nnz), and the
// sparse set-up (PreparedScene) gives the run of a dense reference set-up.
#include "apps/models/city_block.hpp"

#include <gtest/gtest.h>

#include "contact/lcp_solver_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/core/errors.hpp"
#include "lib/recorders/envelope_recorder.hpp"
#include "lib/recorders/response_quantity.hpp"

namespace abut::models {
namespace city_block_test {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

TEST(CityBlock, HasTheStatedBuildingsStoreysAndPairs) {
  CityBlockSpec spec;
  spec.buildings = 4;
  spec.storeys = 3;
  spec.pairs_per_storey = 2;
  const Scene scene = buildCityBlock(spec);
  EXPECT_EQ(scene.domain.numStructures(), 4);
  ASSERT_EQ(scene.interfaces.size(), 3u);
  for (const auto& i : scene.interfaces) EXPECT_EQ(i.pairs.size(), 3u * 2u);
  const PreparedScene prepared(scene);
  EXPECT_EQ(prepared.model().size(), 4 * 3 * 3);  // 3 condensed DOF per storey
  EXPECT_EQ(prepared.B().cols(), 3 * 6 * 2);      // normal + tangent per pair
  // Gaps vary along the row.
  EXPECT_NE(scene.interfaces[0].pairs[0].gap, scene.interfaces[1].pairs[0].gap);
  const auto st = cityBlockStatisticsOf(prepared);
  EXPECT_EQ(st.pairs, 18);
  EXPECT_EQ(st.dof, 36);
}

TEST(CityBlock, RejectsSizesOutOfRange) {
  CityBlockSpec spec;
  spec.buildings = 101;
  EXPECT_THROW(buildCityBlock(spec), InputError);
  spec = {};
  spec.storeys = 21;
  EXPECT_THROW(buildCityBlock(spec), InputError);
  spec = {};
  spec.pairs_per_storey = 4;
  EXPECT_THROW(buildCityBlock(spec), InputError);
  spec = {};
  spec.buildings = 10;
  spec.row_length = 3;  // does not divide 10
  EXPECT_THROW(buildCityBlock(spec), InputError);
  spec.row_length = -1;
  EXPECT_THROW(buildCityBlock(spec), InputError);
}

// Independent rows (row_length) are copies of one row: the same peaks building by
// building and pair by pair, to round-off (the rows share one analysis, so the
// LCP components, not the numbers, are what differ).
TEST(CityBlock, IndependentRowsRepeatOneRowExactly) {
  CityBlockSpec one;
  one.buildings = 4;
  one.storeys = 2;
  one.gap = 0.002;
  one.duration = 1.0;
  CityBlockSpec three = one;
  three.buildings = 12;
  three.row_length = 4;
  const Scene s1 = buildCityBlock(one), s3 = buildCityBlock(three);
  ASSERT_EQ(s3.interfaces.size(), 3u * s1.interfaces.size());
  const SceneResult r1 = PreparedScene(s1).Run(), r3 = PreparedScene(s3).Run();
  ASSERT_EQ(r3.structures.size(), 3u * r1.structures.size());
  ASSERT_EQ(r3.pairs.size(), 3u * r1.pairs.size());
  double max_force = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t b = 0; b < r1.structures.size(); ++b) {
      const auto& x = r1.structures[b];
      const auto& y = r3.structures[k * r1.structures.size() + b];
      EXPECT_NEAR(y.Hx.peak, x.Hx.peak, 1e-9 * x.Hx.peak) << k << " " << b;
      EXPECT_NEAR(y.Ux.peak, x.Ux.peak, 1e-9 * x.Ux.peak) << k << " " << b;
    }
    for (std::size_t j = 0; j < r1.pairs.size(); ++j) {
      const auto& x = r1.pairs[j];
      const auto& y = r3.pairs[k * r1.pairs.size() + j];
      EXPECT_NEAR(y.N.peak, x.N.peak, 1e-9 * std::max(1.0, x.N.peak)) << k << " " << j;
      max_force = std::max(max_force, x.N.peak);
    }
  }
  EXPECT_GT(max_force, 1.0);  // the rows pound [kN]
}

TEST(CityBlock, PerStepMemoryGrowsLinearlyWithTheRow) {
  // Factors (N blocks), Phi and W (~ the N - 1 interfaces): proportional to N up
  // to the end buildings, which have one neighbour only: the ratio lies between
  // 20/10 (factors) and 19/9 = 2.11 (interfaces), plus the W count's double
  // counting of the columns that share both buildings (measured 2.157).
  long bytes[2];
  int k = 0;
  for (int n : {10, 20}) {
    CityBlockSpec spec;
    spec.buildings = n;
    spec.storeys = 4;
    const Scene scene = buildCityBlock(spec);
    bytes[k++] = cityBlockStatisticsOf(PreparedScene(scene)).factor_bytes;
  }
  const double ratio = double(bytes[1]) / double(bytes[0]);
  EXPECT_GT(ratio, 1.9);
  EXPECT_LT(ratio, 2.25);
}

TEST(CityBlock, InterfaceRowsAreSparseAndBHoldsExactlyTheirNonzeros) {
  // A slab-point pair's rows touch the two slab masters only: b_N = (ux_a - ux_b)
  // with ux = Ux - (y - y_c) Rz, so 4 entries (Ux, Rz of both slabs), or 2 for the
  // pair at the plan centre y = y_c (its Rz coefficient is exactly 0); b_T =
  // (uy_a - uy_b) with uy = Uy + (x - x_c) Rz, x - x_c = +-L_x/2: always 4. With 3
  // pairs per storey that is 10 + 12 = 22 entries per storey and interface, so
  // nnz(B) = 22 S (N - 1): linear in N, independent of the DOF count 3 N S.
  for (int n : {3, 6}) {
    CityBlockSpec spec;
    spec.buildings = n;
    spec.storeys = 3;
    spec.pairs_per_storey = 3;
    const Scene scene = buildCityBlock(spec);
    const PreparedScene prepared(scene);
    long sum = 0;
    int centre = 0;
    for (const auto& r : prepared.pairRows()) {
      EXPECT_TRUE(r.bN.nonZeros() == 4 || r.bN.nonZeros() == 2) << r.name;
      EXPECT_EQ(r.bT.nonZeros(), 4) << r.name;
      centre += r.bN.nonZeros() == 2;
      sum += r.bN.nonZeros() + r.bT.nonZeros();
    }
    EXPECT_EQ(centre, spec.storeys * (n - 1));  // the middle one of the 3 per storey
    EXPECT_EQ(prepared.B().nonZeros(), sum);
    EXPECT_EQ(sum, 22L * spec.storeys * (n - 1));
    // The interface of a run holds those entries and nothing of size ndof: 12
    // bytes per entry (value + index) and the 2 column starts of each pair's
    // one-column b_T.
    contact::Interface iface("block", prepared.model().size());
    for (const auto& r : prepared.pairRows())
      iface.AddPair(r.name, r.bN, r.bT, r.spec->gap, r.spec->normal_law->clone(), r.spec->tangential_law->clone());
    EXPECT_EQ(iface.nonZeros(), sum);
    EXPECT_EQ(iface.rowBytes(), 12L * sum + 8L * iface.numPairs());
    EXPECT_EQ(iface.B().nonZeros(), sum);
    EXPECT_EQ(Matrix(iface.B()), Matrix(prepared.B()));
  }
}

// The dense reference set-up of a city block: pair rows by the formula of the
// slab point from the dense rows of T (no sparse code of the model), B = their
// dense matrix, the interface by the dense AddPair overloads, the same analysis.
struct ReferenceRun {
  std::vector<Vector> bN, bT;  // per pair
  std::vector<double> peak_N, peak_T, roof_Ux;
};
ReferenceRun runDenseReference(const Scene& scene, const PreparedScene& prepared) {
  const ReducedModel& m = prepared.model();
  const int n = m.size();
  const Matrix T(m.T);  // n_full x n, dense
  // Rows (ux, uy, rz) of a slab's master node, read from the dense T.
  const auto masterRows = [&](SlabId s) {
    const auto master = static_cast<std::size_t>(m.slab_masters[static_cast<std::size_t>(s.value)].value);
    const int o = m.node_offsets[master], nd = m.node_ndof[master];
    Matrix rows(3, n);
    rows.row(0) = T.row(o + dofIndex(nd, Dof::kUx));
    rows.row(1) = T.row(o + dofIndex(nd, Dof::kUy));
    rows.row(2) = T.row(o + dofIndex(nd, Dof::kRz));
    return rows;
  };
  // Translation rows (ux, uy) of a slab point, (1) of elements/rigid_slab.hpp.
  const auto pointRows = [&](const AttachPoint& p) {
    const Matrix mr = masterRows(*p.slab);
    const Vec3& c = m.node_coordinates[static_cast<std::size_t>(
        m.slab_masters[static_cast<std::size_t>(p.slab->value)].value)];
    Matrix rows(2, n);
    rows.row(0) = mr.row(0) - (p.point.y() - c.y()) * mr.row(2);
    rows.row(1) = mr.row(1) + (p.point.x() - c.x()) * mr.row(2);
    return rows;
  };
  ReferenceRun ref;
  contact::Interface iface("reference", n);
  for (const auto& spec : scene.interfaces)
    for (const auto& p : spec.pairs) {
      const Matrix d = pointRows(p.a) - pointRows(p.b);
      const Vector bn = d.transpose() * p.normal.head<2>();
      const Vector bt = d.transpose() * p.tangents.front().head<2>();
      iface.AddPair(p.name, bn, Matrix(bt), p.gap, p.normal_law->clone(), p.tangential_law->clone());
      ref.bN.push_back(bn);
      ref.bT.push_back(bt);
    }
  const SparseMatrix B = iface.denseB().sparseView();
  const auto solver = contact::makeLcpSolver(scene.analysis.lcp_solver);
  ContactCoupling coupling(iface, *solver, scene.analysis.contact);
  std::vector<DofBlock> blocks;
  for (const auto& s : m.structures) blocks.push_back({s.range.offset, s.range.count, s.name});
  const SparseMatrix K = m.effectiveStiffness();
  const auto& g = scene.ground.front();
  std::vector<GroundInput> ground{{[mo = g.motion](double t) { return mo->acceleration(t); },
                                   m.influenceVector(Dof::kUx)}};
  auto integ = integrators::makeIntegrator(scene.analysis.integrator, scene.analysis.integrator_options);
  const integrators::SecondOrderSystem sys{&m.M, &m.C, &K};
  TransientAnalysis analysis(sys, blocks, ground, B, &coupling, *integ, scene.analysis.transient);
  std::vector<ResponseQuantity> q;
  for (int j = 0; j < iface.numPairs(); ++j) {
    q.push_back(ResponseQuantity::interfaceForce(fmt::format("N{}", j), iface.column(PairId(j))));
    q.push_back(ResponseQuantity::interfaceForce(fmt::format("T{}", j), iface.column(PairId(j)) + 1));
  }
  // Roof Ux: the top slab's master (the last slab of each building).
  for (std::size_t s = 0; s < m.structures.size(); ++s) {
    const SlabId top(static_cast<int>((s + 1) * static_cast<std::size_t>(scene.domain.numSlabs()) /
                                      m.structures.size()) - 1);
    q.push_back(ResponseQuantity::linear(fmt::format("Ux{}", s), "m", Vector(masterRows(top).row(0).transpose())));
  }
  EnvelopeRecorder env(q);
  (void)analysis.Run(env);
  for (int j = 0; j < iface.numPairs(); ++j) {
    ref.peak_N.push_back(env[fmt::format("N{}", j)].peak);
    ref.peak_T.push_back(env[fmt::format("T{}", j)].peak);
  }
  for (std::size_t s = 0; s < m.structures.size(); ++s) ref.roof_Ux.push_back(env[fmt::format("Ux{}", s)].peak);
  return ref;
}

TEST(CityBlock, SparseSetUpRunsLikeADenseReference) {
  CityBlockSpec spec;
  spec.buildings = kSanitized ? 3 : 4;
  spec.storeys = 2;
  spec.gap = 0.001;  // pounding at every interface
  spec.duration = kSanitized ? 0.6 : 1.0;
  const Scene scene = buildCityBlock(spec);
  const PreparedScene prepared(scene);
  const ReferenceRun ref = runDenseReference(scene, prepared);
  // Same rows: the sparse ones are the dense formula's nonzeros (both are one
  // product and one sum per entry: equal to the last bit or within an ulp).
  ASSERT_EQ(ref.bN.size(), prepared.pairRows().size());
  for (std::size_t j = 0; j < ref.bN.size(); ++j) {
    const auto& r = prepared.pairRows()[j];
    EXPECT_LE((Vector(r.bN) - ref.bN[j]).lpNorm<Eigen::Infinity>(), 1e-15 * ref.bN[j].lpNorm<Eigen::Infinity>());
    EXPECT_LE((Vector(Matrix(r.bT).col(0)) - ref.bT[j]).lpNorm<Eigen::Infinity>(),
              1e-15 * ref.bT[j].lpNorm<Eigen::Infinity>());
  }
  const SceneResult run = prepared.Run(true);
  ASSERT_EQ(run.pairs.size(), ref.peak_N.size());
  double max_force = 0.0;
  for (double p : ref.peak_N) max_force = std::max(max_force, p);
  EXPECT_GT(max_force, 1.0);  // pounding happened [kN]
  // Same LCPs from rows equal to round-off: the runs agree to round-off, amplified
  // at most by the contact events (as in the component test below, 1e-8).
  for (std::size_t j = 0; j < run.pairs.size(); ++j) {
    EXPECT_NEAR(run.pairs[j].N.peak, ref.peak_N[j], 1e-8 * std::max(1.0, ref.peak_N[j])) << j;
    EXPECT_NEAR(run.pairs[j].T.peak, ref.peak_T[j], 1e-8 * std::max(1.0, ref.peak_T[j])) << j;
  }
  for (std::size_t s = 0; s < run.structures.size(); ++s)
    EXPECT_NEAR(run.structures[s].Ux.peak, ref.roof_Ux[s], 1e-8 * ref.roof_Ux[s]) << s;
}

// Runs the block's transient with the contact solved by components or whole.
struct BlockRun {
  std::vector<double> peaks;
  int largest_component = 0;
  bool by_components = false;
};
// What a transient analysis of a prepared city block needs around a
// ContactCoupling of its pair rows (the coupling's options are the variable).
// The ground acts along X as the scene says; `slide` adds a slower copy along Y,
// so that the pairs slide.
struct BlockRig {
  const ReducedModel& m;
  contact::Interface iface;
  std::unique_ptr<contact::LcpSolver> solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling;
  std::vector<DofBlock> blocks;
  SparseMatrix K, B;
  std::vector<GroundInput> ground;
  integrators::SecondOrderSystem system;

  BlockRig(const PreparedScene& prepared, const ContactCoupling::Options& options, bool slide)
      : m(prepared.model()),
        iface(withRows(prepared)),
        coupling(iface, *solver, {}, options),
        K(m.effectiveStiffness()),
        B(prepared.B()),
        system{&m.M, &m.C, &K} {
    for (const auto& st : m.structures) blocks.push_back({st.range.offset, st.range.count, st.name});
    const auto motion = prepared.scene().ground.front().motion;
    ground.push_back({[motion](double t) { return motion->acceleration(t); }, m.influenceVector(Dof::kUx)});
    if (slide)
      ground.push_back({[motion](double t) { return 0.8 * motion->acceleration(0.7 * t); },
                        m.influenceVector(Dof::kUy)});
  }
  static contact::Interface withRows(const PreparedScene& prepared) {
    contact::Interface iface("block", prepared.model().size());
    for (const auto& r : prepared.pairRows())
      iface.AddPair(r.name, r.bN, r.bT, r.spec->gap, r.spec->normal_law->clone(), r.spec->tangential_law->clone());
    return iface;
  }
};

BlockRun runBlock(const PreparedScene& prepared, int component_columns) {
  BlockRig rig(prepared, {.component_columns = component_columns}, false);
  const int n = rig.m.size();
  auto integ = integrators::makeIntegrator("newmark");
  TransientAnalysis analysis(rig.system, rig.blocks, rig.ground, rig.B, &rig.coupling, *integ,
                             {.dt = 1e-3, .duration = 1.5, .step_control = StepControl::kAccept});
  std::vector<ResponseQuantity> q;
  for (int j = 0; j < rig.iface.numPairs(); ++j) {
    q.push_back(ResponseQuantity::interfaceForce(fmt::format("N{}", j), rig.iface.column(PairId(j))));
    q.push_back(ResponseQuantity::interfaceForce(fmt::format("T{}", j), rig.iface.column(PairId(j)) + 1));
  }
  for (int i = 0; i < n; ++i) q.push_back(ResponseQuantity::linear(fmt::format("u{}", i), "m", Vector::Unit(n, i)));
  EnvelopeRecorder env(q);
  (void)analysis.Run(env);
  BlockRun out;
  for (const auto& e : env.envelopes()) out.peaks.push_back(e.peak);
  out.largest_component = rig.coupling.largestComponent();
  out.by_components = rig.coupling.byComponents();
  return out;
}

TEST(CityBlock, ComponentWiseContactEqualsTheWholeInterfaceLcp) {
  CityBlockSpec spec;
  spec.buildings = 4;
  spec.storeys = 2;
  spec.gap = 0.001;  // pounding at every interface
  const Scene scene = buildCityBlock(spec);
  const PreparedScene prepared(scene);
  const BlockRun whole = runBlock(prepared, 1000);
  const BlockRun parts = runBlock(prepared, 0);
  ASSERT_FALSE(whole.by_components);
  ASSERT_TRUE(parts.by_components);
  EXPECT_GE(parts.largest_component, 2);  // several pairs coupled through a building
  ASSERT_EQ(whole.peaks.size(), parts.peaks.size());
  double max_force = 0.0;
  for (std::size_t i = 0; i + static_cast<std::size_t>(prepared.model().size()) < whole.peaks.size(); ++i)
    max_force = std::max(max_force, whole.peaks[i]);
  EXPECT_GT(max_force, 1.0);  // pounding happened [kN]
  // Same LCPs, same pivots: the runs agree to round-off (the sums in z = z_hat - W r
  // run in another order), amplified at most by the few hundred contact events.
  for (std::size_t i = 0; i < whole.peaks.size(); ++i)
    EXPECT_NEAR(parts.peaks[i], whole.peaks[i], 1e-8 * std::max(1.0, std::abs(whole.peaks[i]))) << i;
}

// Every committed step's time, forces and statuses.
struct History final : Recorder {
  std::vector<double> t;
  std::vector<Vector> r;
  std::vector<contact::InterfaceStatus> status;
  void Record(const StepSample& s) override {
    t.push_back(s.t);
    r.push_back(*s.r);
    status.push_back(*s.contact_status);
  }
};

// Forwards to a coupling but hides the analysis' hints (structures of the DOFs,
// compliance ids): the coupling must then group by W's sparsity and refill its
// W blocks at every step.
class WithoutHints final : public StepContact {
 public:
  explicit WithoutHints(StepContact& inner) : inner_(inner) {}
  const StepContactResult& Solve(const Vector& z_hat, const SparseMatrix& W, double t) override {
    return inner_.Solve(z_hat, W, t);
  }
  void Commit() override { inner_.Commit(); }
  void Revert() override { inner_.Revert(); }
  const contact::InterfaceStatus& committedStatus() const override { return inner_.committedStatus(); }
  const Vector& committedEventFunctions() const override { return inner_.committedEventFunctions(); }
  int columns() const override { return inner_.columns(); }
  bool needsRate() const override { return inner_.needsRate(); }
  Vector InitialForces(const Vector& z0) override { return inner_.InitialForces(z0); }
  void SetEventFunctionsWanted(bool wanted) override { inner_.SetEventFunctionsWanted(wanted); }
  void SetRate(double a1, const Vector& zdot_offset) override { inner_.SetRate(a1, zdot_offset); }

 private:
  StepContact& inner_;
};

History runHistory(const PreparedScene& prepared, const ContactCoupling::Options& options, StepControl control,
                   bool hints = true) {
  BlockRig rig(prepared, options, true);
  WithoutHints hidden(rig.coupling);
  StepContact* contact = hints ? static_cast<StepContact*>(&rig.coupling) : &hidden;
  auto integ = integrators::makeIntegrator("houbolt");
  TransientAnalysis analysis(rig.system, rig.blocks, rig.ground, rig.B, contact, *integ,
                             {.dt = 2e-3, .duration = 1.5, .step_control = control});
  History h;
  (void)analysis.Run(h);
  return h;
}

// Open pairs are not visited in component mode (their laws lag and catch up when
// they come back, lib/analysis/contact_coupling.hpp). With friction the catch-up matters:
// a pair that returns with a wrong slip has a wrong stick force.
// * Fixed steps: against the whole-interface LCP, which visits every pair at
//   every step (equal to round-off: the sums in z = z_hat - W r run in another order).
// * Event location (event functions of lagging pairs from z; rejected trials leave
//   lagging flags behind): against component mode visiting every pair, the same
//   arithmetic, so bit for bit. (The whole-interface LCP is not the reference
//   here: its round-off differs, and grazing contacts, penetrations within the
//   event dead band, make the located event sequences part at about t = 0.35 s.)
TEST(CityBlock, OpenPairsThatAreNotVisitedRejoinWithTheRightSlip) {
  CityBlockSpec spec;
  spec.buildings = 4;
  spec.storeys = 2;
  spec.gap = 0.002;  // contact comes and goes at every interface
  spec.friction = 0.5;
  const Scene scene = buildCityBlock(spec);
  const PreparedScene prepared(scene);
  for (const StepControl control : {StepControl::kAccept, StepControl::kLocate}) {
    const bool located = control == StepControl::kLocate;
    const History whole =
        runHistory(prepared, {.component_columns = located ? 0 : 1000, .visit_open_pairs = true}, control);
    const History parts = runHistory(prepared, {.component_columns = 0}, control);
    ASSERT_EQ(whole.t.size(), parts.t.size());
    int contact_steps = 0, returns = 0;
    double max_t = 0.0, max_n = 0.0, max_diff = 0.0;
    for (std::size_t k = 0; k < whole.t.size(); ++k) {
      ASSERT_EQ(whole.t[k], parts.t[k]) << k;
      max_n = std::max(max_n, whole.r[k].cwiseAbs().maxCoeff());
      EXPECT_EQ(whole.status[k], parts.status[k]) << "step " << k;
      contact_steps += whole.r[k].cwiseAbs().maxCoeff() > 0.0;
      for (Eigen::Index c = 1; c < whole.r[k].size(); c += 2) max_t = std::max(max_t, std::abs(whole.r[k][c]));
      max_diff = std::max(max_diff, (whole.r[k] - parts.r[k]).lpNorm<Eigen::Infinity>());
      if (k > 0)
        for (std::size_t j = 0; j < whole.status[k].size(); ++j)
          returns += whole.status[k][j] != whole.status[k - 1][j] && whole.r[k][2 * static_cast<Eigen::Index>(j)] > 0;
    }
    EXPECT_GT(contact_steps, 50);
    EXPECT_GT(returns, 10);     // pairs re-enter contact after open phases
    EXPECT_GT(max_t, 1.0);      // friction forces act [kN]
    EXPECT_LE(max_diff, located ? 0.0 : 1e-9 * max_n) << (located ? "located" : "fixed");
  }
}

// The analysis tells the coupling which structure each DOF belongs to (pairs are
// then grouped through the structures, O(candidates)) and numbers its W's (the
// components keep their W blocks while the number stays). Hiding both must give
// the same steps bit for bit: the components come out the same, in the same
// order, with the same W blocks. Event location runs sub-steps with other
// factors, so W changes back and forth there.
TEST(CityBlock, GroupingThroughStructuresEqualsGroupingThroughW) {
  CityBlockSpec spec;
  spec.buildings = 5;
  spec.storeys = 2;
  spec.gap = 0.002;
  const Scene scene = buildCityBlock(spec);
  const PreparedScene prepared(scene);
  for (const StepControl control : {StepControl::kAccept, StepControl::kLocate}) {
    const History with = runHistory(prepared, {.component_columns = 0}, control, true);
    const History without = runHistory(prepared, {.component_columns = 0}, control, false);
    ASSERT_EQ(with.t.size(), without.t.size());
    int contact_steps = 0;
    for (std::size_t k = 0; k < with.t.size(); ++k) {
      ASSERT_EQ(with.t[k], without.t[k]) << k;
      ASSERT_EQ(with.status[k], without.status[k]) << k;
      ASSERT_EQ(with.r[k], without.r[k]) << k;
      contact_steps += with.r[k].cwiseAbs().maxCoeff() > 0.0;
    }
    EXPECT_GT(contact_steps, 50);
  }
}

}  // namespace city_block_test
}  // namespace abut::models
