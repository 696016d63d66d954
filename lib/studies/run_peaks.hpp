#pragma once
// The peaks of one run as named numbers, one per column of a study's results
// (lib/batch): per structure "<structure>.Hx", ".Hy", ".Mz" (peak base forces, kN,
// kNm) and ".Ux", ".Uy", ".Rz" (peak roof displacements, m, rad); per pair
// "<pair>.N", ".T" (peak forces, kN), ".penetration" (largest, m, >= 0),
// ".impacts" (count), ".contact_time" (s), ".impulse" (kN s) and ".fracture_time"
// (s, NaN when the law never broke); with OutputSpec::storey_peaks per
// storey k of a structure "<structure>.storey<k>.drift_x", ".drift_y" (peak
// interstorey drift ratios), ".acc_x", ".acc_y" (peak absolute floor
// accelerations, m/s^2) and ".shear_x", ".shear_y" (peak storey shears, kN), after
// its roof columns. Per ground motion k (0-based, as in
// /ground_motions/<k>) scaled to a target intensity (lib/ground/record_scaling.hpp)
// "ground<k>.scale_factor", ".pga" (of the scaled record, m/s^2) and ".target"
// (the target PGA or Sa, m/s^2), after the pairs. The values are those summary.json
// reports for the same run (lib/io/summary_json.hpp), bit for bit.
#include <string>
#include <vector>

#include "lib/scene/scene.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut::inline studies {

struct RunPeak {
  std::string name;
  double value = 0.0;
  bool integer = false;  // a count (impacts)
};

struct RunPeakColumn {
  std::string name;
  bool integer = false;
};

// The peaks of a result, in column order: structures, then pairs (none uncoupled), then scaled motions.
[[nodiscard]] std::vector<RunPeak> runPeaksOf(const SceneResult& result);
// The columns a run of `scene` has, in the same order, pairs included even when the
// scene is uncoupled (their cells are then empty).
[[nodiscard]] std::vector<RunPeakColumn> runPeakColumnsOf(const Scene& scene);
// Its two parts: the structures' columns (from the domain) and the pairs' (from the interfaces).
// `storeys`: with the storey columns (one level per slab of a structure).
[[nodiscard]] std::vector<RunPeakColumn> structurePeakColumnsOf(const Domain& domain, bool storeys);
[[nodiscard]] std::vector<RunPeakColumn> pairPeakColumnsOf(const Scene& scene);
// The scaled ground motions' columns.
[[nodiscard]] std::vector<RunPeakColumn> groundPeakColumnsOf(const Scene& scene);

}  // namespace abut::studies
