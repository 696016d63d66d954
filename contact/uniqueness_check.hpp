#pragma once
// Uniqueness of the interface LCP (DESIGN.md section 2): the normal block of M
// (the lambda and mu rows and columns of contact/lcp_builder.hpp) is tested for
// the P-property; for one pair with compliance w its principal minors are 1 and
// 1 + w S_r (S_r the segment slopes), so it is P iff 1 + w S_r > 0 on every
// softening segment, i.e. the paper's stability criterion 1 - w k_s > 0.
//
// When the block is not P, DiagnoseNotP() blames the pair of the failing
// principal minor with the smallest margin and, for an LCP of order at most
// `enumeration_max`, enumerates every complementary basis to say which case
// this step is in (no solution, several distinct force vectors, or one). The
// answer is a NotPMatrixInfo (lib/core/errors.hpp) for NotPMatrixError.
#include <vector>

#include "contact/interface.hpp"
#include "contact/lcp_builder.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/types.hpp"

namespace abut::contact {

// Result of the uniqueness test of one LCP's normal block.
enum class [[nodiscard]] PMatrixCheck {
  kNotChecked,  // Options::check_p_matrix off, or no LCP this step
  kPMatrix,     // proven P: the solution is unique
  kNotP,        // a principal minor is <= 0: uniqueness (and stability) lost
  kUnknown,     // too large for the exact test and the sufficient test failed
};
const char* toString(PMatrixCheck check);
// Severity order kNotChecked < kPMatrix < kUnknown < kNotP (the worst of several LCPs).
int severity(PMatrixCheck check);

// The stability margin of a pair with diagonal compliance w [m/kN]: the minimum
// over the law's softening segments of 1 + w S_r (S_r = k_0 + ... + k_r < 0 the
// segment slopes); 1 if the law never softens. <= 0: the pair's LCP block is not P.
double stabilityMargin(const materials::PiecewiseLinearForm& form, double w);

struct NormalBlockCheck {
  PMatrixCheck verdict = PMatrixCheck::kNotChecked;
  std::vector<int> failing;  // kNotP: positions (in the normal block) of the failing minor
};

// The P-test of the builder's normal block (exact up to order p_exact_max).
NormalBlockCheck checkNormalBlock(const LcpBuilder& lcp, int p_exact_max);

// The diagnosis of a non-P block (check.verdict == kNotP). Enumeration (when
// lcp.order() <= enumeration_max) changes the builder's scratch only.
NotPMatrixInfo DiagnoseNotP(const Interface& interface, LcpBuilder& lcp, const Matrix& W,
                            const NormalBlockCheck& check, int enumeration_max);

}  // namespace abut::contact
