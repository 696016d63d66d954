#pragma once
// Reporting a gap study (lib/studies/gap_sweep.hpp), shared by `abut sweep` and
// `abut example liolios --sweep-gap`: the printed tables, gap-sweep.csv, the
// "gap_sweep" object of summary.json and the gap-sweep.png figure.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "lib/io/gnuplot.hpp"
#include "lib/studies/gap_sweep.hpp"

namespace abut::cli {

// `reference` describes the uncoupled run, e.g. "U1 (each building alone, with P-Delta)".
std::string formatGapSweep(const GapSweepResult& r, const std::string& reference);

// One row per gap: gap [m], then per structure Hx, Hy, Mz peaks, then their
// influence coefficients (empty cell = undefined), then per pair impacts, peak
// normal force [kN] and contact time [s]. The header names columns and units.
void WriteGapSweepCsv(const GapSweepResult& r, std::ostream& out);

nlohmann::json gapSweepJson(const GapSweepResult& r, const std::string& reference);

// Influence coefficients vs gap (with the exact and code-rule separations
// marked), the peaks whose coefficient is undefined, impacts and peak normal
// force per pair.
Figure gapSweepFigure(const GapSweepResult& r, const std::string& scene_title, const std::string& reference);

}  // namespace abut::cli
