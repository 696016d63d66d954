// Ground motions: the analytic decaying sine and its derivatives, tabulated
// interpolation, the AT2 and plain readers (round trip of the four shared records,
// malformed files), directions, and Chopra's El Centro SDOF verification.
#include "lib/ground/ground_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include "integrators/integrator_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "lib/ground/ground_motion_tabulated_acceleration.hpp"
#include "lib/io/ground_motion_io.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace ground_motion_test {

constexpr double kEps = std::numeric_limits<double>::epsilon();
const std::string kDir = std::string(ABUT_SHARED_DIR) + "/ground-motions/";

// ---------------------------------------------------------------- analytic
TEST(AnalyticDecayingSine, DerivativesAreConsistent) {
  const AnalyticDecayingSine g;
  EXPECT_EQ(g.options().u0, 0.010);
  EXPECT_NEAR(g.options().omega, 4 * std::numbers::pi, 1e-15);
  // a_g(0) = -2 b w u0 = -0.16 pi, u_g'(0) = w u0 (scene file liolios-two-buildings.md).
  EXPECT_NEAR(g.acceleration(0.0), -0.16 * std::numbers::pi, 1e-15);
  EXPECT_NEAR(*g.velocity(0.0), 0.04 * std::numbers::pi, 1e-15);
  // Central differences of u_g and u_g' reproduce u_g' and u_g'' to O(h^2):
  // h = 1e-4, |u'''| h^2/6 ~ (4 pi)^3 0.01 * 1e-8/6 ~ 3e-8 plus round-off 1e-18/h^2... : 1e-6.
  const double h = 1e-4;
  for (double t : {0.1, 0.37, 1.2, 3.0}) {
    EXPECT_NEAR((*g.displacement(t + h) - *g.displacement(t - h)) / (2 * h), *g.velocity(t), 1e-6) << t;
    EXPECT_NEAR((*g.velocity(t + h) - *g.velocity(t - h)) / (2 * h), g.acceleration(t), 1e-5) << t;
  }
  EXPECT_EQ(g.acceleration(-1.0), 0.0);
  EXPECT_EQ(g.duration(), 5.0);
  EXPECT_THROW((void)g.acceleration(std::numeric_limits<double>::quiet_NaN()), InputError);
  AnalyticDecayingSine::Options bad;
  bad.omega = 0.0;
  EXPECT_THROW(AnalyticDecayingSine{bad}, InputError);
}

// ---------------------------------------------------------------- tabulated
TEST(TabulatedAcceleration, InterpolatesLinearlyAndIsZeroOutside) {
  TabulatedAcceleration::Options o;
  o.scale = 2.0;
  const TabulatedAcceleration a(0.1, {1.0, 3.0, -1.0}, o);
  EXPECT_DOUBLE_EQ(a.acceleration(0.0), 2.0);
  EXPECT_DOUBLE_EQ(a.acceleration(0.05), 4.0);
  EXPECT_DOUBLE_EQ(a.acceleration(0.15), 2.0);
  EXPECT_DOUBLE_EQ(a.acceleration(0.2), -2.0);
  EXPECT_EQ(a.acceleration(0.2000001), 0.0);
  EXPECT_EQ(a.acceleration(-0.01), 0.0);
  EXPECT_DOUBLE_EQ(a.duration(), 0.2);
  EXPECT_EQ(a.displacement(0.1), std::nullopt);
  o.leading_zero = true;
  const TabulatedAcceleration z(0.1, {1.0, 3.0}, o);
  EXPECT_EQ(z.size(), 3u);
  EXPECT_EQ(z.acceleration(0.0), 0.0);
  EXPECT_DOUBLE_EQ(z.acceleration(0.1), 2.0);
  EXPECT_DOUBLE_EQ(z.acceleration(0.05), 1.0);
  const TabulatedAcceleration u({0.0, 0.5, 2.0}, {0.0, 1.0, 4.0}, TabulatedAcceleration::Options{});
  EXPECT_DOUBLE_EQ(u.acceleration(1.25), 2.5);
  EXPECT_THROW(TabulatedAcceleration({0.0, 0.5, 0.5}, {0.0, 1.0, 4.0}, TabulatedAcceleration::Options{}),
               InputError);
  EXPECT_THROW(TabulatedAcceleration(0.0, {1.0}, TabulatedAcceleration::Options{}), InputError);
}

TEST(GroundExcitation, Directions) {
  auto g = std::make_shared<AnalyticDecayingSine>();
  const GroundExcitation both = makeExcitation(g, groundDirection("xy"));
  const Vec3 a = both.acceleration(0.3);
  EXPECT_EQ(a.x(), g->acceleration(0.3));
  EXPECT_EQ(a.y(), g->acceleration(0.3));
  EXPECT_EQ(a.z(), 0.0);
  EXPECT_EQ(groundDirection("y"), Vec3::UnitY());
  EXPECT_THROW((void)groundDirection("z"), InputError);
  EXPECT_THROW((void)makeExcitation(g, Vec3::Zero()), InputError);
  EXPECT_THROW((void)makeExcitation(nullptr, Vec3::UnitX()), InputError);
}

