#pragma once
// Is M a P-matrix (every principal minor det M(alpha, alpha) > 0)? Equivalently,
// LCP(M, q) has exactly one solution for every q (Samelson-Thrall-Wesler; CPS 2009,
// theorem 3.3.7). For the interface LCP this is the structure's stability
// criterion (DESIGN.md section 2): one pair with the crushing law has
// M = I + w 1 k^T and the minor of {0, 1} is 1 - w k_s.
//
// Exact test (n <= Options::exact_max_size, default 16): all 2^n - 1 principal
// minors, by the recursive Schur-complement test of Tsatsomeros and Li (BIT 40,
// 2000): M is P iff m_00 > 0 and both M with row/column 0 deleted and the Schur
// complement M / m_00 are P. Each of the 2^n - 1 nodes checks one pivot
//     det M(S u {r}) / det M(S)
// (S the indices eliminated so far, r the first remaining), so a failure names the
// index set S u {r} and its minor det M(S u {r}). Cost O(2^n n), 2^16 ~ 65k nodes.
// Rounding: a pivot <= tolerance * max|M| counts as non-positive (a minor that
// small relative to the matrix is zero within rounding, and uniqueness is lost
// numerically anyway).
//
// Larger n: necessary conditions (diagonal entries and 2x2 minors positive,
// det M > 0) can prove "no"; sufficient ones prove "yes":
//   - the symmetric part (M + M^T)/2 positive definite (then x^T M x > 0 for x != 0);
//   - M an H-matrix with positive diagonal: the comparison matrix <M>
//     (|m_ii| on the diagonal, -|m_ij| off it) is a nonsingular M-matrix, certified
//     by x > 0 with <M> x > 0 (x = <M>^-1 1); this covers strict diagonal dominance.
// Otherwise the answer is kUnknown. For every n <= exact_max_size the two
// sufficient tests are tried before the exact one (same verdict, O(n^3) instead
// of O(2^n n) when they succeed; a "no" is still found and named exactly).
#include <string>
#include <vector>

#include "lib/core/types.hpp"

namespace abut::contact {

enum class PMatrixVerdict { kYes, kNo, kUnknown };

const char* toString(PMatrixVerdict verdict);

struct PMatrixReport {
  PMatrixVerdict verdict = PMatrixVerdict::kUnknown;
  std::string method;            // how it was decided (or what was tried)
  std::vector<int> failing_set;  // kNo: a principal index set (sorted) with minor <= 0
  double failing_minor = 0.0;    // kNo: det M(failing_set, failing_set)
  [[nodiscard]] bool isP() const { return verdict == PMatrixVerdict::kYes; }
};

struct PMatrixOptions {
  int exact_max_size = 16;    // all principal minors up to this n; 0..24
  double tolerance = 1e-13;   // pivot ratio <= tolerance * max|M| counts as <= 0; [0, 1e-3]
};

// Throws InputError if M is not square or not finite.
PMatrixReport isPMatrix(const Matrix& M, const PMatrixOptions& options = PMatrixOptions());

}  // namespace abut::contact
