#include "lib/model/gravity_analysis.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <cmath>

#include "lib/core/errors.hpp"
#include "lib/model/assembly.hpp"
#include "lib/model/condensation.hpp"
#include "lib/model/dof_map.hpp"

namespace abut::inline model {

GravityResult RunGravityAnalysis(Domain& domain, const std::vector<NodalLoad>& loads) {
  const DofMap dm(domain);
  const FullMatrices full = assembleFull(domain, dm, false);
  Vector F = Vector::Zero(dm.numFull());
  for (std::size_t k = 0; k < loads.size(); ++k) {
    if (!std::isfinite(loads[k].value))
      throw InputError("<api>", fmt::format("RunGravityAnalysis.loads[{}].value", k), fmt::format("{}", loads[k].value),
                       "a finite load");
    F(dm.fullIndex(loads[k].node, loads[k].dof)) += loads[k].value;
  }
  const SparseMatrix& Tc = dm.constraint();
  const SparseMatrix Tct = Tc.transpose();
  const SparseMatrix K = Tct * full.K * Tc;
  GravityResult r;
  r.displacements = Vector::Zero(dm.numFull());
  if (dm.numFree() > 0) {
    Eigen::SimplicialLDLT<SparseMatrix> ldlt(K);
    const bool ok = firstBadPivot(ldlt, dm.numFree()) < 0;
    if (!ok) {
      // The per-structure check of assemble names the structure and the DOF.
      AssemblyOptions check;
      check.condense_massless = false;
      check.include_geometric = false;
      (void)assemble(domain, check);
      throw LossOfDefinitenessError("<all>", 0.0, "gravity analysis: the elastic stiffness is singular (a mechanism)");
    }
    r.displacements = Tc * ldlt.solve(Vector(Tct * F));
  }
  for (int e = 0; e < domain.numElements(); ++e) {
    const ElementId id(e);
    const elements::Element& el = domain.element(id);
    Vector ue(el.numDofs());
    for (std::size_t k = 0; k < el.nodes().size(); ++k)
      ue.segment(static_cast<Eigen::Index>(k) * el.dofsPerNode(), el.dofsPerNode()) =
          r.displacements.segment(dm.nodeOffset(el.nodes()[k]), el.dofsPerNode());
    const double N = el.axialForce(domain.geometry(id), ue);
    r.axial_forces.push_back(N);
    domain.SetAxialForce(id, N);
  }
  return r;
}

}  // namespace abut::model
