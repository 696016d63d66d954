#pragma once
// The end-of-step state of one contact pair, in one place: its laws' trial state
// and its PairStatus (contact/interface_status.hpp). Every path that finishes a
// pair (ContactProblem's LCP answer, lib/contact_coupling's all-open and
// by-components answers, the initial state of pre-compressed pairs) goes through
// these two functions, so that the status the step control compares is computed
// by one rule:
//   broken   the normal law is broken, committed or in its trial (fracture memory);
//   open     d = z_N - g <= 0;
//   contact  d > 0, on the law segment k with d_k < d <= d_k+1; then, for a
//            frictional pair (f > 0) carrying p > 0:
//              slip on face k  if ||s - s_n||_inf > status_tolerance, k the face
//                              e_k maximising e_k^T (s - s_n);
//              stick           otherwise.
//            A frictionless pair, or one with p = 0, has no tangential state.
// Units: d, s in m; p in kN; status_tolerance in m (>= 0).
#include "contact/interface.hpp"
#include "contact/interface_status.hpp"
#include "lib/core/types.hpp"

namespace abut::contact {

// A tangential law with f > 0 (only those pairs get friction rows in the LCP).
[[nodiscard]] bool frictional(const ContactPair& pair);

// Records the end-of-step penetration d [m] in the normal law (unless it is
// already broken) and the slip s [m] (size n_t) in the tangential law, if any.
void SetPairTrialState(ContactPair& pair, double penetration, const Vector& slip);

// The status of `pair` with end-of-step penetration d, normal force p and slip s
// (compared with the committed slip s_n of its tangential law). Reads the laws'
// committed and trial fracture state: call it after SetPairTrialState().
[[nodiscard]] PairStatus classifyPair(const ContactPair& pair, double penetration, double p, const Vector& slip,
                                      double status_tolerance);

}  // namespace abut::contact
