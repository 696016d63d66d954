#pragma once
// Piecewise-linear, possibly nonmonotone normal law through user points
// (d_j, p_j), j = 0..m, starting at (0, 0):
//
//     p(d) = 0 for d <= 0;   linear between consecutive points;
//     beyond d_m: held at p_m (Beyond::kHold, the default) or continued with the
//     last segment's slope (Beyond::kExtend; rejected if that slope is negative,
//     since the force would turn into tension).
//
// Example (the paper's Fig. 1d, concrete crushing; scenes/liolios-two-buildings.md
// section 7.2): points (0, 0), (d1, Fc), (d2, 0) held at zero beyond d2 = fracture,
// i.e. k_0 = Fc/d1, k_1 = -Fc/d1 - Fc/(d2 - d1), k_2 = Fc/(d2 - d1) in (1) of
// normal_law.hpp. crushing() builds it.
//
// Options:
//  - fracture_memory: the curve must end at zero force, held (else InputError).
//    d_break = the first point of the final run of zero-force points (d2 above).
//    Once a step ends with d > d_break and is committed, the pair is broken: it
//    never carries force again (normal or tangential; the contact problem drops it).
//    Without it the law is holonomic: past d_break the force is zero, and it
//    reappears if d comes back below d_break.
//  - damping c_n [kN s/m] >= 0: viscous contact damping while p(d) > 0.
// Units: d in m, p in kN.
#include <limits>
#include <string>
#include <vector>

#include "materials/normal_law.hpp"

namespace abut::materials {

class PiecewiseLinearLaw final : public NormalLaw {
 public:
  enum class Beyond { kHold, kExtend };
  struct Point {
    double d = 0.0;  // penetration [m]
    double p = 0.0;  // force [kN], >= 0
  };
  struct Options {
    Beyond beyond = Beyond::kHold;  // what the law does past the last point
    bool fracture_memory = false;   // a pair past d_break breaks for good (see above)
    double damping = 0.0;           // c_n [kN s/m], >= 0
  };

  // Validates: >= 2 points, the first exactly (0, 0), d strictly increasing,
  // all finite, p >= 0, some p > 0; Beyond::kExtend needs a last slope >= 0;
  // fracture_memory needs p_m = 0 and Beyond::kHold; damping finite and >= 0.
  // Throws InputError(source, field_prefix + "points" | "beyond" | "fracture_memory" | "damping", ...).
  PiecewiseLinearLaw(std::vector<Point> points, const Options& options, const std::string& source = "<api>",
                     const std::string& field_prefix = "");
  explicit PiecewiseLinearLaw(std::vector<Point> points) : PiecewiseLinearLaw(std::move(points), Options()) {}

  // The crushing/softening/fracture law: (0, 0), (d1, Fc), (d2, 0), held at zero.
  static PiecewiseLinearLaw crushing(double Fc, double d1, double d2, const Options& options);
  static PiecewiseLinearLaw crushing(double Fc, double d1, double d2) { return crushing(Fc, d1, d2, Options()); }

  [[nodiscard]] std::string name() const override { return "piecewise_linear"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override;

  [[nodiscard]] const std::vector<Point>& points() const { return points_; }
  [[nodiscard]] const Options& options() const { return options_; }
  // The penetration past which the pair breaks with fracture memory; +inf without.
  [[nodiscard]] double breakPenetration() const { return d_break_; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  [[nodiscard]] bool doBroken(bool trial) const override { return trial ? trial_broken_ : broken_; }
  [[nodiscard]] double doDampingCoefficient() const override { return options_.damping; }
  void DoSetTrialPenetration(double d) override { trial_broken_ = broken_ || d > d_break_; }
  void DoCommit() override { broken_ = trial_broken_; }
  void DoRevert() override { trial_broken_ = broken_; }

  std::vector<Point> points_;
  Options options_;
  PiecewiseLinearForm form_;
  double d_break_ = std::numeric_limits<double>::infinity();
  bool broken_ = false;
  bool trial_broken_ = false;
};

}  // namespace abut::materials
