#include "apps/models/city_block.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "elements/frame_element.hpp"
#include "lib/core/errors.hpp"
#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "materials/elastic_section.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut::models {

namespace {

constexpr double kConcreteModulus = 3.0e7;       // concrete [kN/m^2]
constexpr double kConcreteShearModulus = kConcreteModulus / 2.4;    // [kN/m^2]
constexpr double kStandardGravity = 9.81;  // [m/s^2]

void Require(bool ok, const std::string& field, double value, const std::string& expected) {
  if (!ok) throw InputError("<api> CityBlockSpec", field, fmt::format("{}", value), expected);
}

}  // namespace

Scene buildCityBlock(const CityBlockSpec& spec) {
  Require(spec.buildings >= 1 && spec.buildings <= 100, "buildings", spec.buildings, "1 ... 100");
  Require(spec.storeys >= 1 && spec.storeys <= 20, "storeys", spec.storeys, "1 ... 20");
  Require(spec.pairs_per_storey == 2 || spec.pairs_per_storey == 3, "pairs_per_storey", spec.pairs_per_storey,
          "2 or 3");
  Require(spec.row_length >= 0 && (spec.row_length == 0 || spec.buildings % spec.row_length == 0), "row_length",
          spec.row_length, fmt::format("0 or a divisor of buildings = {}", spec.buildings));
  Require(spec.storey_height > 0, "storey_height", spec.storey_height, "> 0 [m]");
  Require(spec.bay_x > 0, "bay_x", spec.bay_x, "> 0 [m]");
  Require(spec.bay_y > 0, "bay_y", spec.bay_y, "> 0 [m]");
  Require(spec.column_side > 0, "column_side", spec.column_side, "> 0 [m]");
  Require(spec.floor_mass > 0, "floor_mass", spec.floor_mass, "> 0 [t]");
  Require(spec.gap >= 0, "gap", spec.gap, ">= 0 [m]");
  Require(spec.contact_stiffness > 0, "contact_stiffness", spec.contact_stiffness, "> 0 [kN/m]");
  Require(spec.friction >= 0, "friction", spec.friction, ">= 0");
  Require(spec.dt > 0, "dt", spec.dt, "> 0 [s]");
  Require(spec.duration > 0, "duration", spec.duration, "> 0 [s]");

  Scene scene;
  scene.name = fmt::format("city-block/{}x{}", spec.buildings, spec.storeys);
  Domain& d = scene.domain;
  const int N = spec.buildings, S = spec.storeys;
  const int row = spec.row_length > 0 ? spec.row_length : N;  // index within the row: i % row
  const double h = spec.storey_height, Lx = spec.bay_x, Ly = spec.bay_y;

  // --- buildings: columns storey by storey, perimeter beams, one rigid slab per floor.
  std::vector<std::vector<SlabId>> slabs(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i) {
    const StructureId b = d.AddStructure(fmt::format("B{}", i + 1));
    const int li = i % row;
    const double a = spec.column_side * (1.0 + 0.25 * ((li % 3) - 1));
    const double ms = spec.floor_mass * (1.0 + 0.2 * ((li % 2) ? 1.0 : -1.0));
    const auto column = materials::rectangularSection(a, a, kConcreteModulus, kConcreteShearModulus);
    const auto beam = materials::rectangularSection(0.3, 0.6, kConcreteModulus, kConcreteShearModulus);
    const double x0 = i * Lx, x1 = (i + 1) * Lx;
    // Perimeter order of the 6 grid points (counter-clockwise).
    const std::vector<std::pair<double, double>> grid = {{x0, 0},  {x1, 0},  {x1, Ly / 2},
                                                         {x1, Ly}, {x0, Ly}, {x0, Ly / 2}};
    std::vector<NodeId> below;
    for (const auto& [x, y] : grid) {
      const NodeId base = d.AddNode(b, {x, y, 0.0});
      d.FixAll(base);
      below.push_back(base);
    }
    const double floor_weight = ms * kStandardGravity;
    for (int k = 1; k <= S; ++k) {
      std::vector<NodeId> tops;
      for (std::size_t c = 0; c < grid.size(); ++c) {
        const NodeId top = d.AddNode(b, {grid[c].first, grid[c].second, k * h});
        const ElementId col = d.Emplace<elements::FrameElement>(below[c], top, column, Vec3::UnitX());
        // Compression from the floors k ... S, shared by the 6 columns.
        d.SetAxialForce(col, -floor_weight * (S - k + 1) / static_cast<double>(grid.size()));
        tops.push_back(top);
      }
      for (std::size_t c = 0; c < tops.size(); ++c) {
        const NodeId p = tops[c], q = tops[(c + 1) % tops.size()];
        const Vec3 axis = d.node(q).coordinates - d.node(p).coordinates;
        d.Emplace<elements::FrameElement>(p, q, beam, Vec3(Vec3::UnitZ().cross(axis.normalized())));
      }
      const Vec3 centre(0.5 * (x0 + x1), 0.5 * Ly, k * h);
      slabs[static_cast<std::size_t>(i)].push_back(
          d.AddRigidSlab(b, centre, tops, ms, ms * (Lx * Lx + Ly * Ly) / 12.0));
      below = tops;
    }
  }
  scene.pdelta = spec.pdelta;
  scene.assembly.condense_massless = true;
  scene.damping = ModalDamping{{0.05}};

  // --- interfaces between neighbours.
  for (int i = 0; i + 1 < N; ++i) {
    if ((i + 1) % row == 0) continue;  // the next row starts: no neighbour
    const int li = i % row;
    const double gap = spec.gap * (1.0 + 0.5 * std::sin(1.7 * li));
    const double kc = spec.contact_stiffness * (1.0 + 0.5 * std::cos(1.3 * li));
    materials::CoulombFriction::Options fo;
    fo.f = spec.friction;
    fo.k_t = kc;
    InterfaceSpec iface{fmt::format("B{}|B{}", i + 1, i + 2), {}};
    const double x = (i + 1) * Lx;
    for (int k = 1; k <= S; ++k)
      for (int j = 0; j < spec.pairs_per_storey; ++j) {
        const double y = Ly * (j + 0.5) / spec.pairs_per_storey;
        PairSpec p;
        p.name = fmt::format("B{}|B{} s{} y={:g}", i + 1, i + 2, k, y);
        p.a = AttachPoint::onSlab(slabs[static_cast<std::size_t>(i)][static_cast<std::size_t>(k - 1)], {x, y, k * h});
        p.b = AttachPoint::onSlab(slabs[static_cast<std::size_t>(i + 1)][static_cast<std::size_t>(k - 1)],
                                  {x, y, k * h});
        p.normal = Vec3::UnitX();
        p.tangents = {Vec3::UnitY()};
        p.gap = gap;
        p.normal_law = std::make_unique<materials::LinearElasticLaw>(kc);
        p.tangential_law = std::make_unique<materials::CoulombFriction>(fo);
        iface.pairs.push_back(std::move(p));
      }
    scene.interfaces.push_back(std::move(iface));
  }
  scene.coupled = !scene.interfaces.empty();

  AnalyticDecayingSine::Options g;
  g.u0 = spec.u0;
  g.duration = spec.duration;
  scene.ground.push_back(makeExcitation(std::make_shared<AnalyticDecayingSine>(g), Vec3::UnitX()));
  scene.analysis.integrator = spec.integrator;
  scene.analysis.transient.dt = spec.dt;
  scene.analysis.transient.duration = spec.duration;
  scene.analysis.transient.step_control = StepControl::kAccept;
  scene.analysis.lcp_solver = "lemke";
  scene.output.record_history = false;
  return scene;
}

