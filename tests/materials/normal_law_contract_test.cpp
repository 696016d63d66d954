// The NormalLaw contract (tests/contracts/normal_law_contract.hpp) for every
// built-in law (each registered name, fracture memory on and off), and proof
// that each check can fail: one deliberately broken law per promise.
#include "tests/contracts/normal_law_contract.hpp"

#include <gtest/gtest-spi.h>

#include <set>

#include "materials/law_registry.hpp"
#include "materials/normal_law_bilinear_impact.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_hunt_crossley.hpp"
#include "materials/normal_law_jankowski.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/normal_law_power_dashpot.hpp"

namespace abut::contracts {
namespace normal_law_contract_test {

using materials::HertzLaw;
using materials::BilinearImpactLaw;
using materials::HuntCrossleyLaw;
using materials::JankowskiLaw;
using materials::KelvinVoigtLaw;
using materials::LinearElasticLaw;
using materials::NormalLaw;
using materials::PiecewiseLinearForm;
using materials::PiecewiseLinearLaw;
using materials::PowerDashpotLaw;

struct Linear {
  static std::unique_ptr<NormalLaw> make() { return std::make_unique<LinearElasticLaw>(1e6, LinearElasticLaw::Options{.damping = 50.0}); }
};
struct Hertz {
  static std::unique_ptr<NormalLaw> make() { return std::make_unique<HertzLaw>(3.16e7, 0.005, HertzLaw::Options{.segments = 12}); }
};
// k = 1e6 kN/m, c for e = 0.6 at a reduced mass of 50 t.
struct KelvinVoigt {
  static std::unique_ptr<NormalLaw> make() {
    return std::make_unique<KelvinVoigtLaw>(1e6, KelvinVoigtLaw::dampingForRestitution(1e6, 50.0, 0.6));
  }
};
// The same, classical: the dashpot may pull while d > 0.
struct KelvinVoigtTension {
  static std::unique_ptr<NormalLaw> make() {
    return std::make_unique<KelvinVoigtLaw>(1e6, KelvinVoigtLaw::dampingForRestitution(1e6, 50.0, 0.6),
                                            KelvinVoigtLaw::Options{.tension = true});
  }
};
// Hertz k = 3.16e7 kN/m^1.5 in 12 secants to 5 mm, chi from Lankarani-Nikravesh at e = 0.6, v0 = 1 m/s
// (c_n follows the committed penetration).
template <HuntCrossleyLaw::Linearisation L>
struct HuntCrossley {
  static std::unique_ptr<NormalLaw> make() {
    const double k = 3.16e7;
    const double chi = k * HuntCrossleyLaw::hysteresisFactor(HuntCrossleyLaw::DampingModel::kLankaraniNikravesh, 0.6, 1.0);
    return std::make_unique<HuntCrossleyLaw>(k, chi, 0.005, HuntCrossleyLaw::Options{.segments = 12, .linearisation = L});
  }
};
using HuntCrossleyCommitted = HuntCrossley<HuntCrossleyLaw::Linearisation::kCommitted>;
using HuntCrossleyExtrapolated = HuntCrossley<HuntCrossleyLaw::Linearisation::kExtrapolated>;
// Jankowski's law, beta = 3.16e7 kN/m^1.5 in 12 secants to 5 mm, xi for e = 0.6, m = 50 t.
template <JankowskiLaw::Linearisation L>
struct Jankowski {
  static std::unique_ptr<NormalLaw> make() {
    return std::make_unique<JankowskiLaw>(3.16e7, JankowskiLaw::dampingRatioForRestitution(0.6), 50.0, 0.005,
                                          JankowskiLaw::Options{.segments = 12, .linearisation = L});
  }
};
using JankowskiCommitted = Jankowski<JankowskiLaw::Linearisation::kCommitted>;
using JankowskiExtrapolated = Jankowski<JankowskiLaw::Linearisation::kExtrapolated>;
// The power-law dashpot, k = 3.16e7 kN/m^p in 12 secants to 5 mm, alpha = 0.5, m = 50 t:
// p = 1.5 (c(0) = 0, both linearisations) and p = 1 (c constant, also while open).
template <int TenthsOfP, PowerDashpotLaw::Linearisation L>
struct PowerDashpot {
  static std::unique_ptr<NormalLaw> make() {
    return std::make_unique<PowerDashpotLaw>(3.16e7, 0.1 * TenthsOfP, 0.5, 50.0, 0.005,
                                             PowerDashpotLaw::Options{.segments = 12, .linearisation = L});
  }
};
using PowerDashpotCommitted = PowerDashpot<15, PowerDashpotLaw::Linearisation::kCommitted>;
using PowerDashpotExtrapolated = PowerDashpot<15, PowerDashpotLaw::Linearisation::kExtrapolated>;
using PowerDashpotLinear = PowerDashpot<10, PowerDashpotLaw::Linearisation::kCommitted>;
// The bilinear impact law designed for k_h = 3.16e7 kN/m^1.5, e = 0.6, delta_m = 4 mm (delta_y = 0.4 mm).
struct BilinearImpact {
  static std::unique_ptr<NormalLaw> make() {
    const auto d = BilinearImpactLaw::design(3.16e7, 0.6, 0.004);
    return std::make_unique<BilinearImpactLaw>(d.k1, d.k2, d.delta_y);
  }
};
// The paper's crushing law (1125 kN at 0.6 mm, zero from 3 mm), holonomic.
struct Crushing {
  static std::unique_ptr<NormalLaw> make() { return PiecewiseLinearLaw::crushing(1125.0, 0.0006, 0.003).clone(); }
};
struct CrushingWithFractureMemory {
  static std::unique_ptr<NormalLaw> make() {
    return PiecewiseLinearLaw::crushing(1125.0, 0.0006, 0.003, {.fracture_memory = true}).clone();
  }
};
// Softening, then stiffening again beyond the last point.
struct PiecewiseExtended {
  static std::unique_ptr<NormalLaw> make() {
    return std::make_unique<PiecewiseLinearLaw>(std::vector<PiecewiseLinearLaw::Point>{{0, 0}, {0.001, 500}, {0.002, 300}, {0.004, 900}},
                                                PiecewiseLinearLaw::Options{.beyond = PiecewiseLinearLaw::Beyond::kExtend});
  }
};

using BuiltInLaws = ::testing::Types<Linear, Hertz, KelvinVoigt, KelvinVoigtTension, HuntCrossleyCommitted, HuntCrossleyExtrapolated,
                                     JankowskiCommitted, JankowskiExtrapolated, PowerDashpotCommitted,
                                     PowerDashpotExtrapolated, PowerDashpotLinear, BilinearImpact, Crushing,
                                     CrushingWithFractureMemory, PiecewiseExtended>;
INSTANTIATE_TYPED_TEST_SUITE_P(BuiltIn, NormalLawContract, BuiltInLaws);

// A law registered as a built-in without a case above fails here.
TEST(NormalLawContractCoverage, EveryBuiltInNameIsInstantiated) {
  const std::set<std::string> covered = {Linear::make()->name(), Hertz::make()->name(), KelvinVoigt::make()->name(),
                                         HuntCrossleyCommitted::make()->name(), JankowskiCommitted::make()->name(),
                                         PowerDashpotCommitted::make()->name(),
                                         BilinearImpact::make()->name(), Crushing::make()->name()};
  for (const std::string& name : materials::NormalLawRegistry::instance().names())
    if (name != "hertzdamp") {  // (the example's law registers itself)
      EXPECT_TRUE(covered.count(name)) << name;
    }
}

// --- Broken laws: each fails exactly the promise it breaks. ------------------

// A one-kink law with an arbitrary form and optional misbehaviour.
class BrokenLaw final : public NormalLaw {
 public:
  enum class Fault { kNone, kBreaksWhenOpen, kCommitsOnTrial, kForgetfulClone, kUndeclaredDamping, kTensionOnceBroken,
                     kTension };
  BrokenLaw(PiecewiseLinearForm form, Fault fault) : form_(std::move(form)), fault_(fault) {}
  std::string name() const override { return "broken"; }
  std::unique_ptr<NormalLaw> clone() const override {
    if (fault_ == Fault::kForgetfulClone) return std::make_unique<BrokenLaw>(form_, fault_);
    return std::make_unique<BrokenLaw>(*this);
  }

