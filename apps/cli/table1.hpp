#pragma once
// The paper's Table 1 and our version of it: peak base forces of buildings A and B
// (Hx, Hy [kN], Mz [kNm] about each building's own mass centre; peaks of absolute
// values over the run, spec section 10), side by side with the paper's rows, and
// the influence coefficients
//
//     c = (Q_coupled - Q_uncoupled) / Q_uncoupled
//
// of both. For A's Hy and Mz the uncoupled value is zero (A is symmetric and the
// ground moves along X: alone it neither shears along Y nor twists), so c is
// undefined there and printed as "n/a" with that explanation.
// Used by `abut example liolios` and by apps/examples/liolios_two_buildings.cpp.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "apps/models/liolios_two_buildings.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut::cli {

using models::Table1Row;

// Order of the six values everywhere: A Hx, A Hy, A Mz, B Hx, B Hy, B Mz.
inline constexpr std::array<const char*, 6> kTable1Labels = {"A Hx [kN]",  "A Hy [kN]", "A Mz [kNm]",
                                                             "B Hx [kN]",  "B Hy [kN]", "B Mz [kNm]"};
std::array<double, 6> valuesOf(const Table1Row& row);

// Our row from a run of the Liolios scene (structures named A and B).
Table1Row table1RowOf(const SceneResult& result);

// The six influence coefficients; nullopt where the uncoupled value is zero
// (exactly, or to round-off: lib/studies/gap_sweep.hpp influenceCoefficient).
std::array<std::optional<double>, 6> influenceOf(const Table1Row& coupled, const Table1Row& uncoupled);

// "-0.130", or "n/a" for nullopt.
std::string formatCoefficient(const std::optional<double>& c);

// The side-by-side Table 1: paper uncoupled | ours uncoupled | paper coupled |
// ours coupled | c paper | c ours, with a footnote for the n/a entries.
std::string formatTable1(const Table1Row& paper_uncoupled, const Table1Row& ours_uncoupled,
                         const Table1Row& paper_coupled, const Table1Row& ours_coupled,
                         const std::string& uncoupled_id = "U0", const std::string& coupled_id = "C-H-0");

struct CaseRow {
  models::LioliosCase c;
  Table1Row peaks;
  std::vector<int> impacts;        // per pair (empty when uncoupled)
  std::vector<double> peak_normal;  // per pair [kN]
};
// One line per case: definition, six peaks, impacts and peak normal force per pair.
std::string formatCaseTable(const std::vector<CaseRow>& rows);

// Peaks at successive halvings of dt (rows[k] at dts[k]) and the change per
// halving in % of the finest value ("n/a" for a quantity that is zero).
std::string formatConvergence(const std::string& label, const std::vector<double>& dts,
                              const std::vector<Table1Row>& rows);

// Two integrators at the same steps: their relative difference in % of the
// first's value, per step.
std::string formatIntegratorComparison(const std::string& name_a, const std::string& name_b,
                                       const std::vector<double>& dts, const std::vector<Table1Row>& a,
                                       const std::vector<Table1Row>& b);

}  // namespace abut::cli
