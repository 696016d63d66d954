#pragma once
// EnvelopeRecorder: peak absolute value of each quantity over the run and the
// time it occurs (every committed step and sub-step counts, on the grid or not).
#include <string>
#include <unordered_map>
#include <vector>

#include "lib/recorder.hpp"
#include "lib/response_quantity.hpp"

namespace abut {

struct Envelope {
  std::string name, unit;
  double peak = 0.0;       // max |q|
  double time = 0.0;       // when it occurs [s]
  double max = 0.0, min = 0.0;
};

class EnvelopeRecorder final : public Recorder {
 public:
  explicit EnvelopeRecorder(std::vector<ResponseQuantity> quantities);
  void Record(const StepSample& sample) override;
  const std::vector<Envelope>& envelopes() const { return envelopes_; }
  // The first quantity of that name (O(1)); throws InputError if there is none.
  const Envelope& operator[](const std::string& name) const;

 private:
  std::vector<ResponseQuantity> quantities_;
  std::vector<Envelope> envelopes_;
  std::unordered_map<std::string, std::size_t> index_;  // name -> first envelope of that name
};

}  // namespace abut
