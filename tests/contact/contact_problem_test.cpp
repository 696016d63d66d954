// ContactProblem: the per-step LCP reproduces every law through complementarity,
// is a fixed point of z = z_hat - W r and the laws, keeps Coulomb's cone, agrees
// across LCP solvers, diagnoses loss of uniqueness at the right pair and time,
// remembers fracture, and its pre-screening never changes the forces.
//
// Tolerances: every LCP here is solved by a pivoting method, whose answer is a
// basic solution computed by one LU: exact up to rounding, i.e. a few eps times
// the condition number of the basis (kappa(M) <= ~1e3 for the compliances used:
// w k <= ~2) times the problem scale. kRel = 1e-10 leaves a margin of ~4e2 over
// 1e3 * eps and still fails on any wrong active set (which changes forces by O(1)).
#include "contact/contact_problem.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <tuple>

#include "contact/lcp_solver_registry.hpp"
#include "lib/core/errors.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::contact {
namespace contact_problem_test {

using materials::CoulombFriction;
using materials::HertzLaw;
using materials::KelvinVoigtLaw;
using materials::LinearElasticLaw;
using materials::NormalLaw;
using materials::PiecewiseLinearLaw;
using materials::TangentialLaw;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kRel = 1e-10;

// The scene's crushing law (liolios-two-buildings.md 7.2): Fc = 1125 kN, d1 = 0.6 mm, d2 = 3 mm.
constexpr double kFc = 1125.0, kD1 = 0.0006, kD2 = 0.003;
constexpr double kKn = kFc / kD1, kKs = kFc / (kD2 - kD1);

std::unique_ptr<NormalLaw> crushing(bool memory = false) {
  PiecewiseLinearLaw::Options o;
  o.fracture_memory = memory;
  return std::make_unique<PiecewiseLinearLaw>(PiecewiseLinearLaw::crushing(kFc, kD1, kD2, o));
}
std::unique_ptr<TangentialLaw> coulomb(double f, double kt, int tangents = 1, bool rigid = false, int faces = 8) {
  CoulombFriction::Options o;
  o.f = f;
  o.k_t = kt;
  o.tangents = tangents;
  o.directions = faces;
  o.stick = rigid ? CoulombFriction::Stick::kRigid : CoulombFriction::Stick::kElastic;
  return std::make_unique<CoulombFriction>(o);
}

// An interface whose B is the identity: DOF i = column i, so z = u and W is the
// compliance given directly.
struct PairSpec {
  std::unique_ptr<NormalLaw> normal;
  std::unique_ptr<TangentialLaw> tangential;  // null: frictionless, no tangential column
  double gap = 0.0;
};
int numColumns(const std::vector<PairSpec>& specs) {
  int n = 0;
  for (const auto& s : specs) n += 1 + (s.tangential ? s.tangential->numTangents() : 0);
  return n;
}
Interface identityInterface(std::vector<PairSpec> specs) {
  const int n = numColumns(specs);
  Interface itf("test", n);
  int c = 0;
  for (size_t j = 0; j < specs.size(); ++j) {
    const int nt = specs[j].tangential ? specs[j].tangential->numTangents() : 0;
    const Matrix I = Matrix::Identity(n, n);
    itf.AddPair("pair" + std::to_string(j), I.col(c), I.middleCols(c + 1, nt), specs[j].gap,
                std::move(specs[j].normal), std::move(specs[j].tangential));
    c += 1 + nt;
  }
  return itf;
}
std::vector<PairSpec> one(std::unique_ptr<NormalLaw> n, std::unique_ptr<TangentialLaw> t = nullptr, double gap = 0.0) {
  std::vector<PairSpec> v;
  v.push_back({std::move(n), std::move(t), gap});
  return v;
}

// A random symmetric positive definite compliance with eigenvalues in [lo, hi].
Matrix randomSpd(int n, double lo, double hi, std::mt19937& rng) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(lo, hi);
  Matrix A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  const Eigen::HouseholderQR<Matrix> qr(A);
  const Matrix Q = qr.householderQ();
  Vector d(n);
  for (int i = 0; i < n; ++i) d[i] = u(rng);
  Matrix W = Q * d.asDiagonal() * Q.transpose();
  return 0.5 * (W + W.transpose());
}

// Scale of the round-off in p = sum k_i lambda_i at penetration d.
double forceScale(const NormalLaw& law, double d) {
  double s = 0.0;
  for (double k : law.piecewise().slope_changes) s += std::abs(k);
  const auto& kinks = law.piecewise().kinks;
  return s * (std::abs(d) + kinks.back()) + 1.0;
}

const EnumerationSolver& enumeration() {
  static const EnumerationSolver s;
  return s;
}

// ------------------------------------------------------------------ laws

TEST(ContactProblem, EveryLawCurveIsReproducedThroughComplementarity) {
  // One pair, W = 0: the LCP must return p = law(d) for z_hat = g + d over the
  // whole range, including the softening and fracture branches.
  std::vector<std::unique_ptr<NormalLaw>> laws;
  laws.push_back(crushing(false));
  laws.push_back(crushing(true));  // within one step (no commit) fracture memory is holonomic
  laws.push_back(std::make_unique<LinearElasticLaw>(1e6));
  HertzLaw::Options ho;
  ho.segments = 8;
  laws.push_back(std::make_unique<HertzLaw>(2e7, 0.004, ho));
  PiecewiseLinearLaw::Options ext;
  ext.beyond = PiecewiseLinearLaw::Beyond::kExtend;
  laws.push_back(std::make_unique<PiecewiseLinearLaw>(
      std::vector<PiecewiseLinearLaw::Point>{{0, 0}, {0.001, 500}, {0.002, 300}, {0.003, 300}, {0.0035, 800}}, ext));
  const double gap = 0.002;
  for (const auto& law : laws) {
    Interface itf = identityInterface(one(law->clone(), nullptr, gap));
    ContactProblem cp(itf);
    const double d_end = 1.5 * law->piecewise().kinks.back() + 1e-3;
    for (int i = 0; i <= 200; ++i) {
      const double d = -1e-3 + (d_end + 1e-3) * i / 200.0;
      const auto res = cp.Solve(0.0, Vector::Constant(1, gap + d), Matrix::Zero(1, 1), enumeration());
      EXPECT_NEAR(res.r[0], law->force(d), 64 * kEps * forceScale(*law, d)) << law->name() << " d = " << d;
      auto probe = law->clone();  // fracture memory: past d_break the trial state is broken
      probe->SetTrialPenetration(d);
      const bool breaks = probe->trialBroken();
      EXPECT_EQ(res.pairs[0].status.normal,
                breaks ? NormalState::kBroken : d > 0 ? NormalState::kContact : NormalState::kOpen);
      if (d > 0 && !breaks) {
        EXPECT_EQ(res.pairs[0].status.segment, law->piecewise().segment(d));
      }
      EXPECT_EQ(res.p_matrix, d > 0 ? PMatrixCheck::kPMatrix : res.p_matrix);
      cp.Revert();
    }
  }
}