CityBlockStatistics cityBlockStatisticsOf(const PreparedScene& prepared) {
  CityBlockStatistics st;
  const auto& m = prepared.model();
  st.dof = m.size();
  st.pairs = static_cast<int>(prepared.pairRows().size());
  std::vector<int> owner(static_cast<std::size_t>(m.size()), -1), size;
  for (std::size_t s = 0; s < m.structures.size(); ++s) {
    const auto& r = m.structures[s].range;
    for (int k = 0; k < r.count; ++k) owner[static_cast<std::size_t>(r.offset + k)] = static_cast<int>(s);
    size.push_back(r.count);
    st.factor_bytes += 8L * r.count * r.count;
  }
  // Per column of B the structures it touches; Phi has their DOFs, W the columns sharing one.
  const SparseMatrix& B = prepared.B();
  std::vector<long> columns_on(m.structures.size(), 0);
  std::vector<std::vector<int>> touches(static_cast<std::size_t>(B.cols()));
  for (int c = 0; c < B.cols(); ++c) {
    for (SparseMatrix::InnerIterator it(B, c); it; ++it) {
      const int s = owner[static_cast<std::size_t>(it.row())];
      auto& t = touches[static_cast<std::size_t>(c)];
      if (std::find(t.begin(), t.end(), s) == t.end()) t.push_back(s);
    }
    for (int s : touches[static_cast<std::size_t>(c)]) {
      st.factor_bytes += 12L * size[static_cast<std::size_t>(s)];  // Phi: value + row index
      ++columns_on[static_cast<std::size_t>(s)];
    }
  }
  // W: column c against every column touching one of c's structures (an upper
  // bound when two columns share both structures, counted twice).
  for (const auto& t : touches)
    for (int s : t) st.factor_bytes += 12L * columns_on[static_cast<std::size_t>(s)];
  return st;
}

}  // namespace abut::models
