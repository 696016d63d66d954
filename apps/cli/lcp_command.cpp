// `abut lcp`: solve one linear complementarity problem from a file
// (find v >= 0 with w = M v + q >= 0, v^T w = 0; contact/lcp_solver.hpp).
//
// Sample runs:
//   abut lcp ../shared/lcp-cases/siconos/lcp_ortiz.dat
//   abut lcp problem.txt --solver bpp --json
//   abut lcp case.dat --format siconos --solver enum
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "contact/lcp_solver_registry.hpp"
#include "contact/p_matrix.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/lcp_file.hpp"

namespace abut::cli {

namespace {

void PrintLcpHelp(std::ostream& out) {
  const auto& solvers = contact::lcpSolverRegistry();
  std::string names, list;
  for (const auto& e : solvers.entries()) {
    names += (names.empty() ? "" : "|") + e.name;
    list += fmt::format("                   {:<6} {}\n", e.name, e.description);
  }
  out << "usage: abut lcp FILE [--solver " << names << "] [--format siconos|plain] [--json]\n"
         "                [--max-order N] [--max-file-mb M]\n\n"
         "Solves LCP(M, q): find v >= 0 with w = M v + q >= 0 and v'w = 0, and prints the\n"
         "status, the complementarity residual max_i |min(v_i, w_i)|, the iterations\n"
         "(pivots, LU solves or sweeps) and v, w. Exit 0 solved, 1 not solved, 2 bad input.\n\n"
         "  --solver NAME    one of (default lemke):\n"
      << list <<
         "  --format F       siconos (Siconos .dat, dense or sparse block) or plain\n"
         "                   (line 1: n; n lines: the rows of M; one line: q);\n"
         "                   default from the extension: .dat is siconos, else plain\n"
         "  --max-order N    refuse problems larger than n = N (default 2000)\n"
         "  --max-file-mb M  refuse files larger than M MiB (default 64)\n"
         "  --json           {\"status\", \"solver\", \"n\", \"v\", \"w\", \"residual\", \"iterations\"}\n";
}

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json toJson(const Vector& x) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < x.size(); ++i) a.push_back(finiteOrNull(x[i]));
  return a;
}

std::string vectorText(const Vector& x) {
  std::vector<std::string> items;
  for (Eigen::Index i = 0; i < x.size(); ++i) items.push_back(fmt::format("{:.10g}", x[i]));
  return fmt::format("[{}]", fmt::join(items, ", "));
}

}  // namespace

int RunLcp(const Args& args, std::ostream& out, std::ostream&) {
  std::string file, solver_name = "lemke";
  std::optional<io::LcpFileFormat> format;
  bool json = false;
  io::LcpReadLimits limits;
  for (Arguments cursor(args); cursor.Next();) {
    const std::string& a = cursor.current();
    if (a == "--help" || a == "-h") {
      PrintLcpHelp(out);
      return 0;
    } else if (a == "--solver") {
      solver_name = cursor.Value();
    } else if (a == "--format") {
      format = io::parseLcpFormat(cursor.Value(), kCommandLine, "--format");
    } else if (a == "--max-order") {
      limits.max_order = parseInteger(a, cursor.Value(), 1);
    } else if (a == "--max-file-mb") {
      const double mb = parseNumber(a, cursor.Value(), {.min = 0.0, .max = 1e6, .min_open = true}, "MiB");
      limits.max_bytes = static_cast<std::uintmax_t>(mb * (1 << 20));
    } else if (a == "--json") {
      json = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError(kCommandLine, "argument", a, "--solver, --format, --max-order, --max-file-mb, --json or --help");
    } else if (file.empty()) {
      file = a;
    } else {
      throw InputError(kCommandLine, "FILE", a, "a single problem file (already given: " + file + ")");
    }
  }
  if (file.empty()) throw InputError(kCommandLine, "FILE", "", "the problem file to solve");
  const auto solver = contact::makeLcpSolver(solver_name, kCommandLine, "--solver");
  const io::LcpFileFormat fmt_used = format ? *format : io::lcpFormatFromExtension(file);
  const io::LcpProblem problem = io::ReadLcpFile(file, fmt_used, limits);
  const contact::LcpResult r = solver->Solve(problem.M, problem.q);

  if (json) {
    nlohmann::json j;
    j["status"] = contact::toString(r.status);
    j["solver"] = solver->name();
    j["n"] = problem.q.size();
    j["v"] = toJson(r.v);
    j["w"] = toJson(r.w);
    j["residual"] = finiteOrNull(r.residual);
    j["iterations"] = r.iterations;
    out << j.dump(2) << "\n";
  } else {
    const contact::PMatrixReport p = contact::isPMatrix(problem.M);
    std::string pm = fmt::format("{} ({})", contact::toString(p.verdict), p.method);
    if (p.verdict == contact::PMatrixVerdict::kNo)
      pm += fmt::format(": minor of {{{}}} = {:.6g}", fmt::join(p.failing_set, ","), p.failing_minor);
    out << fmt::format("problem:    {} ({}, n = {}){}\n", file,
                       fmt_used == io::LcpFileFormat::kSiconos ? "siconos" : "plain", problem.q.size(),
                       problem.remark.empty() ? "" : " -- " + problem.remark.substr(0, problem.remark.find('\n')));
    out << fmt::format("P-matrix:   {}\n", pm);
    out << fmt::format("solver:     {}\n", solver->name());
    out << fmt::format("status:     {}\n", contact::toString(r.status));
    out << fmt::format("residual:   {:.3e} (max_i |min(v_i, w_i)|; tolerance {:.1e} x (1 + ||q||_inf) = {:.3e})\n",
                       r.residual, solver->tolerance(),
                       solver->tolerance() * (1.0 + problem.q.lpNorm<Eigen::Infinity>()));
    out << fmt::format("iterations: {}\n", r.iterations);
    out << fmt::format("v = {}\nw = {}\n", vectorText(r.v), vectorText(r.w));
  }
  return r.solved() ? 0 : 1;
}

}  // namespace abut::cli
