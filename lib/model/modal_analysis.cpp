#include "lib/model/modal_analysis.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "lib/core/errors.hpp"

namespace abut::inline model {

ModalResult ModalAnalysis(const Matrix& K, const Matrix& M, const Matrix& influence) {
  const Eigen::Index n = K.rows();
  if (K.cols() != n || M.rows() != n || M.cols() != n)
    throw InputError("<api>", "ModalAnalysis", fmt::format("K {}x{}, M {}x{}", K.rows(), K.cols(), M.rows(), M.cols()),
                     "square K and M of one size");
  if (influence.size() > 0 && influence.rows() != n)
    throw InputError("<api>", "ModalAnalysis.influence", fmt::format("{} rows", influence.rows()), fmt::format("{} rows", n));
  if (n == 0) throw InputError("<api>", "ModalAnalysis", "0 DOFs", "a model with DOFs");
  if (Eigen::LLT<Matrix>(M).info() != Eigen::Success)
    throw NumericalError(
        "modal analysis: the mass matrix is not positive definite (a retained DOF without mass); condense the "
        "massless DOFs (AssemblyOptions::condense_massless) or give them mass");
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) throw NumericalError("modal analysis: the eigenproblem did not converge");
  const Vector lambda = es.eigenvalues();
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(lambda(i) > 0.0))
      throw NumericalError(fmt::format(
          "modal analysis: omega^2 = {:.6g} <= 0 in mode {}: the stiffness is not positive definite (a mechanism, or "
          "K + G past buckling; see criticalLoadFactor)",
          lambda(i), i + 1));
  ModalResult r;
  r.omega = lambda.cwiseSqrt();
  r.periods = (2.0 * std::numbers::pi) * r.omega.cwiseInverse();
  r.frequencies = r.omega / (2.0 * std::numbers::pi);
  r.shapes = es.eigenvectors();
  for (Eigen::Index i = 0; i < n; ++i) {
    auto phi = r.shapes.col(i);
    phi /= std::sqrt(phi.dot(M * phi));
    Eigen::Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi(imax) < 0) phi = -phi;
  }
  const Eigen::Index k = influence.size() > 0 ? influence.cols() : 0;
  r.participation = k > 0 ? Matrix(r.shapes.transpose() * M * influence) : Matrix(n, 0);
  r.effective_mass = r.participation.cwiseProduct(r.participation);
  r.total_mass = k > 0 ? Vector((influence.transpose() * M * influence).diagonal()) : Vector(0);
  return r;
}

namespace {
// The influence vectors (ux, uy, uz, rz) on the DOFs `rows`.
Matrix influenceMatrix(const ReducedModel& model, DofRange rows) {
  Matrix iota(rows.count, 4);
  iota.col(0) = model.influenceVector(Dof::kUx, rows);
  iota.col(1) = model.influenceVector(Dof::kUy, rows);
  iota.col(2) = model.influenceVector(Dof::kUz, rows);
  iota.col(3) = model.influenceVector(Dof::kRz, rows);
  return iota;
}
Matrix influenceMatrix(const ReducedModel& model) { return influenceMatrix(model, DofRange{0, model.size()}); }
}  // namespace

ModalResult ModalAnalysis(const ReducedModel& model, StructureId structure, const ModalOptions& options) {
  // The structure's blocks only (O(its DOFs^2 + its nonzeros), whatever the model's size).
  const DofRange r = model.range(structure);
  Matrix K = model.block(model.K, structure);
  if (options.include_geometric && model.includes_geometric) K += model.block(model.G, structure);
  return ModalAnalysis(K, model.block(model.M, structure), influenceMatrix(model, r));
}

ModalResult ModalAnalysis(const ReducedModel& model, const ModalOptions& options) {
  const SparseMatrix K = options.include_geometric ? model.effectiveStiffness() : model.K;
  return ModalAnalysis(Matrix(K), Matrix(model.M), influenceMatrix(model));
}

}  // namespace abut::model
