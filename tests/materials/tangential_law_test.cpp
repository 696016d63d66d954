// TangentialLaw, the base of every friction law: the committed / trial slip
// state machine (OpenSees style) and its input checks, through a minimal law
// written here the way a user extends the hierarchy.
#include "materials/tangential_law.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "lib/core/errors.hpp"

namespace abut::materials {
namespace tangential_law_test {

// A user law: a square friction set |q_T,i| <= f p in 2D, elastic or rigid stick.
class SquareFriction final : public TangentialLaw {
 public:
  SquareFriction(double f, double k_t) : TangentialLaw(2), f_(f), k_t_(k_t), e_(2, 4) {
    e_ << 1, -1, 0, 0, 0, 0, 1, -1;
  }
  std::string name() const override { return "square"; }
  std::unique_ptr<TangentialLaw> clone() const override { return std::make_unique<SquareFriction>(*this); }
  double coefficient() const override { return f_; }
  const Matrix& directions() const override { return e_; }
  double boundFactor() const override { return 1.0; }
  double stickCompliance() const override { return k_t_ > 0.0 ? 1.0 / k_t_ : 0.0; }

 private:
  double f_, k_t_;
  Matrix e_;
};

TEST(TangentialLaw, TrialSlipIsCommittedOrDropped) {
  SquareFriction law(0.4, 1e6);
  EXPECT_EQ(law.numTangents(), 2);
  EXPECT_EQ(law.slip(), Vector::Zero(2));  // a fresh law has not slipped
  const Vector s1 = Vector(Eigen::Vector2d(1e-3, -2e-3));
  law.SetTrialSlip(s1);
  EXPECT_EQ(law.trialSlip(), s1);
  EXPECT_EQ(law.slip(), Vector::Zero(2));  // not before Commit()
  law.Commit();
  EXPECT_EQ(law.slip(), s1);
  law.SetTrialSlip(Vector(Eigen::Vector2d(5e-3, 0.0)));
  law.Revert();
  EXPECT_EQ(law.trialSlip(), s1);  // back to the committed slip
  EXPECT_EQ(law.slip(), s1);
  // A clone carries the committed state (a pair built from a used prototype).
  const auto copy = law.clone();
  EXPECT_EQ(copy->slip(), s1);
  EXPECT_EQ(copy->name(), "square");
}

TEST(TangentialLaw, RigidStickIsZeroCompliance) {
  EXPECT_TRUE(SquareFriction(0.4, 0.0).rigidStick());
  EXPECT_FALSE(SquareFriction(0.4, 1e6).rigidStick());
  EXPECT_DOUBLE_EQ(SquareFriction(0.4, 1e6).stickCompliance(), 1e-6);
}

TEST(TangentialLaw, RejectsWrongSizeAndNonFiniteSlips) {
  SquareFriction law(0.4, 1e6);
  try {
    law.SetTrialSlip(Vector::Zero(1));
    FAIL() << "no error for a slip of size 1";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("size 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("size 2 (the number of tangents)"), std::string::npos) << e.what();
  }
  Vector bad = Vector::Zero(2);
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(law.SetTrialSlip(bad), InputError);
  EXPECT_EQ(law.trialSlip(), Vector::Zero(2));  // nothing recorded on error
}

}  // namespace tangential_law_test
}  // namespace abut::materials
