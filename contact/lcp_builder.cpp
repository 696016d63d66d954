#include "contact/lcp_builder.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <fmt/format.h>
#include <limits>

#include "contact/pair_classifier.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {

void LcpBuilder::Collect(const std::vector<bool>& in_lcp, const std::vector<bool>& damped,
                         const std::vector<bool>& engaged) {
  blocks_.clear();
  F_.clear();
  n_ = 0;
  any_mu_ = any_engaged_ = false;
  for (int j = 0; j < interface_.numPairs(); ++j) {
    if (!in_lcp[static_cast<size_t>(j)]) continue;
    const ContactPair& pair = interface_.pair(PairId(j));
    const auto& form = pair.normalLaw().piecewise();
    PairBlock b;
    b.pair = j;
    b.col = interface_.column(PairId(j));
    b.kinks = form.numKinks();
    b.kappa = std::max(form.maxAbsSlope(), std::numeric_limits<double>::min());
    b.lambda0 = n_;
    if (!engaged.empty() && engaged[static_cast<size_t>(j)]) {
      b.engaged = any_engaged_ = true;
      b.kinks = 0;
    }
    n_ += b.kinks;
    if (!b.engaged && damped[static_cast<size_t>(j)]) {
      b.mu = n_++;
      any_mu_ = true;
    }
    if (frictional(pair)) {
      b.n_t = pair.numTangents();
      b.faces = static_cast<int>(pair.tangentialLaw()->directions().cols());
      b.sigma0 = n_;
      n_ += b.faces;
    }
    b.fN = static_cast<int>(F_.size());
    F_.push_back(b.col);
    if (b.n_t > 0) {
      b.fT = static_cast<int>(F_.size());
      for (int t = 0; t < b.n_t; ++t) F_.push_back(b.col + 1 + t);
    }
    blocks_.push_back(b);
  }
}

// Everything the structure is a function of: a1 (damped rows), the layout, the
// laws' committed forms and friction constants, W_FF. Equal key => equal structure.
void LcpBuilder::BuildKey(double a1) {
  auto& key = key_;
  key.clear();
  key.push_back(a1);
  key.push_back(static_cast<double>(n_));
  for (const PairBlock& b : blocks_) {
    const ContactPair& pair = interface_.pair(PairId(b.pair));
    const auto& form = pair.normalLaw().piecewise();
    key.push_back(static_cast<double>(b.pair));
    // c_n (damped), -2 - c_n (engaged: <= -2), -1 (neither).
    const double c = pair.normalLaw().dampingCoefficient();
    key.push_back(b.mu >= 0 ? c : (b.engaged ? -2.0 - c : -1.0));
    key.insert(key.end(), form.kinks.begin(), form.kinks.end());
    key.insert(key.end(), form.slope_changes.begin(), form.slope_changes.end());
    if (b.n_t > 0) {
      const auto& law = *pair.tangentialLaw();
      key.push_back(law.stickCompliance());
      key.push_back(law.boundFactor() * law.coefficient());
      const Matrix& E = law.directions();
      key.insert(key.end(), E.data(), E.data() + E.size());
    }
  }
  key.insert(key.end(), WFF_.data(), WFF_.data() + WFF_.size());
}

bool LcpBuilder::Gather(double time, const Vector& z_hat, const Matrix& W, double a1) {
  const int nF = static_cast<int>(F_.size());
  WFF_.resize(nF, nF);
  for (int b = 0; b < nF; ++b)
    for (int a = 0; a < nF; ++a) WFF_(a, b) = W(F_[static_cast<size_t>(a)], F_[static_cast<size_t>(b)]);
  zF_.resize(nF);
  for (int a = 0; a < nF; ++a) zF_[a] = z_hat[F_[static_cast<size_t>(a)]];
  BuildKey(any_mu_ || any_engaged_ ? a1 : 0.0);
  const bool hit = cached_ && key_.size() == cached_key_.size() &&
                   std::equal(key_.begin(), key_.end(), cached_key_.begin(), [](double x, double y) {
                     return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
                   });
  if (hit) return false;
  cached_ = false;
  AssembleStructure(time);
  ++assemblies_;
  cached_key_.assign(key_.begin(), key_.end());
  cached_ = true;
  return true;
}

