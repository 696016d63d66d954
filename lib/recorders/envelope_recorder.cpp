#include "lib/recorders/envelope_recorder.hpp"

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::inline recorders {

EnvelopeRecorder::EnvelopeRecorder(std::vector<ResponseQuantity> quantities) {
  values_.reserve(quantities.size());
  for (auto& q : quantities) {
    index_.emplace(q.name, envelopes_.size());  // keeps the first of a repeated name
    envelopes_.push_back({q.name, q.unit});
    values_.push_back(std::move(q.value));
  }
  extremes_.resize(values_.size());
}

void EnvelopeRecorder::Record(const StepSample& sample) {
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const double q = values_[i](sample);
    auto& e = extremes_[i];
    // A NaN fails every comparison: it would vanish from the envelope, so the
    // first non-finite value becomes the peak and stays (NaN > x is never true).
    if (std::abs(q) > e.peak || (!std::isfinite(q) && std::isfinite(e.peak))) {
      e.peak = std::abs(q);
      e.time = sample.t;
    }
    e.max = std::max(e.max, q);
    e.min = std::min(e.min, q);
  }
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
