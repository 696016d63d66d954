#include "contact/uniqueness_check.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>

#include "contact/lcp_enumeration_solver.hpp"
#include "contact/p_matrix.hpp"

namespace abut::contact {

const char* toString(PMatrixCheck check) {
  switch (check) {
    case PMatrixCheck::kNotChecked: return "not checked";
    case PMatrixCheck::kPMatrix: return "P-matrix";
    case PMatrixCheck::kNotP: return "not P";
    case PMatrixCheck::kUnknown: return "unknown";
  }
  return "unknown";
}

int severity(PMatrixCheck c) {
  return c == PMatrixCheck::kNotP ? 3 : c == PMatrixCheck::kUnknown ? 2 : c == PMatrixCheck::kPMatrix ? 1 : 0;
}

double stabilityMargin(const materials::PiecewiseLinearForm& form, double w) {
  double margin = 1.0, s = 0.0;
  for (double k : form.slope_changes) {
    s += k;
    if (s < 0.0) margin = std::min(margin, 1.0 + w * s);
  }
  return margin;
}

NormalBlockCheck checkNormalBlock(const LcpBuilder& lcp, int p_exact_max) {
  const std::vector<int>& vars = lcp.normalVariables();
  const int nb = static_cast<int>(vars.size());
  Matrix block(nb, nb);
  for (int a = 0; a < nb; ++a)
    for (int b = 0; b < nb; ++b) block(a, b) = lcp.M()(vars[static_cast<size_t>(a)], vars[static_cast<size_t>(b)]);
  PMatrixOptions po;
  po.exact_max_size = p_exact_max;
  const PMatrixReport report = isPMatrix(block, po);
  NormalBlockCheck check;
  check.verdict = report.verdict == PMatrixVerdict::kNo        ? PMatrixCheck::kNotP
                  : report.verdict == PMatrixVerdict::kUnknown ? PMatrixCheck::kUnknown
                                                               : PMatrixCheck::kPMatrix;
  if (check.verdict == PMatrixCheck::kNotP) check.failing = report.failing_set;
  return check;
}

namespace {

// How many distinct force vectors solve this step's LCP (up to 2 matter).
void EnumerateCase(LcpBuilder& lcp, const Interface& interface, NotPMatrixInfo& info) {
  EnumerationSolver::Options eo;
  eo.max_size = std::max(lcp.order(), 1);
  const LcpEnumeration all = enumerateLcpSolutions(lcp.M(), lcp.q(), eo);
  std::vector<Vector> forces;
  Vector r = Vector::Zero(interface.numColumns());
  for (const Vector& v : all.solutions) {
    lcp.Forces(v, r);
    const double scale = 1.0 + r.lpNorm<Eigen::Infinity>();
    // Distinct beyond rounding: 1e-9 relative (the enumeration's own distinctness).
    const bool seen = std::any_of(forces.begin(), forces.end(), [&](const Vector& f) {
      return (f - r).lpNorm<Eigen::Infinity>() <= 1e-9 * scale;
    });
    if (!seen) forces.push_back(r);
  }
  info.solutions = static_cast<int>(forces.size());
  info.solution_case = forces.empty()       ? LcpSolutionCase::kNoSolution
                       : forces.size() >= 2 ? LcpSolutionCase::kSeveralSolutions
                                            : LcpSolutionCase::kUniqueHere;
  // Singular bases skipped and nothing found: enumeration proves nothing.
  if (forces.empty() && all.singular_bases > 0) {
    info.solution_case = LcpSolutionCase::kUndetermined;
    info.solutions = -1;
  }
}

}  // namespace

NotPMatrixInfo DiagnoseNotP(const Interface& interface, LcpBuilder& lcp, const Matrix& W,
                            const NormalBlockCheck& check, int enumeration_max) {
  NotPMatrixInfo info;
  double worst = std::numeric_limits<double>::infinity();
  for (int a : check.failing) {
    const int var = lcp.normalVariables()[static_cast<size_t>(a)];
    for (const PairBlock& b : lcp.blocks()) {
      if (!b.owns(var)) continue;
      const ContactPair& pair = interface.pair(PairId(b.pair));
      const double margin = stabilityMargin(pair.normalLaw().piecewise(), W(b.col, b.col));
      info.rows += fmt::format("{}{}:{}", info.rows.empty() ? "" : ", ", pair.name(),
                               var == b.mu ? std::string("mu") : fmt::format("lambda{}", var - b.lambda0));
      if (std::find(info.pairs.begin(), info.pairs.end(), b.pair) == info.pairs.end()) {
        info.pairs.push_back(b.pair);
        info.pair_names.push_back(pair.name());
      }
      if (margin < worst) {
        worst = margin;
        info.pair = b.pair;
      }
    }
  }
  const ContactPair& blamed = interface.pair(PairId(info.pair));
  const int c = interface.column(PairId(info.pair));
  info.pair_name = blamed.name();
  info.compliance = W(c, c);
  info.softening_slope = -blamed.normalLaw().piecewise().minSlope();
  info.criterion = 1.0 - info.compliance * info.softening_slope;
  info.block_order = static_cast<int>(lcp.normalVariables().size());
  if (lcp.order() <= enumeration_max) EnumerateCase(lcp, interface, info);
  return info;
}

}  // namespace abut::contact