void LcpBuilder::AssembleStructure(double time) {
  ForceColumns();
  StickElimination(time);
  Z_.noalias() = -WFF_ * R_;  // z_F = z0 + Z v
  M_.setZero(n_, n_);
  row_scale_.setOnes(n_);
  col_scale_.setOnes(n_);
  normal_vars_.clear();
  for (const PairBlock& b : blocks_) {
    NormalLawRows(b);
    if (b.mu >= 0) DampingRow(b, key_[0]);
    if (b.n_t > 0) CoulombRows(b);
  }
  std::sort(normal_vars_.begin(), normal_vars_.end());
  // Scaling: M' = Dr M Dc (q' = Dr q / L per step; v = L Dc v').
  Ms_.noalias() = row_scale_.asDiagonal() * M_ * col_scale_.asDiagonal();
}

// p = P v (normal rows of r_F) and the slip directions E sigma (tangential rows).
void LcpBuilder::ForceColumns() {
  const int nF = static_cast<int>(F_.size());
  P_.setZero(nF, n_);
  ES_.setZero(nF, n_);
  T_.clear();
  c_t_.resize(nF);
  int nT = 0;
  for (const PairBlock& b : blocks_) {
    const ContactPair& pair = interface_.pair(PairId(b.pair));
    const auto& form = pair.normalLaw().piecewise();
    if (b.engaged) {
      // Eliminated with the tangential rows: compliance 1 / (S_0 + c_n a1), no P entries.
      T_.push_back(b.fN);
      c_t_[nT++] = 1.0 / (form.slope_changes[0] + pair.normalLaw().dampingCoefficient() * key_[0]);
    } else if (b.mu >= 0) {
      P_(b.fN, b.mu) = 1.0;
    } else {
      for (int i = 0; i < b.kinks; ++i) P_(b.fN, b.lambda0 + i) = form.slope_changes[static_cast<size_t>(i)];
    }
    if (b.n_t == 0) continue;
    const auto& law = *pair.tangentialLaw();
    const Matrix& E = law.directions();
    for (int t = 0; t < b.n_t; ++t) {
      T_.push_back(b.fT + t);
      c_t_[nT++] = law.stickCompliance();
      for (int k = 0; k < b.faces; ++k) ES_(b.fT + t, b.sigma0 + k) = E(t, k);
    }
  }
}

// r_F = R v + r0: normal rows explicit, tangential rows from the stick equations
// (C_T + W_TT) q_T = z_hat_T - s_n - W_TN p - E sigma  (r0 is formed per step).
void LcpBuilder::StickElimination(double time) {
  R_ = P_;
  const int nT = static_cast<int>(T_.size());
  if (nT == 0) return;
  A_.resize(nT, nT);
  rhs_.resize(nT, n_);
  WP_.noalias() = WFF_ * P_;  // only the normal columns of W act on P
  for (int a = 0; a < nT; ++a) {
    const int ta = T_[static_cast<size_t>(a)];
    for (int b = 0; b < nT; ++b) A_(a, b) = WFF_(ta, T_[static_cast<size_t>(b)]);
    A_(a, a) += c_t_[a];
    rhs_.row(a) = -(WP_.row(ta) + ES_.row(ta));
  }
  lu_.compute(A_);
  const double rcond = lu_.rcond();
  if (!(rcond > 1e-13))
    throw NumericalError(fmt::format(
        "t = {:.6g} s: the stick equations (C_T + W_TT) q_T = ... of the frictional pairs are singular "
        "(reciprocal condition {:.3g}); with rigid stick the tangential rows of B must be independent (the "
        "normal rows of engaged tension pairs are eliminated with them)",
        time, rcond));
  Z_.noalias() = lu_.solve(rhs_);  // RT, reusing Z's storage
  for (int a = 0; a < nT; ++a) R_.row(T_[static_cast<size_t>(a)]) = Z_.row(a);
}

// lambda_0 - (z_N - g);  lambda_i - lambda_{i-1} + (d_i - d_{i-1})  [m]
void LcpBuilder::NormalLawRows(const PairBlock& b) {
  if (b.engaged) return;  // no variables: its force is eliminated
  const int l0 = b.lambda0;
  M_(l0, l0) += 1.0;
  M_.row(l0) -= Z_.row(b.fN);
  for (int i = 1; i < b.kinks; ++i) {
    M_(l0 + i, l0 + i) = 1.0;
    M_(l0 + i, l0 + i - 1) = -1.0;
  }
  for (int i = 0; i < b.kinks; ++i) normal_vars_.push_back(l0 + i);
}

