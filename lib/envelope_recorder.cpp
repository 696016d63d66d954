#include "lib/envelope_recorder.hpp"

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut {

EnvelopeRecorder::EnvelopeRecorder(std::vector<ResponseQuantity> quantities) : quantities_(std::move(quantities)) {
  for (const auto& q : quantities_) {
    index_.emplace(q.name, envelopes_.size());  // keeps the first of a repeated name
    envelopes_.push_back({q.name, q.unit});
  }
}

void EnvelopeRecorder::Record(const StepSample& sample) {
  for (std::size_t i = 0; i < quantities_.size(); ++i) {
    const double q = quantities_[i].value(sample);
    auto& e = envelopes_[i];
    if (std::abs(q) > e.peak) {
      e.peak = std::abs(q);
      e.time = sample.t;
    }
    e.max = std::max(e.max, q);
    e.min = std::min(e.min, q);
  }
}

const Envelope& EnvelopeRecorder::operator[](const std::string& name) const {
  if (const auto it = index_.find(name); it != index_.end()) return envelopes_[it->second];
  throw InputError("<api>", "envelope", name, "the name of a recorded quantity");
}

}  // namespace abut
