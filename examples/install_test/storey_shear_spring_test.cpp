// The user's element under the contract every abut Element passes, from the
// installed package (include/abut/tests/contracts): symmetric K, stress-free
// rigid translations, linear end forces, pure queries, rejected bad geometry.
#include "tests/contracts/element_contract.hpp"

#include "storey_shear_spring.hpp"

namespace abut::contracts {
namespace {

// A shear spring resists the relative lateral motion a rotation about x or y
// gives its two nodes (one above the other): only the translations and the
// rotation about z are stress-free (modes 0-2 and 5 of rigidBodyModes()).
struct StoreySpringCase {
  static constexpr unsigned kStressFreeModes = 0b100111;
  static ElementCase make() {
    return {std::make_unique<my::StoreyShearSpring>(NodeId(0), NodeId(1), 4.0e4, 6.0e4, 2.0e6),
            {{Vec3(0, 0, 0), Vec3(0, 0, 3)}}};
  }
};

INSTANTIATE_TYPED_TEST_SUITE_P(StoreyShearSpring, ElementContract, ::testing::Types<StoreySpringCase>);

}  // namespace
}  // namespace abut::contracts
