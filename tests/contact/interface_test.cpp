// Interface: the column order of B, z = B^T u, nodal forces -B r, input checks.
#include "contact/interface.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::contact {
namespace interface_test {

std::unique_ptr<materials::NormalLaw> linear() { return std::make_unique<materials::LinearElasticLaw>(1e6); }
std::unique_ptr<materials::TangentialLaw> coulomb(int tangents) {
  materials::CoulombFriction::Options o;
  o.f = 0.4;
  o.k_t = 1e6;
  o.tangents = tangents;
  return std::make_unique<materials::CoulombFriction>(o);
}

// Two buildings with 3 DOFs each (Ux, Uy, Rz at their mass centres), one pair at a
// facade point: approach ux_A - ux_B, tangential uy_A - uy_B (scene section 7.1).
Interface sceneLike() {
  Interface itf("AB", 6);
  for (double y : {-11.25, 11.25}) {
    const double xa = 7.5, xb = -12.8;
    Vector bn(6), bt(6);
    bn << 1, 0, -y, -1, 0, y;     // ux = Ux - (y - yc) Rz
    bt << 0, 1, xa, 0, -1, -xb;   // uy = Uy + (x - xc) Rz
    itf.AddPair(y < 0 ? "south" : "north", bn, bt, 0.002, linear(), coulomb(1));
  }
  return itf;
}

TEST(Interface, ColumnOrderIsNormalThenTangentsPerPair) {
  Interface itf = sceneLike();
  EXPECT_EQ(itf.numPairs(), 2);
  EXPECT_EQ(itf.numColumns(), 4);
  EXPECT_EQ(itf.column(PairId(0)), 0);
  EXPECT_EQ(itf.column(PairId(1)), 2);
  const Matrix B = itf.denseB();
  EXPECT_EQ(B.col(0), Vector(itf.pair(PairId(0)).bN()));
  EXPECT_EQ(B.col(1), Matrix(itf.pair(PairId(0)).bT()).col(0));
  EXPECT_EQ(B.col(2), Vector(itf.pair(PairId(1)).bN()));
  EXPECT_EQ(Matrix(itf.B()), B);
  EXPECT_EQ(itf.find("north"), PairId(1));
  EXPECT_THROW((void)itf.find("east"), InputError);
}

TEST(Interface, KinematicsAndForcesAreTransposes) {
  Interface itf = sceneLike();
  Vector u(6), r(4);
  u << 1e-3, -2e-3, 1e-5, -4e-3, 5e-4, -2e-5;
  r << 100, -30, 50, 10;
  const Matrix B = itf.denseB();
  const Vector z = itf.kinematics(u);
  EXPECT_LE((z - B.transpose() * u).lpNorm<Eigen::Infinity>(), 1e-18);
  const Vector f = itf.nodalForces(r);
  EXPECT_LE((f + B * r).lpNorm<Eigen::Infinity>(), 1e-12);
  // Work: the forces -B r do work -r^T z on u (compressive p opposes closing).
  EXPECT_NEAR(f.dot(u), -r.dot(z), 1e-14);
  // A closing approach: A moves east, B west.
  Vector close = Vector::Zero(6);
  close[0] = 1e-3;
  close[3] = -1e-3;
  EXPECT_NEAR(itf.kinematics(close)[0], 2e-3, 1e-18);
  // The normal force pushes A west (-x) and B east (+x).
  Vector r1 = Vector::Zero(4);
  r1[0] = 10;
  const Vector f1 = itf.nodalForces(r1);
  EXPECT_EQ(f1[0], -10.0);
  EXPECT_EQ(f1[3], 10.0);
}

TEST(Interface, StoresOnlyTheNonzerosOfTheRows) {
  // The scene-like rows have 4 nonzeros each (Ux, Rz of both bodies; Uy, Rz for
  // the tangent): the dense overload drops the exact zeros.
  Interface itf = sceneLike();
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(itf.pair(PairId(j)).bN().nonZeros(), 4);
    EXPECT_EQ(itf.pair(PairId(j)).bT().nonZeros(), 4);
    EXPECT_EQ(itf.pair(PairId(j)).nonZeros(), 8);
  }
  EXPECT_EQ(itf.nonZeros(), 16);
  EXPECT_EQ(itf.B().nonZeros(), 16);
  // A pair far apart in a large DOF space: its storage does not grow with ndof.
  const int n = 100000;
  Interface big("big", n);
  SparseVector bn(n);
  bn.insert(7) = 1.0;
  bn.insert(n - 1) = -1.0;
  SparseMatrix bt(n, 1);
  bt.insert(8, 0) = 1.0;
  bt.insert(n - 2, 0) = 0.0;  // an explicit zero is not kept
  big.AddPair("far", bn, bt, 0.01, linear(), coulomb(1));
  big.AddPair("normal only", bn, 0.01, linear());
  EXPECT_EQ(big.nonZeros(), 2 + 1 + 2);
  // Exactly the 5 entries (8-byte value + 4-byte index each) and the column starts
  // of the two tangent matrices (n_t + 1 = 2 and 1 ints): 5 x 12 + 3 x 4 = 72
  // bytes, against 8 n = 800 kB for one dense row.
  EXPECT_EQ(big.rowBytes(), 5 * 12 + 3 * 4);
  Vector u = Vector::Zero(n);
  u[7] = 3e-3;
  u[n - 1] = -1e-3;
  u[8] = 2e-3;
  const Vector z = big.kinematics(u);
  EXPECT_EQ(z.size(), 3);
  EXPECT_DOUBLE_EQ(z[0], 4e-3);
  EXPECT_DOUBLE_EQ(z[1], 2e-3);
  EXPECT_DOUBLE_EQ(z[2], 4e-3);
  Vector r(3);
  r << 10, -2, 5;
  const Vector f = big.nodalForces(r);
  EXPECT_EQ(f[7], -15.0);
  EXPECT_EQ(f[n - 1], 15.0);
  EXPECT_EQ(f[8], 2.0);
  EXPECT_EQ(f.cwiseAbs().sum(), 32.0);
  EXPECT_EQ(big.B().nonZeros(), 5);
}

