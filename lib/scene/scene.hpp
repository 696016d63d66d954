#pragma once
// Scene: everything one analysis needs, as a user builds it in a C++ model script
// (apps/examples/) or as the scene-file reader (lib/io/scene_file.hpp) builds it:
// the Domain (structures, nodes, elements, rigid slabs, masses, gravity axial
// forces), P-Delta on/off, damping, interfaces (pairs of attachment points on two
// structures with their normal and tangential laws), ground motions, the analysis
// settings and the recorders. RunScene() (lib/scene/scene_runner.hpp) runs it.
//
// Interface pair kinematics (DESIGN.md section 1): point a on the first
// structure, b on the second, unit normal n from a towards b, tangents t_k
// (orthogonal to n):
//     approach  z_N = n . (u_a - u_b),   penetration d = z_N - gap
//     slip      z_T,k = t_k . (u_a - u_b)
//     forces    -p n - q_k t_k on a,  +p n + q_k t_k on b
// An attachment point is a node (its translations) or a point of a rigid slab
// (ux, uy of the slab's rigid in-plane motion at that point; the normal and the
// tangents must then be horizontal).
//
// Units: kN, m, s, tonne.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contact/contact_problem.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/core/parameter_set.hpp"
#include "lib/ground/ground_motion.hpp"
#include "lib/model/assembly.hpp"
#include "lib/model/damping.hpp"
#include "lib/model/domain.hpp"
#include "lib/recorders/peak_interpolation.hpp"
#include "materials/normal_law.hpp"
#include "materials/tangential_law.hpp"

namespace abut::inline scene {

struct AttachPoint {
  std::optional<NodeId> node;
  std::optional<SlabId> slab;
  Vec3 point = Vec3::Zero();  // for a slab point [m]

  static AttachPoint atNode(NodeId n) { return {n, std::nullopt, Vec3::Zero()}; }
  static AttachPoint onSlab(SlabId s, const Vec3& p) { return {std::nullopt, s, p}; }
};

struct PairSpec {
  std::string name;
  AttachPoint a, b;
  Vec3 normal = Vec3::UnitX();  // unit, from a towards b
  std::vector<Vec3> tangents;   // 0, 1 or 2 unit vectors orthogonal to the normal
  double gap = 0.0;             // [m]; negative = initial overlap
  std::unique_ptr<materials::NormalLaw> normal_law;
  std::unique_ptr<materials::TangentialLaw> tangential_law;  // null iff no tangents
};

struct InterfaceSpec {
  std::string name;
  std::vector<PairSpec> pairs;
};

struct AnalysisSpec {
  std::string integrator = "houbolt";  // a name of integrators/integrator_registry.hpp
  ParameterSet integrator_options;     // its options, e.g. {"beta": 0.25}
  TransientOptions transient;          // dt, duration, step control, event tolerance
  std::string lcp_solver = "lemke";    // a name of contact/lcp_solver_registry.hpp
  ParameterSet lcp_solver_options;     // its options, e.g. {"tolerance": 1e-12}
  contact::ContactProblem::Options contact;
  // Each segment of a pair's normal law is an unknown of the per-step LCP (dense):
  // a law with more segments than this is refused before the run (a 100000-point
  // curve would take gigabytes).
  int max_law_segments = 500;
};

struct OutputSpec {
  double history_interval = 0.002;  // [s], 0 or <= dt = every step, else a multiple of dt
  // Off unless asked for: most runs need only the envelopes, and for a small scene
  // recording and writing every sample costs more than the analysis.
  bool record_history = false;
  // Per structure and slab level (rigid slabs by height): the peak interstorey drift
  // ratios and absolute floor accelerations (StructureResult::storeys). Off by
  // default: four more quantities per storey and step.
  bool storey_peaks = false;
  // How the envelopes place a peak that falls between two samples: by the parabola
  // through the three samples around it (the default), or the largest sample.
  PeakEstimate peaks = PeakEstimate::kInterpolated;
  // History rows x columns beyond this are refused before the run (lib/scene/run_size.hpp):
  // 2e7 values are 160 MB in memory and about 300 MB of history.csv.
  double max_history_values = 2e7;
};

struct Scene {
  std::string name = "scene";
  Domain domain;
  bool pdelta = true;         // include the geometric stiffness of the Domain's axial forces
  AssemblyOptions assembly;   // include_geometric is overridden by `pdelta`
  DampingModel damping = ModalDamping{};
  // Per-structure damping by structure name, replacing `damping` for that structure.
  std::map<std::string, DampingModel> structure_damping;
  std::vector<InterfaceSpec> interfaces;  // empty: uncoupled structures
  bool coupled = true;        // false: ignore the interfaces (the uncoupled run of the same scene)
  std::vector<GroundExcitation> ground;
  AnalysisSpec analysis;
  OutputSpec output;
};

}  // namespace abut::scene
