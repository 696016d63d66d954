#include "materials/law_registry.hpp"

#include <cmath>
#include <fmt/format.h>
#include <utility>

#include "lib/core/errors.hpp"
#include "materials/normal_law_bilinear_impact.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_hunt_crossley.hpp"
#include "materials/normal_law_jankowski.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/normal_law_power_dashpot.hpp"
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
// "tension": the classical variant (the dashpot may pull while d > 0).
std::unique_ptr<NormalLaw> MakeKelvinVoigt(LawParameters& p) {
  const double k = p.number("k");
  const KelvinVoigtLaw::Options o{.tension = p.boolean("tension", false)};
  if (p.has("c")) {
    for (const char* other : {"e", "m"})
      p.Check(!p.has(other), other, "either c, or e with the reduced mass m, not both (c is given)");
    return std::make_unique<KelvinVoigtLaw>(k, p.number("c"), o, p.source(), p.prefix());
  }
  if (!p.has("e")) p.Fail("c", "(missing)", "a dashpot c [kN s/m], or a target restitution e with the reduced mass m [t]");
  const double e = p.number("e");
  p.Check(e > 0.0 && e <= 1.0, "e", "a coefficient of restitution in (0, 1]");
  const double m = p.number("m");
  p.Check(std::isfinite(m) && m > 0.0, "m", "the reduced mass m1 m2 / (m1 + m2) > 0 [t] the restitution is calibrated for");
  p.Check(std::isfinite(k) && k > 0.0, "k", "a finite contact stiffness > 0 [kN/m]");
  return std::make_unique<KelvinVoigtLaw>(k, KelvinVoigtLaw::dampingForRestitution(k, m, e), o, p.source(),
                                          p.prefix());
}

// The target restitution e in (0, 1] and impact speed v0 > 0 a damping is calibrated for.
std::pair<double, double> RestitutionTarget(LawParameters& p) {
  const double e = p.number("e");
  p.Check(e > 0.0 && e <= 1.0, "e", "a coefficient of restitution in (0, 1]");
  const double v0 = p.number("v0");
  p.Check(v0 > 0.0, "v0", "the impact velocity > 0 [m/s] the restitution is calibrated for");
  return {e, v0};
}

// "linearisation": "committed" (default) | "extrapolated" (materials/penetration_dashpot.hpp).
DashpotLinearisation ReadLinearisation(LawParameters& p) {
  return p.choice("linearisation", {"committed", "extrapolated"}, "committed") == "committed"
             ? DashpotLinearisation::kCommitted
             : DashpotLinearisation::kExtrapolated;
}

// The secants and dashpot linearisation of a penetration-dependent dashpot law's Options.
template <class Options>
Options ReadSecantDashpotOptions(LawParameters& p) {
  Options o;
  o.segments = p.integer("segments", o.segments);
  o.linearisation = ReadLinearisation(p);
  return o;
}

// k, n, d_max, segments, linearisation, and chi directly or from damping_model, e and v0.
std::unique_ptr<NormalLaw> MakeHuntCrossley(LawParameters& p) {
  using Law = HuntCrossleyLaw;
  const double k = p.number("k");
  const double d_max = p.number("d_max");
  auto o = ReadSecantDashpotOptions<Law::Options>(p);
  o.n = p.number("n", o.n);
  if (p.has("chi")) {
    for (const char* other : {"damping_model", "e", "v0"})
      p.Check(!p.has(other), other, "either chi, or damping_model with e and v0, not both (chi is given)");
    return std::make_unique<Law>(k, p.number("chi"), d_max, o, p.source(), p.prefix());
  }
  if (!p.has("damping_model"))
    p.Fail("chi", "(missing)",
           "a dashpot factor chi [kN s/m^(n+1)], or damping_model (hunt_crossley, lankarani_nikravesh, flores) "
           "with a target restitution e and the impact velocity v0 [m/s]");
  const std::string model = p.choice("damping_model", {"hunt_crossley", "lankarani_nikravesh", "flores"}, "");
  const auto [e, v0] = RestitutionTarget(p);
  p.Check(std::isfinite(k) && k > 0.0, "k", "a finite contact stiffness > 0 [kN/m^n]");
  const Law::DampingModel m = model == "hunt_crossley"         ? Law::DampingModel::kHuntCrossley
                              : model == "lankarani_nikravesh" ? Law::DampingModel::kLankaraniNikravesh
                                                               : Law::DampingModel::kFlores;
  return std::make_unique<Law>(k, k * Law::hysteresisFactor(m, e, v0), d_max, o, p.source(), p.prefix());
}