TEST(ContactProblem, OnePairWithFiniteComplianceIsAFixedPoint) {
  // w k_n = 1.875 > 1 (contact stiffer than the structure) but w k_s = 0.47 < 1:
  // unique, and the chain form's normal block is a P-matrix (DESIGN.md's direct
  // form would have the minor 1 - w (k_n + k_s) < 0 here).
  const double w = 1e-6, gap = 0.001;
  Interface itf = identityInterface(one(crushing(), nullptr, gap));
  ContactProblem cp(itf);
  const auto law = crushing();
  for (int i = 0; i <= 300; ++i) {
    const double zh = gap - 1e-3 + 8e-3 * i / 300.0;
    const auto res = cp.Solve(0.0, Vector::Constant(1, zh), Matrix::Constant(1, 1, w), enumeration());
    const double p = res.r[0], d = res.pairs[0].penetration;
    EXPECT_NEAR(d, zh - gap - w * p, 4 * kEps * (std::abs(zh) + gap));
    EXPECT_NEAR(p, law->force(d), kRel * kFc) << "z_hat = " << zh;
    EXPECT_EQ(res.p_matrix, zh > gap ? PMatrixCheck::kPMatrix : res.p_matrix);
    // The tiny-compliance limit: |p - law(z_hat - g)| <= max|slope| w |p|.
    cp.Revert();
  }
  // W -> 0 (tiny): p -> law(z_hat - g) with error <= max|S| * w * p.
  const double tiny = 1e-12;
  for (double d : {2e-4, 6e-4, 1.5e-3, 2.9e-3, 3.5e-3}) {
    const auto res = cp.Solve(0.0, Vector::Constant(1, gap + d), Matrix::Constant(1, 1, tiny), enumeration());
    EXPECT_NEAR(res.r[0], law->force(d), kKn * tiny * kFc + 64 * kEps * forceScale(*law, d));
  }
}

TEST(ContactProblem, TwoCoupledPairsAreAFixedPointForEverySolver) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> zd(-1e-3, 4.5e-3);
  const std::vector<std::unique_ptr<LcpSolver>> solvers = [] {
    std::vector<std::unique_ptr<LcpSolver>> s;
    for (const char* n : {"enum", "lemke", "murty", "bpp"}) s.push_back(makeLcpSolver(n));
    return s;
  }();
  const auto law = crushing();
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<PairSpec> specs;
    specs.push_back({crushing(), nullptr, 0.0});
    specs.push_back({crushing(), nullptr, 0.0005});
    Interface itf = identityInterface(std::move(specs));
    ContactProblem cp(itf);
    const Matrix W = randomSpd(2, 1e-8, 1.5e-6, rng);  // w k_s <= 0.7
    const Vector zh = Vector(Eigen::Vector2d(zd(rng), zd(rng)));
    Vector r_ref;
    for (const auto& solver : solvers) {
      const auto res = cp.Solve(0.5, zh, W, *solver);
      ASSERT_EQ(res.p_matrix, res.lcp_size > 0 ? PMatrixCheck::kPMatrix : PMatrixCheck::kNotChecked);
      EXPECT_LE((res.z - (zh - W * res.r)).lpNorm<Eigen::Infinity>(), 1e-18);
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(res.r[j], law->force(res.pairs[static_cast<size_t>(j)].penetration), kRel * kFc)
            << solver->name() << " trial " << trial;
      if (r_ref.size() == 0)
        r_ref = res.r;
      else
        EXPECT_LE((res.r - r_ref).lpNorm<Eigen::Infinity>(), kRel * kFc) << solver->name() << " trial " << trial;
      cp.Revert();
    }
  }
}

// ------------------------------------------------------------------ friction

// The stick predictor of one pair (linear law kc, elastic stick kt, gap g, slip s):
// (I + K W) r = K (z_hat - (g, s)), K = diag(kc, kt).
Eigen::Vector2d stickPrediction(const Matrix& W, const Vector& zh, double kc, double kt, double g, double s) {
  const Eigen::Matrix2d K = Eigen::Vector2d(kc, kt).asDiagonal();
  return (Eigen::Matrix2d::Identity() + K * W).lu().solve(K * (zh - Eigen::Vector2d(g, s)));
}