// ---------------------------------------------------------------- AT2 round trip
struct RecordFacts {
  std::string file;
  std::size_t npts;
  double dt, peak_g, peak_time;
  int peak_digits;  // significant digits of the README's peak
};

// From ../shared/ground-motions/README.md (times with the first value at t = 0,
// elCentro's with Chopra's leading zero).
TEST(ReadAt2, AllSharedRecordsRoundTrip) {
  const std::vector<RecordFacts> facts = {{"IELC180.AT2", 4000, 0.01, -0.3129, 2.15, 4},
                                          {"elCentro.AT2", 1559, 0.02, -0.31882, 2.04, 5},
                                          {"ARL360.at2", 2000, 0.02, 0.3081, 5.10, 4},
                                          {"TAK000.AT2", 4096, 0.01, 0.6177, 5.82, 4}};
  for (const auto& f : facts) {
    AccelerationFileOptions o;
    o.leading_zero = f.file == "elCentro.AT2";
    const auto m = ReadAt2(kDir + f.file, o);
    const std::size_t n = f.npts + (o.leading_zero ? 1 : 0);
    ASSERT_EQ(m->size(), n) << f.file;
    EXPECT_EQ(m->dt(), f.dt) << f.file;
    EXPECT_NEAR(m->duration(), (n - 1) * f.dt, 1e-12) << f.file;
    EXPECT_EQ(m->scale(), 9.81);
    EXPECT_EQ(m->name(), f.file);
    std::size_t ipk = 0;
    for (std::size_t i = 0; i < m->size(); ++i)
      if (std::abs(m->values()[i]) > std::abs(m->values()[ipk])) ipk = i;
    // Half a unit in the README's last digit.
    const double tol = 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(f.peak_g))) - (f.peak_digits - 1));
    EXPECT_NEAR(m->values()[ipk], f.peak_g, tol) << f.file;
    EXPECT_NEAR(m->times()[ipk], f.peak_time, 1e-9) << f.file;
    EXPECT_NEAR(m->acceleration(m->times()[ipk]), 9.81 * m->values()[ipk], 1e-12) << f.file;
  }
  // elCentro starts 0, 0.00630, 0.00364 (README: the Chopra table).
  AccelerationFileOptions o;
  o.leading_zero = true;
  const auto el = ReadAt2(kDir + "elCentro.AT2", o);
  EXPECT_EQ(el->values()[0], 0.0);
  EXPECT_EQ(el->values()[1], 0.0063);
  EXPECT_EQ(el->values()[2], 0.00364);
}

