// The two buildings of the Liolios reference scene
// (shared/scenes/liolios-two-buildings.md), built with the public API exactly as
// the scene specifies: 3D frame columns and beams, rigid roof slabs with the
// master at the CM, condensation to 3 DOF per building, string P-Delta with the
// tabulated column forces, modal damping 5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "elements/frame_element.hpp"
#include "lib/model/assembly.hpp"
#include "lib/model/base_reactions.hpp"
#include "lib/model/damping.hpp"
#include "lib/model/domain.hpp"
#include "lib/model/modal_analysis.hpp"
#include "materials/elastic_section.hpp"

namespace abut {
namespace liolios_buildings_test {

constexpr double kE = 3.0e7, kG = kE / 2.4, kH = 4.0, kGravity = 9.81;

struct ColumnSpec {
  double x, y;
  Vec3 vy;
  double dy, dz, P;
};

// Section 3.1 of the scene.
const std::vector<ColumnSpec> kColumnsA = {
    {-15, 14.25, {1, 0, 0}, 0.3, 0.3, 189.75}, {-10, 14.25, {1, 0, 0}, 0.3, 0.3, 199.5},
    {-5, 14.25, {1, 0, 0}, 0.3, 0.3, 199.5},   {0, 14.25, {1, 0, 0}, 0.3, 0.3, 189.75},
    {0, 18.75, {1, 0, 0}, 0.3, 0.3, 180.0},    {0, 23.25, {1, 0, 0}, 0.3, 0.3, 180.0},
    {0, 27.75, {1, 0, 0}, 0.3, 0.3, 180.0},    {0, 32.25, {1, 0, 0}, 0.3, 0.3, 180.0},
    {0, 36.75, {1, 0, 0}, 0.3, 0.3, 189.75},   {-5, 36.75, {1, 0, 0}, 0.3, 0.3, 199.5},
    {-10, 36.75, {1, 0, 0}, 0.3, 0.3, 199.5},  {-15, 36.75, {1, 0, 0}, 0.3, 0.3, 189.75},
    {-15, 32.25, {1, 0, 0}, 0.3, 0.3, 180.0},  {-15, 27.75, {1, 0, 0}, 0.3, 0.3, 180.0},
    {-15, 23.25, {1, 0, 0}, 0.3, 0.3, 180.0},  {-15, 18.75, {1, 0, 0}, 0.3, 0.3, 180.0}};
const std::vector<ColumnSpec> kColumnsB = {
    {0, 0, {0, 1, 0}, 0.6, 0.4, 607.0},          {4.25, 0, {1, 0, 0}, 0.6, 0.4, 309.5},
    {8.5, 0, {1, 0, 0}, 0.6, 0.4, 309.5},        {12.75, 0, {1, 0, 0}, 0.6, 0.4, 309.5},
    {17, 0, {1, 0, 0}, 0.6, 0.4, 309.5},         {21.25, 0, {1, 0, 0}, 0.6, 0.4, 309.5},
    {25.5, 0, {0, 1, 0}, 0.6, 0.4, 383.875},     {25.5, 6.375, {0, 1, 0}, 0.6, 0.4, 458.25},
    {25.5, 12.75, {0, 1, 0}, 0.6, 0.4, 458.25},  {25.5, 19.125, {0, 1, 0}, 0.6, 0.4, 458.25},
    {25.5, 25.5, {0, 1, 0}, 0.6, 0.4, 458.25},   {25.5, 31.875, {0, 1, 0}, 0.6, 0.4, 458.25},
    {25.5, 38.25, {0, 1, 0}, 0.6, 0.4, 458.25},  {25.5, 44.625, {0, 1, 0}, 0.6, 0.4, 458.25},
    {25.5, 51, {0, 1, 0}, 0.6, 0.4, 532.625},    {17, 51, {1, 0, 0}, 0.6, 0.4, 607.0},
    {8.5, 51, {1, 0, 0}, 0.6, 0.4, 607.0},       {0, 51, {0, 1, 0}, 0.6, 0.4, 755.75},
    {0, 38.25, {0, 1, 0}, 0.6, 0.4, 904.5},      {0, 25.5, {0, 1, 0}, 0.6, 0.4, 904.5},
    {0, 12.75, {0, 1, 0}, 0.6, 0.4, 904.5}};

struct Plan {
  double x0, x1, y0, y1;
};

// Section 4 rule: slab + q, beam downstand, half the column weight; CM the
// weight centroid; J = m (Lx^2 + Ly^2) / 12.
struct MassProps {
  double W, m, xc, yc, J;
};
MassProps sceneMass(const Plan& p, const std::vector<ColumnSpec>& cols) {
  const double Lx = p.x1 - p.x0, Ly = p.y1 - p.y0;
  const double w_slab = Lx * Ly * (0.25 * 25.0 + 1.5);
  const double w_beams = 2 * (Lx + Ly) * 0.30 * (0.80 - 0.25) * 25.0;
  double w_cols = 0, sx = 0, sy = 0;
  for (const ColumnSpec& c : cols) {
    const double w = 0.5 * c.dy * c.dz * kH * 25.0;
    w_cols += w;
    sx += w * c.x;
    sy += w * c.y;
  }
  const double W = w_slab + w_beams + w_cols;
  const double xm = 0.5 * (p.x0 + p.x1), ym = 0.5 * (p.y0 + p.y1);
  MassProps r;
  r.W = W;
  r.m = W / kGravity;
  r.xc = ((w_slab + w_beams) * xm + sx) / W;
  r.yc = ((w_slab + w_beams) * ym + sy) / W;
  r.J = r.m * (Lx * Lx + Ly * Ly) / 12.0;
  return r;
}

struct Building {
  StructureId id;
  SlabId slab;
  std::vector<ElementId> columns;
  MassProps mass;
};

Building AddBuilding(Domain& d, const std::string& name, const Plan& plan, const std::vector<ColumnSpec>& cols) {
  Building b;
  b.id = d.AddStructure(name);
  b.mass = sceneMass(plan, cols);
  const materials::ElasticSection beam = materials::rectangularSection(0.3, 0.8, kE, kG);
  std::vector<NodeId> tops;
  for (const ColumnSpec& c : cols) {
    const NodeId base = d.AddNode(b.id, {c.x, c.y, 0});
    d.FixAll(base);
    const NodeId top = d.AddNode(b.id, {c.x, c.y, kH});
    tops.push_back(top);
    const ElementId e = d.Emplace<elements::FrameElement>(base, top, materials::rectangularSection(c.dy, c.dz, kE, kG), c.vy);
    d.SetAxialForce(e, -c.P);  // compression
    b.columns.push_back(e);
  }
  for (std::size_t k = 0; k < tops.size(); ++k) {
    const NodeId i = tops[k], j = tops[(k + 1) % tops.size()];
    const Vec3 vy = elements::FrameTransformation::defaultVy(d.node(i).coordinates, d.node(j).coordinates);
    d.Emplace<elements::FrameElement>(i, j, beam, vy);
  }
  b.slab = d.AddRigidSlab(b.id, {b.mass.xc, b.mass.yc, kH}, tops, b.mass.m, b.mass.J);
  return b;
}

struct Scene {
  Domain d;
  Building A, B;
  Scene() {
    A = AddBuilding(d, "A", {-15, 0, 14.25, 36.75}, kColumnsA);
    B = AddBuilding(d, "B", {0, 25.5, 0, 51}, kColumnsB);
  }
};

std::string matrixText(const Matrix& a) {
  std::string s;
  for (int r = 0; r < a.rows(); ++r) {
    s += "    [";
    for (int c = 0; c < a.cols(); ++c) s += fmt::format("{:16.9e}{}", a(r, c), c + 1 < a.cols() ? ", " : "");
    s += "]\n";
  }
  return s;
}

// Scene table 4 (printed to 10 significant digits): 1e-6 relative as asked.
constexpr double kTable = 1e-6;

TEST(LioliosBuildings, MassesCentresAndInertiaMatchTheSceneTable) {
  const Scene s;
  EXPECT_NEAR(s.A.mass.W, 2997.0, kTable * 2997.0);
  EXPECT_NEAR(s.A.mass.m, 305.504587, kTable * 305.504587);
  EXPECT_NEAR(s.A.mass.xc, -7.5, kTable * 7.5);
  EXPECT_NEAR(s.A.mass.yc, 25.5, kTable * 25.5);
  EXPECT_NEAR(s.A.mass.J, 18616.6858, kTable * 18616.6858);
  EXPECT_NEAR(s.B.mass.W, 10962.0, kTable * 10962.0);
  EXPECT_NEAR(s.B.mass.m, 1117.431193, kTable * 1117.431193);
  EXPECT_NEAR(s.B.mass.xc, 12.805829, kTable * 12.805829);
  EXPECT_NEAR(s.B.mass.yc, 25.416256, kTable * 25.416256);
  EXPECT_NEAR(s.B.mass.J, 302754.0138, kTable * 302754.0138);
  // Section 6: sum P_i = W.
  for (const auto* cols : {&kColumnsA, &kColumnsB}) {
    double sum = 0;
    for (const ColumnSpec& c : *cols) sum += c.P;
    EXPECT_NEAR(sum, cols == &kColumnsA ? 2997.0 : 10962.0, 1e-9);
  }

  const ReducedModel rm = assemble(s.d);
  ASSERT_EQ(rm.size(), 6);
  for (const Building* b : {&s.A, &s.B}) {
    const DofRange r = rm.range(b->id);
    EXPECT_EQ(r.count, 3);
    const NodeId master = s.d.slab(b->slab).masterNode();
    EXPECT_EQ(rm.labels[static_cast<std::size_t>(r.offset)].node, master);
    EXPECT_EQ(rm.labels[static_cast<std::size_t>(r.offset)].dof, Dof::kUx);
    EXPECT_EQ(rm.labels[static_cast<std::size_t>(r.offset + 1)].dof, Dof::kUy);
    EXPECT_EQ(rm.labels[static_cast<std::size_t>(r.offset + 2)].dof, Dof::kRz);
    const Matrix M = rm.block(rm.M, b->id);
    EXPECT_EQ(M, Matrix(Vector(Vec3(b->mass.m, b->mass.m, b->mass.J)).asDiagonal()));
    // The reference point is the mass centre = the master point (exact up to one division).
    EXPECT_NEAR(rm.structure(b->id).centre.x(), b->mass.xc, 1e-14 * 30);
    EXPECT_NEAR(rm.structure(b->id).centre.y(), b->mass.yc, 1e-14 * 60);
  }
}

TEST(LioliosBuildings, StiffnessPDeltaPeriodsAndReactions) {
  const Scene s;
  AssemblyOptions with_g;
  with_g.compute_critical_load_factor = true;
  ReducedModel rm = assemble(s.d, with_g);
  AssemblyOptions no_g;
  no_g.include_geometric = false;
  const ReducedModel rm0 = assemble(s.d, no_g);

  for (const Building* b : {&s.A, &s.B}) {
    const std::string& name = s.d.structure(b->id).name;
    const Matrix K = rm.block(rm.K, b->id);
    const Matrix G = rm.block(rm.G, b->id);
    // The condensation basis does not matter here: string G acts only on the
    // slaved translations, so K of the P-Delta model equals K without it
    // (up to the round-off of the two condensations).
    EXPECT_LT((K - rm0.block(rm0.K, b->id)).norm(), 1e-12 * K.norm());
    // G at the CM is -sum (P_i/h) B_i^T B_i (scene section 6).
    Matrix Gs = Matrix::Zero(3, 3);
    const auto& cols = b == &s.A ? kColumnsA : kColumnsB;
    for (const ColumnSpec& c : cols) {
      Eigen::Matrix<double, 2, 3> Bi;
      Bi << 1, 0, -(c.y - b->mass.yc), 0, 1, c.x - b->mass.xc;
      Gs -= c.P / kH * Bi.transpose() * Bi;
    }
    EXPECT_LT((G - Gs).norm(), 1e-13 * Gs.norm());
    // Base reactions R_s = K + G for a one-storey building (sum of column base
    // shears and torsional moments about the CM); relative round-off of the
    // end-force sums over ~40 elements.
    const Matrix R = baseReactionMatrix(s.d, rm, b->id).middleCols(rm.range(b->id).offset, 3);
    EXPECT_LT((R - (K + G)).norm(), 1e-10 * K.norm());
    const Matrix R0 = baseReactionMatrix(s.d, rm0, b->id).middleCols(rm0.range(b->id).offset, 3);
    EXPECT_LT((R0 - rm0.block(rm0.K, b->id)).norm(), 1e-10 * K.norm());

    const ModalResult m0 = ModalAnalysis(rm0, b->id);
    const ModalResult m1 = ModalAnalysis(rm, b->id);
    for (int i = 0; i < 3; ++i) EXPECT_GT(m1.periods(i), m0.periods(i));  // P-Delta softens every mode
    std::cout << fmt::format("Building {}: K (elastic, [kN/m, kN, kNm]) =\n{}", name, matrixText(K))
              << fmt::format("  G (P-Delta) =\n{}", matrixText(G))
              << fmt::format("  K + G =\n{}", matrixText(K + G))
              << fmt::format("  periods without P-Delta [s]: {:.9f} {:.9f} {:.9f}\n", m0.periods(0), m0.periods(1), m0.periods(2))
              << fmt::format("  periods with P-Delta    [s]: {:.9f} {:.9f} {:.9f}\n", m1.periods(0), m1.periods(1), m1.periods(2))
              << fmt::format("  critical gravity load factor lambda_cr = {:.6f}\n", rm.structure(b->id).critical_load_factor)
              << fmt::format("  mode shapes (with P-Delta, mass-normalised; rows Ux, Uy, Rz):\n{}", matrixText(m1.shapes))
              << fmt::format("  effective mass X, Y, Rz per mode:\n{}", matrixText(m1.effective_mass(Eigen::all, std::vector<int>{0, 1, 3})));
  }
  // A is doubly symmetric about its CM: no coupling between Ux, Uy, Rz.
  const Matrix KA = rm.block(rm.K + rm.G, s.A.id);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        EXPECT_LT(std::abs(KA(i, j)), 1e-12 * std::sqrt(KA(i, i) * KA(j, j))) << i << "," << j;
      }
  // B is not: its west facade (x = 0, 4 bays) is far more flexible along Y than
  // the east one (8 bays), so K_y,rz != 0.
  const Matrix KB = rm.block(rm.K, s.B.id);
  EXPECT_GT(std::abs(KB(1, 2)), 1e-3 * std::sqrt(KB(1, 1) * KB(2, 2)));