TEST(ContactProblem, CoulombConeHoldsStickInsideSlipOnTheBoundary) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> zn(-1e-3, 3e-3), zt(-4e-3, 4e-3), sn(-1e-3, 1e-3), fd(0.05, 1.0);
  const double kc = 1e6, kt = 1e6, gap = 0.0005;
  int sticks = 0, slips = 0, opens = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double f = fd(rng);
    const bool decoupled = trial % 2 == 0;
    Matrix W = randomSpd(2, 1e-8, 2e-6, rng);
    if (decoupled) W(0, 1) = W(1, 0) = 0.0;
    Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(kc), coulomb(f, kt), gap));
    // A committed slip s_n from an earlier step.
    const double s0 = sn(rng);
    itf.pair(PairId(0)).tangentialLaw()->SetTrialSlip(Vector::Constant(1, s0));
    itf.pair(PairId(0)).tangentialLaw()->Commit();
    ContactProblem cp(itf);
    const Vector zh = Vector(Eigen::Vector2d(zn(rng), zt(rng)));
    const auto res = cp.Solve(1.0, zh, W, enumeration());
    const double p = res.r[0], q = res.r[1];
    const auto& st = res.pairs[0].status;
    const double fscale = kc * 1e-2;  // forces are at most kc * |z| ~ 1e4 kN
    EXPECT_LE(std::abs(q), f * p + kRel * fscale) << trial;
    EXPECT_NEAR(p, kc * std::max(0.0, res.pairs[0].penetration), kRel * fscale);
    const Eigen::Vector2d pred = stickPrediction(W, zh, kc, kt, gap, s0);
    const double ds = res.pairs[0].slip[0] - s0;
    if (res.pairs[0].penetration <= 0.0) {
      ++opens;
      EXPECT_EQ(p, 0.0);
      EXPECT_EQ(q, 0.0);
      EXPECT_EQ(res.pairs[0].slip[0], res.z[1]);  // memory reset: the slip follows z_T
      EXPECT_EQ(st.tangential, TangentialState::kNone);
    } else if (pred[0] > 0.0 && std::abs(pred[1]) < f * pred[0] * (1 - 1e-6)) {
      ++sticks;
      EXPECT_NEAR(p, pred[0], kRel * fscale);
      EXPECT_NEAR(q, pred[1], kRel * fscale);
      EXPECT_EQ(st.tangential, TangentialState::kStick) << trial;
      EXPECT_NEAR(ds, 0.0, 1e-15);
    } else if (pred[0] > 0.0 && std::abs(pred[1]) > f * pred[0] * (1 + 1e-6)) {
      ++slips;
      EXPECT_NEAR(std::abs(q), f * p, kRel * fscale) << trial;
      EXPECT_EQ(st.tangential, TangentialState::kSlip) << trial;
      EXPECT_GT(q * ds, 0.0) << "slip in the direction of the force, trial " << trial;
      EXPECT_EQ(st.slip_face, q > 0 ? 0 : 1);
      if (decoupled) { EXPECT_GT(q * pred[1], 0.0) << "slip in the direction of the trial force"; }
      // The stick spring carries exactly the friction force: q = kt (z_T - s).
      EXPECT_NEAR(q, kt * (res.z[1] - res.pairs[0].slip[0]), kRel * fscale);
    }
  }
  // Every branch was exercised.
  RecordProperty("sticks", sticks);
  RecordProperty("slips", slips);
  RecordProperty("opens", opens);
  EXPECT_GT(sticks, 20);
  EXPECT_GT(slips, 20);
  EXPECT_GT(opens, 20);
}

TEST(ContactProblem, OpenPairZeroFrictionAndLargeFriction) {
  const double kc = 1e6, kt = 1e6;
  Matrix W(2, 2);
  W << 1e-6, 2e-7, 2e-7, 1e-6;
  {  // open: no force at all, whatever the tangential motion
    Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(kc), coulomb(0.4, kt), 0.001));
    ContactProblem cp(itf);
    const auto res = cp.Solve(0.0, Vector(Eigen::Vector2d(0.0005, 0.01)), W, enumeration());
    EXPECT_EQ(res.r[0], 0.0);
    EXPECT_EQ(res.r[1], 0.0);
    EXPECT_EQ(res.pairs[0].status.normal, NormalState::kOpen);
  }
  {  // f = 0: no tangential force
    Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(kc), coulomb(0.0, kt)));
    ContactProblem cp(itf);
    const auto res = cp.Solve(0.0, Vector(Eigen::Vector2d(0.002, 0.003)), W, enumeration());
    EXPECT_GT(res.r[0], 0.0);
    EXPECT_EQ(res.r[1], 0.0);
    EXPECT_EQ(res.pairs[0].status.tangential, TangentialState::kNone);
    EXPECT_EQ(res.pairs[0].slip[0], res.z[1]);
  }
  {  // f = 10: stick
    Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(kc), coulomb(10.0, kt)));
    ContactProblem cp(itf);
    const Vector zh = Vector(Eigen::Vector2d(0.002, 0.003));
    const auto res = cp.Solve(0.0, zh, W, enumeration());
    const Eigen::Vector2d pred = stickPrediction(W, zh, kc, kt, 0.0, 0.0);
    EXPECT_NEAR(res.r[0], pred[0], kRel * 1e4);
    EXPECT_NEAR(res.r[1], pred[1], kRel * 1e4);
    EXPECT_EQ(res.pairs[0].status.tangential, TangentialState::kStick);
  }
}

TEST(ContactProblem, RigidStickKeepsTheTangentialGap) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> zn(0.0, 3e-3), zt(-3e-3, 3e-3);
  int sticks = 0, slips = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.4, 0.0, 1, true)));
    ContactProblem cp(itf);
    const Matrix W = randomSpd(2, 1e-7, 2e-6, rng);
    const auto res = cp.Solve(0.0, Vector(Eigen::Vector2d(zn(rng), zt(rng))), W, enumeration());
    const double p = res.r[0], q = res.r[1];
    EXPECT_LE(std::abs(q), 0.4 * p + kRel * 1e4);
    if (res.pairs[0].status.tangential == TangentialState::kStick) {
      ++sticks;
      EXPECT_NEAR(res.z[1], 0.0, 1e-15);  // z_T = s_n = 0
    } else if (res.pairs[0].status.tangential == TangentialState::kSlip) {
      ++slips;
      EXPECT_NEAR(std::abs(q), 0.4 * p, kRel * 1e4);
    }
  }
  EXPECT_GT(sticks, 10);
  EXPECT_GT(slips, 10);
}

TEST(ContactProblem, FrictionPolygonIn3DNeverExceedsTheDisc) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> zn(-5e-4, 3e-3), zt(-4e-3, 4e-3);
  const double f = 0.5, kc = 1e6, kt = 8e5;
  const int faces = 8;
  const double h = std::cos(std::numbers::pi / faces);
  int slips = 0;
  for (int trial = 0; trial < 150; ++trial) {
    Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(kc), coulomb(f, kt, 2, false, faces)));
    ContactProblem cp(itf);
    const Matrix W = randomSpd(3, 1e-8, 1.5e-6, rng);
    const Vector zh = Eigen::Vector3d(zn(rng), zt(rng), zt(rng));
    const auto res = cp.Solve(0.0, zh, W, enumeration());
    const double p = res.r[0];
    const Vector q = res.r.tail(2);
    EXPECT_LE(q.norm(), f * p + kRel * 1e4) << trial;
    const auto& law = *itf.pair(PairId(0)).tangentialLaw();
    const double face_max = (law.directions().transpose() * q).maxCoeff();
    EXPECT_LE(face_max, h * f * p + kRel * 1e4);
    if (res.pairs[0].status.tangential == TangentialState::kSlip) {
      ++slips;
      EXPECT_NEAR(face_max, h * f * p, kRel * 1e4);  // on a face of the polygon
      const Vector ds = res.pairs[0].slip;           // s_n = 0
      EXPECT_GT(ds.dot(q), 0.0);
    }
  }
  EXPECT_GT(slips, 20);
}

