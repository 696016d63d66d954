// A user's model script outside the library: it defines an element class of its
// own (a storey shear spring between two 3D nodes) and uses it in a model built
// with the installed abut, then checks the model's period against the closed form
// T = 2 pi sqrt(m / k) and its torsional period against sqrt(J / k_theta).
#include <abut/lib/model/assembly.hpp>
#include <abut/lib/model/domain.hpp>
#include <abut/lib/model/modal_analysis.hpp>
#include <cmath>
#include <cstdio>
#include <memory>

namespace {

// Storey shear spring: lateral stiffnesses kx, ky and torsional stiffness kt
// between a base node and a top node (6 DOFs each, global axes). The stiffness is
// k [1 -1; -1 1] on each of (ux), (uy), (rz) of the two nodes.
class StoreyShearSpring final : public abut::elements::Element {
 public:
  StoreyShearSpring(abut::NodeId base, abut::NodeId top, double kx, double ky, double kt)
      : Element({base, top}, 6, "StoreyShearSpring"), k_{kx, ky, kt} {}

 private:
  abut::Matrix DoStiffness(const abut::elements::ElementGeometry&) const override {
    abut::Matrix K = abut::Matrix::Zero(12, 12);
    const int dofs[3] = {0, 1, 5};  // ux, uy, rz
    for (int i = 0; i < 3; ++i) {
      const int a = dofs[i], b = 6 + dofs[i];
      K(a, a) += k_[i], K(b, b) += k_[i], K(a, b) -= k_[i], K(b, a) -= k_[i];
    }
    return K;
  }
  double k_[3];
};

}  // namespace

int main() {
  using namespace abut;
  const double kx = 4.0e4, ky = 6.0e4, kt = 2.0e6, m = 100.0, J = 2500.0;  // kN/m, kNm/rad, t, t m^2
  Domain domain;
  const StructureId s = domain.AddStructure("tower");
  const NodeId base = domain.AddNode(s, {0, 0, 0});
  domain.FixAll(base);
  const NodeId top = domain.AddNode(s, {0, 0, 3});
  domain.Fix(top, {Dof::kUz, Dof::kRx, Dof::kRy});  // the spring has no stiffness there
  domain.AddElement(std::make_unique<StoreyShearSpring>(base, top, kx, ky, kt));
  domain.AddRigidSlab(s, {0, 0, 3}, {top}, m, J);
  const ReducedModel model = Assemble(domain);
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
