#pragma once
// The contract every ground::GroundMotion (lib/ground/ground_motion.hpp) passes,
// as a typed, parameterised GoogleTest suite that a user's own motion can
// instantiate:
//
//   struct MyMotionCase {
//     static std::unique_ptr<abut::GroundMotion> make() { return std::make_unique<MyMotion>(...); }
//     static constexpr bool kDefinedBeyondDuration = false;  // true: analytic for all t >= 0
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Mine, GroundMotionContract, ::testing::Types<MyMotionCase>);
//
// (in namespace abut::contracts). What the analysis relies on:
//  * duration() > 0 and finite; a_g finite at every finite t;
//  * the ground is at rest before t = 0 (a_g = 0, and u_g = u_g' = 0 where known);
//  * beyond duration() a_g = 0, unless the motion is analytic for all t >= 0
//    (then it stays finite and continuous there);
//  * non-finite times are rejected (InputError);
//  * where the motion knows u_g' and u_g, they are the integrals of a_g:
//    u_g'(t) - u_g'(0) = int_0^t a_g, u_g(t) - u_g(0) = int_0^t u_g' (composite
//    Simpson on 4000 intervals of [0, duration()]; error ~ 1e-8 of the peak for
//    a smooth record, the tolerance is 1e-6).
// Each check is a predicate (::testing::AssertionResult), so a test can show
// that a broken motion fails it (tests/lib/ground/ground_motion_contract_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "lib/core/errors.hpp"
#include "lib/ground/ground_motion.hpp"

