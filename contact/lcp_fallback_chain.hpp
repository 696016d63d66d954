#pragma once
// LcpFallbackChain: every interface LCP that has a solution gets one.
//
// The interface LCP with friction is never a P-matrix (the s+ / s- columns) and
// with softening laws not copositive either, so a pivoting method may stop
// without a solution where one exists (Lemke: ray termination; Murty / BPP:
// cycling or a singular pivot). Complete enumeration never misses a solution on
// a nonsingular basis. The chain, after the configured solver fails:
//   1. the other pivoting methods, in the order lemke, murty, bpp (skipping the
//      configured one), each with its default options and the same warm start;
//   2. complete enumeration (EnumerationSolver) when the order n of the LCP is at
//      most Options::enumeration_max_order (default 14: 2^14 = 16384 bases, a
//      few ms for the orders that occur; an interface LCP is one component of
//      the interface, contact/component_partition.hpp);
// and reports what it did. Every answer, the configured solver's and each
// fallback's, passes the same validation (ValidateLcpSolution(),
// contact/lcp_solver.hpp): a fallback's answer is accepted only if it is a
// solution within its solver's tolerance. When nothing solves the LCP the
// caller decides (ContactProblem throws LcpNotSolvedError; the transient
// analysis may then split the step, lib/transient_analysis.hpp).
//
// Counting: LcpRescueCounts records, per method, how many LCPs it solved after
// the configured solver had failed; ContactProblem, ContactCoupling and
// TransientStatistics sum them, and summary.json reports them.
#include <array>
#include <string>
#include <vector>

#include "contact/lcp_block_principal_pivoting_solver.hpp"
#include "contact/lcp_enumeration_solver.hpp"
#include "contact/lcp_lemke_solver.hpp"
#include "contact/lcp_murty_pivoting_solver.hpp"
#include "contact/lcp_solver.hpp"

namespace abut::contact {

// LCPs rescued by each fallback method ("lemke", "murty", "bpp", "enum").
struct LcpRescueCounts {
  static constexpr int kMethods = 4;
  static const char* name(int method);  // 0..kMethods-1
  std::array<long, kMethods> by_method{};
  [[nodiscard]] long total() const;
  LcpRescueCounts& operator+=(const LcpRescueCounts& other);
  bool operator==(const LcpRescueCounts&) const = default;
};

class LcpFallbackChain {
 public:
  struct Options {
    bool enabled = true;            // false: the configured solver alone
    int enumeration_max_order = 14;  // largest LCP order enumerated; 0: no enumeration; 0..20
  };

  // What one Solve() did.
  struct Outcome {
    int rescuer = -1;       // the method that solved it after the configured one failed (-1: none needed / none did)
    std::string attempts;   // "lemke: ray termination (residual ...); murty: ..." for the error message
  };

  LcpFallbackChain() : LcpFallbackChain(Options()) {}
  explicit LcpFallbackChain(const Options& options);

  // Solves LCP(M, q) into `sol`: the configured solver, then (if it failed and
  // the chain is enabled) the fallbacks. Returns sol.solved().
  bool Solve(const LcpSolver& configured, const Matrix& M, const Vector& q, const std::vector<bool>& warm_start,
             LcpResult& sol, Outcome& outcome) const;

  [[nodiscard]] const Options& options() const { return options_; }

 private:
  Options options_;
  LemkeSolver lemke_;
  MurtyPivotingSolver murty_;
  BlockPrincipalPivotingSolver bpp_;
  EnumerationSolver enumeration_;
};

}  // namespace abut::contact
