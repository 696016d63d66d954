// Model script: two pounding single-storey oscillators (../shared/scenes/two-oscillators.md).
//
// Read it top to bottom: the two buildings (base node, roof node, storey spring,
// roof mass), their damping, the contact pair, the ground motion, the analysis.
#include "apps/models/two_oscillators.hpp"

#include <cmath>
#include <memory>

#include "elements/zero_length_spring.hpp"
#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "materials/normal_law_linear_elastic.hpp"

namespace abut::models {

namespace {

// A one-DOF building: base node fixed, roof node free in ux only, a storey
// spring k along x between them and the mass m on the roof's ux. Both nodes at
// the same point (a zero-length spring; the storey height plays no role, and a
// plan offset would only show up as a spurious torque Mz).
NodeId AddOscillator(Domain& domain, const std::string& name, double x, double m, double k) {
  const StructureId s = domain.AddStructure(name);
  const NodeId base = domain.AddNode(s, {x, 0.0, 0.0}, 3);
  domain.FixAll(base);
  const NodeId roof = domain.AddNode(s, {x, 0.0, 0.0}, 3);
  domain.Fix(roof, {Dof::kUy, Dof::kRz});
  domain.SetNodalMass(roof, Vector::Unit(3, 0) * m);
  domain.Emplace<elements::ZeroLengthSpring>(base, roof, Vector::Unit(3, 0) * k);
  return roof;
}

}  // namespace

Scene buildTwoOscillatorsScene(const TwoOscillatorsSettings& settings) {
  using P = TwoOscillators;
  Scene scene;
  scene.name = settings.variant == OscillatorVariant::kDamped ? "two-oscillators/D" : "two-oscillators/U";

  // --- 1. The buildings: A to the left of B along x ---------------------------
  const NodeId roof_a = AddOscillator(scene.domain, "A", 0.0, P::kMassA, P::kStiffnessA);
  const NodeId roof_b = AddOscillator(scene.domain, "B", 1.0, P::kMassB, P::kStiffnessB);
  scene.pdelta = false;  // no gravity axial forces
  scene.assembly.condense_massless = true;

  // --- 2. Damping: c = alpha m, alpha = 2 zeta omega per building (variant D) --
  scene.damping = RayleighDamping{0.0, 0.0};
  if (settings.variant == OscillatorVariant::kDamped) {
    scene.structure_damping["A"] = RayleighDamping{2.0 * P::kZeta * std::sqrt(P::kStiffnessA / P::kMassA), 0.0};
    scene.structure_damping["B"] = RayleighDamping{2.0 * P::kZeta * std::sqrt(P::kStiffnessB / P::kMassB), 0.0};
  }

  // --- 3. The contact: approach uA - uB (normal +x from A to B), gap 5 mm -------
  InterfaceSpec contact{"AB", {}};
  PairSpec pair;
  pair.name = "AB";
  pair.a = AttachPoint::atNode(roof_a);
  pair.b = AttachPoint::atNode(roof_b);
  pair.normal = Vec3::UnitX();
  pair.gap = P::kGap;
  pair.normal_law = std::make_unique<materials::LinearElasticLaw>(settings.kc);
  contact.pairs.push_back(std::move(pair));
  scene.interfaces.push_back(std::move(contact));
  scene.coupled = true;

  // --- 4. Ground motion: u_g = 0.01 exp(-2t) sin(4 pi t) along x ---------------
  scene.ground.push_back(makeExcitation(std::make_shared<AnalyticDecayingSine>(), Vec3::UnitX()));

  // --- 5. Analysis -------------------------------------------------------------
  scene.analysis.integrator = settings.integrator;
  scene.analysis.transient.dt = settings.dt;
  scene.analysis.transient.duration = settings.duration;
  scene.analysis.transient.step_control = settings.step_control;
  scene.analysis.lcp_solver = settings.lcp_solver;
  scene.output.history_interval = settings.history_interval;
  return scene;
}

}  // namespace abut::models
