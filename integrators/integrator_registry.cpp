#include "integrators/integrator_registry.hpp"

#include "integrators/generalized_alpha.hpp"
#include "integrators/houbolt.hpp"
#include "integrators/newmark.hpp"

namespace abut::integrators {

namespace {

std::unique_ptr<TransientIntegrator> MakeLinearAcceleration(Parameters&) {
  return std::make_unique<Newmark>(Newmark::Options::linearAcceleration());
}

IntegratorRegistry makeRegistry() {
  IntegratorRegistry r("integrator");
  r.Add("houbolt", "Houbolt, third-order backward differences (the paper's scheme)", Houbolt::FromParameters);
  r.Add("newmark", "Newmark (beta, gamma), default average acceleration", Newmark::FromParameters);
  r.Add("newmark-linear", "Newmark linear acceleration (conditionally stable)", MakeLinearAcceleration);
  r.Add("generalized-alpha", "Chung-Hulbert generalized-alpha (rho_inf)", GeneralizedAlpha::FromParameters);
  return r;
}

}  // namespace

IntegratorRegistry& integratorRegistry() {
  static IntegratorRegistry registry = makeRegistry();
  return registry;
}

std::unique_ptr<TransientIntegrator> makeIntegrator(const std::string& name, const ParameterSet& options) {
  return integratorRegistry().Create(name, options, options.prefix().empty() ? "integrator" : "");
}

std::vector<std::string> integratorNames() { return integratorRegistry().names(); }

}  // namespace abut::integrators
