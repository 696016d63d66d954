#pragma once
// City block: a row of N adjacent buildings of S storeys along X, the scaling
// scene of issue 6. Building i (0-based) occupies x in [i L_x, (i+1) L_x],
// y in [0, L_y]; neighbours share the facade line x = (i+1) L_x (the gap is a
// clearance parameter only, as in ../shared/scenes/liolios-two-buildings.md).
//
// Each building: a 2 x 3 grid of columns (x in {x0, x1}, y in {0, L_y/2, L_y}),
// 3D Euler-Bernoulli frame elements storey by storey (fixed bases), perimeter
// beams at every floor, a rigid slab per floor (mass m_s, polar inertia
// m_s (L_x^2 + L_y^2)/12 at the plan centre) to which the floor's column tops are
// slaved; massless DOFs condensed, so 3 DOF (Ux, Uy, Rz) per storey. Gravity axial
// forces for P-Delta: each column carries 1/6 of the weight of the floors above.
// 5 % modal damping per building.
//
// Variation along the row (deterministic, so runs are reproducible): column side
// a_i = a (1 + 0.25 ((i mod 3) - 1)), floor mass m_s (1 + 0.2 ((i mod 2) ? 1 : -1)),
// so neighbours have different periods and pound; interface i|i+1 has gap
// g_i = g (1 + 0.5 sin(1.7 i)) and normal stiffness k_i = k_c (1 + 0.5 cos(1.3 i)).
//
// Interface i|i+1: `pairs_per_storey` pairs (2 or 3) per floor on the common
// facade at y = L_y (j + 0.5) / pairs_per_storey, on the two floor slabs; normal +X
// (from building i to i+1), tangent +Y; linear elastic no-tension normal law k_i,
// Coulomb friction f with elastic stick k_t = k_i.
//
// Rows of `row_length` (0: one row of N): buildings i and i+1 with (i+1) a multiple
// of it stand apart (no interface between them), and the variation above uses the
// index within the row, so N = m * row_length gives m identical, independent rows.
// That separates the cost of the implementation (it must be m times that of one
// row) from the physics of longer rows (longer chains of pounding buildings).
//
// Ground motion: u_g = u0 exp(-2t) sin(4 pi t) along X (lib/ground/ground_motion_analytic_decaying_sine.hpp).
// Units: kN, m, s, tonne.
#include "lib/scene/scene.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut::models {

struct CityBlockSpec {
  int buildings = 10;            // N, 1 ... 100
  int storeys = 10;              // S, 1 ... 20
  int pairs_per_storey = 3;      // 2 or 3
  int row_length = 0;            // 0: one row; else independent rows of this many (N a multiple)
  double storey_height = 3.2;    // [m]
  double bay_x = 8.0;            // L_x [m]
  double bay_y = 12.0;           // L_y [m]
  double column_side = 0.5;      // a [m] (square columns)
  double floor_mass = 90.0;      // m_s [t]
  double gap = 0.004;            // g [m]
  double contact_stiffness = 1e6;  // k_c [kN/m]
  double friction = 0.3;         // f (0: frictionless pairs with a tangent row still)
  double u0 = 0.02;              // ground displacement amplitude [m]
  bool pdelta = true;
  // Analysis defaults (Scene::analysis can be changed afterwards).
  std::string integrator = "houbolt";
  double dt = 0.001;             // [s]
  double duration = 5.0;         // [s]
};

// Throws InputError for N outside 1..100, S outside 1..20, pairs_per_storey not 2
// or 3, row_length < 0 or not dividing N, non-positive sizes, masses, stiffnesses or dt.
Scene buildCityBlock(const CityBlockSpec& spec);

// What the per-step work holds in memory for a prepared city block (exact counts
// of what lib/analysis/effective_stiffness.hpp stores): the dense Cholesky factors of the
// buildings (sum of n_b^2 doubles), Phi = K_hat^-1 B (its structural nonzeros: a
// column touches two buildings) and W (entries whose columns share a building).
struct CityBlockStatistics {
  int pairs = 0;
  int dof = 0;
  long factor_bytes = 0;  // factors + Phi + W
};
CityBlockStatistics cityBlockStatisticsOf(const PreparedScene& prepared);

}  // namespace abut::models
