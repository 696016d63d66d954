#pragma once
// FrameElement: straight two-node linear-elastic Euler-Bernoulli beam-column
// (no shear deformation, no rigid end zones), 3D (12 DOFs) or planar (6 DOFs).
//
// Local DOFs (axes from FrameTransformation: x along i->j, y from v_y, z = x cross y):
//   node i: u1 v1 w1 tx1 ty1 tz1, node j: u2 v2 w2 tx2 ty2 tz2
// Local elastic stiffness (Przemieniecki / McGuire et al. 2nd ed. eq. 4.34):
//   axial    EA/L [1 -1; -1 1] on (u1, u2)
//   torsion  GJ/L [1 -1; -1 1] on (tx1, tx2)
//   x-y bending (Iz) on (v1, tz1, v2, tz2):
//     EIz/L^3 [12 6L -12 6L; 6L 4L^2 -6L 2L^2; -12 -6L 12 -6L; 6L 2L^2 -6L 4L^2]
//   x-z bending (Iy) on (w1, ty1, w2, ty2): the same with the signs of the
//     L-terms of the coupling flipped (theta_y = -dw/dx).
// Geometric stiffness for the axial force N (tension positive, so a column in
// compression P has N = -P and loses stiffness):
//   String (default; the linear "P-Delta" form): N/L [1 -1; -1 1] on (v1, v2)
//     and on (w1, w2); nothing on rotations, no torsional (Wagner) term. A column
//     fixed at the base then gets -P/h on its top's two lateral translations.
//   Consistent (cubic shape functions): N/(30L) [36 3L -36 3L; 3L 4L^2 -3L -L^2;
//     -36 -3L 36 -3L; 3L -L^2 -3L 4L^2] on (v1, tz1, v2, tz2), its mirror on
//     (w1, ty1, w2, ty2); no torsional (Wagner) term.
// Mass (m_bar = mass per unit length [t/m]; zero by default = massless member):
//   Consistent: m_bar L/6 [2 1; 1 2] axially and (with r^2 = (Iy+Iz)/A) in
//     torsion; m_bar L/420 [156 22L 54 -13L; 22L 4L^2 13L -3L^2; 54 13L 156 -22L;
//     -13L -3L^2 -22L 4L^2] in x-y bending, its mirror in x-z bending.
//   Lumped: m_bar L/2 on each translation, nothing on rotations.
// Planar mode (Options::planar): the member lies in a plane z = const, nodes
// carry (ux, uy, rz); v_y = Z x e_x and the matrices are the in-plane subset of
// the 3D ones (exact: in-plane and out-of-plane DOFs decouple), Iz bends in-plane.
//
// endForces() (inherited) gives global end forces; localEndForces() the same in
// local axes: (N_i = -N, V_yi, V_zi, T_i, M_yi, M_zi, N_j = N, ...).
// Units: kN, m, s, tonne.
#include <memory>

#include "elements/element.hpp"
#include "elements/element_context.hpp"
#include "elements/frame_transformation.hpp"
#include "materials/elastic_section.hpp"

namespace abut::elements {

enum class FrameMass { kConsistent, kLumped };
enum class FrameGeometricStiffness { kString, kConsistent };

class FrameElement final : public Element {
 public:
  struct Options {
    double mass_per_length = 0.0;                                    // m_bar [t/m], >= 0
    FrameMass mass = FrameMass::kConsistent;                         // used when m_bar > 0
    FrameGeometricStiffness geometric = FrameGeometricStiffness::kString;
    bool planar = false;  // 2D member in the x-y plane, 3 DOFs per node; vy ignored
  };

  // 3D member i -> j with local y along vy (see FrameTransformation).
  FrameElement(NodeId i, NodeId j, const materials::ElasticSection& section, const Vec3& vy, Options options);
  FrameElement(NodeId i, NodeId j, const materials::ElasticSection& section, const Vec3& vy)
      : FrameElement(i, j, section, vy, Options{}) {}
  // Planar member (Options::planar forced on).
  static std::unique_ptr<FrameElement> planar(NodeId i, NodeId j, const materials::ElasticSection& section,
                                              Options options);
  static std::unique_ptr<FrameElement> planar(NodeId i, NodeId j, const materials::ElasticSection& section);
  // The "frames" kind of elements/element_registry.hpp: "nodes" [i, j], "section",
  // "planar", "mass_per_length", "mass", "geometric", "vy", "axial_force"
  // (docs/scene-format.md, section 4).
  static std::unique_ptr<Element> FromParameters(Parameters& params, ElementContext& context);

  const materials::ElasticSection& section() const { return section_; }
  const Options& options() const { return options_; }
  const FrameTransformation& transformation() const { return transformation_; }

  // Local-axis 12 x 12 matrices of the 3D member of length L.
  Matrix localStiffness(double L) const;
  Matrix localGeometricStiffness(double L, double axial_force) const;
  Matrix localMass(double L) const;

  // 12 local end forces (K_l + G_l(N)) T u for the global element displacements
  // u (numDofs() entries); for a planar member the 3D vector with the
  // out-of-plane entries zero.
  Vector localEndForces(const ElementGeometry& geometry, const Vector& u, double axial_force = 0.0) const;

 private:
  Matrix doStiffness(const ElementGeometry& geometry) const override;
  Matrix doMass(const ElementGeometry& geometry) const override;
  Matrix doGeometricStiffness(const ElementGeometry& geometry, double axial_force) const override;
  double doAxialForce(const ElementGeometry& geometry, const Vector& u) const override;

  FrameTransformation transformationFor(const ElementGeometry& geometry) const;
  // Local 12x12 -> global numDofs() x numDofs().
  Matrix toGlobal(const Matrix& a_local, const ElementGeometry& geometry) const;
  // Global element displacements -> 12 global 3D displacements.
  Vector expand(const Vector& u) const;

  materials::ElasticSection section_;
  FrameTransformation transformation_;
  Options options_;
};

}  // namespace abut::elements
