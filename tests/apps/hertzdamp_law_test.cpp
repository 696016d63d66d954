// The example's user-defined contact law (apps/examples/hertzdamp_law.hpp) passes
// the NormalLaw contract every law must pass (tests/contracts/normal_law_contract.hpp).
#include "apps/examples/hertzdamp_law.hpp"

#include "tests/contracts/normal_law_contract.hpp"

namespace abut::contracts {
namespace hertzdamp_law_test {

// The parameters of hertzdamp_pounding.cpp (m_eff of the two oscillators, 75 t).
struct ExampleHertzdamp {
  static std::unique_ptr<materials::NormalLaw> make() {
    return std::make_unique<examples::HertzdampLaw>(examples::HertzdampLaw::Parameters{
        .kh = 3.16e7, .d_max = 0.005, .segments = 40, .e = 0.65, .m_eff = 75.0, .d_design = 1e-3});
  }
};

INSTANTIATE_TYPED_TEST_SUITE_P(Example, NormalLawContract, ::testing::Types<ExampleHertzdamp>);

}  // namespace hertzdamp_law_test
}  // namespace abut::contracts