TEST(Interface, SparseAndDenseOverloadsAgree) {
  Interface dense = sceneLike();
  Interface sparse("AB", 6);
  for (int j = 0; j < 2; ++j) {
    const auto& p = dense.pair(PairId(j));
    sparse.AddPair(p.name(), p.bN(), p.bT(), p.gap(), linear(), coulomb(1));
  }
  EXPECT_EQ(Matrix(sparse.B()), dense.denseB());
  // The sparse overloads check like the dense ones (same fields).
  SparseVector wrong(5), zero(6), nan(6);
  wrong.insert(0) = 1.0;
  zero.insert(1) = 0.0;
  nan.insert(2) = std::nan("");
  EXPECT_THROW(sparse.AddPair("w", wrong, 0.0, linear()), InputError);
  EXPECT_THROW(sparse.AddPair("z", zero, 0.0, linear()), InputError);
  EXPECT_THROW(sparse.AddPair("n", nan, 0.0, linear()), InputError);
  SparseVector ok(6);
  ok.insert(0) = 1.0;
  EXPECT_THROW(sparse.AddPair("t", ok, SparseMatrix(6, 3), 0.0, linear(), coulomb(2)), InputError);
  EXPECT_THROW(sparse.AddPair("north", ok, 0.0, linear()), InputError);  // duplicate name
  EXPECT_EQ(sparse.numPairs(), 2);
}

TEST(Interface, RejectsInconsistentPairs) {
  Interface itf("I", 2);
  const auto field = [](auto add) {
    try {
      add();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Ones(3), 0.0, linear()); }).find("b_n"), std::string::npos);
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Zero(2), 0.0, linear()); }).find("b_n"), std::string::npos);
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Ones(2), std::nan(""), linear()); }).find("gap"), std::string::npos);
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Ones(2), 0.0, nullptr); }).find("normal_law"), std::string::npos);
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Ones(2), Matrix::Ones(2, 1), 0.0, linear(), nullptr); })
                .find("tangential_law"),
            std::string::npos);
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Ones(2), Matrix::Ones(2, 1), 0.0, linear(), coulomb(2)); })
                .find("tangential_law"),
            std::string::npos);
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Ones(2), Matrix::Ones(2, 3), 0.0, linear(), coulomb(2)); }).find("b_t"),
            std::string::npos);
  EXPECT_EQ(field([&] { itf.AddPair("a", Vector::Ones(2), -0.001, linear()); }), "(accepted)");  // initial overlap
  EXPECT_NE(field([&] { itf.AddPair("a", Vector::Ones(2), 0.0, linear()); }).find("name"), std::string::npos);
  EXPECT_EQ(itf.numPairs(), 1);
  EXPECT_THROW(Interface("bad", 0), InputError);
  EXPECT_THROW((void)itf.kinematics(Vector::Zero(3)), InputError);
}

}  // namespace interface_test
}  // namespace abut::contact