// ------------------------------------------------------------------ two pairs of the scene

TEST(ContactProblem, LioliosTwoPairsAgreeWithEnumerationForEverySolver) {
  // Two pairs at y = 14.25 and 36.75 on the facade x = 0, crushing law and
  // Coulomb f = 0.4 with kt = kn; W = B^T K_hat^-1 B of two 3-DOF buildings
  // (scene masses, K_hat = a0 M + K with a random SPD storey stiffness).
  Interface itf("AB", 6);
  const double ycA = 25.5, xcA = -7.5, ycB = 25.416256, xcB = 12.805829;
  for (double y : {14.25, 36.75}) {
    Vector bn(6), bt(6);
    bn << 1, 0, -(y - ycA), -1, 0, (y - ycB);
    bt << 0, 1, (0 - xcA), 0, -1, -(0 - xcB);
    itf.AddPair(y < 20 ? "south" : "north", bn, bt, 0.0, crushing(), coulomb(0.4, kKn));
  }
  const Matrix B = itf.denseB();
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> un(-1e-3, 4e-3), ut(-2e-3, 2e-3);
  const std::vector<std::unique_ptr<LcpSolver>> solvers = [] {
    std::vector<std::unique_ptr<LcpSolver>> s;
    for (const char* n : {"enum", "lemke", "murty", "bpp"}) s.push_back(makeLcpSolver(n));
    return s;
  }();
  Vector mass(6);
  mass << 305.504587, 305.504587, 18616.6858, 1117.431193, 1117.431193, 302754.0138;
  int slipping = 0, sticking = 0, softening = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double dt = trial % 3 == 0 ? 0.01 : 0.004;  // dt = 0.01: w k_n ~ 1 (w k_s < 1 still)
    Matrix K = Matrix::Zero(6, 6);
    K.topLeftCorner(3, 3) = randomSpd(3, 1e4, 1e5, rng) * Vector(Eigen::Vector3d(1, 1, 400)).asDiagonal();
    K.bottomRightCorner(3, 3) = randomSpd(3, 5e4, 3e5, rng) * Vector(Eigen::Vector3d(1, 1, 700)).asDiagonal();
    K = 0.5 * (K + K.transpose()).eval();
    const Matrix Khat = Matrix((2.0 / (dt * dt)) * mass).asDiagonal().toDenseMatrix() + K;
    const Matrix Wm = B.transpose() * Khat.ldlt().solve(B);
    const Matrix W = 0.5 * (Wm + Wm.transpose());
    Vector zh(4);
    zh << un(rng), ut(rng), un(rng), ut(rng);
    if (trial % 2 == 1) zh[1] *= 0.1, zh[3] *= 0.1;  // small tangential motion: stick
    ContactProblem cp(itf);
    Vector r_ref;
    for (const auto& solver : solvers) {
      const auto res = cp.Solve(2.0, zh, W, *solver);
      if (res.lcp_size > 0) { EXPECT_EQ(res.p_matrix, PMatrixCheck::kPMatrix); }
      for (int j = 0; j < 2; ++j) {
        const auto& pr = res.pairs[static_cast<size_t>(j)];
        EXPECT_NEAR(pr.p, crushing()->force(pr.penetration), kRel * kFc);
        EXPECT_LE(std::abs(pr.q_t[0]), 0.4 * pr.p + kRel * kFc);
        if (solver->name() == "enum") {
          slipping += pr.status.tangential == TangentialState::kSlip;
          sticking += pr.status.tangential == TangentialState::kStick;
          softening += pr.status.segment == 1;
        }
      }
      if (r_ref.size() == 0)
        r_ref = res.r;
      else
        EXPECT_LE((res.r - r_ref).lpNorm<Eigen::Infinity>(), kRel * kFc) << solver->name() << " trial " << trial;
      cp.Revert();
    }
  }
  RecordProperty("slipping", slipping);
  RecordProperty("sticking", sticking);
  RecordProperty("softening", softening);
  EXPECT_GT(slipping, 5);
  EXPECT_GT(sticking, 5);
  EXPECT_GT(softening, 5);
}

// A run whose active set, W (two time steps), committed slips and law states
// (fracture memory) all change, solved by a problem that keeps its caches and by
// one built fresh at every step. Returns the number of LCPs the kept problem
// answered from its last active set.
int compareKeptAndFresh(bool reuse_active_set) {
  Interface itf("AB", 4);
  {
    const Matrix I = Matrix::Identity(4, 4);
    itf.AddPair("south", I.col(0), I.middleCols(1, 1), 0.0, crushing(true), coulomb(0.4, kKn));
    itf.AddPair("north", I.col(2), I.middleCols(3, 1), 0.0, crushing(false), coulomb(0.4, kKn));
  }
  std::mt19937 rng(7);
  const Matrix W1 = randomSpd(4, 1e-7, 4e-7, rng), W2 = randomSpd(4, 2e-7, 6e-7, rng);
  ContactProblem::Options o;
  o.screen_pairs = false;  // a fresh problem has no committed status to screen with
  o.warm_start = false;
  o.reuse_active_set = reuse_active_set;
  ContactProblem kept(itf, o);
  const LemkeSolver lemke;
  long solves = 0;
  int reused = 0;
  bool broke = false;
  for (int step = 0; step < 400; ++step) {
    const double t = 0.01 * step;
    const Matrix& W = (step / 50) % 2 == 0 ? W1 : W2;
    Vector zh(4);
    zh << 2.5e-3 * std::sin(3.0 * t) + 1e-3, 1e-3 * std::cos(5.0 * t), 1.5e-3 * std::sin(2.0 * t + 1.0),
        8e-4 * std::sin(7.0 * t);
    ContactProblem fresh(itf, o);
    const ContactProblem::Result expected = fresh.Solve(t, zh, W, lemke);
    fresh.Revert();
    const ContactProblem::Result& got = kept.Solve(t, zh, W, lemke);
    EXPECT_EQ(got.lcp_size, expected.lcp_size) << "step " << step;
    for (int c = 0; c < 4; ++c) {
      if (reuse_active_set) {
        // Another pivoting path to the same basic solution: rounding only (kRel, above).
        EXPECT_NEAR(got.r[c], expected.r[c], kRel * kFc) << "step " << step << " column " << c;
        EXPECT_NEAR(got.z[c], expected.z[c], kRel * kD2) << "step " << step << " column " << c;
      } else {
        EXPECT_EQ(got.r[c], expected.r[c]) << "step " << step << " column " << c;
        EXPECT_EQ(got.z[c], expected.z[c]) << "step " << step << " column " << c;
      }
    }
    EXPECT_EQ(got.status, expected.status) << "step " << step;
    EXPECT_EQ(got.p_matrix, expected.p_matrix);
    EXPECT_EQ(expected.reused_active_sets, 0);  // a fresh problem has nothing to reuse
    solves += got.lcp_size > 0;
    reused += got.reused_active_sets;
    kept.Commit();
    broke = broke || itf.pair(PairId(0)).normalLaw().broken();
  }
  EXPECT_TRUE(broke);  // the layout changed when the south pair fractured
  // One assembly per distinct (layout, W) at least, far fewer than the solves.
  EXPECT_GE(kept.structureAssemblies(), 3);
  EXPECT_LT(kept.structureAssemblies(), solves / 4);
  return reused;
}

