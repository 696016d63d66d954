#pragma once
// Error types. Two kinds of failure are distinguished:
//  - InputError: the user's input is wrong; the message names the source (file),
//    the field (a JSON pointer or parameter name), the offending value and what
//    was expected.
//  - NumericalError and its children: the mathematics went wrong (a non-P interface
//    matrix, K + G losing definiteness, a diverging step); they carry the data
//    needed to diagnose it (time, pair, structure) and advice.
// Internal invariants use ABUT_ASSERT, which throws LogicError (never UB).
#include <fmt/format.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace abut {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  // source: file name or "<api>" for programmatic input; field: JSON pointer or
  // parameter name; value: the offending value as text; expected: what is valid.
  InputError(std::string source, std::string field, std::string value, std::string expected)
      : Error(fmt::format("{}: field '{}' has value '{}'; expected {}", source, field, value, expected)),
        source_(std::move(source)),
        field_(std::move(field)),
        value_(std::move(value)),
        expected_(std::move(expected)) {}
  // For errors at a position in a text file (line numbers from 1).
  static InputError atLine(const std::string& file, int line, const std::string& what) {
    return InputError(file, fmt::format("line {}", line), what, "a well-formed line");
  }
  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string source_, field_, value_, expected_;
};

class NumericalError : public Error {
 public:
  using Error::Error;
};

// K + G (or the effective stiffness) is not positive definite.
class LossOfDefinitenessError : public NumericalError {
 public:
  LossOfDefinitenessError(std::string structure, double critical_load_factor, const std::string& detail)
      : NumericalError(fmt::format("stiffness K + G of structure '{}' is not positive definite{}: {}", structure,
                                   critical_load_factor > 0
                                       ? fmt::format(" (critical gravity load factor {:.4g})", critical_load_factor)
                                       : std::string(),
                                   detail)),
        structure_(std::move(structure)),
        critical_load_factor_(critical_load_factor) {}
  const std::string& structure() const { return structure_; }
  double criticalLoadFactor() const { return critical_load_factor_; }

 private:
  std::string structure_;
  double critical_load_factor_;
};

// What the uniqueness test found out about this step's LCP when its normal
// block is not a P-matrix (then LCP(M, q) has, for some q, no solution or
// several; which of them holds for THIS q is decided by enumeration when the
// LCP is small enough).
enum class LcpSolutionCase {
  kNoSolution,         // enumeration proved: no solution at this step
  kSeveralSolutions,   // enumeration found at least two distinct force vectors
  kUniqueHere,         // exactly one here, but not for every load (not P)
  kUndetermined,       // too large to enumerate
};
inline const char* toString(LcpSolutionCase c) {
  switch (c) {
    case LcpSolutionCase::kNoSolution: return "the LCP has no solution at this step";
    case LcpSolutionCase::kSeveralSolutions: return "the LCP has several solutions at this step";
    case LcpSolutionCase::kUniqueHere: return "the LCP has one solution at this step, but not for every load";
    case LcpSolutionCase::kUndetermined: return "the LCP may have no solution or several (too large to enumerate)";
  }
  return "unknown";
}

struct NotPMatrixInfo {
  int pair = -1;                        // the pair blamed (smallest margin 1 + w S_r), PairId index
  std::string pair_name;                // its name
  std::vector<int> pairs;               // every pair of the failing principal minor
  std::vector<std::string> pair_names;  // their names (same order)
  double criterion = 0.0;               // 1 - w k_s of the blamed pair (<= 0: unstable)
  double compliance = 0.0;              // w = W_NN of the blamed pair [m/kN]
  double softening_slope = 0.0;         // k_s of its law [kN/m] (> 0 when it softens)
  int block_order = 0;                  // order of the normal block tested
  std::string rows;                     // the failing minor's rows, "name:lambda1, ..."
  LcpSolutionCase solution_case = LcpSolutionCase::kUndetermined;
  int solutions = -1;                   // distinct solutions found (-1: not enumerated)
};

// The interface LCP matrix is not a P-matrix: uniqueness (and stability) is lost.
// All diagnostic data are fields; the message is formed from them.
class NotPMatrixError : public NumericalError {
 public:
  NotPMatrixError(double time, NotPMatrixInfo info)
      : NumericalError(message(time, info)), time_(time), info_(std::move(info)) {}
  double time() const { return time_; }
  int pair() const { return info_.pair; }
  const std::string& pairName() const { return info_.pair_name; }
  double criterion() const { return info_.criterion; }
  const NotPMatrixInfo& info() const { return info_; }

 private:
  static std::string message(double time, const NotPMatrixInfo& i) {
    const double inv_w = i.compliance > 0.0 ? 1.0 / i.compliance : std::numeric_limits<double>::infinity();
    return fmt::format(
        "interface LCP is not a P-matrix at t = {:.6g} s, pair '{}': {}{}. Stability criterion of pair '{}': "
        "1 - w k_s = {:.6g} <= 0 (w = W_NN = {:.6g} m/kN, softening slope k_s = {:.6g} kN/m, 1/w = {:.6g} kN/m); "
        "the normal block of order {} has a non-positive principal minor on rows {{{}}}. The softening is steeper "
        "than the structure can follow (snap-back). To change: a stiffer structure at the pair (raises 1/w), a "
        "gentler softening slope of the law (k_s < 1/w), or a smaller dt (the dynamic stiffness grows as 1/dt^2)",
        time, i.pair_name, toString(i.solution_case),
        i.solutions >= 0 ? fmt::format(" ({} found by enumeration)", i.solutions) : std::string(), i.pair_name,
        i.criterion, i.compliance, i.softening_slope, inv_w, i.block_order, i.rows);
  }

  double time_;
  NotPMatrixInfo info_;
};

// A step produced non-finite or exploding values, or an LCP failed to solve.
class DivergenceError : public NumericalError {
 public:
  DivergenceError(double time, const std::string& detail)
      : NumericalError(fmt::format("step diverged at t = {:.6g} s: {}", time, detail)), time_(time), detail_(detail) {}
  double time() const { return time_; }
  const std::string& detail() const { return detail_; }

 private:
  double time_;
  std::string detail_;
};

// An LCP that every method of the fallback chain failed on (no proof that it
// has no solution). The transient analysis may split the step on it.
class LcpNotSolvedError : public DivergenceError {
 public:
  LcpNotSolvedError(double time, const std::string& detail, int order) : DivergenceError(time, detail), order_(order) {}
  int order() const { return order_; }

 private:
  int order_;
};

class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace abut

#define ABUT_ASSERT(cond, ...)                                                                       \
  do {                                                                                               \
    if (!(cond))                                                                                     \
      throw ::abut::LogicError(fmt::format("internal error at {}:{}: {} ({})", __FILE__, __LINE__, \
                                           #cond, fmt::format(__VA_ARGS__)));                        \
  } while (0)
