#include "lib/model/condensation.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::inline model {

int firstBadPivot(const Eigen::SimplicialLDLT<SparseMatrix>& ldlt, int n) {
  if (n == 0) return -1;
  // On a zero pivot Eigen stops the factorization there (info NumericalIssue)
  // with D filled up to it: scanning D in order finds it first.
  const Vector D = ldlt.vectorD();
  double dmax = 0.0;
  for (int i = 0; i < D.size(); ++i) {
    // A pivot below n eps max|D| (of the pivots so far) is round-off of a
    // singular (mechanism) block.
    if (!(D(i) > static_cast<double>(n) * 1e-16 * dmax)) return ldlt.permutationPinv().indices()(i);
    dmax = std::max(dmax, std::abs(D(i)));
  }
  return ldlt.info() == Eigen::Success ? -1 : 0;
}

CondensationResult staticCondensation(const SparseMatrix& K, std::vector<int> retained, const std::string& structure,
                                      const std::vector<std::string>& dof_names) {
  const int n = static_cast<int>(K.rows());
  if (K.cols() != n) throw InputError("<api>", "staticCondensation.K", fmt::format("{}x{}", K.rows(), K.cols()), "square");
  std::sort(retained.begin(), retained.end());
  if (std::adjacent_find(retained.begin(), retained.end()) != retained.end())
    throw InputError("<api>", "staticCondensation.retained", "a repeated index", "distinct indices");
  std::vector<int> pos(static_cast<std::size_t>(n), -1);  // >= 0: position among retained; <= -2: among condensed
  for (std::size_t k = 0; k < retained.size(); ++k) {
    const int i = retained[k];
    if (i < 0 || i >= n)
      throw InputError("<api>", "staticCondensation.retained", std::to_string(i), fmt::format("an index in [0, {})", n));
    pos[static_cast<std::size_t>(i)] = static_cast<int>(k);
  }
  std::vector<int> condensed;
  for (int i = 0; i < n; ++i)
    if (pos[static_cast<std::size_t>(i)] < 0) {
      pos[static_cast<std::size_t>(i)] = -2 - static_cast<int>(condensed.size());
      condensed.push_back(i);
    }
  const int nr = static_cast<int>(retained.size());
  const int nc = static_cast<int>(condensed.size());

  CondensationResult result;
  result.retained = retained;
  result.T = Matrix::Zero(n, nr);
  for (int k = 0; k < nr; ++k) result.T(retained[static_cast<std::size_t>(k)], k) = 1.0;
  if (nc == 0) return result;

  std::vector<Triplet> tcc;
  Matrix Kcr = Matrix::Zero(nc, nr);
  for (int c = 0; c < K.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(K, c); it; ++it) {
      const int pr = pos[static_cast<std::size_t>(it.row())];
      const int pc = pos[static_cast<std::size_t>(it.col())];
      if (pr <= -2 && pc <= -2) tcc.emplace_back(-2 - pr, -2 - pc, it.value());
      if (pr <= -2 && pc >= 0) Kcr(-2 - pr, pc) += it.value();
    }
  SparseMatrix Kcc(nc, nc);
  Kcc.setFromTriplets(tcc.begin(), tcc.end());
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(Kcc);
  const int bad = firstBadPivot(ldlt, nc);
  if (bad >= 0) {
    const int full = condensed[static_cast<std::size_t>(bad)];
    const std::string name = full < static_cast<int>(dof_names.size()) ? dof_names[static_cast<std::size_t>(full)]
                                                                       : fmt::format("DOF {}", full);
    throw NumericalError(fmt::format(
        "structure '{}': the stiffness of the condensed (massless) DOFs is not positive definite near {}: a "
        "mechanism (a DOF without stiffness, e.g. an unrestrained rotation) or a missing support; fix that DOF, "
        "add stiffness, or retain it",
        structure, name));
  }
  const Matrix X = ldlt.solve(Kcr);
  for (int k = 0; k < nc; ++k) result.T.row(condensed[static_cast<std::size_t>(k)]) = -X.row(k);
  return result;
}

}  // namespace abut::model
