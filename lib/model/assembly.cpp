#include "lib/model/assembly.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <cmath>

#include "lib/core/errors.hpp"
#include "lib/model/condensation.hpp"
#include "lib/model/pdelta.hpp"

namespace abut::inline model {

namespace {

void Scatter(const Matrix& a, const std::vector<int>& idx, std::vector<Triplet>& out) {
  for (int c = 0; c < a.cols(); ++c)
    for (int r = 0; r < a.rows(); ++r)
      if (a(r, c) != 0.0) out.emplace_back(idx[static_cast<std::size_t>(r)], idx[static_cast<std::size_t>(c)], a(r, c));
}

SparseMatrix fromTriplets(int n, const std::vector<Triplet>& t) {
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

SparseMatrix symmetrized(const SparseMatrix& a) {
  SparseMatrix at = a.transpose();
  SparseMatrix s = 0.5 * (a + at);
  s.prune(0.0);
  return s;
}

// Index (in `a`) of the first non-positive pivot of a sparse LDL^T, -1 if
// positive definite.
int firstNonPositivePivot(const SparseMatrix& a) {
  const Eigen::SimplicialLDLT<SparseMatrix> ldlt(a);
  return firstBadPivot(ldlt, static_cast<int>(a.rows()));
}

std::string dofText(const Domain& domain, const DofLabel& l) {
  const Vec3& x = domain.node(l.node).coordinates;
  return fmt::format("node {} {} at ({:.4g}, {:.4g}, {:.4g})", l.node.value, dofName(l.dof), x.x(), x.y(), x.z());
}

}  // namespace

FullMatrices assembleFull(const Domain& domain, const DofMap& dofs, bool include_geometric) {
  std::vector<Triplet> tk, tg, tm;
  for (int e = 0; e < domain.numElements(); ++e) {
    const ElementId id(e);
    const elements::Element& el = domain.element(id);
    const elements::ElementGeometry g = domain.geometry(id);
    std::vector<int> idx;
    for (const NodeId& n : el.nodes())
      for (int d = 0; d < el.dofsPerNode(); ++d) idx.push_back(dofs.nodeOffset(n) + d);
    Scatter(el.stiffness(g), idx, tk);
    Scatter(el.mass(g), idx, tm);
    const double N = domain.axialForce(id);
    if (include_geometric && N != 0.0) Scatter(el.geometricStiffness(g, N), idx, tg);
  }
  for (int i = 0; i < domain.numNodes(); ++i) {
    const Node& n = domain.node(NodeId(i));
    for (int d = 0; d < n.ndof; ++d)
      if (n.mass(d) != 0.0) tm.emplace_back(dofs.nodeOffset(n.id) + d, dofs.nodeOffset(n.id) + d, n.mass(d));
  }
  for (int s = 0; s < domain.numSlabs(); ++s) {
    const elements::RigidSlab& slab = domain.slab(SlabId(s));
    const Node& m = domain.node(slab.masterNode());
    const auto d = elements::RigidSlab::slavedDofs(m.ndof);
    const int o = dofs.nodeOffset(m.id);
    if (slab.mass() != 0.0) {
      tm.emplace_back(o + d[0], o + d[0], slab.mass());
      tm.emplace_back(o + d[1], o + d[1], slab.mass());
    }
    if (slab.polarInertia() != 0.0) tm.emplace_back(o + d[2], o + d[2], slab.polarInertia());
  }
  const int n = dofs.numFull();
  return FullMatrices{fromTriplets(n, tk), fromTriplets(n, tg), fromTriplets(n, tm)};
}

ReducedModel assemble(const Domain& domain, const AssemblyOptions& options) {
  const DofMap dm(domain);
  const FullMatrices full = assembleFull(domain, dm, options.include_geometric);
  const SparseMatrix& Tc = dm.constraint();
  const SparseMatrix Tct = Tc.transpose();
  const SparseMatrix Kf = Tct * full.K * Tc;
  const SparseMatrix Gf = Tct * full.G * Tc;
  const SparseMatrix Mf = Tct * full.M * Tc;
  const int nf = dm.numFree();

  // Retained free DOFs: massive ones, requested ones, or all.
  std::vector<bool> keep(static_cast<std::size_t>(nf), !options.condense_massless);
  const Vector mdiag = Mf.diagonal();
  for (int i = 0; i < nf; ++i)
    if (mdiag(i) > 0.0) keep[static_cast<std::size_t>(i)] = true;
  for (std::size_t k = 0; k < options.retain.size(); ++k) {
    const auto& [node, dof] = options.retain[k];
    const int full_index = dm.fullIndex(node, dof);
    const int f = dm.freeIndex(full_index);
    if (f < 0)
      throw InputError("<api>", fmt::format("AssemblyOptions.retain[{}]", k),
                       fmt::format("node {} {}", node.value, dofName(dof)),
                       dm.status(full_index) == DofStatus::kSlaved
                           ? std::string("a free DOF (this one is slaved to a rigid slab: retain nothing, it "
                                         "follows the slab's master, or use ReducedModel::nodeRows)")
                           : std::string("a free DOF (this one is fixed)"));
    keep[static_cast<std::size_t>(f)] = true;
  }

  ReducedModel rm;
  rm.includes_geometric = options.include_geometric;
  std::vector<Triplet> tt;
  int nred = 0;
  for (int s = 0; s < domain.numStructures(); ++s) {
    const StructureId sid(s);
    const std::string& name = domain.structure(sid).name;
    const DofRange fr = dm.freeRange(sid);
    ReducedStructure rs;
    rs.id = sid;
    rs.name = name;
    rs.range.offset = nred;
    if (fr.count > 0) {
      const SparseMatrix Ks = Kf.block(fr.offset, fr.offset, fr.count, fr.count);
      const SparseMatrix Gs = Gf.block(fr.offset, fr.offset, fr.count, fr.count);
      const bool has_g = options.include_geometric && Gs.nonZeros() > 0;
      auto label = [&](int local) { return dm.freeLabels()[static_cast<std::size_t>(fr.offset + local)]; };
      if (options.check_definiteness) {
        if (const int bad = firstNonPositivePivot(Ks); bad >= 0)
          throw LossOfDefinitenessError(
              name, 0.0,
              fmt::format("the elastic stiffness is not positive definite near {}: a mechanism (a DOF without "
                          "stiffness, e.g. an unrestrained rotation) or a missing support",
                          dofText(domain, label(bad))));
        if (has_g && firstNonPositivePivot(SparseMatrix(Ks + Gs)) >= 0)
          CheckPositiveDefinite(Matrix(Ks), Matrix(Gs), name);  // throws with lambda_cr
      }
      if (options.compute_critical_load_factor) rs.critical_load_factor = criticalLoadFactor(Matrix(Ks), Matrix(Gs), name);

      std::vector<int> retained;
      std::vector<std::string> names;
      for (int i = 0; i < fr.count; ++i) {
        if (keep[static_cast<std::size_t>(fr.offset + i)]) retained.push_back(i);
        names.push_back(dofText(domain, label(i)));
      }
      if (retained.empty())
        throw InputError("<api>", fmt::format("structure '{}'", name), "no mass and no retained DOF",
                         "a structure with mass (or AssemblyOptions::retain / condense_massless = false)");
      const CondensationResult cr = staticCondensation(has_g ? SparseMatrix(Ks + Gs) : Ks, retained, name, names);
      for (int k = 0; k < static_cast<int>(cr.retained.size()); ++k) {
        rm.labels.push_back(label(cr.retained[static_cast<std::size_t>(k)]));
        for (int i = 0; i < fr.count; ++i)
          if (cr.T(i, k) != 0.0) tt.emplace_back(fr.offset + i, nred + k, cr.T(i, k));
      }
      nred += static_cast<int>(cr.retained.size());
    }
    rs.range.count = nred - rs.range.offset;
    rm.structures.push_back(rs);
  }
  SparseMatrix Tcond(nf, nred);
  Tcond.setFromTriplets(tt.begin(), tt.end());
  const SparseMatrix Tcondt = Tcond.transpose();
  rm.K = symmetrized(Tcondt * Kf * Tcond);
  rm.G = symmetrized(Tcondt * Gf * Tcond);
  rm.M = symmetrized(Tcondt * Mf * Tcond);
  rm.C = SparseMatrix(nred, nred);
  rm.T = Tc * Tcond;
  rm.T_rows = rm.T;

  for (int i = 0; i < domain.numNodes(); ++i) {
    const Node& n = domain.node(NodeId(i));
    rm.node_offsets.push_back(dm.nodeOffset(n.id));
    rm.node_ndof.push_back(n.ndof);
    rm.node_coordinates.push_back(n.coordinates);
  }
  for (int s = 0; s < domain.numSlabs(); ++s) rm.slab_masters.push_back(domain.slab(SlabId(s)).masterNode());

  // Reference points from the rigid-body first moments of the full mass matrix.
  std::vector<int> full_node(static_cast<std::size_t>(dm.numFull()));
  std::vector<int> full_local(static_cast<std::size_t>(dm.numFull()));
  for (int i = 0; i < domain.numNodes(); ++i)
    for (int d = 0; d < domain.node(NodeId(i)).ndof; ++d) {
      full_node[static_cast<std::size_t>(dm.nodeOffset(NodeId(i)) + d)] = i;
      full_local[static_cast<std::size_t>(dm.nodeOffset(NodeId(i)) + d)] = d;
    }
  const int ns = domain.numStructures();
  std::vector<double> mx(static_cast<std::size_t>(ns)), my(mx), sx(mx), sy(mx);
  for (int c = 0; c < full.M.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(full.M, c); it; ++it) {
      const Node& a = domain.node(NodeId(full_node[static_cast<std::size_t>(it.row())]));
      const Node& b = domain.node(NodeId(full_node[static_cast<std::size_t>(it.col())]));
      if (a.structure != b.structure) continue;
      const int la = full_local[static_cast<std::size_t>(it.row())];
      const int lb = full_local[static_cast<std::size_t>(it.col())];
      const auto s = static_cast<std::size_t>(a.structure.value);
      if (la == dofIndex(a.ndof, Dof::kUx) && lb == dofIndex(b.ndof, Dof::kUx)) {
        mx[s] += it.value();
        sx[s] += it.value() * b.coordinates.x();
      }
      if (la == dofIndex(a.ndof, Dof::kUy) && lb == dofIndex(b.ndof, Dof::kUy)) {
        my[s] += it.value();
        sy[s] += it.value() * b.coordinates.y();
      }
    }
  // Node centroids of all structures in one pass over the nodes.
  std::vector<Vec3> centroids(static_cast<std::size_t>(ns), Vec3::Zero());
  std::vector<int> counts(static_cast<std::size_t>(ns), 0);
  for (int i = 0; i < domain.numNodes(); ++i) {
    const Node& node = domain.node(NodeId(i));
    centroids[static_cast<std::size_t>(node.structure.value)] += node.coordinates;
    ++counts[static_cast<std::size_t>(node.structure.value)];
  }
  for (int s = 0; s < ns; ++s) {
    ReducedStructure& rs = rm.structures[static_cast<std::size_t>(s)];
    const auto si = static_cast<std::size_t>(s);
    rs.total_mass = mx[si];
    if (const auto& p = domain.structure(StructureId(s)).reference_point) {
      rs.centre = *p;
      continue;
    }
    Vec3 centroid = centroids[si];
    if (counts[si] > 0) centroid /= counts[si];
    rs.centre = centroid;
    if (mx[si] > 0.0) rs.centre.x() = sx[si] / mx[si];
    if (my[si] > 0.0) rs.centre.y() = sy[si] / my[si];
  }
  return rm;
}

}  // namespace abut::model
