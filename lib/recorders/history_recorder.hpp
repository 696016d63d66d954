#pragma once
// HistoryRecorder: time histories of quantities, sampled every `interval`
// seconds on the analysis grid (a multiple of dt; 0 = every grid step), kept in
// memory and written as CSV with a header naming each column and its unit,
// e.g. "t [s],HxA [kN],N AB [kN]" (a header field with a comma or a quote is
// quoted as RFC 4180 says). Sub-steps inserted at contact events are not sampled
// (the columns stay equally spaced).
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "lib/analysis/recorder.hpp"
#include "lib/recorders/response_quantity.hpp"

namespace abut::inline recorders {

class HistoryRecorder final : public Recorder {
 public:
  HistoryRecorder(std::vector<ResponseQuantity> quantities, double interval);
  void Record(const StepSample& sample) override;

  const std::vector<ResponseQuantity>& quantities() const { return quantities_; }
  const std::vector<double>& times() const { return times_; }
  // value(k, i): quantity i at times()[k] (k < times().size()).
  double value(std::size_t k, std::size_t i) const { return values_[k * quantities_.size() + i]; }
  std::vector<double> column(const std::string& name) const;

  void WriteCsv(std::ostream& out) const;

 private:
  std::vector<ResponseQuantity> quantities_;
  double interval_;
  double next_ = 0.0;
  std::vector<double> times_;
  std::vector<double> values_;  // row after row, quantities_.size() per row: no allocation per sample
};

}  // namespace abut::recorders