// beta, the reduced mass m, d_max, segments, linearisation, and xi directly or from e.
std::unique_ptr<NormalLaw> MakeJankowski(LawParameters& p) {
  using Law = JankowskiLaw;
  const double beta = p.number("beta");
  const double m = p.number("m");
  const double d_max = p.number("d_max");
  const auto o = ReadSecantDashpotOptions<Law::Options>(p);
  if (p.has("xi")) {
    p.Check(!p.has("e"), "e", "either xi or a target restitution e, not both (xi is given)");
    return std::make_unique<Law>(beta, p.number("xi"), m, d_max, o, p.source(), p.prefix());
  }
  if (!p.has("e")) p.Fail("xi", "(missing)", "an impact damping ratio xi, or a target restitution e in (0, 1]");
  const double e = p.number("e");
  p.Check(e > 0.0 && e <= 1.0, "e", "a coefficient of restitution in (0, 1]");
  return std::make_unique<Law>(beta, Law::dampingRatioForRestitution(e), m, d_max, o, p.source(), p.prefix());
}

// k, p, alpha, the reduced mass m, d_max, segments, linearisation.
std::unique_ptr<NormalLaw> MakePowerDashpot(LawParameters& p) {
  using Law = PowerDashpotLaw;
  const double k = p.number("k");
  const double exponent = p.number("p");
  const double alpha = p.number("alpha");
  const double m = p.number("m");
  const double d_max = p.number("d_max");
  const auto o = ReadSecantDashpotOptions<Law::Options>(p);
  return std::make_unique<Law>(k, exponent, alpha, m, d_max, o, p.source(), p.prefix());
}

// k1, k2, delta_y directly, or the design equations from k_h, e, delta_m and a (one way only).
std::unique_ptr<NormalLaw> MakeBilinearImpact(LawParameters& p) {
  if (p.has("k1")) {
    for (const char* other : {"k_h", "e", "delta_m", "a"})
      p.Check(!p.has(other), other, "either k1, k2, delta_y, or k_h, e, delta_m (and a), not both (k1 is given)");
    const double k1 = p.number("k1");
    const double k2 = p.number("k2");
    return std::make_unique<BilinearImpactLaw>(k1, k2, p.number("delta_y"), p.source(), p.prefix());
  }
  if (!p.has("k_h"))
    p.Fail("k1", "(missing)",
           "k1, k2 [kN/m] and delta_y [m], or the design from a Hertz stiffness k_h [kN/m^1.5], a target "
           "restitution e and the largest penetration delta_m [m]");
  const double k_h = p.number("k_h");
  p.Check(k_h > 0.0, "k_h", "a Hertz stiffness > 0 [kN/m^1.5]");
  const double e = p.number("e");
  p.Check(e > 0.0 && e <= 1.0, "e", "a coefficient of restitution in (0, 1]");
  const double delta_m = p.number("delta_m");
  p.Check(delta_m > 0.0, "delta_m", "the largest penetration expected > 0 [m]");
  const double a = p.number("a", 0.1);
  p.Check(a > 0.0 && a < 1.0, "a", "the yield ratio delta_y / delta_m in (0, 1)");
  const auto d = BilinearImpactLaw::design(k_h, e, delta_m, a);
  return std::make_unique<BilinearImpactLaw>(d.k1, d.k2, d.delta_y, p.source(), p.prefix());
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
  r.Add("kelvin_voigt",
        "Kelvin-Voigt spring k [kN/m] and dashpot c, or c from a restitution e and reduced mass m; tension: the "
        "dashpot may pull while d > 0 (classical, default false)",
        MakeKelvinVoigt);
  r.Add("hunt_crossley",
        "Hunt-Crossley k d^n + chi d^n d' (n 1.5, in secant segments up to d_max), chi or damping_model with e and v0",
        MakeHuntCrossley);
  r.Add("jankowski",
        "Jankowski beta d^1.5 + c d' on approach, c = 2 xi sqrt(beta sqrt(d) m), xi or from e; reduced mass m, d_max",
        MakeJankowski);
  r.Add("power_dashpot",
        "power-law dashpot k d^p + alpha sqrt(m k) d^((p-1)/2) d' (p in [1, 3], in secant segments up to d_max; "
        "e depends on p and alpha only), reduced mass m",
        MakePowerDashpot);
  r.Add("bilinear_impact",
        "Muthukumar-DesRoches bilinear hysteresis (OpenSees ImpactMaterial): k1, k2, delta_y, or k_h, e, delta_m, a",
        MakeBilinearImpact);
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
