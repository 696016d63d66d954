#pragma once
// Rows of a study database without the per-run times (wall_s, analysis_s), which
// differ from run to run: what two studies of the same tasks must agree on.
#include <filesystem>
#include <vector>

#include "lib/io/study_database.hpp"

namespace abut::testing {

inline std::vector<StudyRow> timelessRows(const std::filesystem::path& db) {
  const StudyDatabase d = StudyDatabase::OpenExisting(db);
  std::size_t wall = 0;
  while (d.columns()[wall].name != "wall_s") ++wall;
  auto rows = d.rows();
  for (auto& r : rows) r.values[wall] = r.values[wall + 1] = std::monostate{};  // wall_s, analysis_s
  return rows;
}

}  // namespace abut::testing
