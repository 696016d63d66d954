// The shipped scene files (scenes/*.json) against the C++ model scripts of the
// same scenes (apps/models/), and the two oscillators against the exact
// event-driven solution (lib/studies/exact_pounding_solver.hpp).
#include <gtest/gtest.h>

#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <limits>
#include <numbers>

#include "apps/models/liolios_two_buildings.hpp"
#include "apps/models/two_oscillators.hpp"
#include "integrators/accuracy.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/exact_pounding_solver.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace scene_files_test {

const std::string kScenes = std::string(ABUT_SOURCE_DIR) + "/scenes/";

// Relative Frobenius distance of two matrices (0 for two zero matrices).
double relativeDistance(const Matrix& a, const Matrix& b) {
  const double scale = std::max(a.norm(), b.norm());
  return scale == 0.0 ? 0.0 : (a - b).norm() / scale;
}

// The assembled per-structure K, G, M, C of two prepared scenes agree to `tol`
// relative (each against its own norm; a zero G must be zero in both). Returns
// the largest relative distance seen.
double ExpectSameModel(const PreparedScene& a, const PreparedScene& b, double tol) {
  double worst = 0.0;
  const ReducedModel& ma = a.model();
  const ReducedModel& mb = b.model();
  EXPECT_EQ(ma.structures.size(), mb.structures.size());
  EXPECT_EQ(ma.size(), mb.size());
  if (ma.structures.size() != mb.structures.size() || ma.size() != mb.size()) return 1.0;
  for (std::size_t s = 0; s < ma.structures.size(); ++s) {
    const auto& sa = ma.structures[s];
    SCOPED_TRACE("structure " + sa.name);
    EXPECT_EQ(sa.name, mb.structures[s].name);
    const StructureId id = sa.id;
    for (const SparseMatrix* m : {&ma.K, &ma.G, &ma.M, &ma.C}) {
      const SparseMatrix& other = m == &ma.K ? mb.K : m == &ma.G ? mb.G : m == &ma.M ? mb.M : mb.C;
      const double d = relativeDistance(ma.block(*m, id), mb.block(other, id));
      EXPECT_LE(d, tol);
      worst = std::max(worst, d);
    }
    EXPECT_LE((sa.centre - mb.structures[s].centre).norm(), tol * std::max(1.0, sa.centre.norm()));
  }
  return worst;
}

// Peaks of every reported quantity agree to `rel` relative; quantities that are
// zero to round-off in one (e.g. A's Hy in U0) are compared against `rel` times
// the largest peak of the same kind in the structure. Returns the largest
// relative difference seen.
double ExpectSamePeaks(const SceneResult& a, const SceneResult& b, double rel) {
  double worst = 0.0;
  EXPECT_EQ(a.structures.size(), b.structures.size());
  if (a.structures.size() != b.structures.size() || a.pairs.size() != b.pairs.size()) return 1.0;
  for (std::size_t s = 0; s < a.structures.size(); ++s) {
    const auto& x = a.structures[s];
    const auto& y = b.structures[s];
    SCOPED_TRACE("structure " + x.name);
    const double force = std::max({x.Hx.peak, x.Hy.peak}), disp = std::max({x.Ux.peak, x.Uy.peak});
    auto same = [rel, &worst](const Envelope& p, const Envelope& q, double floor) {
      const double scale = std::max({std::abs(p.peak), floor});
      EXPECT_LE(std::abs(p.peak - q.peak), rel * scale) << p.name;
      if (scale > 0.0) worst = std::max(worst, std::abs(p.peak - q.peak) / scale);
    };
    same(x.Hx, y.Hx, force);
    same(x.Hy, y.Hy, force);
    same(x.Mz, y.Mz, std::max(x.Mz.peak, 1.0 * force));
    same(x.Ux, y.Ux, disp);
    same(x.Uy, y.Uy, disp);
    same(x.Rz, y.Rz, x.Rz.peak);
    EXPECT_EQ(x.periods.size(), y.periods.size());
    for (int i = 0; i < std::min(x.periods.size(), y.periods.size()); ++i) EXPECT_NEAR(x.periods(i), y.periods(i), rel * x.periods(i));
  }
  for (std::size_t j = 0; j < a.pairs.size(); ++j) {
    const auto& p = a.pairs[j];
    const auto& q = b.pairs[j];
    SCOPED_TRACE("pair " + p.name);
    EXPECT_EQ(p.name, q.name);
    EXPECT_LE(std::abs(p.N.peak - q.N.peak), rel * std::max(p.N.peak, 1.0));
    EXPECT_LE(std::abs(p.T.peak - q.T.peak), rel * std::max(p.N.peak, 1.0));
    EXPECT_EQ(p.impacts, q.impacts);
    EXPECT_NEAR(p.contact_time, q.contact_time, 1e-9);
    worst = std::max(worst, std::abs(p.N.peak - q.N.peak) / std::max(p.N.peak, 1.0));
  }
  return worst;
}

