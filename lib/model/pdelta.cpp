#include "lib/model/pdelta.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <limits>

#include "lib/core/errors.hpp"

namespace abut::inline model {

bool isPositiveDefinite(const Matrix& a) {
  if (a.rows() != a.cols()) return false;
  if (a.rows() == 0) return true;
  Eigen::LLT<Matrix> llt(a);
  return llt.info() == Eigen::Success;
}

double criticalLoadFactor(const Matrix& K, const Matrix& G, const std::string& structure) {
  if (K.rows() != K.cols() || G.rows() != K.rows() || G.cols() != K.cols())
    throw InputError("<api>", "criticalLoadFactor", fmt::format("K {}x{}, G {}x{}", K.rows(), K.cols(), G.rows(), G.cols()),
                     "square matrices of one size");
  if (!isPositiveDefinite(K))
    throw LossOfDefinitenessError(structure, 0.0,
                                  "the elastic stiffness K itself is not positive definite (a mechanism or a "
                                  "missing support), independent of the gravity load");
  if (K.rows() == 0) return std::numeric_limits<double>::infinity();
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(-G, K, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success)
    throw NumericalError(fmt::format("structure '{}': the buckling eigenproblem did not converge", structure));
  const double mu_max = es.eigenvalues().maxCoeff();
  // mu below eps times the scale of (-G) relative to K is round-off of mu = 0.
  const double scale = es.eigenvalues().cwiseAbs().maxCoeff();
  if (!(mu_max > 1e-14 * scale) || mu_max <= 0.0) return std::numeric_limits<double>::infinity();
  return 1.0 / mu_max;
}

void CheckPositiveDefinite(const Matrix& K, const Matrix& G, const std::string& structure) {
  if (isPositiveDefinite(K + G)) return;
  const double lambda = criticalLoadFactor(K, G, structure);
  throw LossOfDefinitenessError(
      structure, lambda,
      fmt::format("the gravity axial forces reach or exceed the buckling load (K + lambda G becomes singular at "
                  "lambda = {:.6g}); reduce the gravity load or stiffen the structure",
                  lambda));
}

}  // namespace abut::model
