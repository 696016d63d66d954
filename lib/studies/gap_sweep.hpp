#pragma once
// Gap study: how the pounding of adjacent structures changes with the clearance
// between them, and which clearance the code rules would require.
//
// RunGapSweep(scene, gaps) runs the scene once UNCOUPLED (its interfaces ignored,
// everything else as set, e.g. with P-Delta) as the reference, then COUPLED once
// for every gap g (every pair of every interface gets gap = g; the geometry is not
// moved). Per gap it returns each structure's peak base forces Hx, Hy, Mz (peaks
// of absolute values, kN and kNm) and their influence coefficients
//
//     c = (Q_coupled - Q_uncoupled) / Q_uncoupled,
//
// undefined (std::nullopt) when Q_uncoupled is zero to round-off: |Q_u| <=
// kZeroPeakRelative * max(Hx_u, Hy_u) of that structure (times 1 m for Mz), e.g. Hy
// and Mz of a symmetric building shaken along a symmetry axis.
//
// Separation from the uncoupled run, per pair (DESIGN.md section 1: approach
// z_N = n . (u_a - u_b)): each side's displacement along the normal at its own
// attachment point (any floor, any slab point or node), u_a(t) = n . u_a(t) and
// u_b(t) = n . u_b(t), recorded at every step, their peaks |u_a|max, |u_b|max, and
// the code rules of lib/studies/separation_rules.hpp with the dominant periods of the two
// structures (the mode with the largest effective mass along n, of each structure
// alone, with the damping ratio of that structure's own damping, else the scene's). The exact clearance that
// avoids contact is max_t z_N(t) of the uncoupled run (no contact at a gap g
// means the coupled run IS the uncoupled one, so contact occurs iff g < max z_N):
// the ground truth against which the rules are judged. The smallest swept gap
// without contact should be the first swept gap >= that value.
//
// Requirement: each pair joins two different structures.
#include <optional>
#include <string>
#include <vector>

#include "lib/scene/scene.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/separation_rules.hpp"

namespace abut::inline studies {

constexpr double kZeroPeakRelative = 1e-9;

struct BasePeaks {
  std::string structure;
  double Hx = 0.0, Hy = 0.0, Mz = 0.0;  // [kN, kN, kNm]
};
struct BaseInfluence {
  std::string structure;
  std::optional<double> Hx, Hy, Mz;  // [-]; nullopt: uncoupled value zero
};

[[nodiscard]] BasePeaks basePeaksOf(const StructureResult& s);
[[nodiscard]] std::vector<BasePeaks> basePeaksOf(const SceneResult& r);
// c = (coupled - uncoupled)/uncoupled, nullopt when |uncoupled| <= kZeroPeakRelative * scale.
[[nodiscard]] std::optional<double> influenceCoefficient(double coupled, double uncoupled, double scale);
[[nodiscard]] BaseInfluence influenceCoefficients(const BasePeaks& coupled, const BasePeaks& uncoupled);

struct PairSeparation {
  std::string pair, structure_a, structure_b;
  double u_a = 0.0, u_b = 0.0;  // peak |displacement along n| at the pair point, each structure alone [m]
  double T_a = 0.0, T_b = 0.0;  // dominant periods along n [s]
  double zeta_a = 0.0, zeta_b = 0.0;
  SeparationRules rules;        // ABS, SRSS, DDC [m]
  double max_approach = 0.0;    // max_t z_N(t), uncoupled [m] (negative: the points never close)
  double time = 0.0;            // when [s]
  double exact() const { return max_approach > 0.0 ? max_approach : 0.0; }
};

// Runs `prepared` uncoupled (its result in `uncoupled`, if given) and measures the
// separation of every pair. Throws InputError if a pair joins a structure to itself.
[[nodiscard]] std::vector<PairSeparation> UncoupledSeparation(const PreparedScene& prepared,
                                                              SceneResult* uncoupled = nullptr);

struct GapSweepPoint {
  double gap = 0.0;  // [m]
  std::vector<BasePeaks> peaks;
  std::vector<BaseInfluence> influence;
  std::vector<int> impacts;          // per pair
  std::vector<double> peak_normal;   // per pair [kN]
  std::vector<double> contact_time;  // per pair [s]
  bool contact() const;
};

struct GapSweepResult {
  std::vector<BasePeaks> uncoupled;
  std::vector<GapSweepPoint> points;
  // The smallest swept gap without contact there and at every larger swept gap.
  std::optional<double> smallest_gap_without_contact;
  std::vector<PairSeparation> separation;
  // Governing requirements (largest over the pairs) [m].
  double exact = 0.0, abs = 0.0, srss = 0.0, ddc = 0.0;
  std::vector<std::string> warnings;  // of the coupled runs' step (SceneResult::warnings)
};

// Throws InputError if the scene has no interface pair or `gaps` is empty. The
// scene's gaps and output settings are restored on return (also on throw).
[[nodiscard]] GapSweepResult RunGapSweep(Scene& scene, const std::vector<double>& gaps);

// "FROM:TO:STEP" [m], FROM <= TO, STEP > 0, at most 10000 gaps; the gaps are
// FROM + k STEP up to TO (TO included within 1e-9 STEP). Errors name `source`
// and `field`.
[[nodiscard]] std::vector<double> parseGapRange(const std::string& text, const std::string& source,
                                                const std::string& field);

}  // namespace abut::studies