// ---------------------------------------------------------------- Liolios

// Both build the same Domain in the same order from the same doubles (the file
// writes d2 = 5 d1 and k_t = Fc/d1 as the script's products,
// 0.0029999999999999996 and 1875000.0000000002): measured differences are 0.
// The bounds allow for a different order of additions (a few ulps; 1e-12 on
// the matrices, 1e-9 on the peaks). Note: with 0.003 and 1875000 instead, the
// peaks still agree to 1e-9 but C-H-0's impact count changes (146 -> 130 for
// pair 1 over 2.5 s): past d2 the holonomic law's force is 0 and the count of
// episodes with N > 0 is decided by round-off, so the counts are compared
// exactly only between runs of identical input.
constexpr double kMatrixTol = 1e-12;
constexpr double kPeakTol = 1e-9;
// 2.5 s covers the first impacts (from t = 0.4 s) and the peaks of A's and B's
// shears in C-H-0 at a fraction of the 5 s run.
constexpr double kShortDuration = 2.5;

void CompareLiolios(const std::string& id, const SceneOverrides& case_overrides) {
  SCOPED_TRACE("case " + id);
  models::LioliosSettings settings;
  settings.duration = kShortDuration;
  const Scene script = models::buildLioliosScene(models::lioliosCaseById(id), settings);
  SceneOverrides overrides = case_overrides;
  overrides.push_back({"/analysis/duration", kShortDuration});
  const Scene file = ReadSceneFile(kScenes + "liolios-two-buildings.json", overrides);
  const PreparedScene ps(script), pf(file);
  const double dm = ExpectSameModel(ps, pf, kMatrixTol);
  const SceneResult rs = ps.Run(), rf = pf.Run();
  EXPECT_EQ(rs.coupled, rf.coupled);
  const double dp = ExpectSamePeaks(rs, rf, kPeakTol);
  std::cout << fmt::format("[{}] file vs script: matrices {:.1e}, peaks {:.1e} (relative); file: A Hx {:.3f} Hy {:.3f} "
                           "Mz {:.3f}, B Hx {:.3f} Hy {:.3f} Mz {:.3f}\n",
                           id, dm, dp, rf.structure("A").Hx.peak, rf.structure("A").Hy.peak,
                           rf.structure("A").Mz.peak, rf.structure("B").Hx.peak, rf.structure("B").Hy.peak,
                           rf.structure("B").Mz.peak);
}

TEST(LioliosSceneFile, MainCaseMatchesTheModelScript) { CompareLiolios("C-H-0", {}); }

TEST(LioliosSceneFile, UncoupledCaseByOverridesMatchesTheModelScript) {
  CompareLiolios("U0", {{"/coupled", false}, {"/pdelta", false}});
}

TEST(LioliosSceneFile, FractureCaseWithGapByOverridesMatchesTheModelScript) {
  SceneOverrides o;
  for (int j = 0; j < 2; ++j) {
    o.push_back({fmt::format("/interfaces/0/pairs/{}/gap", j), 0.005});
    o.push_back({fmt::format("/interfaces/0/pairs/{}/normal_law/fracture_memory", j), true});
  }
  CompareLiolios("C-F-5", o);
}

// ---------------------------------------------------------------- two oscillators

TEST(TwoOscillatorsSceneFile, MatchesTheModelScript) {
  const Scene script = models::buildTwoOscillatorsScene();
  const Scene file = ReadSceneFile(kScenes + "two-oscillators.json");
  const PreparedScene ps(script), pf(file);
  // Same doubles (alpha = 2 zeta omega written to 17 digits): exact up to the
  // order of additions; 1e-12 is the same bound as for Liolios.
  const double dm = ExpectSameModel(ps, pf, kMatrixTol);
  const double dp = ExpectSamePeaks(ps.Run(), pf.Run(), kPeakTol);
  std::cout << fmt::format("file vs script: matrices {:.1e}, peaks {:.1e} (relative)\n", dm, dp);
}

