#pragma once
// RunScene: assembles a Scene, sets its damping, builds the interface from the
// attachment points, runs the transient analysis and returns the envelopes and
// time histories an engineer reads: per structure the base shears Hx, Hy and the
// torque Mz about its reference point (mass centre) and the roof displacements
// Ux, Uy, Rz; per pair the normal force, tangential force and penetration, the
// number of impacts and the total contact time.
//
// PreparedScene keeps the assembled model, B and the interface so that several
// runs (coupled / uncoupled, gap sweeps, benchmarks) reuse the assembly.
// Every map it keeps (pair rows, B, roof and base rows) is sparse and built
// without any n-sized dense intermediate, so preparing a row of N buildings and
// each recorded step cost O(N), not O(N^2) (issue 6, city blocks).
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contact/interface.hpp"
#include "lib/model/modal_analysis.hpp"
#include "lib/model/reduced_model.hpp"
#include "lib/recorders/envelope_recorder.hpp"
#include "lib/recorders/history_recorder.hpp"
#include "lib/scene/scene.hpp"

namespace abut::inline scene {

// A storey of a structure: from the level below (the structure's base for the
// first) to a rigid slab, the slabs in the order of their master points' heights.
struct StoreyResult {
  int level = 0;               // 1 for the lowest slab
  double z = 0.0, height = 0.0;  // [m] the slab master's height and the storey's
  Envelope drift_x, drift_y;   // [-] interstorey drift ratio: (u_k - u_{k-1}) / height, of the slab masters
  Envelope acc_x, acc_y;       // [m/s^2] absolute acceleration of the slab master (relative + ground)
  // [kN] storey shear: the force the storey's elements carry across its mid-height,
  // minus the sum of their end forces at their lower nodes ((K + G) u), with the sign
  // of the base shear (storey 1 of a frame on its supports is Hx, Hy).
  Envelope shear_x, shear_y;
};

struct StructureResult {
  std::string name;
  Envelope Hx, Hy, Mz;  // [kN, kN, kNm] base forces about the reference point
  Envelope Ux, Uy, Rz;  // [m, m, rad] roof (top slab master, else top node)
  Vector periods;       // [s] of the structure alone (K + G when P-Delta is on)
  Vec3 centre;          // reference point
  double mass = 0.0;    // [t]
  std::vector<StoreyResult> storeys;  // with OutputSpec::storey_peaks only
};

struct PairResult {
  std::string name;
  double gap = 0.0;            // [m] the initial gap (input, reported with the results)
  Envelope N, T, penetration;  // [kN, kN, m]; T along the first tangent, force on b
  int impacts = 0;             // separate contact episodes
  double contact_time = 0.0;   // [s]
  double impulse = 0.0;        // [kN s] time integral of the normal force
  double fracture_time = std::nan("");  // [s] when the normal law first broke; NaN: never
};

// A ground motion of the scene as run: its name, the record file it was read from
// ("" for an analytic or inline one), direction, peak ground acceleration (of a
// tabulated record, after scaling) and how it was scaled to a target intensity
// (null: not scaled; lib/ground/record_scaling.hpp).
struct GroundMotionResult {
  std::string name, file;
  Vec3 direction = Vec3::UnitX();
  std::optional<double> pga;  // [m/s^2]
  std::shared_ptr<const RecordScaling> scaling;
};

struct SceneResult {
  std::string scene, integrator;
  double dt = 0.0;
  bool coupled = false;
  std::vector<StructureResult> structures;
  std::vector<PairResult> pairs;
  std::vector<GroundMotionResult> ground_motions;  // in the scene's order
  // dt coarse against the contact periods or the shortest mode (lib/scene/step_size_check.hpp);
  // the caller reports them (log, summary.json "warnings").
  std::vector<std::string> warnings;
  TransientStatistics stats;
  double cpu_seconds = 0.0;                  // the time-stepping loop alone
  std::unique_ptr<HistoryRecorder> history;  // null when OutputSpec::record_history is off