  // Modal damping 5 % per building: Phi^T C Phi = diag(2 zeta omega) per block
  // and no coupling between the buildings.
  SetDamping(rm, ModalDamping{{0.05}});
  const Matrix C = Matrix(rm.C);
  EXPECT_EQ(C.block(0, 3, 3, 3).norm(), 0.0);
  for (const Building* b : {&s.A, &s.B}) {
    const ModalResult m = ModalAnalysis(rm, b->id);
    const Matrix modal_c = m.shapes.transpose() * rm.block(rm.C, b->id) * m.shapes;
    const Matrix expected = Vector(0.1 * m.omega).asDiagonal();
    EXPECT_LT((modal_c - expected).norm(), 1e-12 * expected.norm());
    std::cout << fmt::format("Building {}: C (modal 5 %, with P-Delta) =\n{}", s.d.structure(b->id).name,
                             matrixText(rm.block(rm.C, b->id)));
  }
}

TEST(LioliosBuildings, ContactPointKinematics) {
  const Scene s;
  const ReducedModel rm = assemble(s.d);
  // Pair 1 at (0, 14.25, h): A's node A4t (column 4's top) and a point of B's
  // slab that is not a node; both maps must give the rigid-slab relation of the
  // scene (section 7.1 offsets).
  const Matrix a_point = rm.slabPointRows(s.A.slab, {0, 14.25, kH});
  const NodeId a4t = s.d.element(s.A.columns[3]).nodes()[1];
  const Matrix a_node = rm.nodeRows(a4t);
  EXPECT_LT((a_node.row(0) - a_point.row(0)).norm(), 1e-14 * 20);
  EXPECT_LT((a_node.row(1) - a_point.row(1)).norm(), 1e-14 * 20);
  EXPECT_LT((a_node.row(5) - a_point.row(2)).norm(), 1e-14);
  const DofRange ra = rm.range(s.A.id), rb = rm.range(s.B.id);
  EXPECT_NEAR(a_point(0, ra.offset + 2), 11.25, 1e-12);  // ux = UxA - (y - ycA) RzA
  EXPECT_NEAR(a_point(1, ra.offset + 2), 7.5, 1e-12);    // uy = UyA + (x - xcA) RzA
  const Matrix b_point = rm.slabPointRows(s.B.slab, {0, 14.25, kH});
  EXPECT_NEAR(b_point(0, rb.offset + 2), 11.166256, 1e-6);
  EXPECT_NEAR(b_point(1, rb.offset + 2), -12.805829, 1e-6);
  EXPECT_EQ(b_point.middleCols(ra.offset, 3).norm(), 0.0);
}

}  // namespace liolios_buildings_test
}  // namespace abut
