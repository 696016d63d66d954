#include "lib/recorders/energy_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace abut::inline recorders {

EnergyRecorder::EnergyRecorder(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                               std::vector<Vector> influence, const SparseMatrix& B)
    : M_(M), C_(C), K_(K), B_(B) {
  for (const auto& i : influence) m_iota_.push_back(M * i);
}

void EnergyRecorder::Record(const StepSample& s) {
  const Vector& u = *s.u;
  const Vector& v = *s.v;
  double p_damp = C_.nonZeros() > 0 ? v.dot(C_ * v) : 0.0;
  double p_in = 0.0;
  if (s.ground_acceleration)
    for (std::size_t k = 0; k < m_iota_.size() && static_cast<int>(k) < s.ground_acceleration->size(); ++k)
      p_in -= (*s.ground_acceleration)(static_cast<int>(k)) * v.dot(m_iota_[k]);
  double p_int = 0.0;
  if (s.r && s.r->size() == B_.cols() && B_.cols() > 0) p_int = -v.dot(B_ * (*s.r));
  if (started_) {
    const double h = s.t - now_.t;
    now_.damping += 0.5 * h * (p_damp + p_damp_);
    now_.input += 0.5 * h * (p_in + p_in_);
    now_.interface += 0.5 * h * (p_int + p_int_);
  }
  started_ = true;
  now_.t = s.t;
  now_.kinetic = 0.5 * v.dot(M_ * v);
  now_.strain = 0.5 * u.dot(K_ * u);
  p_damp_ = p_damp, p_in_ = p_in, p_int_ = p_int;
  max_error_ = std::max(max_error_, std::abs(now_.error()));
  max_energy_ = std::max({max_energy_, now_.kinetic + now_.strain, std::abs(now_.input), now_.damping});
}

}  // namespace abut::recorders
