#include "materials/law_registry.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_linear.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb.hpp"

namespace abut::materials {

// ---------------------------------------------------------------- built-in laws

namespace {

std::unique_ptr<NormalLaw> makePiecewiseLinear(LawParameters& p) {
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

std::unique_ptr<NormalLaw> makeLinear(LawParameters& p) {
  const double kc = p.number("kc");
  LinearElasticLaw::Options o;
  o.damping = p.number("damping", 0.0);
  return std::make_unique<LinearElasticLaw>(kc, o, p.source(), p.prefix());
}

std::unique_ptr<NormalLaw> makeHertz(LawParameters& p) {
  const double kh = p.number("kh");
  const double d_max = p.number("d_max");
  HertzLaw::Options o;
  o.segments = p.integer("segments", o.segments);
  o.damping = p.number("damping", 0.0);
  return std::make_unique<HertzLaw>(kh, d_max, o, p.source(), p.prefix());
}

std::unique_ptr<TangentialLaw> makeCoulomb(LawParameters& p) {
  CoulombFriction::Options o;
  o.f = p.number("f");
  o.stick = p.choice("stick", {"elastic", "rigid"}, "elastic") == "elastic" ? CoulombFriction::Stick::kElastic
                                                                            : CoulombFriction::Stick::kRigid;
  if (o.stick == CoulombFriction::Stick::kElastic) o.k_t = p.number("kt");
  o.tangents = p.integer("tangents", 1);
  o.directions = p.integer("directions", o.directions);
  return std::make_unique<CoulombFriction>(o, p.source(), p.prefix());
}

void registerBuiltins(LawRegistry<NormalLaw>& r) {
  r.add("piecewise_linear", makePiecewiseLinear);
  r.add("linear", makeLinear);
  r.add("hertz", makeHertz);
}
void registerBuiltins(LawRegistry<TangentialLaw>& r) { r.add("coulomb", makeCoulomb); }

}  // namespace

// ---------------------------------------------------------------- registry

template <class Law>
LawRegistry<Law>::LawRegistry() {
  registerBuiltins(*this);
}

template <class Law>
LawRegistry<Law>& LawRegistry<Law>::instance() {
  static LawRegistry registry;
  return registry;
}

template <class Law>
void LawRegistry<Law>::add(const std::string& name, Factory factory) {
  if (name.empty()) throw InputError("<api>", "law name", "\"\"", "a non-empty name");
  if (!factory) throw InputError("<api>", "law factory", name, "a callable factory");
  if (contains(name)) throw InputError("<api>", "law name", name, "a name not registered yet");
  factories_.emplace(name, std::move(factory));
}

template <class Law>
std::vector<std::string> LawRegistry<Law>::names() const {
  std::vector<std::string> n;
  for (const auto& [name, f] : factories_) n.push_back(name);
  return n;
}

template <class Law>
std::unique_ptr<Law> LawRegistry<Law>::create(const std::string& name, LawParameters& params) const {
  const auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string list;
    for (const auto& n : names()) list += (list.empty() ? "" : ", ") + n;
    throw InputError(params.source(), params.prefix() + "type", name, "a registered law: " + list);
  }
  std::unique_ptr<Law> law = it->second(params);
  ABUT_ASSERT(law != nullptr, "the factory of law '{}' returned null", name);
  params.RejectUnread();
  return law;
}

template class LawRegistry<NormalLaw>;
template class LawRegistry<TangentialLaw>;

}  // namespace abut::materials
