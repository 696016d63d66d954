#include "apps/cli/gap_sweep_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ostream>

namespace abut::cli {

namespace {

constexpr const char* kQ[] = {"Hx", "Hy", "Mz"};

double get(const BasePeaks& p, int q) { return q == 0 ? p.Hx : q == 1 ? p.Hy : p.Mz; }
std::optional<double> get(const BaseInfluence& c, int q) { return q == 0 ? c.Hx : q == 1 ? c.Hy : c.Mz; }

nlohmann::json orNull(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }

std::string mm(double m) { return fmt::format("{:.2f}", 1e3 * m); }

std::string versus(double rule, double exact) {
  if (!(exact > 0.0)) return "";
  return fmt::format("{:+.0f} %", 100.0 * (rule - exact) / exact);
}

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf", "#7f7f7f"};

}  // namespace

std::string formatGapSweep(const GapSweepResult& r, const std::string& reference) {
  std::string s = fmt::format("Coupled runs per gap; influence coefficients c = (Qc - Qu)/Qu against the uncoupled {}\n",
                              reference);
  s += fmt::format("{:>8}", "gap[mm]");
  for (const auto& u : r.uncoupled)
    for (const char* q : kQ) s += fmt::format("{:>9}", u.structure + " " + q);
  s += " |";
  for (const auto& u : r.uncoupled)
    for (const char* q : kQ) s += fmt::format("{:>8}", "c " + u.structure + q);
  s += " | impacts\n";
  s += fmt::format("{:>8}", "uncoupl.");
  for (const auto& u : r.uncoupled)
    for (int q = 0; q < 3; ++q) s += fmt::format("{:>9.1f}", std::abs(get(u, q)) < 0.05 ? 0.0 : get(u, q));
  s += " |\n";
  for (const auto& p : r.points) {
    s += fmt::format("{:>8.3g}", p.gap * 1e3);
    for (const auto& b : p.peaks)
      for (int q = 0; q < 3; ++q) s += fmt::format("{:>9.1f}", std::abs(get(b, q)) < 0.05 ? 0.0 : get(b, q));
    s += " |";
    for (const auto& c : p.influence)
      for (int q = 0; q < 3; ++q) {
        const auto x = get(c, q);
        s += fmt::format("{:>8}", x ? fmt::format("{:+.3f}", *x) : "n/a");
      }
    s += " | ";
    for (std::size_t k = 0; k < p.impacts.size(); ++k) s += fmt::format("{}{}", k ? "/" : "", p.impacts[k]);
    s += "\n";
  }
  s += "Units: H [kN], Mz [kNm]; n/a: the uncoupled value is zero, c is undefined.\n\n";

  s += "Required separation from the uncoupled peak displacements at the pair points (along the pair normal):\n";
  s += fmt::format("{:<16}{:>10}{:>10}{:>8}{:>8}{:>7}{:>10}{:>10}{:>10}{:>12}  {}\n", "pair", "|uA| [mm]", "|uB| [mm]",
                   "T_A [s]", "T_B [s]", "rho", "ABS [mm]", "SRSS [mm]", "DDC [mm]", "exact [mm]", "at t [s]");
  for (const auto& p : r.separation)
    s += fmt::format("{:<16}{:>10}{:>10}{:>8.4f}{:>8.4f}{:>7.3f}{:>10}{:>10}{:>10}{:>12}  {:.3f}\n", p.pair, mm(p.u_a),
                     mm(p.u_b), p.T_a, p.T_b, p.rules.rho, mm(p.rules.abs), mm(p.rules.srss), mm(p.rules.ddc),
                     mm(p.exact()), p.time);
  s += fmt::format("{:<16}{:>10}{:>10}{:>8}{:>8}{:>7}{:>10}{:>10}{:>10}{:>12}\n", "governing", "", "", "", "", "",
                   mm(r.abs), mm(r.srss), mm(r.ddc), mm(r.exact));
  s += fmt::format("{:<59}{:>10}{:>10}{:>10}\n", "rule vs exact", versus(r.abs, r.exact), versus(r.srss, r.exact),
                   versus(r.ddc, r.exact));
  s += "exact = max over t of the approach ux_a - ux_b at the pair point in the uncoupled run: no contact iff gap >= exact.\n";
  if (r.smallest_gap_without_contact)
    s += fmt::format("Smallest swept gap without contact: {} mm (exact requirement {} mm).\n",
                     fmt::format("{:g}", 1e3 * *r.smallest_gap_without_contact), mm(r.exact));
  else
    s += fmt::format("Contact at every swept gap (exact requirement {} mm: sweep further).\n", mm(r.exact));
  return s;
}

void WriteGapSweepCsv(const GapSweepResult& r, std::ostream& out) {
  out << "gap [m]";
  for (const auto& u : r.uncoupled)
    for (int q = 0; q < 3; ++q) out << "," << kQ[q] << u.structure << (q == 2 ? " [kNm]" : " [kN]");
  for (const auto& u : r.uncoupled)
    for (int q = 0; q < 3; ++q) out << ",c_" << kQ[q] << u.structure << " [-]";
  const std::size_t npairs = r.points.empty() ? 0 : r.points.front().impacts.size();
  for (std::size_t k = 0; k < npairs; ++k)
    out << fmt::format(",impacts{0} [-],Npeak{0} [kN],contact_time{0} [s]", k + 1);
  out << "\n";
  for (const auto& p : r.points) {
    out << fmt::format("{:.10g}", p.gap);
    for (const auto& b : p.peaks)
      for (int q = 0; q < 3; ++q) out << fmt::format(",{:.10g}", get(b, q));
    for (const auto& c : p.influence)
      for (int q = 0; q < 3; ++q) {
        const auto x = get(c, q);
        out << "," << (x ? fmt::format("{:.10g}", *x) : "");
      }
    for (std::size_t k = 0; k < p.impacts.size(); ++k)
      out << fmt::format(",{},{:.10g},{:.10g}", p.impacts[k], p.peak_normal[k], p.contact_time[k]);
    out << "\n";
  }
}

nlohmann::json gapSweepJson(const GapSweepResult& r, const std::string& reference) {
  nlohmann::json j;
  j["reference"] = reference;
  for (const auto& u : r.uncoupled) j["uncoupled"][u.structure] = {{"Hx", u.Hx}, {"Hy", u.Hy}, {"Mz", u.Mz}};
  j["points"] = nlohmann::json::array();
  for (const auto& p : r.points) {
    nlohmann::json o;
    o["gap"] = p.gap;
    for (std::size_t s = 0; s < p.peaks.size(); ++s) {
      const auto& b = p.peaks[s];
      const auto& c = p.influence[s];
      o["peaks"][b.structure] = {{"Hx", b.Hx}, {"Hy", b.Hy}, {"Mz", b.Mz}};
      o["influence"][b.structure] = {{"Hx", orNull(c.Hx)}, {"Hy", orNull(c.Hy)}, {"Mz", orNull(c.Mz)}};
    }
    o["impacts"] = p.impacts;
    o["peak_normal_force"] = p.peak_normal;
    o["contact_time"] = p.contact_time;
    j["points"].push_back(o);
  }
  j["smallest_gap_without_contact"] = orNull(r.smallest_gap_without_contact);
  j["separation"]["pairs"] = nlohmann::json::array();
  for (const auto& p : r.separation)
    j["separation"]["pairs"].push_back({{"pair", p.pair},
                                        {"structure_a", p.structure_a},
                                        {"structure_b", p.structure_b},
                                        {"u_a", p.u_a},
                                        {"u_b", p.u_b},
                                        {"T_a", p.T_a},
                                        {"T_b", p.T_b},
                                        {"zeta_a", p.zeta_a},
                                        {"zeta_b", p.zeta_b},
                                        {"rho", p.rules.rho},
                                        {"abs", p.rules.abs},
                                        {"srss", p.rules.srss},
                                        {"ddc", p.rules.ddc},
                                        {"exact", p.exact()},
                                        {"max_approach_time", p.time}});
  j["separation"]["governing"] = {{"exact", r.exact}, {"abs", r.abs}, {"srss", r.srss}, {"ddc", r.ddc}};
  return j;
}

Figure gapSweepFigure(const GapSweepResult& r, const std::string& scene_title, const std::string& reference) {
  Figure f;
  f.title = fmt::format("Gap study: {} - how the clearance between the buildings changes the pounding\n"
                        "coupled run per gap vs the uncoupled {}",
                        scene_title, reference);
  f.rows = 2, f.cols = 2;
  f.width = 1500, f.height = 1000;
  f.note = "Vertical lines: the clearance that avoids contact exactly (max approach of the uncoupled run) and what the "
           "code rules require from the uncoupled peak displacements\nat the pair points: ABS = |uA| + |uB|, SRSS = "
           "sqrt(uA^2 + uB^2), DDC = sqrt(uA^2 + uB^2 - 2 rho uA uB) (rho: Der Kiureghian's correlation of the two "
           "dominant periods).";
  std::vector<double> gaps_mm;
  for (const auto& p : r.points) gaps_mm.push_back(1e3 * p.gap);
  // Labels at staggered heights: the rules' values are often close together.
  const std::vector<PlotMarker> markers = {
      {1e3 * r.exact, fmt::format("exact (no contact) {:.1f} mm", 1e3 * r.exact), "#000000", 1, 0.40},
      {1e3 * r.abs, fmt::format("ABS {:.1f} mm", 1e3 * r.abs), "#d62728", 2, 0.03},
      {1e3 * r.srss, fmt::format("SRSS {:.1f} mm", 1e3 * r.srss), "#2ca02c", 2, 0.40},
      {1e3 * r.ddc, fmt::format("DDC {:.1f} mm", 1e3 * r.ddc), "#1f77b4", 2, 0.03}};
  const double xmax = std::max(gaps_mm.empty() ? 0.0 : gaps_mm.back(), 1e3 * r.abs) * 1.05;

  PlotPanel c{"Influence coefficients c = (Qc - Qu)/Qu", "gap [mm]", "c [-]", {}, markers, true, "top right", 0.0,
              xmax, {}, {}};
  PlotPanel undefined{"Peaks whose uncoupled value is zero (c undefined)", "gap [mm]", "peak [kN] / [kNm]", {},
                      markers, false, "top right", 0.0, xmax, {}, {}};
  int color = 0;
  for (std::size_t s = 0; s < r.uncoupled.size(); ++s)
    for (int q = 0; q < 3; ++q) {
      PlotSeries ser;
      ser.x = gaps_mm;
      ser.style = "linespoints";
      ser.color = kColors[color++ % 8];
      bool defined = true;
      for (const auto& p : r.points) defined = defined && get(p.influence[s], q).has_value();
      if (defined) {
        ser.title = fmt::format("{} {}", r.uncoupled[s].structure, kQ[q]);
        for (const auto& p : r.points) ser.y.push_back(*get(p.influence[s], q));
        c.series.push_back(ser);
      } else {
        ser.title = fmt::format("{} {} {}", r.uncoupled[s].structure, kQ[q], q == 2 ? "[kNm]" : "[kN]");
        for (const auto& p : r.points) ser.y.push_back(get(p.peaks[s], q));
        undefined.series.push_back(ser);
      }
    }
  f.panels.push_back(c);
  if (!undefined.series.empty()) f.panels.push_back(undefined);

  PlotPanel impacts{"Number of impacts (separate contact episodes) per pair", "gap [mm]", "impacts [-]", {}, markers,
                    false, "top right", 0.0, xmax, -0.2, {}};
  PlotPanel normal{"Peak normal contact force per pair", "gap [mm]", "max N [kN]", {}, markers, false, "top right",
                   0.0, xmax, 0.0, {}};
  const std::size_t npairs = r.points.empty() ? 0 : r.points.front().impacts.size();
  for (std::size_t k = 0; k < npairs; ++k) {
    PlotSeries a, n;
    a.title = n.title = k < r.separation.size() ? r.separation[k].pair : fmt::format("pair {}", k + 1);
    a.style = n.style = "linespoints";
    a.color = n.color = kColors[k % 8];
    a.x = n.x = gaps_mm;
    for (const auto& p : r.points) a.y.push_back(p.impacts[k]), n.y.push_back(p.peak_normal[k]);
    impacts.series.push_back(a);
    normal.series.push_back(n);
  }
  if (npairs > 0) {
    f.panels.push_back(impacts);
    f.panels.push_back(normal);
  }
  while (static_cast<int>(f.panels.size()) > f.rows * f.cols) ++f.rows;
  return f;
}

}  // namespace abut::cli
