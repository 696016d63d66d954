#include "contact/lcp_solver_registry.hpp"

namespace abut::contact {

namespace {

LcpSolverRegistry makeRegistry() {
  LcpSolverRegistry r("LCP solver");
  r.Add("lemke", "Lemke's complementary pivoting, lexicographic anti-cycling",
        LemkeSolver::FromParameters);
  r.Add("murty", "Murty's least-index principal pivoting (P-matrices)", MurtyPivotingSolver::FromParameters);
  r.Add("bpp", "block principal pivoting (Judice-Pires), Murty fallback", BlockPrincipalPivotingSolver::FromParameters);
  r.Add("pgs", "projected Gauss-Seidel (iterative, symmetric positive definite M)",
        ProjectedGaussSeidelSolver::FromParameters);
  r.Add("enum", "complete enumeration of the 2^n bases (small n; the reference)", EnumerationSolver::FromParameters);
  return r;
}

}  // namespace

LcpSolverRegistry& lcpSolverRegistry() {
  static LcpSolverRegistry registry = makeRegistry();
  return registry;
}

std::vector<std::string> lcpSolverNames() { return lcpSolverRegistry().names(); }

std::unique_ptr<LcpSolver> makeLcpSolver(std::string_view name, const std::string& source, const std::string& field) {
  return makeLcpSolver(name, ParameterSet(source), field);
}

std::unique_ptr<LcpSolver> makeLcpSolver(std::string_view name, const ParameterSet& options, const std::string& field) {
  return lcpSolverRegistry().Create(std::string(name), options, field);
}

}  // namespace abut::contact
