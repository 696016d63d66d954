// Model script: the two buildings of Liolios et al. (../shared/scenes/liolios-two-buildings.md).
//
// Read it top to bottom: materials and sections, building A, building B, masses
// and P-Delta loads from the tributary rule, damping, the interface with its two
// pairs and their laws, the ground motion, the analysis. Copy it to model your own
// buildings.
#include "apps/models/liolios_two_buildings.hpp"

#include <cmath>
#include <memory>

#include "elements/frame_element.hpp"
#include "lib/core/errors.hpp"
#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "materials/elastic_section.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::models {

namespace {

// --- 1. Materials (kN, m) -------------------------------------------------------
constexpr double kE = 3.0e7;            // concrete [kN/m^2]
constexpr double kG = kE / 2.4;         // shear modulus [kN/m^2]
constexpr double kUnitWeight = 25.0;    // [kN/m^3]
constexpr double kGravity = 9.81;       // [m/s^2]
constexpr double kStorey = 4.0;         // storey height h [m]
constexpr double kSlabLoad = 0.25 * kUnitWeight + 1.5;  // slab + superimposed dead load [kN/m^2]
constexpr double kBeamDownstand = 0.30 * (0.80 - 0.25) * kUnitWeight;  // [kN/m]

struct ColumnSpec {
  std::string name;
  double x, y;
  double dy, dz;  // section sides along local y and z [m]
  Vec3 vy;        // local y axis
};

// A one-storey perimeter frame on a rigid roof slab, as the spec builds it:
// columns fixed at the base, perimeter beams between consecutive column tops
// (counter-clockwise), the roof slab rigid in its plane with its master at the
// weight centroid. Returns the slab; fills the tributary column loads.
struct Building {
  StructureId id;
  SlabId roof;
  std::vector<ElementId> columns;
  Vec3 centre;
};

Building BuildPerimeterBuilding(Domain& domain, const std::string& name, const std::vector<ColumnSpec>& columns,
                                double x0, double x1, double y0, double y1) {
  Building b;
  b.id = domain.AddStructure(name);
  const auto beam_section = materials::rectangularSection(0.30, 0.80, kE, kG);

  // Columns: base fixed, top free; local x = +Z.
  std::vector<NodeId> tops;
  for (const auto& c : columns) {
    const NodeId base = domain.AddNode(b.id, {c.x, c.y, 0.0});
    domain.FixAll(base);
    const NodeId top = domain.AddNode(b.id, {c.x, c.y, kStorey});
    b.columns.push_back(domain.Emplace<elements::FrameElement>(
        base, top, materials::rectangularSection(c.dy, c.dz, kE, kG), c.vy));
    tops.push_back(top);
  }
  // Perimeter beams, local y horizontal (= Z x x), local z vertical: 30/80 with
  // the 80 cm depth resisting vertical bending.
  std::vector<double> beam_lengths;
  for (std::size_t i = 0; i < tops.size(); ++i) {
    const NodeId a = tops[i], c = tops[(i + 1) % tops.size()];
    const Vec3 axis = domain.node(c).coordinates - domain.node(a).coordinates;
    domain.Emplace<elements::FrameElement>(a, c, beam_section, Vec3(Vec3::UnitZ().cross(axis.normalized())));
    beam_lengths.push_back(axis.norm());
  }

  // Seismic weight (spec section 4): slab + q over the plan, beam downstands over
  // the beam length, half the column self-weight; the centroid of those weights.
  const double Lx = x1 - x0, Ly = y1 - y0;
  double beam_total = 0.0;
  for (double l : beam_lengths) beam_total += l;
  const double w_slab = kSlabLoad * Lx * Ly, w_beams = kBeamDownstand * beam_total;
  double w_cols = 0.0;
  Vec3 moment = (w_slab + w_beams) * Vec3(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0);
  std::vector<double> half_column(columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) {
    half_column[i] = 0.5 * columns[i].dy * columns[i].dz * kStorey * kUnitWeight;
    w_cols += half_column[i];
    moment += half_column[i] * Vec3(columns[i].x, columns[i].y, 0.0);
  }
  const double W = w_slab + w_beams + w_cols;
  b.centre = moment / W;
  b.centre.z() = kStorey;
  const double m = W / kGravity;
  const double J = m * (Lx * Lx + Ly * Ly) / 12.0;
  b.roof = domain.AddRigidSlab(b.id, b.centre, tops, m, J);

  // P-Delta loads (spec section 6): the slab load spread uniformly along the
  // perimeter beams, each beam simply supported on its two end columns, plus the
  // column's top half-weight. Compression P gives the axial force -P.
  const double line_load = w_slab / beam_total + kBeamDownstand;  // [kN/m]
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const double before = beam_lengths[(i + columns.size() - 1) % columns.size()];
    const double after = beam_lengths[i];
    const double P = line_load * 0.5 * (before + after) + half_column[i];
    domain.SetAxialForce(b.columns[i], -P);
  }
  return b;
}

// 30/30 columns of A at every perimeter grid point, numbered counter-clockwise
// from the south-west corner: 3 bays of 5 m along X, 5 of 4.5 m along Y.
std::vector<ColumnSpec> columnsOfA() {
  std::vector<ColumnSpec> c;
  const Vec3 vy = Vec3::UnitX();
  auto add = [&](double x, double y) { c.push_back({fmt::format("A{}", c.size() + 1), x, y, 0.3, 0.3, vy}); };
  for (int i = 0; i < 3; ++i) add(-15.0 + 5.0 * i, 14.25);   // south, A1..A3
  for (int i = 0; i < 5; ++i) add(0.0, 14.25 + 4.5 * i);     // east (facing B), A4..A8
  for (int i = 0; i < 3; ++i) add(0.0 - 5.0 * i, 36.75);     // north, A9..A11
  for (int i = 0; i < 5; ++i) add(-15.0, 36.75 - 4.5 * i);   // west, A12..A16
  return c;
}

