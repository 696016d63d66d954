#pragma once
// The built-in integrators as TransientIntegratorContract cases
// (tests/contracts/transient_integrator_contract.hpp): what each scheme claims, as
// traits, so that tests branch on properties, never on names. traitsOf() gives the
// same traits at run time for the tests that loop over schemes.
#include <memory>
#include <string>
#include <vector>

#include "integrators/integrator_registry.hpp"
#include "tests/contracts/transient_integrator_contract.hpp"

namespace abut::integrators::testing {

template <const char* Name, bool Dissipative, double StabilityLimit, int StartupSteps, int Recurrence>
struct BuiltInScheme {
  static constexpr const char* kName = Name;
  static std::unique_ptr<TransientIntegrator> make() { return makeIntegrator(Name); }
  static constexpr int kOrder = 2;
  static constexpr bool kDissipative = Dissipative;
  static constexpr double kStabilityLimit = StabilityLimit;
  static constexpr int kStartupSteps = StartupSteps;
  // Not part of the contract: the length of the linear recurrence that the
  // free-vibration displacements satisfy (Newmark with the consistent start keeps
  // a = -omega^2 u, so 2 of its 3 state vectors are independent).
  static constexpr int kRecurrence = Recurrence;
};

inline constexpr char kHoubolt[] = "houbolt", kNewmark[] = "newmark", kNewmarkLinear[] = "newmark-linear",
                      kGeneralizedAlpha[] = "generalized-alpha";
inline constexpr double kStable = contracts::kUnconditionallyStable;
using HouboltScheme = BuiltInScheme<kHoubolt, true, kStable, 2, 3>;
using NewmarkScheme = BuiltInScheme<kNewmark, false, kStable, 0, 2>;
// Linear acceleration: stable for omega dt < 2 sqrt(3), dt/T < sqrt(3)/pi.
using NewmarkLinearScheme = BuiltInScheme<kNewmarkLinear, false, 0.5513288954217921, 0, 2>;
using GeneralizedAlphaScheme = BuiltInScheme<kGeneralizedAlpha, true, kStable, 0, 3>;

using BuiltInSchemes = ::testing::Types<HouboltScheme, NewmarkScheme, NewmarkLinearScheme, GeneralizedAlphaScheme>;

struct SchemeTraits {
  std::string name;
  int order;
  bool dissipative;
  double stability_limit;
  int startup_steps;
  int recurrence;
};
template <class S>
SchemeTraits traitsOf() {
  return {S::kName, S::kOrder, S::kDissipative, S::kStabilityLimit, S::kStartupSteps, S::kRecurrence};
}
inline std::vector<SchemeTraits> builtInSchemes() {
  return {traitsOf<HouboltScheme>(), traitsOf<NewmarkScheme>(), traitsOf<NewmarkLinearScheme>(),
          traitsOf<GeneralizedAlphaScheme>()};
}

}  // namespace abut::integrators::testing
