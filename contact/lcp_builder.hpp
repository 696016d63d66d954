#pragma once
// LcpBuilder: assembles the LCP of ContactProblem (the equations, the chain form
// and the scaling are in contact/contact_problem.hpp) like a system descriptor
// (Chrono's ChSystemDescriptor): each pair in the LCP brings its variables and
// its complementarity rows, each of its laws its part of them.
//
//   normal law, K kinks (chain form)   variables lambda_0 .. lambda_{K-1};
//                                      force column   p = sum_i k_i lambda_i;
//                                      rows  lambda_0 - (z_N - g),
//                                            lambda_i - lambda_{i-1} + (d_i - d_{i-1}).
//   contact damping (damped pairs)     variable mu;  force column p = mu (replaces the above);
//                                      row  mu - (sum_i k_i lambda_i + c_n zdot_N).
//   engaged tension pair (a law that   no variables; its normal force p is eliminated with the
//   allows tension, d > 0: contact/    tangential ones, from its equality p = S_0 (z_N - g) + c_n zdot_N,
//   contact_problem.hpp)               zdot_N = a1 z_N + o:  C_N p + (W r)_N = z_hat_N - g_N,
//                                      C_N = 1 / (S_0 + c_n a1), g_N = C_N (S_0 g - c_n o).
//   Coulomb law (f > 0), faces e_k     variables sigma_k;  slip columns E sigma of the
//                                      stick equations (C_T + W_TT) q_T = z_T - s_n - W_TN p - E sigma;
//                                      rows  h f p - e_k^T q_T.
// The eliminated rows X (tangential forces and engaged normal forces) solve
//   (C_X + W_XX) r_X = z_hat_X - o_X - W_X,rest P v - E sigma
// (o_X the committed slips s_n or the offsets g_N), one LU per structure.
//
// The unknown forces r_F (normal and tangential forces of the pairs in the LCP,
// the global columns F) are affine in the variables: r_F = R v + r0 (r0 from
// the committed slips, per step), and z_F = z0 + Z v. The LCP is then
// M v + q with M = rows of (v, Z, R), q from (z0, r0, gaps, kinks).
//
// Two parts, so that a steady step costs only the second:
//  * the structure (M, R, Z, the stick LU, the scaling): a function of W_FF, the
//    layout, the damping coefficient a1 and the laws' committed forms. Gather()
//    compares those inputs bitwise with the last ones (the key) and rebuilds
//    only on a change;
//  * q, formed every step by FormQ().
// Scaling (positive diagonals, solutions and the P-property unchanged): the mu
// variables and the friction rows by the pair's stiffness scale max_r |S_r|, the
// whole q by its largest entry L; Forces() undoes it (v = L Dc v').
#include <vector>

#include <Eigen/LU>

#include "contact/interface.hpp"
#include "lib/core/types.hpp"

namespace abut::contact {

// Where one pair's unknowns live in the assembled LCP.
struct PairBlock {
  int pair = -1;     // pair index
  int col = -1;      // global column of b_N (tangents follow)
  int n_t = 0;       // tangential force unknowns (0 if frictionless)
  int lambda0 = -1;  // first lambda variable
  int kinks = 0;
  int mu = -1;       // damping variable, -1 if undamped
  bool engaged = false;  // tension pair with its normal force eliminated (kinks = 0, mu = -1)
  int sigma0 = -1;   // first friction variable
  int faces = 0;
  int fN = -1;       // index of p_j in the unknown forces r_F
  int fT = -1;       // index of q_T,j in r_F
  double kappa = 1.0;  // stiffness scale of the law [kN/m]
  [[nodiscard]] int numVariables() const { return kinks + (mu >= 0 ? 1 : 0) + faces; }
  [[nodiscard]] bool owns(int variable) const { return variable >= lambda0 && variable < lambda0 + numVariables(); }
};

class LcpBuilder {
 public:
  // `interface` must outlive the builder.
  explicit LcpBuilder(const Interface& interface) : interface_(interface) {}

  // The variables of the pairs flagged in `in_lcp` (id order); `damped` pairs get mu;
  // `engaged` pairs (empty: none; frictionless, one-kink laws, checked by the caller)
  // have their normal force eliminated (no variables).
  void Collect(const std::vector<bool>& in_lcp, const std::vector<bool>& damped,
               const std::vector<bool>& engaged = {});
  [[nodiscard]] int order() const { return n_; }
  [[nodiscard]] const std::vector<PairBlock>& blocks() const { return blocks_; }
  [[nodiscard]] bool anyDamped() const { return any_mu_; }
  // An engaged pair is in the set (its force is nonzero even when order() == 0).
  [[nodiscard]] bool anyEngaged() const { return any_engaged_; }

  // W_FF, z_F of this step and, on a key change, the structure. Returns true
  // when the structure was rebuilt. Throws NumericalError (with `time`) for a
  // singular stick system. a1: the rate coefficient of the damped rows [1/s].
  bool Gather(double time, const Vector& z_hat, const Matrix& W, double a1);
  // Forget the structure (the next Gather() rebuilds).
  void Invalidate() { cached_ = false; }

  // q of this step; zdot_offset (size numColumns) only read for damped pairs.
  void FormQ(double a1, const Vector* zdot_offset);

  // The scaled LCP (M' v' + q').
  [[nodiscard]] const Matrix& M() const { return Ms_; }
  [[nodiscard]] const Vector& q() const { return qs_; }
  // The lambda and mu variables, ascending (the normal block of M).
  [[nodiscard]] const std::vector<int>& normalVariables() const { return normal_vars_; }

  // The global forces r (size numColumns; zero outside F) of the scaled solution v'.
  void Forces(const Vector& v_scaled, Vector& r);

  [[nodiscard]] long assemblies() const { return assemblies_; }

 private:
  void BuildKey(double a1);
  void AssembleStructure(double time);
  // The laws' parts of the structure.
  void ForceColumns();                 // P (normal rows of r_F) and E sigma (tangential rows)
  void StickElimination(double time);  // R: r_F = R v + r0
  void NormalLawRows(const PairBlock& b);
  void DampingRow(const PairBlock& b, double a1);
  void CoulombRows(const PairBlock& b);

  const Interface& interface_;
  std::vector<PairBlock> blocks_;
  std::vector<int> F_;  // global columns of the unknown forces r_F
  std::vector<int> T_;  // tangential rows of r_F
  int n_ = 0;
  bool any_mu_ = false, any_engaged_ = false;
  std::vector<double> key_, cached_key_;
  bool cached_ = false;
  long assemblies_ = 0;
  // Structure (q-independent): r_F = R v + r0, z_F = z0 + Z v, scaled M' = Dr M Dc.
  Matrix WFF_, P_, ES_, A_, rhs_, WP_, R_, Z_, M_, Ms_;
  Eigen::PartialPivLU<Matrix> lu_;  // of the stick system C_T + W_TT
  Vector c_t_, row_scale_, col_scale_;
  std::vector<int> normal_vars_;
  // Per step.
  Vector zF_, rhs0_, r0T_, r0_, z0_, q_, qs_, v_, rF_;
  double L_ = 1.0;
};

}  // namespace abut::contact
