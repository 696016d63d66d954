#include "materials/law_registry.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::materials {

// ---------------------------------------------------------------- built-in laws

namespace {

std::unique_ptr<NormalLaw> MakePiecewiseLinear(LawParameters& p) {
  std::vector<PiecewiseLinearLaw::Point> points;
  for (const auto& [d, f] : p.pairs("points", "an array of [penetration m, force kN] pairs starting at [0, 0]"))
    points.push_back({d, f});
  PiecewiseLinearLaw::Options o;
  o.beyond = p.choice("beyond", {"hold", "extend"}, "hold") == "hold" ? PiecewiseLinearLaw::Beyond::kHold
                                                                      : PiecewiseLinearLaw::Beyond::kExtend;
  o.fracture_memory = p.boolean("fracture_memory", false);
  o.damping = p.number("damping", 0.0);
  return std::make_unique<PiecewiseLinearLaw>(std::move(points), o, p.source(), p.prefix());
}

std::unique_ptr<NormalLaw> MakeLinear(LawParameters& p) {
  const double kc = p.number("kc");
  LinearElasticLaw::Options o;
  o.damping = p.number("damping", 0.0);
  return std::make_unique<LinearElasticLaw>(kc, o, p.source(), p.prefix());
}

std::unique_ptr<NormalLaw> MakeHertz(LawParameters& p) {
  const double kh = p.number("kh");
  const double d_max = p.number("d_max");
  HertzLaw::Options o;
  o.segments = p.integer("segments", o.segments);
  o.damping = p.number("damping", 0.0);
  return std::make_unique<HertzLaw>(kh, d_max, o, p.source(), p.prefix());
}

// k, and c directly or from a target restitution e and the reduced mass m (one way only).
std::unique_ptr<NormalLaw> MakeKelvinVoigt(LawParameters& p) {
  const double k = p.number("k");
  if (p.has("c")) {
    for (const char* other : {"e", "m"})
      p.Check(!p.has(other), other, "either c, or e with the reduced mass m, not both (c is given)");
    return std::make_unique<KelvinVoigtLaw>(k, p.number("c"), p.source(), p.prefix());
  }
  if (!p.has("e")) p.Fail("c", "(missing)", "a dashpot c [kN s/m], or a target restitution e with the reduced mass m [t]");
  const double e = p.number("e");
  p.Check(e > 0.0 && e <= 1.0, "e", "a coefficient of restitution in (0, 1]");
  const double m = p.number("m");
  p.Check(std::isfinite(m) && m > 0.0, "m", "the reduced mass m1 m2 / (m1 + m2) > 0 [t] the restitution is calibrated for");
  p.Check(std::isfinite(k) && k > 0.0, "k", "a finite contact stiffness > 0 [kN/m]");
  return std::make_unique<KelvinVoigtLaw>(k, KelvinVoigtLaw::dampingForRestitution(k, m, e), p.source(), p.prefix());
}

std::unique_ptr<TangentialLaw> MakeCoulomb(LawParameters& p) {
  CoulombFriction::Options o;
  o.f = p.number("f");
  o.stick = p.choice("stick", {"elastic", "rigid"}, "elastic") == "elastic" ? CoulombFriction::Stick::kElastic
                                                                            : CoulombFriction::Stick::kRigid;
  if (o.stick == CoulombFriction::Stick::kElastic) o.k_t = p.number("kt");
  o.tangents = p.integer("tangents", 1);
  o.directions = p.integer("directions", o.directions);
  return std::make_unique<CoulombFriction>(o, p.source(), p.prefix());
}

void RegisterBuiltins(Registry<NormalLaw>& r) {
  r.Add("piecewise_linear", "points [[d, p], ...] from [0, 0], beyond the last: hold or extend", MakePiecewiseLinear);
  r.Add("linear", "linear elastic spring kc [kN/m]", MakeLinear);
  r.Add("hertz", "Hertz kh d^1.5 in secant segments up to d_max", MakeHertz);
  r.Add("kelvin_voigt", "Kelvin-Voigt spring k [kN/m] and dashpot c, or c from a restitution e and reduced mass m",
        MakeKelvinVoigt);
}
void RegisterBuiltins(Registry<TangentialLaw>& r) {
  r.Add("coulomb", "Coulomb friction f with elastic (kt) or rigid stick", MakeCoulomb);
}

}  // namespace

// ---------------------------------------------------------------- registry

template <class Law>
LawRegistry<Law>::LawRegistry() : Registry<Law>("law") {
  RegisterBuiltins(*this);
}

template <class Law>
LawRegistry<Law>& LawRegistry<Law>::instance() {
  static LawRegistry registry;
  return registry;
}

template class LawRegistry<NormalLaw>;
template class LawRegistry<TangentialLaw>;

}  // namespace abut::materials
