#pragma once
// Law registries: laws are created by name from their parameters
// (materials/law_parameters.hpp), so that scene files, model scripts and the CLI
// never name a C++ class. The registry knows no file format: lib/io/law_spec.hpp
// creates laws from JSON,
//
//   auto law = io::createLaw(NormalLawRegistry::instance(), "linear", {{"kc", 1e6}});
//   auto f   = io::createLaw(TangentialLawRegistry::instance(), "coulomb", {{"f", 0.4}, {"kt", 1.875e6}});
//
// Adding a law = one class deriving NormalLaw (or TangentialLaw) plus ONE call:
//
//   NormalLawRegistry::instance().add("hertzdamp", [](LawParameters& p) {
//     return std::make_unique<HertzDampLaw>(p.number("kh"), p.number("d_max"), ...);
//   });
//
// Built-in normal laws and their parameters (units kN, m, s):
//   "piecewise_linear": points [[d, p], ...] (required, from [0, 0]), beyond "hold" | "extend"
//                       (default "hold"), fracture_memory (bool, false), damping c_n (0)
//   "linear":           kc (required), damping (0)
//   "hertz":            kh (required), d_max (required), segments (20), damping (0)
// Built-in tangential laws:
//   "coulomb":          f (required), stick "elastic" | "rigid" ("elastic"), kt (required for
//                       elastic stick), tangents 1 | 2 (1), directions n_d (8, used when tangents = 2)
// Errors: an unknown law name, a missing, unknown (unread) or invalid parameter gives
// InputError(source, prefix + field, value, expected).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "materials/law_parameters.hpp"
#include "materials/normal_law.hpp"
#include "materials/tangential_law.hpp"

namespace abut::materials {

template <class Law>
class LawRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Law>(LawParameters&)>;

  // The process-wide registry, with the built-in laws registered.
  static LawRegistry& instance();

  // Registers `factory` under `name` (non-empty, not yet registered; else InputError).
  void add(const std::string& name, Factory factory);
  [[nodiscard]] bool contains(const std::string& name) const { return factories_.count(name) > 0; }
  [[nodiscard]] std::vector<std::string> names() const;

  // Creates the law `name` from `params`; an unknown name -> InputError on field
  // params.prefix() + "type"; parameters the factory did not read -> InputError on that field.
  [[nodiscard]] std::unique_ptr<Law> create(const std::string& name, LawParameters& params) const;

 private:
  LawRegistry();
  std::map<std::string, Factory> factories_;
};

using NormalLawRegistry = LawRegistry<NormalLaw>;
using TangentialLawRegistry = LawRegistry<TangentialLaw>;

extern template class LawRegistry<NormalLaw>;
extern template class LawRegistry<TangentialLaw>;

}  // namespace abut::materials
