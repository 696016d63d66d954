#pragma once
// The effective stiffness of an implicit step and its interface compliance:
//
//     K_hat = a0 M + a1 C + K,    Phi = K_hat^-1 B,    W = B^T Phi          (1)
//
// K_hat is factorized once per distinct coefficient pair (a0, a1) and reused:
// with a constant dt the per-step cost is one back-substitution (DESIGN.md
// section 2). Structures are independent (no matrix couples two of them), so
// K_hat is factorized block by block, one block per structure: the cost grows
// linearly with the number of buildings, and Phi is sparse (a column of B, i.e.
// an interface pair, touches only the two structures it joins). Blocks up to
// Options::dense_block_limit DOFs use a dense Cholesky factor (faster for the
// small condensed buildings), larger ones a sparse LDL^T.
//
// W (interface compliance, symmetric positive semi-definite) is kept sparse:
// W_ij != 0 only when columns i and j touch a common structure.
//
// A K_hat that is not positive definite (it cannot be for a0 > 0 unless K + G is
// badly indefinite) throws LossOfDefinitenessError naming the structure.
#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <list>
#include <memory>
#include <string>
#include <vector>

#include "integrators/transient_integrator.hpp"
#include "lib/core/types.hpp"

namespace abut::inline analysis {

struct DofBlock {
  int offset = 0;
  int size = 0;
  std::string name;  // the structure, for messages
};

class EffectiveStiffness final {
 public:
  struct Options {
    int dense_block_limit = 400;  // DOFs; above it a block is factorized sparse
    int cache_capacity = 8;       // distinct (a0, a1) kept; the least recently used goes first
  };

  // The factor of one K_hat, with Phi and W for the interface columns B.
  struct Factor {
    integrators::EffectiveCoefficients coefficients;
    // Unique in the process (a counter): W changes exactly when the factor does,
    // so the id lets a contact model keep what it derives from W (StepContact).
    long id = 0;
    std::vector<Eigen::LLT<Matrix>> dense;                          // per block (dense ones)
    std::vector<std::unique_ptr<Eigen::SimplicialLDLT<SparseMatrix>>> sparse;  // per block (sparse ones)
    SparseMatrix Phi;  // n x nc
    SparseMatrix W;    // nc x nc
  };

  // M, C, K: the reduced system (C may be empty); blocks: a partition of the DOFs
  // into consecutive ranges with no coupling between them; B: the interface
  // columns (n x nc, may have no columns). The matrices must outlive this object.
  EffectiveStiffness(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                     std::vector<DofBlock> blocks, const SparseMatrix& B, Options options);
  EffectiveStiffness(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                     std::vector<DofBlock> blocks, const SparseMatrix& B)
      : EffectiveStiffness(M, C, K, std::move(blocks), B, Options{}) {}

  // The factor for these coefficients (computed on first use, then cached).
  const Factor& factor(const integrators::EffectiveCoefficients& c);

  // x = K_hat^-1 b with a factor from factor().
  void Solve(const Factor& f, const Vector& b, Vector& x) const;

  int factorizations() const { return factorizations_; }
  // Thread CPU time spent in factorizations (with Phi and W) so far [s].
  double factorizationSeconds() const { return factorization_seconds_; }
  const std::vector<DofBlock>& blocks() const { return blocks_; }
  int size() const { return static_cast<int>(M_.rows()); }
  int interfaceColumns() const { return static_cast<int>(B_.cols()); }

 private:
  std::unique_ptr<Factor> build(const integrators::EffectiveCoefficients& c) const;
  // Block b of K_hat = (a0 M + K) + a1 C as a dense matrix, straight from the
  // sparse columns (the same sums, in the same order, as the sparse expression).
  Matrix denseBlock(const DofBlock& b, const integrators::EffectiveCoefficients& c) const;

  const SparseMatrix& M_;
  const SparseMatrix& C_;
  const SparseMatrix& K_;
  std::vector<DofBlock> blocks_;
  const SparseMatrix& B_;
  Options options_;
  // Fixed for the object's life, so not redone per factorization (event location
  // factorizes for every trial step size).
  SparseMatrix Bt_;            // B^T
  std::vector<int> block_of_;  // DOF -> its block
  bool all_dense_ = true;      // every block at most dense_block_limit DOFs
  std::list<std::unique_ptr<Factor>> cache_;  // most recently used first
  int factorizations_ = 0;
  double factorization_seconds_ = 0.0;
};

}  // namespace abut::analysis