TEST(TwoOscillatorsSceneFile, AssembledMatricesAreTheSpecs) {
  const Scene file = ReadSceneFile(kScenes + "two-oscillators.json");
  const PreparedScene p(file);
  const Matrix K = Matrix(p.model().K), M = Matrix(p.model().M), C = Matrix(p.model().C);
  ASSERT_EQ(K.rows(), 2);
  // 1 DOF per building, A first: exact numbers (products of the file's values).
  EXPECT_DOUBLE_EQ(K(0, 0), 40000.0);
  EXPECT_DOUBLE_EQ(K(1, 1), 60000.0);
  EXPECT_DOUBLE_EQ(M(0, 0), 100.0);
  EXPECT_DOUBLE_EQ(M(1, 1), 300.0);
  EXPECT_DOUBLE_EQ(C(0, 0), 2.0 * 0.05 * 20.0 * 100.0);
  EXPECT_DOUBLE_EQ(C(1, 1), 2.0 * 0.05 * std::sqrt(200.0) * 300.0);
  EXPECT_EQ(K(0, 1), 0.0);
  EXPECT_EQ(C(0, 1), 0.0);
}

// The exact solution of the two oscillators, variant D (tests/support/two_oscillators.hpp).
struct ExactReference {
  ExactPoundingResult r = testing::TwoOscillators().exact();
};

// Houbolt with event location against the exact solution (variant D, kc = 1e6).
// Tolerances from Houbolt's period elongation PE(dt/T) (integrators/accuracy.hpp):
//  - a roof peak reached after n = t_peak / T own-period cycles is off by about
//    the phase error 2 pi n PE(dt/T) (measured: 0.4 to 1.2 times it); bound: twice;
//  - the contact time is the sum of the closed phases, each about half a period
//    T_c of the closed system (2 pi / 116.98 rad/s = 0.0537 s), so it is
//    elongated by PE(dt/T_c) (measured: 0.98 to 1.00 times it); bound: 1.25 PE t_c;
//  - the peak force: the approach speed carries A's phase error and the closed
//    phase reaches its peak a quarter of T_c after closing:
//    2 pi (n_A PE(dt/T_A) + PE(dt/T_c)/4) (measured: below 0.12 times it).
// The errors must also fall at least 8 times over two halvings (order >= 1.5;
// Houbolt is second order and event location removes the O(dt) event error).
TEST(TwoOscillatorsSceneFile, ConvergesToTheExactSolution) {
  static const ExactReference exact;
  const ExactPoundingResult& e = exact.r;
  ASSERT_EQ(e.impacts.size(), 1u);
  const double TA = 2.0 * std::numbers::pi / 20.0, TB = 2.0 * std::numbers::pi / std::sqrt(200.0);
  const double Tc = 2.0 * std::numbers::pi / 116.97834;  // closed system M^-1 (K + kc b b^T), largest omega
  auto PE = [](double dt, double T) { return integrators::analyzeAccuracy("houbolt", dt / T).period_elongation; };
  const double twopi = 2.0 * std::numbers::pi;
  std::vector<std::array<double, 3>> errors;  // uA, uB, contact time
  for (double dt : {1e-3, 5e-4, 2.5e-4}) {
    SCOPED_TRACE(fmt::format("dt = {}", dt));
    const Scene file = ReadSceneFile(kScenes + "two-oscillators.json", {{"/analysis/dt", dt}});
    ASSERT_EQ(file.analysis.transient.step_control, StepControl::kLocate);
    const SceneResult r = RunScene(file);
    const double eA = std::abs(r.structure("A").Ux.peak / e.peak_abs_u(0) - 1.0);
    const double eB = std::abs(r.structure("B").Ux.peak / e.peak_abs_u(1) - 1.0);
    const double eN = std::abs(r.pairs[0].N.peak / e.peak_force[0] - 1.0);
    const double et = std::abs(r.pairs[0].contact_time - e.contact_time[0]);
    const double tolA = 2.0 * twopi * (e.peak_abs_u_time(0) / TA) * PE(dt, TA);
    const double tolB = 2.0 * twopi * (e.peak_abs_u_time(1) / TB) * PE(dt, TB);
    const double tolN = twopi * ((e.peak_force_time[0] / TA) * PE(dt, TA) + PE(dt, Tc) / 4.0);
    const double tolt = 1.25 * PE(dt, Tc) * e.contact_time[0];
    std::cout << fmt::format("dt {:.3e}: |uA| rel {:.2e} (tol {:.2e}), |uB| rel {:.2e} ({:.2e}), N rel {:.2e} ({:.2e}), "
                             "contact time {:.2e} s ({:.2e}), impacts {}\n",
                             dt, eA, tolA, eB, tolB, eN, tolN, et, tolt, r.pairs[0].impacts);
    EXPECT_LE(eA, tolA);
    EXPECT_LE(eB, tolB);
    EXPECT_LE(eN, tolN);
    EXPECT_LE(et, tolt);
    EXPECT_EQ(r.pairs[0].impacts, e.impacts[0]);
    errors.push_back({eA, eB, et});
  }
  for (int q = 0; q < 3; ++q) EXPECT_GE(errors[0][q] / errors[2][q], 8.0) << "quantity " << q;
}

