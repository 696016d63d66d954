#pragma once
// The seed paper's example: two adjacent one-storey RC buildings A (symmetric)
// and B (asymmetric), frictional pounding with crushing/fracture on their common
// facade, P-Delta, the ground displacement u0 exp(-2t) sin(4 pi t) along X.
// Specification: ../shared/scenes/liolios-two-buildings.md (geometry calibrated to
// the paper's uncoupled Table 1 row). The builder in the .cpp reads top to bottom
// as a worked example and is the template for modelling other buildings.
#include <string>
#include <vector>

#include "lib/scene/scene.hpp"

namespace abut::models {

// One case of the spec's section 9.
struct LioliosCase {
  std::string id = "C-H-0";
  bool contact = true;
  bool pdelta = true;
  double gap = 0.0;              // [m]
  bool fracture_memory = false;  // normal law variant 'fracture_memory' (else 'holonomic')
};

// U0, U1, C-H-{0,2,5,10,20}, C-F-{0,2,5,10,20}.
const std::vector<LioliosCase>& lioliosCases();
// Throws InputError for an unknown id.
LioliosCase lioliosCaseById(const std::string& id);

struct LioliosSettings {
  std::string integrator = "houbolt";
  double dt = 0.001;        // [s]
  double duration = 5.0;    // [s]
  StepControl step_control = StepControl::kAccept;
  std::string lcp_solver = "lemke";
  double history_interval = 0.002;  // [s]
};

// The paper's Table 1 (section 11 of the spec).
struct Table1Row {
  double HxA, HyA, MzA, HxB, HyB, MzB;
};
constexpr Table1Row kPaperUncoupled{902.0, 0.0, 0.0, 3071.9, 588.3, 12161.0};
constexpr Table1Row kPaperCoupled{784.8, 87.3, 438.7, 3302.5, 403.1, 11543.4};

Scene buildLioliosScene(const LioliosCase& c, const LioliosSettings& settings = {});

}  // namespace abut::models