TEST(ContactProblem, CachedStructureGivesBitForBitTheAnswerOfAFreshProblem) {
  EXPECT_EQ(compareKeptAndFresh(false), 0);
}

TEST(ContactProblem, ReusedActiveSetGivesTheSolversAnswer) {
  // Smooth kinematics: most steps keep their active set.
  EXPECT_GT(compareKeptAndFresh(true), 100);
}

// ------------------------------------------------------------------ uniqueness diagnostics

TEST(ContactProblem, SofteningPastTheStabilityLimitNamesPairAndTime) {
  const auto make = [] {
    std::vector<PairSpec> specs;
    specs.push_back({crushing(), nullptr, 0.0});
    specs.push_back({crushing(), nullptr, 0.0});
    return identityInterface(std::move(specs));
  };
  const Vector zh = Vector(Eigen::Vector2d(1e-3, 1e-3));
  {  // pair 1: w k_s = 3e-6 * 468750 = 1.41 > 1
    Interface itf = make();
    ContactProblem cp(itf);
    const Matrix W = Vector(Eigen::Vector2d(1e-7, 3e-6)).asDiagonal();
    try {
      (void)cp.Solve(0.37, zh, W, enumeration());
      FAIL() << "no NotPMatrixError";
    } catch (const NotPMatrixError& e) {
      EXPECT_EQ(e.pair(), 1);
      EXPECT_EQ(e.time(), 0.37);
      EXPECT_NE(std::string(e.what()).find("pair1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1 - w k_s = -0.406"), std::string::npos) << e.what();
    }
    ContactProblem::Options o;
    o.continue_on_non_p = true;
    ContactProblem going(itf, o);
    auto res = going.Solve(0.37, zh, W, enumeration());
    EXPECT_EQ(res.p_matrix, PMatrixCheck::kNotP);
    ASSERT_TRUE(res.critical_pair.has_value());
    EXPECT_EQ(*res.critical_pair, 1);
    EXPECT_LT(res.pairs[1].stability_margin, 0.0);
    EXPECT_GT(res.pairs[0].stability_margin, 0.0);
  }
  {  // swapped: pair 0 unstable
    Interface itf = make();
    ContactProblem cp(itf);
    const Matrix W = Vector(Eigen::Vector2d(2.5e-6, 1e-7)).asDiagonal();
    try {
      (void)cp.Solve(1.5, zh, W, enumeration());
      FAIL() << "no NotPMatrixError";
    } catch (const NotPMatrixError& e) {
      EXPECT_EQ(e.pair(), 0);
      EXPECT_EQ(e.time(), 1.5);
    }
  }
  {  // below the limit: w k_s = 2e-6 * 468750 = 0.94 < 1 (and w k_n = 3.75 > 1): no error
    Interface itf = make();
    ContactProblem cp(itf);
    const Matrix W = Vector(Eigen::Vector2d(2e-6, 2e-6)).asDiagonal();
    const auto res = cp.Solve(0.37, zh, W, enumeration());
    EXPECT_EQ(res.p_matrix, PMatrixCheck::kPMatrix);
    EXPECT_NEAR(res.pairs[0].stability_margin, 1 - 2e-6 * kKs, 1e-12);
  }
}

