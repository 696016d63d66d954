#include "contact/interface.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::contact {

ContactPair::ContactPair(std::string name, SparseVector b_n, SparseMatrix b_t, double gap,
                         std::unique_ptr<materials::NormalLaw> normal,
                         std::unique_ptr<materials::TangentialLaw> tangential)
    : name_(std::move(name)),
      b_n_(std::move(b_n)),
      b_t_(std::move(b_t)),
      gap_(gap),
      normal_(std::move(normal)),
      tangential_(std::move(tangential)) {}

namespace {

bool allFinite(const double* v, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

Interface::Interface(std::string name, int ndof) : name_(std::move(name)), ndof_(ndof) {
  if (ndof <= 0) throw InputError("<api>", fmt::format("interface {}: ndof", name_), fmt::format("{}", ndof), "> 0");
}

PairId Interface::AddPair(std::string name, const SparseVector& b_n, const SparseMatrix& b_t, double gap,
                          std::unique_ptr<materials::NormalLaw> normal,
                          std::unique_ptr<materials::TangentialLaw> tangential) {
  const auto field = [&](const char* what) { return fmt::format("interface {}: pair {}.{}", name_, name, what); };
  if (name.empty()) throw InputError("<api>", field("name"), "\"\"", "a non-empty pair name");
  if (index_.count(name) > 0) throw InputError("<api>", field("name"), name, "a name not used by another pair");
  if (b_n.size() != ndof_)
    throw InputError("<api>", field("b_n"), fmt::format("size {}", b_n.size()), fmt::format("size {} (ndof)", ndof_));
  if (!allFinite(b_n.valuePtr(), b_n.nonZeros()))
    throw InputError("<api>", field("b_n"), "non-finite entries", "finite entries");
  SparseVector bn = b_n.pruned(0.0, 0.0);  // drops the exact zeros only
  if (bn.nonZeros() == 0) throw InputError("<api>", field("b_n"), "zero", "a nonzero row");
  if (b_t.rows() != ndof_ || b_t.cols() > 2)
    throw InputError("<api>", field("b_t"), fmt::format("{}x{}", b_t.rows(), b_t.cols()),
                     fmt::format("{} x (0, 1 or 2)", ndof_));
  SparseMatrix bt = b_t.pruned(0.0, 0.0);
  bt.makeCompressed();
  if (!allFinite(bt.valuePtr(), bt.nonZeros()))
    throw InputError("<api>", field("b_t"), "non-finite entries", "finite entries");
  if (!std::isfinite(gap)) throw InputError("<api>", field("gap"), fmt::format("{}", gap), "a finite gap [m]");
  if (!normal) throw InputError("<api>", field("normal_law"), "null", "a normal law");
  if (bt.cols() > 0 && !tangential)
    throw InputError("<api>", field("tangential_law"), "null",
                     fmt::format("a tangential law for the {} tangent column(s) of b_t", bt.cols()));
  if (bt.cols() == 0 && tangential)
    throw InputError("<api>", field("tangential_law"), tangential->name(), "none: b_t has no tangent column");
  if (tangential && tangential->numTangents() != bt.cols())
    throw InputError("<api>", field("tangential_law"), fmt::format("{} tangents", tangential->numTangents()),
                     fmt::format("{} tangents (the columns of b_t)", bt.cols()));
  // A pulling normal force has no Coulomb cone (|q_T| <= f p < 0): refused here, not mid-run.
  if (normal->allowsTension() && tangential && tangential->coefficient() > 0.0)
    throw InputError("<api>", field("tangential_law"), fmt::format("{} (f = {})", tangential->name(), tangential->coefficient()),
                     fmt::format("no friction (f = 0) with the normal law '{}' allowing tension", normal->name()));
  const int n_cols = 1 + static_cast<int>(bt.cols());
  nonzeros_ += bn.nonZeros() + bt.nonZeros();
  index_.emplace(name, numPairs());
  pairs_.emplace_back(std::move(name), std::move(bn), std::move(bt), gap, std::move(normal), std::move(tangential));
  columns_.push_back(num_columns_);
  num_columns_ += n_cols;
  return PairId(numPairs() - 1);
}

PairId Interface::AddPair(std::string name, const Vector& b_n, const Matrix& b_t, double gap,
                          std::unique_ptr<materials::NormalLaw> normal,
                          std::unique_ptr<materials::TangentialLaw> tangential) {
  // sparseView() drops the exact zeros only: non-finite entries reach the checks.
  return AddPair(std::move(name), SparseVector(b_n.sparseView()), SparseMatrix(b_t.sparseView()), gap,
                 std::move(normal), std::move(tangential));
}

PairId Interface::AddPair(std::string name, const SparseVector& b_n, double gap,
                          std::unique_ptr<materials::NormalLaw> normal) {
  return AddPair(std::move(name), b_n, SparseMatrix(ndof_, 0), gap, std::move(normal), nullptr);
}

PairId Interface::AddPair(std::string name, const Vector& b_n, double gap, std::unique_ptr<materials::NormalLaw> normal) {
  return AddPair(std::move(name), b_n, Matrix(ndof_, 0), gap, std::move(normal), nullptr);
}

void Interface::ThrowBadId(PairId id) const {
  throw InputError("<api>", fmt::format("interface {}: pair id", name_), fmt::format("{}", id.value),
                   fmt::format("0..{}", numPairs() - 1));
}

PairId Interface::find(const std::string& name) const {
  if (const auto it = index_.find(name); it != index_.end()) return PairId(it->second);
  throw InputError("<api>", fmt::format("interface {}: pair", name_), name, "the name of a pair of the interface");
}

long Interface::rowBytes() const {
  using Index = SparseMatrix::StorageIndex;
  long bytes = 0;
  for (const auto& p : pairs_) {
    bytes += static_cast<long>(p.bN().data().allocatedSize()) * static_cast<long>(sizeof(double) + sizeof(Index));
    bytes += static_cast<long>(p.bT().data().allocatedSize()) * static_cast<long>(sizeof(double) + sizeof(Index));
    bytes += static_cast<long>(p.bT().outerSize() + 1) * static_cast<long>(sizeof(Index));
  }
  return bytes;
}

Matrix Interface::denseB() const { return Matrix(B()); }

SparseMatrix Interface::B() const {
  std::vector<Triplet> t;
  t.reserve(static_cast<std::size_t>(nonzeros_));
  for (int j = 0; j < numPairs(); ++j) {
    const auto& p = pairs_[static_cast<size_t>(j)];
    const int c = columns_[static_cast<size_t>(j)];
    for (SparseVector::InnerIterator it(p.bN()); it; ++it) t.emplace_back(static_cast<int>(it.index()), c, it.value());
    for (int k = 0; k < p.numTangents(); ++k)
      for (SparseMatrix::InnerIterator it(p.bT(), k); it; ++it) t.emplace_back(it.row(), c + 1 + k, it.value());
  }
  SparseMatrix B(ndof_, num_columns_);
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

Vector Interface::kinematics(const Vector& u) const {
  if (u.size() != ndof_)
    throw InputError("<api>", fmt::format("interface {}: u", name_), fmt::format("size {}", u.size()),
                     fmt::format("size {} (ndof)", ndof_));
  Vector z(num_columns_);
  for (int j = 0; j < numPairs(); ++j) {
    const auto& p = pairs_[static_cast<size_t>(j)];
    const int c = columns_[static_cast<size_t>(j)];
    double zn = 0.0;
    for (SparseVector::InnerIterator it(p.bN()); it; ++it) zn += it.value() * u[it.index()];
    z[c] = zn;
    for (int k = 0; k < p.numTangents(); ++k) {
      double zt = 0.0;
      for (SparseMatrix::InnerIterator it(p.bT(), k); it; ++it) zt += it.value() * u[it.row()];
      z[c + 1 + k] = zt;
    }
  }
  return z;
}

Vector Interface::nodalForces(const Vector& r) const {
  if (r.size() != num_columns_)
    throw InputError("<api>", fmt::format("interface {}: r", name_), fmt::format("size {}", r.size()),
                     fmt::format("size {} (numColumns)", num_columns_));
  Vector f = Vector::Zero(ndof_);
  for (int j = 0; j < numPairs(); ++j) {
    const auto& p = pairs_[static_cast<size_t>(j)];
    const int c = columns_[static_cast<size_t>(j)];
    for (SparseVector::InnerIterator it(p.bN()); it; ++it) f[it.index()] -= it.value() * r[c];
    for (int k = 0; k < p.numTangents(); ++k)
      for (SparseMatrix::InnerIterator it(p.bT(), k); it; ++it) f[it.row()] -= it.value() * r[c + 1 + k];
  }
  return f;
}

}  // namespace abut::contact
