#include "lib/studies/run_peaks.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "lib/ground/record_scaling.hpp"

namespace abut::inline studies {

namespace {

constexpr const char* kStructureQuantities[] = {"Hx", "Hy", "Mz", "Ux", "Uy", "Rz"};
constexpr const char* kStoreyQuantities[] = {"drift_x", "drift_y", "acc_x", "acc_y", "shear_x", "shear_y"};
constexpr const char* kPairQuantities[] = {"N",       "T", "penetration", "impacts", "contact_time",
                                           "impulse", "fracture_time"};
constexpr const char* kScalingQuantities[] = {"scale_factor", "pga", "target"};

}  // namespace

std::vector<RunPeak> runPeaksOf(const SceneResult& result) {
  std::vector<RunPeak> peaks;
  for (const auto& s : result.structures) {
    const Envelope* e[] = {&s.Hx, &s.Hy, &s.Mz, &s.Ux, &s.Uy, &s.Rz};
    for (int i = 0; i < 6; ++i) peaks.push_back({s.name + "." + kStructureQuantities[i], e[i]->peak, false});
    for (const auto& st : s.storeys) {
      const Envelope* q[] = {&st.drift_x, &st.drift_y, &st.acc_x, &st.acc_y, &st.shear_x, &st.shear_y};
      for (int i = 0; i < 6; ++i)
        peaks.push_back({fmt::format("{}.storey{}.{}", s.name, st.level, kStoreyQuantities[i]), q[i]->peak, false});
    }
  }
  for (const auto& p : result.pairs) {
    peaks.push_back({p.name + ".N", p.N.peak, false});
    peaks.push_back({p.name + ".T", p.T.peak, false});
    // As summary.json: the largest penetration, 0 when the pair never closed.
    peaks.push_back({p.name + ".penetration", std::max(0.0, p.penetration.max), false});
    peaks.push_back({p.name + ".impacts", static_cast<double>(p.impacts), true});
    peaks.push_back({p.name + ".contact_time", p.contact_time, false});
    peaks.push_back({p.name + ".impulse", p.impulse, false});
    peaks.push_back({p.name + ".fracture_time", p.fracture_time, false});  // NaN (NULL): never broke
  }
  for (std::size_t k = 0; k < result.ground_motions.size(); ++k) {
    const auto& g = result.ground_motions[k];
    if (!g.scaling) continue;
    const double values[] = {g.scaling->factor, g.pga.value_or(0.0), g.scaling->target.value};
    for (int i = 0; i < 3; ++i) peaks.push_back({fmt::format("ground{}.{}", k, kScalingQuantities[i]), values[i], false});
  }
  return peaks;
}

std::vector<RunPeakColumn> structurePeakColumnsOf(const Domain& domain, bool storeys) {
  std::vector<int> slabs(static_cast<std::size_t>(domain.numStructures()), 0);
  for (int k = 0; k < domain.numSlabs(); ++k) ++slabs[static_cast<std::size_t>(domain.slabStructure(SlabId(k)).value)];
  std::vector<RunPeakColumn> columns;
  for (int k = 0; k < domain.numStructures(); ++k) {
    const std::string& name = domain.structure(StructureId(k)).name;
    for (const char* q : kStructureQuantities) columns.push_back({name + "." + q, false});
    if (storeys)
      for (int level = 1; level <= slabs[static_cast<std::size_t>(k)]; ++level)
        for (const char* q : kStoreyQuantities) columns.push_back({fmt::format("{}.storey{}.{}", name, level, q), false});
  }
  return columns;
}

std::vector<RunPeakColumn> runPeakColumnsOf(const Scene& scene) {
  std::vector<RunPeakColumn> columns = structurePeakColumnsOf(scene.domain, scene.output.storey_peaks);
  for (auto& c : pairPeakColumnsOf(scene)) columns.push_back(std::move(c));
  for (auto& c : groundPeakColumnsOf(scene)) columns.push_back(std::move(c));
  return columns;
}

std::vector<RunPeakColumn> groundPeakColumnsOf(const Scene& scene) {
  std::vector<RunPeakColumn> columns;
  for (std::size_t k = 0; k < scene.ground.size(); ++k)
    if (scene.ground[k].scaling || scene.ground[k].deferred_target)
      for (const char* q : kScalingQuantities) columns.push_back({fmt::format("ground{}.{}", k, q), false});
  return columns;
}

std::vector<RunPeakColumn> pairPeakColumnsOf(const Scene& scene) {
  std::vector<RunPeakColumn> columns;
  for (const auto& iface : scene.interfaces)
    for (std::size_t j = 0; j < iface.pairs.size(); ++j) {
      const auto& p = iface.pairs[j];
      // The pair's name as PreparedScene gives it.
      const std::string name = p.name.empty() ? fmt::format("{}/{}", iface.name, j + 1) : p.name;
      for (const char* q : kPairQuantities) columns.push_back({name + "." + q, std::string(q) == "impacts"});
    }
  return columns;
}

}  // namespace abut::studies
