// P-Delta: geometric stiffness in assembled models, definiteness check and the
// critical load factor.
#include "lib/model/pdelta.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"
#include "lib/model/assembly.hpp"
#include "tests/support/test_models.hpp"

namespace abut {
namespace pdelta_test {

using testing::ColumnAt;
using testing::kE;
using testing::kH;

constexpr double kRel = 1e-12;  // Schur complements of well-conditioned matrices

TEST(PDelta, ColumnUnderPLosesPOverH) {
  const ColumnAt c{0, 0, Vec3::UnitX(), 0.3, 0.3};
  const double P = 500.0, k = testing::swayY(c);
  for (const auto form : {elements::FrameGeometricStiffness::kString, elements::FrameGeometricStiffness::kConsistent}) {
    Domain d;
    const StructureId s = d.AddStructure("S");
    const NodeId base = d.AddNode(s, {0, 0, 0}), top = d.AddNode(s, {0, 0, kH});
    d.FixAll(base);
    d.Fix(top, {Dof::kRx, Dof::kRy});  // rigid beams
    elements::FrameElement::Options o;
    o.geometric = form;
    const ElementId e =
        d.Emplace<elements::FrameElement>(base, top, materials::rectangularSection(0.3, 0.3, kE, testing::kG), Vec3::UnitX(), o);
    d.AddRigidSlab(s, {0, 0, kH}, {top}, 1.0, 1.0);
    d.SetAxialForce(e, -P);
    const ReducedModel rm = assemble(d);
    const Matrix Kt(rm.effectiveStiffness());
    // String: P/h; consistent cubic shapes with fixed rotations: 6P/(5h).
    const double loss = form == elements::FrameGeometricStiffness::kString ? P / kH : 6 * P / (5 * kH);
    EXPECT_NEAR(Kt(0, 0), k - loss, kRel * k);
    EXPECT_NEAR(Kt(1, 1), k - loss, kRel * k);
    EXPECT_NEAR(Matrix(rm.K)(0, 0), k, kRel * k);
    // Without G in the model the column keeps its full stiffness.
    AssemblyOptions no_g;
    no_g.include_geometric = false;
    EXPECT_NEAR(Matrix(assemble(d, no_g).effectiveStiffness())(0, 0), k, kRel * k);
  }
}

// A 4-column storey with rigid beams, each column carrying P.
Domain storeyDomain(double P, const std::string& name) {
  Domain d;
  const StructureId s = d.AddStructure(name);
  const std::vector<ColumnAt> cols = {{0, 0, Vec3::UnitX(), 0.3, 0.3},
                                      {5, 0, Vec3::UnitX(), 0.3, 0.3},
                                      {5, 5, Vec3::UnitX(), 0.3, 0.3},
                                      {0, 5, Vec3::UnitX(), 0.3, 0.3}};
  const testing::Storey st = testing::AddStorey(d, s, cols, 2.5, 2.5, 10.0, 40.0, true);
  for (const ElementId& e : st.columns) d.SetAxialForce(e, -P);
  return d;
}

TEST(PDelta, LossOfDefinitenessAtTheSwayBucklingLoad) {
  // String P-Delta, rigid beams: sway buckling when sum P / h = sum k, i.e.
  // P_cr = k h per column (the torsional mode has extra GJ/h and is later).
  const double k = testing::swayY({0, 0, Vec3::UnitX(), 0.3, 0.3});
  const double Pcr = k * kH;
  AssemblyOptions o;
  o.compute_critical_load_factor = true;
  const ReducedModel rm = assemble(storeyDomain(0.5 * Pcr, "A"), o);
  EXPECT_NEAR(rm.structures[0].critical_load_factor, 2.0, 2.0 * 1e-10);
  // 25 % over the buckling load: lambda_cr = 0.8, and the error says so.
  try {
    (void)assemble(storeyDomain(1.25 * Pcr, "A"));
    FAIL() << "no throw";
  } catch (const LossOfDefinitenessError& e) {
    EXPECT_EQ(e.structure(), "A");
    EXPECT_NEAR(e.criticalLoadFactor(), 0.8, 0.8 * 1e-10);
    EXPECT_NE(std::string(e.what()).find("structure 'A'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.8"), std::string::npos) << e.what();
  }
  // Just below the load it still assembles.
  EXPECT_NO_THROW((void)assemble(storeyDomain(0.999 * Pcr, "A")));
}

TEST(PDelta, ConsistentCantileverBucklingLoadOfOneElement) {
  // One cubic element, cantilever: K - P G singular at
  // p = P L^2 / EI = (5.2 - sqrt(19.84)) / 0.3 = 2.48596 (exact: pi^2/4 = 2.4674).
  Domain d;
  const StructureId s = d.AddStructure("cantilever");
  const NodeId base = d.AddNode(s, {0, 0, 0}), top = d.AddNode(s, {0, 0, kH});
  d.FixAll(base);
  elements::FrameElement::Options o;
  o.geometric = elements::FrameGeometricStiffness::kConsistent;
  const materials::ElasticSection sec = materials::rectangularSection(0.3, 0.3, kE, testing::kG);
  const ElementId e = d.Emplace<elements::FrameElement>(base, top, sec, Vec3::UnitX(), o);
  d.SetNodalMass(top, (Vector(6) << 1, 1, 1, 0, 0, 0).finished());
  d.SetAxialForce(e, -1.0);
  AssemblyOptions ao;
  ao.compute_critical_load_factor = true;
  const ReducedModel rm = assemble(d, ao);
  const double p = (5.2 - std::sqrt(19.84)) / 0.3;
  const double expected = p * kE * sec.Iz / (kH * kH);
  EXPECT_NEAR(rm.structures[0].critical_load_factor, expected, 1e-10 * expected);
}

TEST(PDelta, CriticalLoadFactorEdgeCases) {
  const Matrix K = Matrix::Identity(2, 2) * 4.0;
  EXPECT_EQ(criticalLoadFactor(K, Matrix::Zero(2, 2)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(criticalLoadFactor(K, Matrix::Identity(2, 2)), std::numeric_limits<double>::infinity());  // tension
  EXPECT_NEAR(criticalLoadFactor(K, -Matrix::Identity(2, 2)), 4.0, 4.0 * 1e-14);
  Matrix singular = K;
  singular(1, 1) = 0;
  EXPECT_THROW((void)criticalLoadFactor(singular, Matrix::Zero(2, 2), "X"), LossOfDefinitenessError);
  EXPECT_NO_THROW(CheckPositiveDefinite(K, -Matrix::Identity(2, 2), "X"));
  EXPECT_THROW(CheckPositiveDefinite(K, -5 * Matrix::Identity(2, 2), "X"), LossOfDefinitenessError);
}

}  // namespace pdelta_test
}  // namespace abut