// The error's data are fields, and the case of this step is named by enumeration.
// Pair 1 (w = 3e-6 m/kN, w k_s = 1.41 > 1) with free penetration d_hat = 3.5 mm
// has three equilibria d = d_hat - w p(d): on the rising branch d = d_hat / (1 + w k_n)
// = 0.528 mm < d1, on the softening branch d = 1.769 mm in (d1, d2), and past
// fracture d = d_hat = 3.5 mm > d2 (p = 0). Pair 0 (w = 1e-7, stable) has one
// (d = 3.5 mm > d2, p = 0). So the LCP has exactly 3 distinct force vectors.
TEST(ContactProblem, NotPMatrixErrorCarriesPairNameCriterionAndTheCase) {
  std::vector<PairSpec> specs;
  specs.push_back({crushing(), nullptr, 0.0});
  specs.push_back({crushing(), nullptr, 0.0});
  Interface itf = identityInterface(std::move(specs));
  ContactProblem cp(itf);
  const Matrix W = Vector(Eigen::Vector2d(1e-7, 3e-6)).asDiagonal();
  try {
    (void)cp.Solve(0.81, Vector(Eigen::Vector2d(3.5e-3, 3.5e-3)), W, enumeration());
    FAIL() << "no NotPMatrixError";
  } catch (const NotPMatrixError& e) {
    EXPECT_EQ(e.time(), 0.81);
    EXPECT_EQ(e.pair(), 1);
    EXPECT_EQ(e.pairName(), "pair1");
    EXPECT_EQ(e.info().pair_names, std::vector<std::string>{"pair1"});
    EXPECT_NEAR(e.criterion(), 1.0 - 3e-6 * kKs, 1e-12);  // -0.40625, exact but for rounding of k_s
    EXPECT_DOUBLE_EQ(e.info().compliance, 3e-6);
    EXPECT_NEAR(e.info().softening_slope, kKs, 1e-9 * kKs);
    EXPECT_EQ(e.info().solution_case, LcpSolutionCase::kSeveralSolutions);
    EXPECT_EQ(e.info().solutions, 3);
    const std::string msg = e.what();
    for (const char* part : {"t = 0.81 s", "pair 'pair1'", "several solutions", "3 found by enumeration",
                             "1 - w k_s = -0.406", "stiffer structure", "smaller dt"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << " in: " << msg;
    EXPECT_EQ(msg.find("interfaces"), std::string::npos) << msg;
  }
}

// ------------------------------------------------------------------ fracture memory

TEST(ContactProblem, FractureMemoryBreaksOnCommitAndRevertUndoes) {
  const double w = 1e-7;
  Interface itf = identityInterface(one(crushing(true), coulomb(0.4, kKn)));
  ContactProblem cp(itf);
  Matrix W = Matrix::Identity(2, 2) * w;
  const auto at = [&](double d, double zt = 2e-4) { return Vector(Eigen::Vector2d(d, zt)); };
  // Loaded, then past d2 in a trial that is reverted.
  auto res = cp.Solve(0.1, at(5e-4), W, enumeration());
  EXPECT_GT(res.r[0], 0.0);
  cp.Commit();
  res = cp.Solve(0.2, at(3.5e-3), W, enumeration());
  EXPECT_NEAR(res.r[0], 0.0, 64 * kEps * forceScale(*crushing(), 3.5e-3));
  EXPECT_EQ(res.pairs[0].status.normal, NormalState::kBroken);
  cp.Revert();
  EXPECT_FALSE(itf.pair(PairId(0)).normalLaw().broken());
  res = cp.Solve(0.2, at(1e-3), W, enumeration());
  EXPECT_GT(res.r[0], 100.0);  // intact: carries load again
  cp.Revert();
  // Past d2 and committed: broken for good, normal and tangential.
  res = cp.Solve(0.2, at(3.5e-3), W, enumeration());
  cp.Commit();
  EXPECT_TRUE(itf.pair(PairId(0)).normalLaw().broken());
  for (double d : {1e-4, 6e-4, 1.5e-3, 2.9e-3, 1e-2}) {
    res = cp.Solve(0.3, at(d, 1e-3), W, enumeration());
    EXPECT_EQ(res.r[0], 0.0);
    EXPECT_EQ(res.r[1], 0.0);
    EXPECT_FALSE(res.pairs[0].in_lcp);
    EXPECT_EQ(res.lcp_size, 0);
    EXPECT_EQ(res.pairs[0].status.normal, NormalState::kBroken);
    cp.Commit();
  }
  // Holonomic: the force comes back below d2.
  Interface holo = identityInterface(one(crushing(false)));
  ContactProblem ch(holo);
  (void)ch.Solve(0.0, Vector::Constant(1, 3.5e-3), Matrix::Constant(1, 1, w), enumeration());
  ch.Commit();
  EXPECT_GT(ch.Solve(0.0, Vector::Constant(1, 1e-3), Matrix::Constant(1, 1, w), enumeration()).r[0], 100.0);
}

// ------------------------------------------------------------------ pre-screening

TEST(ContactProblem, PreScreeningGivesExactlyTheFullForces) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> zn(-6e-4, 1.2e-3), zt(-2e-3, 2e-3), gp(0.0, 1e-3);
  int reduced = 0, grown = 0;
  const LemkeSolver lemke;
  for (int trial = 0; trial < 80; ++trial) {
    const auto make = [&](std::vector<double> gaps) {
      std::vector<PairSpec> specs;
      for (int j = 0; j < 4; ++j) {
        if (j % 2 == 0)
          specs.push_back({crushing(), coulomb(0.3, kKn), gaps[static_cast<size_t>(j)]});
        else
          specs.push_back({std::make_unique<LinearElasticLaw>(1e6), nullptr, gaps[static_cast<size_t>(j)]});
      }
      return identityInterface(std::move(specs));
    };
    std::vector<double> gaps;
    for (int j = 0; j < 4; ++j) gaps.push_back(gp(rng));
    Interface a = make(gaps), b = make(gaps);
    const int nc = a.numColumns();
    // Strongly coupled compliance (random eigenvectors): one pair's force can push another closed.
    const Matrix W = randomSpd(nc, 1e-8, 1.5e-6, rng);
    Vector zh(nc);
    for (int j = 0; j < 4; ++j) {
      // Free approaches around the gap: some pairs start open and are pushed closed
      // by the others' forces through the off-diagonal (negative) compliances.
      zh[a.column(PairId(j))] = gaps[static_cast<size_t>(j)] + zn(rng);
      if (a.pair(PairId(j)).numTangents() > 0) zh[a.column(PairId(j)) + 1] = zt(rng);
    }
    ContactProblem::Options full;
    full.screen_pairs = false;
    ContactProblem screened(a), all(b, full);
    // Lemke (cheap per solve; the forces are unique, so any solver that solves gives them).
    const auto rs = screened.Solve(0.0, zh, W, lemke);
    const auto rf = all.Solve(0.0, zh, W, lemke);
    EXPECT_LE((rs.r - rf.r).lpNorm<Eigen::Infinity>(), kRel * 1e4) << trial;
    EXPECT_EQ(rs.status, rf.status) << trial;
    reduced += rs.pairs_in_lcp < 4;
    grown += rs.lcp_solves > 1;
    // Every excluded pair ends open.
    for (int j = 0; j < 4; ++j)
      if (!rs.pairs[static_cast<size_t>(j)].in_lcp) { EXPECT_LE(rs.pairs[static_cast<size_t>(j)].penetration, 0.0); }
  }
  RecordProperty("trials_reduced", reduced);
  RecordProperty("trials_grown", grown);
  EXPECT_GT(reduced, 30);  // screening does reduce the LCP
  EXPECT_GT(grown, 3);     // and the inclusion step is exercised
}

// ------------------------------------------------------------------ contact damping

TEST(ContactProblem, ContactDampingActsOnlyInContact) {
  const double kc = 1e6, c = 2e3, w = 5e-7, gap = 0.0;
  LinearElasticLaw::Options o;
  o.damping = c;
  Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(kc, o), nullptr, gap));
  ContactProblem cp(itf);
  const Matrix W = Matrix::Constant(1, 1, w);
  EXPECT_THROW((void)cp.Solve(0.0, Vector::Constant(1, 1e-3), W, enumeration()), InputError);
  ContactProblem::RateMap rate;
  rate.a1 = 11.0 / (6 * 0.005);  // Houbolt, dt = 5 ms
  int damped = 0, clipped = 0;
  for (double zh : {-1e-3, 5e-4, 1e-3, 2e-3}) {
    for (double off : {-2.0, -0.5, 0.0, 0.3, 1.0}) {
      rate.zdot_offset = Vector::Constant(1, off);
      const auto res = cp.Solve(0.0, Vector::Constant(1, zh), W, enumeration(), &rate);
      const double p = res.r[0], d = res.pairs[0].penetration, z = res.z[0];
      EXPECT_NEAR(d, zh - w * p, 1e-18);
      const double zdot = rate.a1 * z + off;
      if (res.pairs[0].damped) {
        ++damped;
        EXPECT_GT(d, 0.0);
        EXPECT_NEAR(p, std::max(0.0, kc * d + c * zdot), kRel * 1e4) << zh << " " << off;
        clipped += p == 0.0;
      } else {
        EXPECT_NEAR(p, kc * std::max(d, 0.0), kRel * 1e4);
      }
      EXPECT_GE(p, 0.0);
      if (d <= 0.0) {
        EXPECT_EQ(p, 0.0);  // never a force outside contact
      }
      cp.Revert();
    }
  }
  EXPECT_GT(damped, 5);
  EXPECT_GT(clipped, 0);  // a fast separation clips the force to zero
}

