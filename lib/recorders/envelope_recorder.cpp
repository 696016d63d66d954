#include "lib/recorders/envelope_recorder.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"
#include "lib/recorders/peak_interpolation.hpp"

namespace abut::inline recorders {

EnvelopeRecorder::EnvelopeRecorder(std::vector<ResponseQuantity> quantities, PeakEstimate estimate)
    : interpolate_(estimate == PeakEstimate::kInterpolated) {
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::Index columns = 0;
  for (std::size_t i = 0; i < quantities.size(); ++i) {
    auto& q = quantities[i];
    index_.emplace(q.name, envelopes_.size());  // keeps the first of a repeated name
    envelopes_.push_back({q.name, q.unit});
    if (q.displacement_row) {
      const auto row = static_cast<Eigen::Index>(linear_of_row_.size());
      for (SparseVector::InnerIterator it(*q.displacement_row); it; ++it) entries.emplace_back(row, it.index(), it.value());
      columns = std::max(columns, q.displacement_row->size());
      linear_of_row_.push_back(i);
    } else {
      values_.push_back(std::move(q.value));
      called_.push_back(i);
    }
  }
  linear_rows_.resize(static_cast<Eigen::Index>(linear_of_row_.size()), columns);
  linear_rows_.setFromTriplets(entries.begin(), entries.end());
  linear_rows_.makeCompressed();
  extremes_.resize(quantities.size());
}

[[gnu::always_inline]] inline void EnvelopeRecorder::Extend(Extremes& e, double q, double t) const {
  // A NaN fails every comparison: it would vanish from the envelope, so the
  // first non-finite value becomes the peak and stays (NaN > x is never true).
  if (std::abs(q) > e.peak || (!std::isfinite(q) && std::isfinite(e.peak))) {
    e.peak = std::abs(q);
    e.time = t;
  }
  e.max = std::max(e.max, q);
  e.min = std::min(e.min, q);
}

[[gnu::always_inline]] inline void EnvelopeRecorder::Update(std::size_t i, double q, double t) {
  auto& e = extremes_[i];
  Extend(e, q, t);
  if (!interpolate_) return;
  // The previous sample is an extremum of its neighbours (twice a cycle): the
  // parabola's vertex extends the envelope.
  const bool extremum = e.last != 0.0 && ((e.last >= e.before && e.last >= q) || (e.last <= e.before && e.last <= q));
  if (samples_ >= 2 && extremum && !changed_last_ && !changed_now_)
    if (const auto p = ParabolicPeak(times_[0], e.before, times_[1], e.last, t, q)) Extend(e, p->value, p->time);
  e.before = e.last;
  e.last = q;
}

void EnvelopeRecorder::Record(const StepSample& sample) {
  if (interpolate_) {
    changed_now_ = false;
    if (sample.contact_status && *sample.contact_status != last_status_) {
      changed_now_ = samples_ > 0;
      last_status_ = *sample.contact_status;  // copied only when it changed
    }
  }
  if (!linear_of_row_.empty()) {
    const Vector& u = *sample.u;
    if (u.size() < linear_rows_.cols())
      throw InputError("<api>", "EnvelopeRecorder sample.u", fmt::format("{} entries", u.size()),
                       fmt::format("at least {} (the rows' size)", linear_rows_.cols()));
    const int* outer = linear_rows_.outerIndexPtr();
    const int* inner = linear_rows_.innerIndexPtr();
    const double* value = linear_rows_.valuePtr();
    for (std::size_t k = 0; k < linear_of_row_.size(); ++k) {
      double q = 0.0;  // the sum of ResponseQuantity::linear's `value`, term for term
      for (int p = outer[k]; p < outer[k + 1]; ++p) q += value[p] * u[inner[p]];
      Update(linear_of_row_[k], q, sample.t);
    }
  }
  for (std::size_t k = 0; k < values_.size(); ++k) Update(called_[k], values_[k](sample), sample.t);
  times_[0] = times_[1];
  times_[1] = sample.t;
  changed_last_ = changed_now_;
  ++samples_;
}

const Envelope& EnvelopeRecorder::refreshed(std::size_t i) const {
  const auto& x = extremes_[i];
  auto& e = envelopes_[i];
  e.peak = x.peak, e.time = x.time, e.max = x.max, e.min = x.min;
  return e;
}

const std::vector<Envelope>& EnvelopeRecorder::envelopes() const {
  for (std::size_t i = 0; i < extremes_.size(); ++i) (void)refreshed(i);
  return envelopes_;
}

Envelope EnvelopeRecorder::operator[](const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw InputError("<api>", "envelope", name, "the name of a recorded quantity");
  return refreshed(it->second);
}

}  // namespace abut::recorders