// 40/60 columns of B, the 60 cm side (local y) in the plane of its facade; the
// corners with the 60 cm side along Y. South 6 bays of 4.25, east 8 of 6.375,
// north 3 of 8.5, west (facing A) 4 of 12.75.
std::vector<ColumnSpec> columnsOfB() {
  std::vector<ColumnSpec> c;
  auto add = [&](double x, double y, const Vec3& vy) {
    c.push_back({fmt::format("B{}", c.size() + 1), x, y, 0.6, 0.4, vy});
  };
  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY();
  for (int i = 0; i < 6; ++i) add(4.25 * i, 0.0, i == 0 ? Y : X);      // south, B1..B6
  for (int i = 0; i < 8; ++i) add(25.5, 6.375 * i, Y);                  // east, B7..B14
  for (int i = 0; i < 3; ++i) add(25.5 - 8.5 * i, 51.0, i == 0 ? Y : X);  // north, B15..B17
  for (int i = 0; i < 4; ++i) add(0.0, 51.0 - 12.75 * i, Y);            // west, B18..B21
  return c;
}

}  // namespace

const std::vector<LioliosCase>& lioliosCases() {
  static const std::vector<LioliosCase> cases = [] {
    std::vector<LioliosCase> v{{"U0", false, false, 0.0, false}, {"U1", false, true, 0.0, false}};
    for (bool fracture : {false, true})
      for (int mm : {0, 2, 5, 10, 20})
        v.push_back({fmt::format("C-{}-{}", fracture ? "F" : "H", mm), true, true, mm * 1e-3, fracture});
    return v;
  }();
  return cases;
}

LioliosCase lioliosCaseById(const std::string& id) {
  for (const auto& c : lioliosCases())
    if (c.id == id) return c;
  throw InputError("<command line>", "case", id, "one of U0, U1, C-H-0/2/5/10/20, C-F-0/2/5/10/20");
}

Scene buildLioliosScene(const LioliosCase& c, const LioliosSettings& settings) {
  Scene scene;
  scene.name = "liolios-two-buildings/" + c.id;

  // --- 2. The two buildings ------------------------------------------------------
  const Building A = BuildPerimeterBuilding(scene.domain, "A", columnsOfA(), -15.0, 0.0, 14.25, 36.75);
  const Building B = BuildPerimeterBuilding(scene.domain, "B", columnsOfB(), 0.0, 25.5, 0.0, 51.0);

  // --- 3. P-Delta, condensation, damping ------------------------------------------
  // Static condensation of every massless DOF leaves (Ux, Uy, Rz) per building.
  scene.pdelta = c.pdelta;
  scene.assembly.condense_massless = true;
  scene.damping = ModalDamping{{0.05}};  // 5 % in every mode of each building, from its own K (+ G)

  // --- 4. The interface: two pairs at the ends of the facade overlap, x = 0 -------
  // Normal +X from A to B (approach = ux_A - ux_B), tangent +Y (T > 0 pushes B north).
  if (c.contact) {
    const double sigma_c = 18000.0, area = 0.25 * 0.25;  // [kN/m^2], slab edge corner zone [m^2]
    const double Fc = sigma_c * area;                    // crushing force 1125 kN
    const double d1 = sigma_c / kE * 1.0;                // 0.6 mm over a 1 m local length
    const double d2 = 5.0 * d1;                          // fracture
    materials::PiecewiseLinearLaw::Options law_options;
    law_options.fracture_memory = c.fracture_memory;
    const auto crushing = materials::PiecewiseLinearLaw::crushing(Fc, d1, d2, law_options);
    materials::CoulombFriction::Options friction;
    friction.f = 0.40;
    friction.k_t = Fc / d1;  // stick stiffness = initial normal stiffness
    InterfaceSpec facade{"J-J", {}};
    for (double y : {14.25, 36.75}) {
      PairSpec p;
      p.name = fmt::format("J-J y={:g}", y);
      p.a = AttachPoint::onSlab(A.roof, {0.0, y, kStorey});
      p.b = AttachPoint::onSlab(B.roof, {0.0, y, kStorey});
      p.normal = Vec3::UnitX();
      p.tangents = {Vec3::UnitY()};
      p.gap = c.gap;
      p.normal_law = crushing.clone();
      p.tangential_law = std::make_unique<materials::CoulombFriction>(friction);
      facade.pairs.push_back(std::move(p));
    }
    scene.interfaces.push_back(std::move(facade));
  }
  scene.coupled = c.contact;

  // --- 5. Ground motion: u_g = u0 exp(-2t) sin(4 pi t), u0 = 10 mm, along X -------
  scene.ground.push_back(makeExcitation(std::make_shared<AnalyticDecayingSine>(), Vec3::UnitX()));

  // --- 6. Analysis ----------------------------------------------------------------
  scene.analysis.integrator = settings.integrator;
  scene.analysis.transient.dt = settings.dt;
  scene.analysis.transient.duration = settings.duration;
  scene.analysis.transient.step_control = settings.step_control;
  scene.analysis.lcp_solver = settings.lcp_solver;
  scene.output.history_interval = settings.history_interval;
  return scene;
}

}  // namespace abut::models
