#pragma once
// Is a fixed time step coarse against what the scene contains? A step that is
// too large for the contacts gives peak contact forces that are far off with no
// sign of it (a row of 1-, 3- and 5-storey buildings under El Centro,
// scenes/row-of-three.json, T_c = 33 ms: pair B2|B3 f1's peak N is 570 kN at
// dt = 5 ms, 1645 kN at 1 ms, 1695 kN at 0.1 ms); this check says so before the run.
//
// Contact period of a pair: while it is closed the two points oscillate against
// the contact spring with period
//
//     T_c = 2 pi sqrt(m_eff / k),   1 / m_eff = b_N^T M^-1 b_N,
//
// k the stiffest segment of the normal law (PiecewiseLinearForm::maxAbsSlope) and
// m_eff the apparent mass of the pair: b_N^T M^-1 b_N is the relative acceleration
// of the two points along n per unit pair force, so 1/m_eff = 1/m_a + 1/m_b with
// each body's mobility at its point (a slab point off the mass centre adds its
// rotation, r^2 / J). The structures' stiffness is neglected against k (k >> the
// storey stiffness for pounding), which shortens nothing.
// Shortest mode: T_min, the shortest period of each structure alone (K + G with
// P-Delta); the integrator's period error grows with (dt/T)^2 (integrators/accuracy.hpp).
//
// Criterion (kStepsPerPeriod = 10): warn if dt > T_c / 10 for some pair (coupled
// runs), or dt > T_min / 10 for some structure; an impact lasts about T_c / 2, so
// fewer than ~5 steps resolve it badly. The warning names the worst pair or
// structure, the step that would meet the criterion and `--tolerance` (step
// doubling, lib/studies/step_doubling.hpp) for an error estimate.
#include <string>
#include <vector>

#include "lib/scene/scene_runner.hpp"

namespace abut::inline scene {

constexpr double kStepsPerPeriod = 10.0;

struct ContactPeriod {
  std::string pair;
  double m_eff = 0.0;   // [t]
  double k = 0.0;       // [kN/m]
  double period = 0.0;  // T_c [s]
};
struct ShortestMode {
  std::string structure;
  double period = 0.0;  // T_min [s]
};
struct StepSizeScales {
  std::vector<ContactPeriod> contact;  // pairs with a stiffness and a mass at both points
  std::vector<ShortestMode> modes;     // one per structure
};

// The periods above (independent of dt); `periods` per structure, ascending (ModalAnalysis).
[[nodiscard]] StepSizeScales stepSizeScalesOf(const PreparedScene& prepared, const std::vector<Vector>& periods);

// The warnings for the analysis' dt and integrator (empty: dt is fine); `coupled`
// false skips the contacts.
[[nodiscard]] std::vector<std::string> stepSizeWarnings(const StepSizeScales& scales, const AnalysisSpec& analysis,
                                                        bool coupled);

}  // namespace abut::scene