class MalformedFile : public ::testing::Test {
 protected:
  abut::testing::TempFolder dir_{"abut-ground-motion-test"};
  std::string Write(const std::string& name, const std::string& text) {
    const auto path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // Expects InputError whose message names the file and "line N".
  template <class F>
  void ExpectError(F&& f, const std::string& path, int line, const std::string& fragment) {
    try {
      f();
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      EXPECT_NE(msg.find(fmt::format("line {}", line)), std::string::npos) << msg;
      EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    }
  }
  const std::string head = "PEER STRONG MOTION DATABASE RECORD\r\nSOME EVENT\r\nACCELERATION TIME SERIES IN UNITS OF G\r\n";
};

TEST_F(MalformedFile, TruncatedNonNumericAndWrongNpts) {
  const auto ok = Write("ok.at2", head + "NPTS=    6, DT=   .0100 SEC\r\n .1E-01 .2E-01 -.3E-01\r\n .4 .5 .6\r\n");
  EXPECT_EQ(ReadAt2(ok)->size(), 6u);
  EXPECT_DOUBLE_EQ(ReadAt2(ok)->values()[2], -0.03);
  const auto truncated = Write("truncated.at2", head + "NPTS=    6, DT=   .0100 SEC\r\n .1 .2 .3\r\n .4 .5\r\n");
  ExpectError([&] { (void)ReadAt2(truncated); }, truncated, 6, "truncated: 5 values read, NPTS = 6");
  const auto nonnum = Write("nonnumeric.at2", head + "NPTS=    6, DT=   .0100 SEC\r\n .1 .2 .3\r\n .4 x.5 .6\r\n");
  ExpectError([&] { (void)ReadAt2(nonnum); }, nonnum, 6, "non-numeric value 'x.5'");
  const auto toomany = Write("toomany.at2", head + "NPTS=    4, DT=   .0100 SEC\r\n .1 .2 .3\r\n .4 .5 .6\r\n");
  ExpectError([&] { (void)ReadAt2(toomany); }, toomany, 6, "more values than NPTS = 4");
  const auto badhead = Write("nohead.at2", head + "N = 6 DT .01\r\n .1 .2 .3\r\n");
  try {
    (void)ReadAt2(badhead);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NPTS"), std::string::npos) << e.what();
  }
  const auto zero_dt = Write("zerodt.at2", head + "NPTS=    3, DT=   0.0 SEC\r\n .1 .2 .3\r\n");
  ExpectError([&] { (void)ReadAt2(zero_dt); }, zero_dt, 4, "DT");
  EXPECT_THROW((void)ReadAt2("/nonexistent/file.at2"), InputError);
}

TEST_F(MalformedFile, PlainFiles) {
  const auto one = Write("one.txt", "# a comment\n0.1\n0.2\n\n-0.3\n");
  PlainFileOptions o;
  o.dt = 0.02;
  const auto m = ReadPlainMotion(one, o);
  EXPECT_EQ(m->size(), 3u);
  EXPECT_DOUBLE_EQ(m->acceleration(0.04), -0.3);  // m/s^2 by default for plain files
  const auto two = Write("two.txt", "0.0 0.0\n0.5 1.0\n1.5 3.0\n");
  PlainFileOptions o2;
  o2.in_g = true;
  const auto m2 = ReadPlainMotion(two, o2);
  EXPECT_DOUBLE_EQ(m2->acceleration(1.0), 2.0 * 9.81);
  const auto bad = Write("bad.txt", "0.0 0.0\n0.5 1.0 7\n");
  ExpectError([&] { (void)ReadPlainMotion(bad, o2); }, bad, 2, "3 columns");
  const auto order = Write("order.txt", "0.0 0.0\n0.5 1.0\n0.4 1.0\n");
  ExpectError([&] { (void)ReadPlainMotion(order, o2); }, order, 3, "time 0.4");
  const auto nn = Write("nn.txt", "0.1\nabc\n");
  ExpectError([&] { (void)ReadPlainMotion(nn, o); }, nn, 2, "non-numeric value 'abc'");
}

// ---------------------------------------------------------------- El Centro SDOF
// README verification: Chopra's El Centro (elCentro.AT2 with a leading zero,
// dt = 0.02 s, g = 9.81), zeta = 2 %: peak deformations 0.06794, 0.15159, 0.18967 m
// for Tn = 0.5, 1, 2 s (exact piecewise-linear-excitation recurrence). That
// recurrence gives the exact response *at the record's 0.02 s grid points*, so the
// reference peaks are the maxima over that grid (the continuous maxima between the
// grid points are larger: 0.068275, 0.151618, 0.189708 m, which both integrators
// converge to when every sub-step is sampled). Newmark and Houbolt on the
// linearly interpolated record converge at order 2 to the exact response; we run
// dt = 0.02/2, /4, /8, take the peak over the 0.02 s grid, and require
//   |peak(finest) - reference| <= 3 * |peak(finest) - peak(previous)|/3 + 5e-6 m,
// i.e. within the Richardson error estimate (times a safety 3) plus half a unit in
// the reference's last digit.
double peakDeformation(double Tn, double zeta, double dt, const GroundMotion& g, const std::string& integrator,
                       long sample_every) {
  const double w = 2 * std::numbers::pi / Tn;
  SparseMatrix M(1, 1), C(1, 1), K(1, 1);
  M.insert(0, 0) = 1.0;
  C.insert(0, 0) = 2 * zeta * w;
  K.insert(0, 0) = w * w;
  auto integ = integrators::makeIntegrator(integrator);
  const Vector z = Vector::Zero(1);
  integ->Start({&M, &C, &K}, 0.0, z, z, Vector::Constant(1, -g.acceleration(0.0)));
  const long n = std::lround(g.duration() / dt);
  double peak = 0.0;
  for (long i = 1; i <= n; ++i) {
    const Vector f = Vector::Constant(1, -g.acceleration(i * dt));
    const auto c = integ->coefficients(dt);
    const Vector u = integ->effectiveLoad(dt, f) / (c.a0 + c.a1 * 2 * zeta * w + w * w);
    integ->Commit(dt, u, f);
    if (i % sample_every == 0) peak = std::max(peak, std::abs(u[0]));
  }
  return peak;
}

TEST(ElCentroSdof, ChopraPeaksWithNewmarkAndHoubolt) {
  AccelerationFileOptions o;
  o.leading_zero = true;
  const auto g = ReadAt2(kDir + "elCentro.AT2", o);
  const double Tn[3] = {0.5, 1.0, 2.0}, ref[3] = {0.06794, 0.15159, 0.18967};
  for (const std::string integrator : {"newmark", "houbolt"}) {
    for (int i = 0; i < 3; ++i) {
      std::vector<double> peaks;
      for (int k : {2, 4, 8}) peaks.push_back(peakDeformation(Tn[i], 0.02, 0.02 / k, *g, integrator, k));
      const double change = std::abs(peaks[2] - peaks[1]);
      const double estimate = change / 3.0;  // Richardson: e(h/2) ~ (P(h/2) - P(h))/(2^2 - 1)
      std::printf("%s Tn = %.1f s: peaks %.6f %.6f %.6f (ref %.5f), Richardson %.6f\n", integrator.c_str(), Tn[i],
                  peaks[0], peaks[1], peaks[2], ref[i], (4 * peaks[2] - peaks[1]) / 3);
      EXPECT_LE(std::abs(peaks[2] - ref[i]), 3.0 * estimate + 5e-6) << integrator << " Tn " << Tn[i];
    }
  }
}

}  // namespace ground_motion_test
}  // namespace abut
