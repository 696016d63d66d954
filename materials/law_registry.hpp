#pragma once
// Law registries: laws are created by name from their parameters
// (lib/core/parameters.hpp), so that scene files, model scripts and the CLI
// never name a C++ class. The registry knows no file format: lib/io/law_spec.hpp
// creates laws from JSON,
//
//   auto law = io::createLaw(NormalLawRegistry::instance(), "linear", {{"kc", 1e6}});
//   auto f   = io::createLaw(TangentialLawRegistry::instance(), "coulomb", {{"f", 0.4}, {"kt", 1.875e6}});
//
// Adding a law = one class deriving NormalLaw (or TangentialLaw) plus ONE call:
//
//   NormalLawRegistry::instance().Add("hertzdamp", [](LawParameters& p) {
//     return std::make_unique<HertzDampLaw>(p.number("kh"), p.number("d_max"), ...);
//   });
//
// Built-in normal laws and their parameters (units kN, m, s):
//   "piecewise_linear": points [[d, p], ...] (required, from [0, 0]), beyond "hold" | "extend"
//                       (default "hold"), fracture_memory (bool, false), damping c_n (0)
//   "linear":           kc (required), damping (0)
//   "hertz":            kh (required), d_max (required), segments (20), damping (0)
//   "kelvin_voigt":     k (required), and c, or e (in (0, 1]) with the reduced mass m [t]:
//                       c = 2 xi sqrt(k m), xi = -ln e / sqrt(pi^2 + ln^2 e)
//                       (materials/normal_law_kelvin_voigt.hpp)
//   "hunt_crossley":    k, d_max (required), n (1.5), segments (20), linearisation "committed" |
//                       "extrapolated" ("committed"), and chi, or damping_model "hunt_crossley" |
//                       "lankarani_nikravesh" | "flores" with a target e in (0, 1] and the impact
//                       velocity v0 > 0 (materials/normal_law_hunt_crossley.hpp)
//   "jankowski":        beta, m (reduced mass), d_max (required), segments (20), linearisation,
//                       and xi, or a target e in (0, 1] (materials/normal_law_jankowski.hpp)
//   "power_dashpot":    k, p in [1, 3], alpha >= 0, m (reduced mass), d_max (required), segments
//                       (20), linearisation (materials/normal_law_power_dashpot.hpp)
//   "bilinear_impact":  k1 > k2 >= 0, delta_y (required), or the design from k_h, e in (0, 1],
//                       delta_m and a (0.1) (materials/normal_law_bilinear_impact.hpp)
// Built-in tangential laws:
//   "coulomb":          f (required), stick "elastic" | "rigid" ("elastic"), kt (required for
//                       elastic stick), tangents 1 | 2 (1), directions n_d (8, used when tangents = 2)
// Errors: an unknown law name, a missing, unknown (unread) or invalid parameter gives
// InputError(source, prefix + field, value, expected); create(name, params) is
// Registry::create.
#include <memory>
#include <string>
#include <vector>

#include "lib/core/registry.hpp"
#include "materials/normal_law.hpp"
#include "materials/tangential_law.hpp"

namespace abut::materials {

// Law parameters are the generic named parameters of lib/core/parameters.hpp.
using LawParameters = Parameters;

// A registry of laws (lib/core/registry.hpp) that starts with the built-in ones.
template <class Law>
class LawRegistry : public Registry<Law> {
 public:
  // The process-wide registry, with the built-in laws registered.
  static LawRegistry& instance();

 private:
  LawRegistry();
};

using NormalLawRegistry = LawRegistry<NormalLaw>;
using TangentialLawRegistry = LawRegistry<TangentialLaw>;

extern template class LawRegistry<NormalLaw>;
extern template class LawRegistry<TangentialLaw>;

}  // namespace abut::materials
