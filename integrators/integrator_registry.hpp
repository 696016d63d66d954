#pragma once
// The integrators by name (lib/core/registry.hpp), for scene files ("integrator",
// "integrator_options"), the command line, benchmarks and tests:
//   "houbolt"            Houbolt (integrators/houbolt.hpp); no options
//   "newmark"            Newmark, options beta (1/4), gamma (1/2): average acceleration
//   "newmark-linear"     Newmark linear acceleration (beta 1/6, gamma 1/2); no options
//   "generalized-alpha"  Chung-Hulbert, option rho_inf (0.9)
// Adding an integrator: its class (a TransientIntegrator with a static
// FromParameters) and one line in integrator_registry.cpp, or at run time
// integratorRegistry().Add(name, description, factory) from a model script.
#include <memory>
#include <string>
#include <vector>

#include "integrators/transient_integrator.hpp"
#include "lib/core/registry.hpp"

namespace abut::integrators {

using IntegratorRegistry = Registry<TransientIntegrator>;

// The process-wide registry, with the built-in integrators registered.
IntegratorRegistry& integratorRegistry();

// integratorRegistry().Create(name, options): unknown name or option -> InputError.
[[nodiscard]] std::unique_ptr<TransientIntegrator> makeIntegrator(const std::string& name,
                                                                  const ParameterSet& options = ParameterSet());

// The registered names, in registration order (the built-ins as above).
std::vector<std::string> integratorNames();

}  // namespace abut::integrators