namespace abut::contracts {
namespace ground_motion {

using abut::GroundMotion;

inline ::testing::AssertionResult durationAndValuesAreFinite(const GroundMotion& g) {
  const double T = g.duration();
  if (!(std::isfinite(T) && T > 0.0)) return ::testing::AssertionFailure() << "duration() = " << T;
  for (int k = -100; k <= 1000; ++k) {
    const double t = 0.01 * k * T;
    if (!std::isfinite(g.acceleration(t))) return ::testing::AssertionFailure() << "a_g(" << t << ") = " << g.acceleration(t);
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult atRestBeforeTheStart(const GroundMotion& g) {
  for (double t : {-1e-9, -1e-3, -0.5, -1e3}) {
    if (g.acceleration(t) != 0.0) return ::testing::AssertionFailure() << "a_g(" << t << ") = " << g.acceleration(t);
    if (auto v = g.velocity(t); v && *v != 0.0) return ::testing::AssertionFailure() << "u_g'(" << t << ") = " << *v;
    if (auto u = g.displacement(t); u && *u != 0.0) return ::testing::AssertionFailure() << "u_g(" << t << ") = " << *u;
  }
  return ::testing::AssertionSuccess();
}

// Zero past the record; an analytic motion continuous through its nominal end.
inline ::testing::AssertionResult beyondTheRecordAsStated(const GroundMotion& g, bool defined_beyond) {
  const double T = g.duration();
  if (defined_beyond) {
    const double h = 1e-7 * T;
    const double jump = std::abs(g.acceleration(T + h) - g.acceleration(T - h));
    double scale = 0.0;
    for (int k = 0; k <= 1000; ++k) scale = std::max(scale, std::abs(g.acceleration(0.001 * k * T)));
    if (jump > 1e-4 * scale) return ::testing::AssertionFailure() << "a_g jumps by " << jump << " at the nominal end";
    return ::testing::AssertionSuccess();
  }
  for (double f : {1.0 + 1e-9, 1.001, 1.5, 10.0, 1e3}) {
    const double t = f * T;
    if (g.acceleration(t) != 0.0) return ::testing::AssertionFailure() << "a_g(" << t << ") = " << g.acceleration(t) << " past the record";
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult rejectsNonFiniteTimes(const GroundMotion& g) {
  const std::function<void(double)> queries[] = {[&](double t) { (void)g.acceleration(t); },
                                                 [&](double t) { (void)g.velocity(t); },
                                                 [&](double t) { (void)g.displacement(t); }};
  for (const auto& q : queries)
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
      try {
        q(bad);
        return ::testing::AssertionFailure() << "a query at t = " << bad << " did not throw";
      } catch (const InputError&) {
      }
    }
  return ::testing::AssertionSuccess();
}

// int_0^t f by composite Simpson on n (even) intervals.
inline double simpson(const std::function<double(double)>& f, double t, int n) {
  const double h = t / n;
  double s = f(0.0) + f(t);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(i * h);
  return s * h / 3.0;
}

// Compares F(t) - F(0) with int_0^t f at 10 times in (0, duration()].
inline ::testing::AssertionResult isTheIntegral(const std::function<double(double)>& F,
                                                const std::function<double(double)>& f, double T, const char* what) {
  const int n = 4000;
  double scale = 0.0;
  for (int k = 0; k <= n; ++k) scale = std::max(scale, std::abs(F(k * T / n)));
  for (int k = 1; k <= 10; ++k) {
    const double t = 0.1 * k * T;
    const double integral = simpson(f, t, 2 * ((n * k / 10 + 1) / 2));
    const double diff = std::abs(F(t) - F(0.0) - integral);
    if (diff > 1e-6 * scale)
      return ::testing::AssertionFailure() << what << " at t = " << t << ": " << F(t) - F(0.0) << " vs the integral "
                                           << integral << " (peak " << scale << ")";
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult velocityAndDisplacementIntegrateTheAcceleration(const GroundMotion& g) {
  const double T = g.duration();
  const bool has_v = g.velocity(0.0).has_value(), has_u = g.displacement(0.0).has_value();
  const auto a = [&](double t) { return g.acceleration(t); };
  const auto v = [&](double t) { return *g.velocity(t); };
  const auto u = [&](double t) { return *g.displacement(t); };
  if (has_v)
    if (auto ok = isTheIntegral(v, a, T, "u_g'(t) - u_g'(0)"); !ok) return ok;
  if (has_u && has_v)
    if (auto ok = isTheIntegral(u, v, T, "u_g(t) - u_g(0)"); !ok) return ok;
  if (has_u && !has_v) return ::testing::AssertionFailure() << "u_g known without u_g'";
  for (double t : {0.3 * T, T})  // known everywhere or nowhere
    if (g.velocity(t).has_value() != has_v || g.displacement(t).has_value() != has_u)
      return ::testing::AssertionFailure() << "u_g, u_g' known at some times only";
  return ::testing::AssertionSuccess();
}

template <class Case>
constexpr bool definedBeyondDuration() {
  if constexpr (requires { Case::kDefinedBeyondDuration; }) return Case::kDefinedBeyondDuration;
  else return false;
}

}  // namespace ground_motion

template <class Case>
class GroundMotionContract : public ::testing::Test {
 protected:
  std::unique_ptr<const GroundMotion> g = Case::make();
};

TYPED_TEST_SUITE_P(GroundMotionContract);

TYPED_TEST_P(GroundMotionContract, DurationAndValuesAreFinite) {
  EXPECT_TRUE(ground_motion::durationAndValuesAreFinite(*this->g));
}
TYPED_TEST_P(GroundMotionContract, AtRestBeforeTheStart) { EXPECT_TRUE(ground_motion::atRestBeforeTheStart(*this->g)); }
TYPED_TEST_P(GroundMotionContract, BeyondTheRecordAsStated) {
  EXPECT_TRUE(ground_motion::beyondTheRecordAsStated(*this->g, ground_motion::definedBeyondDuration<TypeParam>()));
}
TYPED_TEST_P(GroundMotionContract, RejectsNonFiniteTimes) { EXPECT_TRUE(ground_motion::rejectsNonFiniteTimes(*this->g)); }
TYPED_TEST_P(GroundMotionContract, VelocityAndDisplacementIntegrateTheAcceleration) {
  EXPECT_TRUE(ground_motion::velocityAndDisplacementIntegrateTheAcceleration(*this->g));
}

REGISTER_TYPED_TEST_SUITE_P(GroundMotionContract, DurationAndValuesAreFinite, AtRestBeforeTheStart,
                            BeyondTheRecordAsStated, RejectsNonFiniteTimes,
                            VelocityAndDisplacementIntegrateTheAcceleration);

}  // namespace abut::contracts
