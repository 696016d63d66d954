#include "lib/analysis/effective_stiffness.hpp"

#include <atomic>
#include <chrono>

#include <algorithm>

#include "lib/core/errors.hpp"

namespace abut::inline analysis {

namespace {

// W <- (W + W^T) / 2 against round-off (W = B^T K_hat^-1 B is symmetric in exact
// arithmetic). In place when the pattern is symmetric (it is structurally: W_ij
// and W_ji are both stored iff columns i and j touch a common block), so that no
// transposed copy of the largest per-step matrix is made; otherwise by a copy.
void SymmetrizeInPlace(SparseMatrix& W) {
  const auto* outer = W.outerIndexPtr();
  const auto* inner = W.innerIndexPtr();
  double* values = W.valuePtr();
  // Position of entry (row, col) in the compressed storage, -1 if not stored.
  const auto find = [&](int row, int col) -> Eigen::Index {
    const auto* first = inner + outer[col];
    const auto* last = inner + outer[col + 1];
    const auto* it = std::lower_bound(first, last, row);
    return it != last && *it == row ? it - inner : -1;
  };
  bool symmetric = W.rows() == W.cols();
  for (int j = 0; symmetric && j < W.cols(); ++j)
    for (auto k = outer[j]; k < outer[j + 1]; ++k)
      if (find(j, inner[k]) < 0) {
        symmetric = false;
        break;
      }
  if (!symmetric) {
    const SparseMatrix Wt = W.transpose();
    W = 0.5 * (W + Wt);
    return;
  }
  for (int j = 0; j < W.cols(); ++j)
    for (auto k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (i <= j) continue;  // each off-diagonal pair once, from its lower entry
      const Eigen::Index m = find(j, i);
      const double mean = 0.5 * (values[k] + values[m]);
      values[k] = values[m] = mean;
    }
}

}  // namespace

EffectiveStiffness::EffectiveStiffness(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                                       std::vector<DofBlock> blocks, const SparseMatrix& B, Options options)
    : M_(M), C_(C), K_(K), blocks_(std::move(blocks)), B_(B), options_(options) {
  const int n = static_cast<int>(M.rows());
  if (M.cols() != n || K.rows() != n || K.cols() != n || (C.size() != 0 && (C.rows() != n || C.cols() != n)))
    throw InputError("<api>", "EffectiveStiffness matrices", std::to_string(n), "square M, C, K of one size");
  if (B.rows() != n)
    throw InputError("<api>", "EffectiveStiffness B rows", std::to_string(B.rows()), std::to_string(n));
  if (blocks_.empty()) blocks_.push_back({0, n, "model"});
  int next = 0;
  for (const auto& b : blocks_) {
    if (b.offset != next || b.size <= 0)
      throw InputError("<api>", "EffectiveStiffness blocks", b.name, "consecutive non-empty ranges covering all DOFs");
    next += b.size;
  }
  if (next != n) throw InputError("<api>", "EffectiveStiffness blocks", std::to_string(next), std::to_string(n));
  if (options_.cache_capacity < 1) options_.cache_capacity = 1;
  Bt_ = B_.transpose();
  block_of_.resize(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < blocks_.size(); ++k) {
    std::fill_n(block_of_.begin() + blocks_[k].offset, blocks_[k].size, static_cast<int>(k));
    all_dense_ = all_dense_ && blocks_[k].size <= options_.dense_block_limit;
  }
}

Matrix EffectiveStiffness::denseBlock(const DofBlock& b, const integrators::EffectiveCoefficients& c) const {
  Matrix A = Matrix::Zero(b.size, b.size);
  const int first = b.offset, last = b.offset + b.size;
  // Entries outside the block are dropped, as Khat.block() drops them.
  // (1.0 * x is x exactly: K is added unscaled, as in the sparse sum.)
  const auto add = [&](const SparseMatrix& X, double s) {
    for (int j = first; j < last; ++j)
      for (SparseMatrix::InnerIterator it(X, j); it; ++it)
        if (it.row() >= first && it.row() < last) A(it.row() - first, j - first) += s * it.value();
  };
  add(M_, c.a0);
  add(K_, 1.0);
  if (C_.nonZeros() > 0) add(C_, c.a1);
  return A;
}

const EffectiveStiffness::Factor& EffectiveStiffness::factor(const integrators::EffectiveCoefficients& c) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if ((*it)->coefficients == c) {
      if (it != cache_.begin()) cache_.splice(cache_.begin(), cache_, it);
      return *cache_.front();
    }
  // The set-up share of a run (a transient analysis with a fixed dt factorizes a
  // few times, at the start), reported apart from the stepping. steady_clock, not
  // the thread CPU clock: that is a system call (1.3 us on this VM), and a run with
  // event location factorizes for every new sub-step (1131 times in 5000 steps of
  // the paper scene), which made such runs 16 % slower.
  const auto t0 = std::chrono::steady_clock::now();
  cache_.push_front(build(c));
  factorization_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++factorizations_;
  while (static_cast<int>(cache_.size()) > options_.cache_capacity) cache_.pop_back();
  return *cache_.front();
}

