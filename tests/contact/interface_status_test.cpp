// PairStatus: the names the step control and the logs use, and equality (an event
// is any change of any field).
#include "contact/interface_status.hpp"

#include <gtest/gtest.h>

namespace abut::contact {
namespace interface_status_test {

PairStatus contact(int segment, TangentialState t = TangentialState::kNone, int face = -1) {
  PairStatus s;
  s.normal = NormalState::kContact;
  s.segment = segment;
  s.tangential = t;
  s.slip_face = face;
  return s;
}

TEST(InterfaceStatus, NamesEveryState) {
  EXPECT_EQ(toString(PairStatus{}), "open");
  PairStatus broken;
  broken.normal = NormalState::kBroken;
  EXPECT_EQ(toString(broken), "broken");
  EXPECT_EQ(toString(contact(1)), "contact[1]");
  EXPECT_EQ(toString(contact(0, TangentialState::kStick)), "contact[0] stick");
  EXPECT_EQ(toString(contact(0, TangentialState::kSlip, 0)), "contact[0] slip+");
  EXPECT_EQ(toString(contact(0, TangentialState::kSlip, 1)), "contact[0] slip-");
  // Two tangents: a polygon face by number.
  EXPECT_EQ(toString(contact(2, TangentialState::kSlip, 5), 2), "contact[2] slip[5]");
}

TEST(InterfaceStatus, AnyFieldChangeIsAnEvent) {
  const PairStatus base = contact(0, TangentialState::kSlip, 1);
  EXPECT_EQ(base, contact(0, TangentialState::kSlip, 1));
  EXPECT_NE(base, contact(1, TangentialState::kSlip, 1));   // segment
  EXPECT_NE(base, contact(0, TangentialState::kSlip, 0));   // slip face
  EXPECT_NE(base, contact(0, TangentialState::kStick, 1));  // stick / slip
  EXPECT_NE(base, PairStatus{});                             // open
  const InterfaceStatus a{base, PairStatus{}}, b{base, contact(0)};
  EXPECT_NE(a, b);
}

}  // namespace interface_status_test
}  // namespace abut::contact
