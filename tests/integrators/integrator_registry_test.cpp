#include "integrators/integrator_registry.hpp"

#include <gtest/gtest.h>

#include "integrators/generalized_alpha.hpp"
#include "lib/core/errors.hpp"

namespace abut::integrators {
namespace integrator_registry_test {

TEST(IntegratorFactory, BuildsEveryListedName) {
  for (const auto& name : integratorNames()) EXPECT_EQ(makeIntegrator(name)->name(), name);
  auto g = makeIntegrator("generalized-alpha", ParameterSet().Set("rho_inf", 0.3));
  EXPECT_DOUBLE_EQ(dynamic_cast<GeneralizedAlpha&>(*g).options().rho_inf, 0.3);
}

TEST(IntegratorFactory, UnknownNameIsAnInputErrorListingTheValidOnes) {
  try {
    (void)makeIntegrator("wilson-theta");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("wilson-theta"), std::string::npos) << msg;
    EXPECT_NE(msg.find("houbolt"), std::string::npos) << msg;
    EXPECT_NE(msg.find("generalized-alpha"), std::string::npos) << msg;
  }
}

}  // namespace integrator_registry_test
}  // namespace abut::integrators