// Tension allowed (materials/normal_law_kelvin_voigt.hpp, contact_problem.hpp "tension"):
// an engaged pair (d > 0 at the end of the step) carries p = k d + c zdot of either sign,
// a pair ending with d <= 0 none; the elimination is exact, so the fixed point
// d = z_hat - w p holds to rounding (kRel of the force scale, as above).
TEST(ContactProblem, TensionPairPullsWhilePenetratingAndCarriesNothingOpen) {
  const double k = 1e6, c = 2e3, w = 5e-7;
  Interface itf = identityInterface(one(std::make_unique<KelvinVoigtLaw>(k, c, KelvinVoigtLaw::Options{.tension = true})));
  ContactProblem cp(itf);
  const Matrix W = Matrix::Constant(1, 1, w);
  ContactProblem::RateMap rate;
  rate.a1 = 2.0 / 0.005;  // Newmark average acceleration, dt = 5 ms
  int engaged = 0, pulls = 0, released = 0;
  for (double zh : {-1e-3, 1e-6, 5e-4, 1e-3, 2e-3}) {
    for (double off : {-2.0, -0.5, 0.0, 0.3, 1.0}) {
      rate.zdot_offset = Vector::Constant(1, off);
      const auto res = cp.Solve(0.0, Vector::Constant(1, zh), W, enumeration(), &rate);
      const double p = res.r[0], d = res.pairs[0].penetration, zdot = rate.a1 * res.z[0] + off;
      EXPECT_NEAR(d, zh - w * p, 1e-18);
      if (res.pairs[0].damped) {
        ++engaged;
        EXPECT_GT(d, 0.0);
        EXPECT_NEAR(p, k * d + c * zdot, kRel * 1e4) << zh << " " << off;
        pulls += p < 0.0;
      } else {
        // Open, or released (engaged it would end open: its elastic force only, this step).
        EXPECT_NEAR(p, k * std::max(d, 0.0), kRel * 1e4) << zh << " " << off;
        released += d > 0.0;
      }
      if (d <= 0.0) {
        EXPECT_EQ(p, 0.0);
      }
      cp.Revert();
    }
  }
  EXPECT_GT(engaged, 5);
  EXPECT_GT(pulls, 0);
  EXPECT_GT(released, 0);  // a fast approach (zh = 1e-6, zdot > 0)
  // Separation: with zh < 0 the elastic force alone leaves the pair open, the pull keeps
  // it closed, d = (zh - w c off) / (1 + w (k + c a1)) > 0. Tried engaged only when it was in
  // contact at the last commit (the iteration's start; a fresh pair is tried elastic first).
  const double zh = -1e-6, off = -0.5;
  rate.zdot_offset = Vector::Constant(1, off);
  const double d_pull = (zh - w * c * off) / (1.0 + w * (k + c * rate.a1));
  ASSERT_GT(d_pull, 0.0);
  const auto fresh = cp.Solve(0.0, Vector::Constant(1, zh), W, enumeration(), &rate);
  EXPECT_EQ(fresh.r[0], 0.0);
  cp.Revert();
  rate.zdot_offset = Vector::Constant(1, 1.0);
  (void)cp.Solve(0.0, Vector::Constant(1, 1e-3), W, enumeration(), &rate);
  cp.Commit();
  rate.zdot_offset = Vector::Constant(1, off);
  const auto held = cp.Solve(0.0, Vector::Constant(1, zh), W, enumeration(), &rate);
  EXPECT_TRUE(held.pairs[0].damped);
  EXPECT_NEAR(held.pairs[0].penetration, d_pull, kRel * std::abs(d_pull) + 1e-18);
  EXPECT_LT(held.r[0], 0.0);
  EXPECT_EQ(held.lcp_size, 0);  // only an engaged pair: no LCP, the elimination alone
}

