#include "apps/cli/table1.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lib/studies/gap_sweep.hpp"

namespace abut::cli {

namespace {

std::string dtText(double dt) { return fmt::format("{:g} ms", dt * 1e3); }

// Scale of "zero to round-off" for building b (0 = A, 1 = B): its larger force peak.
double scaleOf(const std::array<double, 6>& v, int i) { return std::max(v[i < 3 ? 0 : 3], v[i < 3 ? 1 : 4]); }

// Relative change (b - a)/|ref| in %, n/a when ref is zero to round-off.
std::string relChange(double a, double b, double ref, double scale) {
  const auto c = influenceCoefficient(ref + (b - a), ref, scale);
  return c ? fmt::format("{:+.3f} %", 100.0 * *c) : std::string("n/a");
}

}  // namespace

std::array<double, 6> valuesOf(const Table1Row& r) { return {r.HxA, r.HyA, r.MzA, r.HxB, r.HyB, r.MzB}; }

Table1Row table1RowOf(const SceneResult& result) {
  const auto& a = result.structure("A");
  const auto& b = result.structure("B");
  return {a.Hx.peak, a.Hy.peak, a.Mz.peak, b.Hx.peak, b.Hy.peak, b.Mz.peak};
}

std::array<std::optional<double>, 6> influenceOf(const Table1Row& coupled, const Table1Row& uncoupled) {
  const auto c = valuesOf(coupled), u = valuesOf(uncoupled);
  std::array<std::optional<double>, 6> r;
  for (int i = 0; i < 6; ++i) r[i] = influenceCoefficient(c[i], u[i], scaleOf(u, i));
  return r;
}

std::string formatCoefficient(const std::optional<double>& c) {
  return c ? fmt::format("{:+.3f}", *c) : std::string("n/a");
}

std::string formatTable1(const Table1Row& pu, const Table1Row& ou, const Table1Row& pc, const Table1Row& oc,
                         const std::string& uid, const std::string& cid) {
  const auto vpu = valuesOf(pu), vou = valuesOf(ou), vpc = valuesOf(pc), voc = valuesOf(oc);
  const auto cp = influenceOf(pc, pu), co = influenceOf(oc, ou);
  std::string s;
  s += fmt::format("{:<12}|{:^23}|{:^23}|{:^21}\n", "", "uncoupled", "coupled", "c = (Qc - Qu)/Qu");
  s += fmt::format("{:<12}|{:>11}{:>12}|{:>11}{:>12}|{:>10}{:>11}\n", "quantity", "paper", "abut " + uid, "paper",
                   "abut " + cid, "paper", "abut");
  s += std::string(12, '-') + "+" + std::string(23, '-') + "+" + std::string(23, '-') + "+" + std::string(21, '-') +
       "\n";
  bool any_na = false;
  for (int i = 0; i < 6; ++i) {
    any_na = any_na || !cp[i] || !co[i];
    s += fmt::format("{:<12}|{:>11.1f}{:>12.1f}|{:>11.1f}{:>12.1f}|{:>10}{:>11}\n", kTable1Labels[i], vpu[i],
                     std::abs(vou[i]) < 0.05 ? 0.0 : vou[i], vpc[i], voc[i], formatCoefficient(cp[i]),
                     formatCoefficient(co[i]));
  }
  if (any_na)
    s += "n/a: the uncoupled value is zero (A is symmetric and the ground moves along X, so alone A neither\n"
         "     shears along Y nor twists); c would divide by zero. Compare the coupled values directly.\n";
  return s;
}

std::string formatCaseTable(const std::vector<CaseRow>& rows) {
  std::string s = fmt::format("{:<7} {:<7} {:>7} {:<9}", "case", "P-Delta", "gap[mm]", "law");
  for (const char* l : kTable1Labels) s += fmt::format("{:>11}", std::string(l).substr(0, 4));
  s += fmt::format("  {:>9}  {:>15}\n", "impacts", "max N1/N2 [kN]");
  for (const auto& r : rows) {
    const auto v = valuesOf(r.peaks);
    s += fmt::format("{:<7} {:<7} {:>7} {:<9}", r.c.id, r.c.pdelta ? "yes" : "no",
                     r.c.contact ? fmt::format("{:g}", r.c.gap * 1e3) : "-",
                     r.c.contact ? (r.c.fracture_memory ? "fracture" : "holonomic") : "none");
    for (double x : v) s += fmt::format("{:>11.1f}", std::abs(x) < 0.05 ? 0.0 : x);
    if (r.impacts.empty()) {
      s += fmt::format("  {:>9}  {:>15}\n", "-", "-");
    } else {
      std::string imp, nn;
      for (std::size_t k = 0; k < r.impacts.size(); ++k) {
        imp += fmt::format("{}{}", k ? "/" : "", r.impacts[k]);
        nn += fmt::format("{}{:.0f}", k ? "/" : "", r.peak_normal[k]);
      }
      s += fmt::format("  {:>9}  {:>15}\n", imp, nn);
    }
  }
  s += "Units: Hx, Hy [kN], Mz [kNm] about each building's mass centre; peaks of |.| over 0-5 s.\n"
       "impacts: separate contact episodes of pair 1 (south, y = 14.25 m) / pair 2 (north, y = 36.75 m).\n";
  return s;
}

std::string formatConvergence(const std::string& label, const std::vector<double>& dts,
                              const std::vector<Table1Row>& rows) {
  std::string s = fmt::format("{:<12}", label);
  for (double dt : dts) s += fmt::format("{:>12}", "dt=" + dtText(dt));
  for (std::size_t k = 1; k < dts.size(); ++k) s += fmt::format("{:>18}", dtText(dts[k - 1]) + "->" + dtText(dts[k]));
  s += "\n";
  const auto finest = valuesOf(rows.back());
  for (int i = 0; i < 6; ++i) {
    s += fmt::format("{:<12}", kTable1Labels[i]);
    for (const auto& r : rows) {
      const double x = valuesOf(r)[i];
      s += fmt::format("{:>12.2f}", std::abs(x) < 0.005 ? 0.0 : x);
    }
    for (std::size_t k = 1; k < rows.size(); ++k)
      s += fmt::format("{:>18}", relChange(valuesOf(rows[k - 1])[i], valuesOf(rows[k])[i], finest[i], scaleOf(finest, i)));
    s += "\n";
  }
  return s;
}

std::string formatIntegratorComparison(const std::string& name_a, const std::string& name_b,
                                       const std::vector<double>& dts, const std::vector<Table1Row>& a,
                                       const std::vector<Table1Row>& b) {
  std::string s = fmt::format("({} - {}) / {}\n{:<12}", name_b, name_a, name_a, "quantity");
  for (double dt : dts) s += fmt::format("{:>14}", "dt=" + dtText(dt));
  s += "\n";
  for (int i = 0; i < 6; ++i) {
    s += fmt::format("{:<12}", kTable1Labels[i]);
    for (std::size_t k = 0; k < dts.size(); ++k) {
      const auto va = valuesOf(a[k]), vb = valuesOf(b[k]);
      s += fmt::format("{:>14}", relChange(va[i], vb[i], va[i], scaleOf(va, i)));
    }
    s += "\n";
  }
  return s;
}

}  // namespace abut::cli
