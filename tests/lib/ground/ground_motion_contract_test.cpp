// The GroundMotion contract (tests/contracts/ground_motion_contract.hpp) for the
// analytic and tabulated motions, and proof that each check can fail.
#include "tests/contracts/ground_motion_contract.hpp"

#include <gtest/gtest-spi.h>

#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "lib/ground/ground_motion_tabulated_acceleration.hpp"

namespace abut::contracts {
namespace ground_motion_contract_test {

struct PaperMotion {
  static constexpr bool kDefinedBeyondDuration = true;
  static std::unique_ptr<GroundMotion> make() { return std::make_unique<AnalyticDecayingSine>(); }
};
struct UndampedSine {
  static constexpr bool kDefinedBeyondDuration = true;
  static std::unique_ptr<GroundMotion> make() {
    return std::make_unique<AnalyticDecayingSine>(
        AnalyticDecayingSine::Options{.u0 = -0.02, .decay = 0.0, .omega = 3.0, .duration = 2.0});
  }
};
struct EquallySpaced {
  static std::unique_ptr<GroundMotion> make() {
    return std::make_unique<TabulatedAcceleration>(0.02, std::vector<double>{0.0, 0.1, -0.3, 0.25, 0.05, -0.1, 0.0},
                                                   TabulatedAcceleration::Options{.scale = 9.81});
  }
};
struct IrregularWithLeadingZero {
  static std::unique_ptr<GroundMotion> make() {
    return std::make_unique<TabulatedAcceleration>(std::vector<double>{0.0, 0.01, 0.035, 0.05},
                                                   std::vector<double>{0.2, -0.4, 0.1, 0.3},
                                                   TabulatedAcceleration::Options{.leading_zero = true});
  }
};

using BuiltInMotions = ::testing::Types<PaperMotion, UndampedSine, EquallySpaced, IrregularWithLeadingZero>;
INSTANTIATE_TYPED_TEST_SUITE_P(BuiltIn, GroundMotionContract, BuiltInMotions);

// u_g = sin(t) on [0, 2]; the faults break one promise each.
class BrokenMotion final : public GroundMotion {
 public:
  enum class Fault { kNone, kWrongVelocity, kMovesBeforeTheStart, kBeyondTheRecord };
  explicit BrokenMotion(Fault f) : GroundMotion("broken"), fault_(f) {}

 private:
  double doAcceleration(double t) const override {
    if (t < 0.0) return fault_ == Fault::kMovesBeforeTheStart ? 1e-3 : 0.0;
    if (t > 2.0 && fault_ != Fault::kBeyondTheRecord) return 0.0;
    return -std::sin(t);
  }
  std::optional<double> doVelocity(double t) const override {
    if (t < 0.0) return 0.0;
    return fault_ == Fault::kWrongVelocity ? -std::cos(t) : std::cos(t);
  }
  std::optional<double> doDisplacement(double t) const override { return t < 0.0 ? 0.0 : std::sin(t); }
  double doDuration() const override { return 2.0; }
  Fault fault_;
};
using Fault = BrokenMotion::Fault;

TEST(GroundMotionContractCanFail, TheReferenceBrokenMotionWithoutFaultPasses) {
  const BrokenMotion g(Fault::kNone);
  EXPECT_TRUE(ground_motion::durationAndValuesAreFinite(g));
  EXPECT_TRUE(ground_motion::atRestBeforeTheStart(g));
  EXPECT_TRUE(ground_motion::beyondTheRecordAsStated(g, false));
  EXPECT_TRUE(ground_motion::rejectsNonFiniteTimes(g));
  EXPECT_TRUE(ground_motion::velocityAndDisplacementIntegrateTheAcceleration(g));
}

TEST(GroundMotionContractCanFail, EachFaultIsCaught) {
  EXPECT_FALSE(ground_motion::velocityAndDisplacementIntegrateTheAcceleration(BrokenMotion(Fault::kWrongVelocity)));
  EXPECT_NONFATAL_FAILURE(
      EXPECT_TRUE(ground_motion::velocityAndDisplacementIntegrateTheAcceleration(BrokenMotion(Fault::kWrongVelocity))),
      "the integral");
  EXPECT_FALSE(ground_motion::atRestBeforeTheStart(BrokenMotion(Fault::kMovesBeforeTheStart)));
  EXPECT_FALSE(ground_motion::beyondTheRecordAsStated(BrokenMotion(Fault::kBeyondTheRecord), false));
  // A record claimed analytic beyond its end but cut to zero there jumps.
  EXPECT_FALSE(ground_motion::beyondTheRecordAsStated(BrokenMotion(Fault::kNone), true));
}

}  // namespace ground_motion_contract_test
}  // namespace abut::contracts