// An engaged tension pair coupled to an ordinary one through W: the answer is the fixed
// point of z = z_hat - W r and both laws, for every solver.
TEST(ContactProblem, TensionPairCoupledToAnOrdinaryPairIsAFixedPoint) {
  const double k = 1e6, c = 3e3;
  std::vector<PairSpec> specs;
  specs.push_back({std::make_unique<KelvinVoigtLaw>(k, c, KelvinVoigtLaw::Options{.tension = true}), nullptr, 0.0});
  specs.push_back({crushing(), nullptr, 0.0});
  Interface itf = identityInterface(std::move(specs));
  Matrix W(2, 2);
  W << 6e-7, 2e-7, 2e-7, 4e-7;
  ContactProblem::RateMap rate;
  rate.a1 = 2.0 / 0.002;
  for (const char* name : {"lemke", "murty", "bpp", "enum"}) {
    const auto solver = makeLcpSolver(name);
    ContactProblem cp(itf);
    for (const auto& [zh0, zh1, off] : {std::tuple{1e-3, 5e-4, -1.0}, std::tuple{4e-4, 1e-3, -0.3},
                                        std::tuple{2e-3, 2e-4, 0.5}}) {
      rate.zdot_offset = Vector::Constant(2, off);
      const Vector zh = (Vector(2) << zh0, zh1).finished();
      const auto res = cp.Solve(0.0, zh, W, *solver, &rate);
      const Vector z = zh - W * res.r;
      EXPECT_LT((z - res.z).norm(), 1e-18) << name;
      ASSERT_TRUE(res.pairs[0].damped) << name << " " << zh0;
      EXPECT_NEAR(res.r[0], k * z[0] + c * (rate.a1 * z[0] + off), kRel * 1e4) << name;
      EXPECT_NEAR(res.r[1], itf.pair(PairId(1)).normalLaw().force(z[1]), kRel * 1e4) << name;
      cp.Revert();
    }
  }
}

// A law allowing tension must be a linear spring (one kink at 0); friction with it is refused.
class TensionCrushing final : public NormalLaw {
 public:
  std::string name() const override { return "tension_crushing"; }
  std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<TensionCrushing>(*this); }

 private:
  const materials::PiecewiseLinearForm& doPiecewise() const override { return form_; }
  double doDampingCoefficient() const override { return 100.0; }
  bool doAllowsTension() const override { return true; }
  materials::PiecewiseLinearForm form_ = PiecewiseLinearLaw::crushing(kFc, kD1, kD2).piecewise();
};

TEST(ContactProblem, TensionRequiresALinearSpringWithoutFriction) {
  Interface itf = identityInterface(one(std::make_unique<TensionCrushing>()));
  ContactProblem cp(itf);
  ContactProblem::RateMap rate{.a1 = 400.0, .zdot_offset = Vector::Zero(1)};
  try {
    (void)cp.Solve(0.0, Vector::Constant(1, 1e-3), Matrix::Constant(1, 1, 1e-7), enumeration(), &rate);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pair pair0: normal_law") << e.what();
  }
  Interface frictional("f", 2);
  try {
    frictional.AddPair("a", Vector::Unit(2, 0), Matrix(Vector::Unit(2, 1)), 0.0,
                       std::make_unique<KelvinVoigtLaw>(1e6, 10.0, KelvinVoigtLaw::Options{.tension = true}),
                       coulomb(0.4, 1e6));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.field().find("tangential_law"), std::string::npos) << e.what();
  }
  frictional.AddPair("b", Vector::Unit(2, 0), Matrix(Vector::Unit(2, 1)), 0.0,
                     std::make_unique<KelvinVoigtLaw>(1e6, 10.0, KelvinVoigtLaw::Options{.tension = true}),
                     coulomb(0.0, 1e6));  // f = 0: no friction, accepted
  EXPECT_EQ(frictional.numPairs(), 1);
}

// ------------------------------------------------------------------ state and status

TEST(ContactProblem, CommitAcceptsAndRevertDropsTheSlip) {
  Interface itf = identityInterface(one(std::make_unique<LinearElasticLaw>(1e6), coulomb(0.2, 1e6)));
  ContactProblem cp(itf);
  const Matrix W = Matrix::Identity(2, 2) * 1e-7;
  const Vector zh = Vector(Eigen::Vector2d(1e-3, 5e-3));  // q_trial = 5000 > f p ~ 180: slips
  auto res = cp.Solve(0.0, zh, W, enumeration());
  EXPECT_EQ(toString(res.pairs[0].status), "contact[0] slip+");
  const double s = res.pairs[0].slip[0];
  EXPECT_GT(s, 0.0);
  auto* law = itf.pair(PairId(0)).tangentialLaw();
  EXPECT_EQ(law->slip()[0], 0.0);
  cp.Revert();
  EXPECT_EQ(law->trialSlip()[0], 0.0);
  res = cp.Solve(0.0, zh, W, enumeration());
  cp.Commit();
  EXPECT_EQ(law->slip()[0], s);
  EXPECT_EQ(cp.committedStatus()[0], res.status[0]);
  // Same kinematics again: now it sticks at the committed slip.
  res = cp.Solve(0.0, zh, W, enumeration());
  EXPECT_EQ(toString(res.pairs[0].status), "contact[0] stick");
  // Moving back: slip-.
  res = cp.Solve(0.0, Vector(Eigen::Vector2d(1e-3, -5e-3)), W, enumeration());
  EXPECT_EQ(toString(res.pairs[0].status), "contact[0] slip-");
  res = cp.Solve(0.0, Vector(Eigen::Vector2d(-1e-3, -5e-3)), W, enumeration());
  EXPECT_EQ(toString(res.pairs[0].status), "open");
}

TEST(ContactProblem, RejectsBadInputs) {
  Interface itf = identityInterface(one(crushing()));
  ContactProblem cp(itf);
  const Matrix W = Matrix::Constant(1, 1, 1e-6);
  EXPECT_THROW((void)cp.Solve(0.0, Vector::Zero(2), W, enumeration()), InputError);
  EXPECT_THROW((void)cp.Solve(0.0, Vector::Zero(1), Matrix::Zero(2, 2), enumeration()), InputError);
  EXPECT_THROW((void)cp.Solve(0.0, Vector::Constant(1, std::nan("")), W, enumeration()), InputError);
  EXPECT_THROW((void)cp.Solve(0.0, Vector::Zero(1), Matrix::Constant(1, 1, -1.0), enumeration()), InputError);
  Interface two = identityInterface([] {
    std::vector<PairSpec> s;
    s.push_back({crushing(), nullptr, 0.0});
    s.push_back({crushing(), nullptr, 0.0});
    return s;
  }());
  ContactProblem c2(two);
  Matrix asym(2, 2);
  asym << 1e-6, 1e-7, 0.0, 1e-6;
  EXPECT_THROW((void)c2.Solve(0.0, Vector::Zero(2), asym, enumeration()), InputError);
}

}  // namespace contact_problem_test
}  // namespace abut::contact
