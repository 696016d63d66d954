// A user's model script outside the library: it defines an element class of its
// own (storey_shear_spring.hpp, which passes the library's Element contract:
// storey_shear_spring_test.cpp) and uses it in a model built with the installed
// abut, then checks the model's period against the closed form
// T = 2 pi sqrt(m / k) and its torsional period against sqrt(J / k_theta).
#include <cmath>
#include <cstdio>
#include <memory>

#include "lib/model/assembly.hpp"
#include "lib/model/domain.hpp"
#include "lib/model/modal_analysis.hpp"
#include "storey_shear_spring.hpp"

int main() {
  using namespace abut;
  const double kx = 4.0e4, ky = 6.0e4, kt = 2.0e6, m = 100.0, J = 2500.0;  // kN/m, kNm/rad, t, t m^2
  Domain domain;
  const StructureId s = domain.AddStructure("tower");
  const NodeId base = domain.AddNode(s, {0, 0, 0});
  domain.FixAll(base);
  const NodeId top = domain.AddNode(s, {0, 0, 3});
  domain.Fix(top, {Dof::kUz, Dof::kRx, Dof::kRy});  // the spring has no stiffness there
  domain.AddElement(std::make_unique<my::StoreyShearSpring>(base, top, kx, ky, kt));
  domain.AddRigidSlab(s, {0, 0, 3}, {top}, m, J);
  const ReducedModel model = assemble(domain);
  const ModalResult modes = ModalAnalysis(model);
  const double pi = 3.14159265358979323846;
  const double expected[3] = {2 * pi * std::sqrt(m / kx), 2 * pi * std::sqrt(m / ky), 2 * pi * std::sqrt(J / kt)};
  // Modes come in ascending frequency: the longest period (sway along x) first.
  const double sorted[3] = {expected[0], expected[1], expected[2]};
  std::printf("my_model: %d DOFs, periods", model.size());
  bool ok = model.size() == 3 && modes.periods.size() == 3;
  for (int i = 0; ok && i < 3; ++i) {
    std::printf(" %.6f (expected %.6f)", modes.periods(i), sorted[i]);
    ok = std::abs(modes.periods(i) - sorted[i]) <= 1e-9 * sorted[i];
  }
  std::printf("\n");
  return ok ? 0 : 1;
}