// The impulse of the normal force (trapezoidal over the committed steps) against the
// exact one, kc times the integral of the penetration over the closed phases of the
// event-driven solution (30-point Gauss-Legendre per phase: the penetration is
// analytic inside a phase, so the quadrature is exact to round-off). Houbolt's
// O(dt^2) error must fall at least 8 times over two halvings.
TEST(TwoOscillatorsSceneFile, ImpulseConvergesToTheExactOne) {
  const testing::TwoOscillators model;
  const ExactPoundingResult e = model.exact();
  ExactPoundingOptions options;
  const auto solver = ExactPoundingSolver::decayingSine(model.Md, model.Cd, model.Kd, model.iota,
                                                        {{model.bN, model.gap, model.kc}});
  double exact_impulse = 0.0;
  for (std::size_t k = 0; k + 1 < e.events.size(); k += 2) {
    ASSERT_TRUE(e.events[k].closing && !e.events[k + 1].closing);
    const double t0 = e.events[k].t, t1 = e.events[k + 1].t;
    const auto& rule = boost::math::quadrature::gauss<double, 30>::abscissa();
    const auto& weights = boost::math::quadrature::gauss<double, 30>::weights();
    std::vector<double> times;
    std::vector<double> w;
    for (std::size_t i = rule.size(); i-- > 0;) {  // the rule is symmetric: -x_i, then +x_i
      if (rule[i] == 0.0) continue;
      times.push_back(0.5 * (t0 + t1) - 0.5 * (t1 - t0) * rule[i]), w.push_back(weights[i]);
    }
    if (rule[0] == 0.0) times.push_back(0.5 * (t0 + t1)), w.push_back(weights[0]);
    for (std::size_t i = rule[0] == 0.0 ? 1 : 0; i < rule.size(); ++i)
      times.push_back(0.5 * (t0 + t1) + 0.5 * (t1 - t0) * rule[i]), w.push_back(weights[i]);
    const auto states = solver.statesAt(times, options);
    for (std::size_t i = 0; i < times.size(); ++i)
      exact_impulse += 0.5 * (t1 - t0) * w[i] * model.kc * (model.bN.dot(states[i].head(2)) - model.gap);
  }
  ASSERT_GT(exact_impulse, 0.0);
  std::vector<double> errors;
  for (double dt : {1e-3, 5e-4, 2.5e-4}) {
    const SceneResult r = RunScene(ReadSceneFile(kScenes + "two-oscillators.json", {{"/analysis/dt", dt}}));
    errors.push_back(std::abs(r.pairs[0].impulse / exact_impulse - 1.0));
    std::cout << fmt::format("dt {:.3e}: impulse {:.9g} kN s, exact {:.9g}, rel error {:.2e}\n", dt,
                             r.pairs[0].impulse, exact_impulse, errors.back());
  }
  EXPECT_LT(errors[0], 0.02);
  EXPECT_GE(errors[0] / errors[2], 8.0);
}

// A law with fracture memory breaks once: the run notes the time, a run that ends one
// step earlier has no fracture.
TEST(LioliosSceneFile, FractureTimeIsTheFirstStepWithABrokenPair) {
  SceneOverrides o;
  for (int j = 0; j < 2; ++j) {
    o.push_back({fmt::format("/interfaces/0/pairs/{}/gap", j), 0.005});
    o.push_back({fmt::format("/interfaces/0/pairs/{}/normal_law/fracture_memory", j), true});
  }
  o.push_back({"/output/history", false});
  const SceneResult r = RunScene(ReadSceneFile(kScenes + "liolios-two-buildings.json", o));
  double first = std::numeric_limits<double>::infinity();
  for (const auto& p : r.pairs)
    if (std::isfinite(p.fracture_time)) first = std::min(first, p.fracture_time);
  ASSERT_TRUE(std::isfinite(first)) << "no pair broke";
  EXPECT_GT(first, 0.0);
  o.push_back({"/analysis/duration", std::floor(first / r.dt - 1e-9) * r.dt});  // the last grid time before it
  const SceneResult before = RunScene(ReadSceneFile(kScenes + "liolios-two-buildings.json", o));
  for (const auto& p : before.pairs) EXPECT_TRUE(std::isnan(p.fracture_time)) << p.name << " " << p.fracture_time;
}

}  // namespace scene_files_test
}  // namespace abut