 private:
  const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  bool doBroken(bool trial) const override { return trial ? trial_broken_ : broken_; }
  // Damped once past the break point, with hasDamping() left at its default (c_n > 0 now).
  double doDampingCoefficient() const override { return fault_ == Fault::kUndeclaredDamping && broken_ ? 10.0 : 0.0; }
  // kTensionOnceBroken: the property changes with the state; kTension: declared for any form.
  bool doAllowsTension() const override {
    return fault_ == Fault::kTension || (fault_ == Fault::kTensionOnceBroken && broken_);
  }
  void DoSetTrialPenetration(double d) override {
    const bool past = d > kBreak || (fault_ == Fault::kBreaksWhenOpen && d < -1e-4);  // "separation breaks it"
    trial_broken_ = broken_ || past;
    if (fault_ == Fault::kCommitsOnTrial) broken_ = trial_broken_;
  }
  void DoCommit() override { broken_ = trial_broken_; }
  void DoRevert() override { trial_broken_ = broken_; }

  static constexpr double kBreak = 0.002;
  PiecewiseLinearForm form_;
  Fault fault_;
  bool broken_ = false, trial_broken_ = false;
};

PiecewiseLinearForm linearForm() { return {{0.0}, {1e6}}; }

template <BrokenLaw::Fault F>
std::unique_ptr<NormalLaw> broken() {
  return std::make_unique<BrokenLaw>(linearForm(), F);
}

TEST(NormalLawContractCanFail, TheReferenceBrokenLawWithoutFaultPasses) {
  const auto make = &broken<BrokenLaw::Fault::kNone>;
  EXPECT_TRUE(normal_law::noTensionAndNoForceWhenOpen(*make()));
  EXPECT_TRUE(normal_law::forceIsItsPiecewiseForm(*make()));
  EXPECT_TRUE(normal_law::cloneKeepsState(make));
  EXPECT_TRUE(normal_law::trialCommitRevert(make));
  EXPECT_TRUE(normal_law::openPairKeepsItsState(make));
}

TEST(NormalLawContractCanFail, ALawThatChangesStateWhileOpen) {
  const auto make = &broken<BrokenLaw::Fault::kBreaksWhenOpen>;
  EXPECT_FALSE(normal_law::openPairKeepsItsState(make));
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(normal_law::openPairKeepsItsState(make)), "d <= 0");
  EXPECT_TRUE(normal_law::trialCommitRevert(make));  // only the open-pair promise is broken
}

TEST(NormalLawContractCanFail, ALawWhoseTrialIsCommittedAtOnce) {
  EXPECT_FALSE(normal_law::trialCommitRevert(&broken<BrokenLaw::Fault::kCommitsOnTrial>));
}

TEST(NormalLawContractCanFail, ACloneThatForgetsTheState) {
  EXPECT_FALSE(normal_law::cloneKeepsState(&broken<BrokenLaw::Fault::kForgetfulClone>));
}

TEST(NormalLawContractCanFail, ALawWhoseDampingIsNotDeclared) {
  EXPECT_TRUE(normal_law::dampingIsDeclared(&broken<BrokenLaw::Fault::kNone>));
  EXPECT_FALSE(normal_law::dampingIsDeclared(&broken<BrokenLaw::Fault::kUndeclaredDamping>));
}

TEST(NormalLawContractCanFail, ALawWhoseTensionIsNotAPropertyOrNotALinearSpring) {
  EXPECT_TRUE(normal_law::tensionIsDeclared(&broken<BrokenLaw::Fault::kNone>));
  EXPECT_TRUE(normal_law::tensionIsDeclared(&broken<BrokenLaw::Fault::kTension>));  // linear: allowed
  EXPECT_FALSE(normal_law::tensionIsDeclared(&broken<BrokenLaw::Fault::kTensionOnceBroken>));
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(normal_law::tensionIsDeclared(&broken<BrokenLaw::Fault::kTensionOnceBroken>)),
                          "changed with the state");
  const auto two_kinks = [] {
    return std::make_unique<BrokenLaw>(PiecewiseLinearForm{{0.0, 0.001}, {1e6, -5e5}}, BrokenLaw::Fault::kTension);
  };
  EXPECT_FALSE(normal_law::tensionIsDeclared(two_kinks));
}

TEST(NormalLawContractCanFail, TensionAndAMisplacedFirstKink) {
  // Softening into tension: p = 1e6 d - 2e6 (d - 1 mm) < 0 beyond 2 mm.
  const BrokenLaw tension({{0.0, 0.001}, {1e6, -2e6}}, BrokenLaw::Fault::kNone);
  EXPECT_FALSE(normal_law::noTensionAndNoForceWhenOpen(tension));
  EXPECT_TRUE(normal_law::forceIsItsPiecewiseForm(tension));
  // A first kink at d = 0.1 mm, not 0 (the contact problem's chain starts at 0).
  const BrokenLaw shifted({{1e-4}, {1e6}}, BrokenLaw::Fault::kNone);
  EXPECT_FALSE(normal_law::forceIsItsPiecewiseForm(shifted));
  // Kinks out of order.
  const BrokenLaw unordered({{0.0, 0.002, 0.001}, {1e6, -1e5, -1e5}}, BrokenLaw::Fault::kNone);
  EXPECT_FALSE(normal_law::forceIsItsPiecewiseForm(unordered));
}

}  // namespace normal_law_contract_test
}  // namespace abut::contracts
