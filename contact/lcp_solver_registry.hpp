#pragma once
// The LCP solvers by name (lib/core/registry.hpp), for scene files ("lcp_solver",
// "lcp_solver_options"), command lines, benchmarks and tests:
//   "lemke" LemkeSolver, "murty" MurtyPivotingSolver, "bpp" BlockPrincipalPivotingSolver,
//   "pgs" ProjectedGaussSeidelSolver, "enum" EnumerationSolver; each takes the
//   fields of its Options as named options (e.g. {"tolerance": 1e-12, "max_pivots": 500}).
// Adding a solver: its class (an LcpSolver with a static FromParameters) and one
// line in lcp_solver_registry.cpp, or lcpSolverRegistry().Add(...) from a model script.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "contact/lcp_block_principal_pivoting_solver.hpp"
#include "contact/lcp_enumeration_solver.hpp"
#include "contact/lcp_lemke_solver.hpp"
#include "contact/lcp_murty_pivoting_solver.hpp"
#include "contact/lcp_projected_gauss_seidel_solver.hpp"
#include "contact/lcp_solver.hpp"
#include "lib/core/registry.hpp"

namespace abut::contact {

using LcpSolverRegistry = Registry<LcpSolver>;

// The process-wide registry, with the built-in solvers registered.
LcpSolverRegistry& lcpSolverRegistry();

// The registered names, in the order above.
std::vector<std::string> lcpSolverNames();

// The solver `name` with default options; an unknown name throws
// InputError(source, field, name, the list).
std::unique_ptr<LcpSolver> makeLcpSolver(std::string_view name, const std::string& source = "<api>",
                                         const std::string& field = "solver");
// The same with options (errors name options.source() and options.prefix() + key).
std::unique_ptr<LcpSolver> makeLcpSolver(std::string_view name, const ParameterSet& options,
                                         const std::string& field = "solver");

}  // namespace abut::contact
