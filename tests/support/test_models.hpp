#pragma once
// Small models shared by the tests of tests/lib (test helpers, not library code).
#include <vector>

#include "elements/frame_element.hpp"
#include "lib/model/domain.hpp"
#include "materials/elastic_section.hpp"

namespace abut::testing {

constexpr double kE = 3.0e7;   // [kN/m^2]
constexpr double kG = kE / 2.4;
constexpr double kH = 4.0;     // storey height [m]

struct ColumnAt {
  double x, y;
  Vec3 vy;          // local y of the column
  double dy, dz;    // section sides along local y, z
};

struct Storey {
  StructureId structure;
  SlabId slab;
  std::vector<NodeId> tops;
  std::vector<ElementId> columns;
};

// One storey of fixed-base columns from z = z0 to z0 + h under a rigid slab with
// master at (xc, yc). fix_top_rotations: rx, ry of the column tops fixed
// (infinitely stiff beams); otherwise free (cantilevers, no beams). `bases`: the
// column bottoms (fixed new nodes if empty).
inline Storey AddStorey(Domain& d, StructureId s, const std::vector<ColumnAt>& cols, double xc, double yc, double mass,
                        double polar, bool fix_top_rotations, double z0 = 0.0, const std::vector<NodeId>& bases = {}) {
  Storey st;
  st.structure = s;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const ColumnAt& c = cols[k];
    NodeId base;
    if (bases.empty()) {
      base = d.AddNode(s, {c.x, c.y, z0});
      d.FixAll(base);
    } else {
      base = bases[k];
    }
    const NodeId top = d.AddNode(s, {c.x, c.y, z0 + kH});
    if (fix_top_rotations) d.Fix(top, {Dof::kRx, Dof::kRy});
    st.columns.push_back(
        d.Emplace<elements::FrameElement>(base, top, materials::rectangularSection(c.dy, c.dz, kE, kG), c.vy));
    st.tops.push_back(top);
  }
  st.slab = d.AddRigidSlab(s, {xc, yc, z0 + kH}, st.tops, mass, polar);
  return st;
}

// Sway stiffness of a fixed-fixed column (rotations fixed at both ends) along
// local y (bending about local z, Iz = dz dy^3 / 12) and along local z.
inline double swayY(const ColumnAt& c) { return 12 * kE * (c.dz * c.dy * c.dy * c.dy / 12) / (kH * kH * kH); }
inline double swayZ(const ColumnAt& c) { return 12 * kE * (c.dy * c.dz * c.dz * c.dz / 12) / (kH * kH * kH); }

}  // namespace abut::testing
