#pragma once
// Recorder: observes the committed states of a transient analysis. The analysis
// calls Record() after the initial state and after every committed step or
// sub-step; `on_grid` is true at the times t_k = k dt of the nominal step (the
// times a history file samples), false at the ends of sub-steps that step
// control inserted at contact events (envelopes must see those too).
#include <memory>
#include <vector>

#include "contact/interface_status.hpp"
#include "lib/core/types.hpp"

namespace abut::inline analysis {

struct StepSample {
  double t = 0.0;
  const Vector* u = nullptr;   // reduced displacements relative to the ground
  const Vector* v = nullptr;
  const Vector* a = nullptr;
  const Vector* r = nullptr;   // interface forces (stacked as the columns of B); empty without contact
  const Vector* z = nullptr;   // interface kinematics B^T u (approach, tangential slip)
  const contact::InterfaceStatus* contact_status = nullptr;  // per pair; null without contact
  const Vector* ground_acceleration = nullptr;  // one value per ground direction [m/s^2]
  bool on_grid = true;
};

class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void Record(const StepSample& sample) = 0;
  virtual void Finish() {}
};

// Forwards to several recorders.
class RecorderList final : public Recorder {
 public:
  void Add(Recorder* r) { list_.push_back(r); }
  void Record(const StepSample& s) override {
    for (auto* r : list_) r->Record(s);
  }
  void Finish() override {
    for (auto* r : list_) r->Finish();
  }

 private:
  std::vector<Recorder*> list_;
};

}  // namespace abut::analysis
