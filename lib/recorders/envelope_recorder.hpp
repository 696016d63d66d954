#pragma once
// EnvelopeRecorder: peak absolute value of each quantity over the run and the
// time it occurs (every committed step and sub-step counts, on the grid or not).
// By default a peak between two samples is placed by the parabola through the
// three samples around it (peak_interpolation.hpp); PeakEstimate::kSampled keeps
// the largest sample, as a recorder of OpenSees reports it. No parabola spans a
// change of the contact status (a pair opening, closing, sticking, slipping or
// entering another segment of its law): there the response has a kink (a force
// peaks at a law's corner, which a located event makes a sample), and a parabola
// across it would overshoot.
//
// A city block records ~3 quantities per interface pair, thousands per step: the
// per-step data (the value functions and 4 doubles per quantity) is kept apart
// from the names, so that a step streams through two compact arrays. The quantities
// linear in u with a sparse row (ResponseQuantity::displacement_row: roof
// displacements, base forces, drifts, storey shears) are the rows of one sparse
// matrix, evaluated in one pass; only the others cost a call each.
#include <string>
#include <unordered_map>
#include <vector>

#include "lib/analysis/recorder.hpp"
#include "lib/recorders/peak_interpolation.hpp"
#include "lib/recorders/response_quantity.hpp"

namespace abut::inline recorders {

struct Envelope {
  std::string name, unit;
  double peak = 0.0;       // max |q| (non-finite from the first non-finite value on)
  double time = 0.0;       // when it occurs [s]
  double max = 0.0, min = 0.0;
};

class EnvelopeRecorder final : public Recorder {
 public:
  explicit EnvelopeRecorder(std::vector<ResponseQuantity> quantities,
                            PeakEstimate estimate = PeakEstimate::kInterpolated);
  void Record(const StepSample& sample) override;
  // The envelopes so far (a snapshot, refreshed by each call).
  const std::vector<Envelope>& envelopes() const;
  // The first quantity of that name (O(1)), a snapshot; throws InputError if there is none.
  Envelope operator[](const std::string& name) const;

 private:
  struct Extremes {
    double peak = 0.0, time = 0.0, max = 0.0, min = 0.0;
    double last = 0.0, before = 0.0;  // the previous two samples, for the interpolation
  };
  void Update(std::size_t i, double q, double t);
  void Extend(Extremes& e, double q, double t) const;

  bool interpolate_;
  double times_[2] = {0.0, 0.0};  // the times of the samples `before` and `last`
  long samples_ = 0;
  // Whether the contact status changed into the sample `last` and into this one.
  bool changed_last_ = false, changed_now_ = false;
  contact::InterfaceStatus last_status_;

  // Quantity i = linear_of_row_[k] is row k of linear_rows_ (row-major: a row is contiguous).
  SparseRowMatrix linear_rows_;
  std::vector<std::size_t> linear_of_row_;
  // The other quantities: quantity called_[k] is values_[k](sample).
  std::vector<std::function<double(const StepSample&)>> values_;
  std::vector<std::size_t> called_;
  std::vector<Extremes> extremes_;
  mutable std::vector<Envelope> envelopes_;  // names and units; the numbers copied on read
  const Envelope& refreshed(std::size_t i) const;  // envelopes_[i] with the current numbers
  std::unordered_map<std::string, std::size_t> index_;  // name -> first envelope of that name
};

}  // namespace abut::recorders
