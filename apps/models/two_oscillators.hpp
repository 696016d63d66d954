#pragma once
// The smallest pounding scene: two single-storey buildings A and B, one
// horizontal DOF each, one frictionless contact pair between them
// (../shared/scenes/two-oscillators.md; scene file scenes/two-oscillators.json).
//
//   A: m_A = 100 t, k_A = 40000 kN/m (omega_A = 20 rad/s)
//   B: m_B = 300 t, k_B = 60000 kN/m (omega_B = 14.142 rad/s)
//   contact: approach uA - uB, gap 5 mm, N = k_c max(uA - uB - gap, 0)
//   ground: u_g = 0.01 exp(-2t) sin(4 pi t) m along x under both
//
// Variant D (default): 5 % mass-proportional Rayleigh damping per building,
// c = alpha m with alpha = 2 zeta omega; k_c = 1e6 kN/m. Variant U: no damping,
// any k_c.
//
// Each building is a base node (fixed) and a roof node joined by a zero-length
// spring along x (2D nodes at one point: ux, uy, rz; uy and rz of the roof fixed), the mass
// on the roof's ux. Units kN, m, s, t.
#include <string>

#include "lib/scene/scene.hpp"

namespace abut::models {

enum class OscillatorVariant { kDamped, kUndamped };  // D, U of the spec

struct TwoOscillators {
  static constexpr double kMassA = 100.0, kStiffnessA = 40000.0;  // [t], [kN/m]
  static constexpr double kMassB = 300.0, kStiffnessB = 60000.0;
  static constexpr double kGap = 0.005;   // [m]
  static constexpr double kZeta = 0.05;   // variant D
  static constexpr double kContactStiffness = 1.0e6;  // [kN/m], variant D
};

struct TwoOscillatorsSettings {
  OscillatorVariant variant = OscillatorVariant::kDamped;
  double kc = TwoOscillators::kContactStiffness;  // [kN/m] > 0
  std::string integrator = "houbolt";
  double dt = 0.0005;       // [s]
  double duration = 5.0;    // [s]
  StepControl step_control = StepControl::kLocate;
  std::string lcp_solver = "lemke";
  double history_interval = 0.002;  // [s]
};

Scene buildTwoOscillatorsScene(const TwoOscillatorsSettings& settings = {});

}  // namespace abut::models