  const StructureResult& structure(const std::string& name) const;
};

struct StepSizeScales;  // lib/scene/step_size_check.hpp

// An assembled scene, ready to run many times.
class PreparedScene {
 public:
  explicit PreparedScene(const Scene& scene);
  // `scene` with the assembled model, interface rows and periods of `same_structures`,
  // which must have been prepared from a scene with the same structures, damping
  // and interface geometry (pair points, normals, tangents): only laws, gaps, ground
  // motions, analysis and output may differ. A study (lib/batch) prepares each
  // structural variant once; the runs are bit for bit those of PreparedScene(scene).
  PreparedScene(const PreparedScene& same_structures, const Scene& scene);

  // Runs with the scene's settings; `coupled` false ignores the interfaces.
  // `extra` (optional) also observes every committed step (e.g. a progress bar).
  SceneResult Run(bool coupled, Recorder* extra = nullptr) const;
  SceneResult Run() const { return Run(scene_.coupled); }

  const ReducedModel& model() const { return model_; }
  const Scene& scene() const { return scene_; }
  const SparseMatrix& B() const { return B_; }
  // The interface kinematic rows of every pair of every interface spec, in order;
  // sparse (a pair touches the DOFs of its two bodies only): bN n, bT n x n_t.
  struct PairRows {
    std::string name;
    SparseVector bN;
    SparseMatrix bT;
    const PairSpec* spec;
  };
  const std::vector<PairRows>& pairRows() const { return rows_; }
  // Per structure, its periods alone (ascending; K + G with P-Delta).
  const std::vector<Vector>& periods() const { return periods_; }
  // The step-size warnings a run with these analysis settings would carry.
  std::vector<std::string> stepSizeWarningsFor(const AnalysisSpec& analysis, bool coupled) const;
  // The scene's ground motions as run: a record with a target at a structure's period
  // (GroundExcitation::deferred_target) scaled to it with that structure's periods.
  const std::vector<GroundExcitation>& ground() const { return ground_; }

 private:
  // ground_ from the scene's motions and periods_; InputError("<api>",
  // "ground_motions[k].scale_to...") for a mode the structure lacks or a record of zeros.
  void ResolveGround();

  const Scene& scene_;
  ReducedModel model_;
  SparseMatrix K_eff_;
  std::vector<PairRows> rows_;
  SparseMatrix B_;
  std::vector<SparseRowMatrix> base_rows_;  // per structure 3 x n (Hx, Hy, Mz)
  std::vector<SparseRowMatrix> roof_rows_;  // per structure 3 x n (Ux, Uy, Rz)
  struct StoreyRows {
    double z = 0.0, height = 0.0;
    SparseVector drift_x, drift_y;  // (u_k - u_{k-1}) / height
    SparseVector ux, uy;            // the slab master's translations
    SparseVector shear_x, shear_y;  // storey shear: minus the lower-end forces of the elements across mid-height
    std::array<std::string, 6> names;  // "<structure>.storey<k>." drift_x, drift_y, acc_x, acc_y, shear_x, shear_y
  };
  // Per structure, by level; shared with the rebound copies (made once per structures).
  std::shared_ptr<const std::vector<std::vector<StoreyRows>>> storey_rows_;
  std::vector<Vector> periods_;
  std::vector<GroundExcitation> ground_;
  std::shared_ptr<const StepSizeScales> step_scales_;  // shared: PreparedScene stays copyable
};

// The history column (and envelope name) of a pair quantity: "N <pair>", "T <pair>",
// "pen <pair>", with the pair's name as in summary.json, so the two outputs agree.
[[nodiscard]] std::string pairColumnName(const std::string& quantity, const std::string& pair);

inline SceneResult RunScene(const Scene& scene) { return PreparedScene(scene).Run(); }

}  // namespace abut::scene
