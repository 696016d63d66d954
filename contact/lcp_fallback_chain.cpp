#include "contact/lcp_fallback_chain.hpp"

#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::contact {

const char* LcpRescueCounts::name(int method) {
  static constexpr std::array<const char*, kMethods> names = {"lemke", "murty", "bpp", "enum"};
  return names.at(static_cast<size_t>(method));
}

long LcpRescueCounts::total() const {
  long sum = 0;
  for (long k : by_method) sum += k;
  return sum;
}

LcpRescueCounts& LcpRescueCounts::operator+=(const LcpRescueCounts& other) {
  for (int k = 0; k < kMethods; ++k) by_method[static_cast<size_t>(k)] += other.by_method[static_cast<size_t>(k)];
  return *this;
}

namespace {
EnumerationSolver::Options enumerationOptions(const LcpFallbackChain::Options& o) {
  EnumerationSolver::Options e;
  e.max_size = std::max(o.enumeration_max_order, 1);
  return e;
}

void Record(const LcpSolver& solver, const LcpResult& sol, std::string& attempts) {
  attempts += fmt::format("{}'{}': {} (residual {:.3g})", attempts.empty() ? "" : "; ", solver.name(),
                          toString(sol.status), sol.residual);
}
}  // namespace

LcpFallbackChain::LcpFallbackChain(const Options& options)
    : options_(options), enumeration_(enumerationOptions(options)) {
  if (options.enumeration_max_order < 0 || options.enumeration_max_order > 20)
    throw InputError("<api>", "LcpFallbackChain::Options::enumeration_max_order",
                     fmt::format("{}", options.enumeration_max_order), "0..20");
}

bool LcpFallbackChain::Solve(const LcpSolver& configured, const Matrix& M, const Vector& q,
                             const std::vector<bool>& warm_start, LcpResult& sol, Outcome& outcome) const {
  outcome.rescuer = -1;
  outcome.attempts.clear();
  configured.Solve(M, q, warm_start, sol);
  if (sol.solved()) return true;
  Record(configured, sol, outcome.attempts);
  if (!options_.enabled) return false;
  const std::array<const LcpSolver*, LcpRescueCounts::kMethods> methods = {&lemke_, &murty_, &bpp_, &enumeration_};
  for (int k = 0; k < LcpRescueCounts::kMethods; ++k) {
    const LcpSolver& s = *methods[static_cast<size_t>(k)];
    if (s.name() == configured.name()) continue;
    if (&s == &enumeration_ && q.size() > options_.enumeration_max_order) {
      outcome.attempts += fmt::format("; 'enum': order {} above the enumeration limit {}", q.size(),
                                      options_.enumeration_max_order);
      continue;
    }
    s.Solve(M, q, warm_start, sol);
    if (sol.solved()) {
      outcome.rescuer = k;
      return true;
    }
    Record(s, sol, outcome.attempts);
  }
  return false;
}

}  // namespace abut::contact