std::unique_ptr<EffectiveStiffness::Factor> EffectiveStiffness::build(
    const integrators::EffectiveCoefficients& c) const {
  static std::atomic<long> next_id{1};
  auto f = std::make_unique<Factor>();
  f->coefficients = c;
  f->id = next_id++;
  SparseMatrix Khat;  // only for sparse blocks
  if (!all_dense_) {
    Khat = c.a0 * M_ + K_;
    if (C_.nonZeros() > 0) Khat += c.a1 * C_;
  }
  for (const auto& b : blocks_) {
    if (b.size <= options_.dense_block_limit) {
      f->dense.emplace_back(denseBlock(b, c));
      f->sparse.emplace_back(nullptr);
      if (f->dense.back().info() != Eigen::Success)
        throw LossOfDefinitenessError(b.name, -1.0,
                                      fmt::format("effective stiffness a0 M + a1 C + K + G is not positive definite "
                                                  "(a0 = {:.6g}, a1 = {:.6g})",
                                                  c.a0, c.a1));
    } else {
      f->dense.emplace_back(Matrix(0, 0));  // a valid (empty) factor: a default LLT has no info
      const SparseMatrix block = Khat.block(b.offset, b.offset, b.size, b.size);
      auto ldlt = std::make_unique<Eigen::SimplicialLDLT<SparseMatrix>>(block);
      if (ldlt->info() != Eigen::Success || (ldlt->vectorD().array() <= 0.0).any())
        throw LossOfDefinitenessError(b.name, -1.0,
                                      fmt::format("effective stiffness a0 M + a1 C + K + G is not positive definite "
                                                  "(a0 = {:.6g}, a1 = {:.6g})",
                                                  c.a0, c.a1));
      f->sparse.emplace_back(std::move(ldlt));
    }
  }
  // Phi column by column, only on the blocks the column touches: the column's
  // nonzeros name them (O(nnz(B) + sum of the touched blocks' solves), never a
  // scan of every block for every column).
  // The columns are filled in order, each block's rows ascending: Phi is written
  // in its compressed form directly (no triplets to sort).
  const int n = size(), nc = interfaceColumns();
  std::vector<int> touched;
  f->Phi.resize(n, nc);
  f->Phi.reserve(B_.nonZeros());
  Vector rhs, xb;
  for (int j = 0; j < nc; ++j) {
    f->Phi.startVec(j);
    touched.clear();
    for (SparseMatrix::InnerIterator it(B_, j); it; ++it) touched.push_back(block_of_[static_cast<std::size_t>(it.row())]);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (const int k : touched) {
      const auto& b = blocks_[static_cast<std::size_t>(k)];
      rhs.setZero(b.size);
      for (SparseMatrix::InnerIterator it(B_, j); it; ++it)
        if (block_of_[static_cast<std::size_t>(it.row())] == k) rhs(it.row() - b.offset) = it.value();
      const auto ks = static_cast<std::size_t>(k);
      if (f->sparse[ks])
        xb = f->sparse[ks]->solve(rhs);
      else
        xb = f->dense[ks].solve(rhs);
      for (int i = 0; i < b.size; ++i)
        if (xb(i) != 0.0) f->Phi.insertBack(b.offset + i, j) = xb(i);
    }
  }
  f->Phi.finalize();
  // W = B^T Phi by the plain sparse product (Eigen's pruning product, `.pruned()`
  // on the product, is several times slower), then exact zeros dropped in place.
  f->W = Bt_ * f->Phi;
  f->W.makeCompressed();
  SymmetrizeInPlace(f->W);
  f->W.prune(0.0, 0.0);
  return f;
}

void EffectiveStiffness::Solve(const Factor& f, const Vector& b, Vector& x) const {
  x.resize(b.size());
  for (std::size_t k = 0; k < blocks_.size(); ++k) {
    const auto& blk = blocks_[k];
    auto xb = x.segment(blk.offset, blk.size);
    if (f.sparse[k]) {
      xb = f.sparse[k]->solve(b.segment(blk.offset, blk.size));
    } else if (blk.size == 1) {
      // K_hat = l^2: no triangular solver machinery for a 1x1 block.
      const double l = f.dense[k].matrixLLT()(0, 0);
      xb(0) = b(blk.offset) / (l * l);
    } else {
      // In place, vector triangular solves (no temporaries, no matrix kernels).
      xb = b.segment(blk.offset, blk.size);
      const Matrix& L = f.dense[k].matrixLLT();
      L.triangularView<Eigen::Lower>().solveInPlace(xb);
      L.triangularView<Eigen::Lower>().transpose().solveInPlace(xb);
    }
  }
}

}  // namespace abut::analysis
