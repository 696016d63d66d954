#pragma once
// Elastic frame cross-sections.
//
// An ElasticSection holds the stiffness data of a 3D Euler-Bernoulli beam-column
// in its local axes (x along the member, y and z the principal axes of the
// section):
//
//     E  Young's modulus [kN/m^2]        G  shear modulus [kN/m^2]
//     A  area [m^2]
//     Iz second moment about local z [m^4]: bending in the local x-y plane
//        (deflection v along local y, rotation theta_z)
//     Iy second moment about local y [m^4]: bending in the local x-z plane
//     J  Saint-Venant torsion constant [m^4]
//
// rectangularSection(dy, dz, E, G) for a solid rectangle with side dy along local
// y and dz along local z:
//
//     A = dy dz,  Iz = dz dy^3 / 12,  Iy = dy dz^3 / 12,
//     J = a b^3 (1/3 - 0.21 (b/a) (1 - (b/a)^4 / 12)),  a = max(dy, dz), b = min(dy, dz)
//
// (Roark's Formulas for Stress and Strain, table of torsion constants, solid
// rectangle; the approximation is within about 0.5 % of the exact series.)
// Units: kN, m.
#include <string>

namespace abut::materials {

struct ElasticSection {
  double E = 0.0;   // [kN/m^2], > 0
  double G = 0.0;   // [kN/m^2], > 0
  double A = 0.0;   // [m^2], > 0
  double Iy = 0.0;  // [m^4], > 0
  double Iz = 0.0;  // [m^4], > 0
  double J = 0.0;   // [m^4], > 0

  // Throws InputError (source "<api>", field `where`.<member>) unless every
  // member is finite and > 0.
  void Validate(const std::string& where = "ElasticSection") const;
};

// Saint-Venant torsion constant of a solid rectangle with sides s1, s2 > 0 (any
// order), Roark's formula above.
[[nodiscard]] double rectangleTorsionConstant(double s1, double s2);

// Solid rectangle dy (along local y) by dz (along local z) of an elastic material.
[[nodiscard]] ElasticSection rectangularSection(double dy, double dz, double E, double G);

}  // namespace abut::materials