// mu - (sum k lambda + c (a1 z_N + o))  [kN, scaled by 1/kappa]
void LcpBuilder::DampingRow(const PairBlock& b, double a1) {
  const auto& law = interface_.pair(PairId(b.pair)).normalLaw();
  const auto& form = law.piecewise();
  const double c = law.dampingCoefficient();
  M_(b.mu, b.mu) += 1.0;
  for (int i = 0; i < b.kinks; ++i) M_(b.mu, b.lambda0 + i) -= form.slope_changes[static_cast<size_t>(i)];
  M_.row(b.mu) -= c * a1 * Z_.row(b.fN);
  row_scale_[b.mu] = 1.0 / b.kappa;
  col_scale_[b.mu] = b.kappa;
  normal_vars_.push_back(b.mu);
}

// h f p - e_k^T q_T  [kN, scaled by 1/kappa]
void LcpBuilder::CoulombRows(const PairBlock& b) {
  const auto& law = *interface_.pair(PairId(b.pair)).tangentialLaw();
  const double hf = law.boundFactor() * law.coefficient();
  const Matrix& E = law.directions();
  for (int k = 0; k < b.faces; ++k) {
    const int row = b.sigma0 + k;
    M_.row(row) = hf * R_.row(b.fN) - E.col(k).transpose() * R_.middleRows(b.fT, b.n_t);
    row_scale_[row] = 1.0 / b.kappa;
  }
}

void LcpBuilder::FormQ(double a1, const Vector* zdot_offset) {
  // r0: the stick elimination of the committed slips (and of the engaged pairs'
  // offsets g_N); z0 = z_F - W_FF r0. Rows in the order of T_ (ForceColumns).
  const int nF = static_cast<int>(F_.size());
  r0_.setZero(nF);
  const int nT = static_cast<int>(T_.size());
  if (nT > 0) {
    rhs0_.resize(nT);
    int a = 0;
    for (const PairBlock& b : blocks_) {
      if (b.engaged) {
        const ContactPair& pair = interface_.pair(PairId(b.pair));
        const double s0 = pair.normalLaw().piecewise().slope_changes[0];
        const double c = pair.normalLaw().dampingCoefficient();
        const double o = zdot_offset != nullptr ? (*zdot_offset)[b.col] : 0.0;
        rhs0_[a++] = zF_[b.fN] - (s0 * pair.gap() - c * o) / (s0 + c * a1);
      }
      if (b.n_t == 0) continue;
      const Vector& slip = interface_.pair(PairId(b.pair)).tangentialLaw()->slip();
      for (int t = 0; t < b.n_t; ++t, ++a) rhs0_[a] = zF_[b.fT + t] - slip[t];
    }
    r0T_.noalias() = lu_.solve(rhs0_);
    for (int k = 0; k < nT; ++k) r0_[T_[static_cast<size_t>(k)]] = r0T_[k];
  }
  z0_ = zF_;
  z0_.noalias() -= WFF_ * r0_;
  q_.setZero(n_);
  for (const PairBlock& b : blocks_) {
    const ContactPair& pair = interface_.pair(PairId(b.pair));
    const auto& form = pair.normalLaw().piecewise();
    const int l0 = b.lambda0;
    if (b.kinks > 0) q_[l0] = -(z0_[b.fN] - pair.gap());
    for (int i = 1; i < b.kinks; ++i)
      q_[l0 + i] = form.kinks[static_cast<size_t>(i)] - form.kinks[static_cast<size_t>(i) - 1];
    if (b.mu >= 0) {
      const double c = pair.normalLaw().dampingCoefficient();
      q_[b.mu] = -c * (a1 * z0_[b.fN] + (*zdot_offset)[b.col]);
    }
    if (b.n_t > 0) {
      const auto& law = *pair.tangentialLaw();
      const double hf = law.boundFactor() * law.coefficient();
      const Matrix& E = law.directions();
      for (int k = 0; k < b.faces; ++k)
        q_[b.sigma0 + k] = hf * r0_[b.fN] - E.col(k).dot(r0_.segment(b.fT, b.n_t));
    }
  }
  qs_ = row_scale_.cwiseProduct(q_);
  const double qmax = n_ > 0 ? qs_.lpNorm<Eigen::Infinity>() : 0.0;
  L_ = qmax > 0.0 ? qmax : 1.0;
  qs_ /= L_;
}

void LcpBuilder::Forces(const Vector& v_scaled, Vector& r) {
  v_ = L_ * col_scale_.cwiseProduct(v_scaled);
  rF_ = r0_;
  rF_.noalias() += R_ * v_;
  for (size_t a = 0; a < F_.size(); ++a) r[F_[a]] = rF_[static_cast<Eigen::Index>(a)];
}

}  // namespace abut::contact
