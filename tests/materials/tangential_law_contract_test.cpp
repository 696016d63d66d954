// The TangentialLaw contract (tests/contracts/tangential_law_contract.hpp) for
// Coulomb friction (elastic and rigid stick, 1 and 2 tangents), and proof that
// its checks can fail: broken friction laws.
#include "tests/contracts/tangential_law_contract.hpp"

#include <gtest/gtest-spi.h>

#include <set>

#include "materials/law_registry.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::contracts {
namespace tangential_law_contract_test {

using materials::CoulombFriction;
using materials::TangentialLaw;

template <CoulombFriction::Stick S, int Tangents, int Directions = 8>
struct Coulomb {
  static std::unique_ptr<TangentialLaw> make() {
    return std::make_unique<CoulombFriction>(CoulombFriction::Options{
        .f = 0.4, .stick = S, .k_t = 1.875e6, .tangents = Tangents, .directions = Directions});
  }
};
using Elastic1 = Coulomb<CoulombFriction::Stick::kElastic, 1>;
using Elastic2 = Coulomb<CoulombFriction::Stick::kElastic, 2>;
using Rigid1 = Coulomb<CoulombFriction::Stick::kRigid, 1>;
using Rigid2Triangle = Coulomb<CoulombFriction::Stick::kRigid, 2, 3>;  // the coarsest polygon
using Elastic2Fine = Coulomb<CoulombFriction::Stick::kElastic, 2, 720>;

using BuiltInFriction = ::testing::Types<Elastic1, Elastic2, Rigid1, Rigid2Triangle, Elastic2Fine>;
INSTANTIATE_TYPED_TEST_SUITE_P(BuiltIn, TangentialLawContract, BuiltInFriction);

TEST(TangentialLawContractCoverage, EveryBuiltInNameIsInstantiated) {
  for (const std::string& name : materials::TangentialLawRegistry::instance().names())
    EXPECT_EQ(name, Elastic1::make()->name());
}

// A friction law with a chosen polygon, compliance and clone.
class BrokenFriction final : public TangentialLaw {
 public:
  BrokenFriction(Matrix e, double h, double compliance, bool forgetful_clone)
      : TangentialLaw(static_cast<int>(e.rows())), e_(std::move(e)), h_(h), c_(compliance), forgetful_(forgetful_clone) {}
  std::string name() const override { return "broken"; }
  std::unique_ptr<TangentialLaw> clone() const override {
    return forgetful_ ? std::make_unique<BrokenFriction>(e_, h_, c_, true) : std::make_unique<BrokenFriction>(*this);
  }
  double coefficient() const override { return 0.3; }
  const Matrix& directions() const override { return e_; }
  double boundFactor() const override { return h_; }
  double stickCompliance() const override { return c_; }

 private:
  Matrix e_;
  double h_, c_;
  bool forgetful_;
};

Matrix square() {
  Matrix e(2, 4);
  e << 1, 0, -1, 0, 0, 1, 0, -1;
  return e;
}

TEST(TangentialLawContractCanFail, TheSquareInscribedPasses) {
  BrokenFriction ok(square(), std::cos(std::numbers::pi / 4), 1e-6, false);
  EXPECT_TRUE(tangential_law::parametersAreValid(ok));
  EXPECT_TRUE(tangential_law::frictionSetIsInsideTheCoulombDisc(ok));
  EXPECT_TRUE(tangential_law::cloneKeepsState(ok));
}

TEST(TangentialLawContractCanFail, ACircumscribedOrOpenPolygon) {
  // h = 1 on the square: its corners reach sqrt(2) f p.
  EXPECT_FALSE(tangential_law::frictionSetIsInsideTheCoulombDisc(BrokenFriction(square(), 1.0, 1e-6, false)));
  EXPECT_NONFATAL_FAILURE(
      EXPECT_TRUE(tangential_law::frictionSetIsInsideTheCoulombDisc(BrokenFriction(square(), 1.0, 1e-6, false))),
      "friction set reaches");
  // Only three faces of the square: unbounded along -y.
  EXPECT_FALSE(tangential_law::frictionSetIsInsideTheCoulombDisc(
      BrokenFriction(square().leftCols(3), std::cos(std::numbers::pi / 4), 1e-6, false)));
  // Non-unit normals.
  EXPECT_FALSE(tangential_law::frictionSetIsInsideTheCoulombDisc(BrokenFriction(2.0 * square(), 0.5, 1e-6, false)));
}

TEST(TangentialLawContractCanFail, BadParametersAndAForgetfulClone) {
  EXPECT_FALSE(tangential_law::parametersAreValid(BrokenFriction(square(), 0.7, -1e-6, false)));
  EXPECT_FALSE(tangential_law::parametersAreValid(BrokenFriction(square(), 1.5, 1e-6, false)));
  BrokenFriction forgetful(square(), 0.7, 1e-6, true);
  EXPECT_FALSE(tangential_law::cloneKeepsState(forgetful));
}

}  // namespace tangential_law_contract_test
}  // namespace abut::contracts
