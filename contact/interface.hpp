#pragma once
// Interface: a set of contact pairs, each given by its kinematic rows in the
// (reduced) system DOF space, so that the contact layer never sees the Domain.
//
// Pair j (DESIGN.md section 1):
//   approach            z_N,j = b_N,j^T u     (positive = closing)       [m]
//   penetration         d_j   = z_N,j - g_j   (> 0 in contact)           [m]
//   tangential motion   z_T,j = b_T,j^T u     (n_t = 0, 1 or 2 columns)  [m]
//   forces              p_j >= 0 (compressive normal), q_T,j (tangential) [kN]
// Stacked over the pairs in id order, with the COLUMN ORDER
//     B = [b_N,1, b_T,1 (n_t,1 columns), b_N,2, b_T,2, ...]      (ndof x numColumns)
// the kinematics are z = B^T u and the forces r = (p_1, q_T,1, p_2, q_T,2, ...) act
// on the structure as the nodal force vector -B r. (With b_N = n on node a's and
// -n on node b's DOFs this is -p n on a and +p n on b, as in DESIGN.md.) The lib
// layer builds b_N, b_T from node positions and the DOF transformation.
//
// Initial gap g: g >= 0 is the usual clearance. A NEGATIVE gap is accepted and
// means an initial overlap (a pre-compressed pair, e.g. a preloaded bearing or
// backfill): at u = 0 the pair already carries p(-g) > 0. That is meaningful only
// if the caller starts from the corresponding equilibrium (a static contact
// solution including the preload); started from u = 0 at rest, the preload acts
// as a suddenly applied force.
//
// Each pair owns its NormalLaw and, when n_t > 0, its TangentialLaw (clone() them
// from a prototype to share parameters). A pair with n_t = 0 is frictionless in the
// sense of having no tangential unknown at all (1D pounding).
//
// Storage: b_N and b_T are SPARSE (a pair's rows touch the few DOFs of the two
// bodies it joins, e.g. 4 of a city block's thousands), so an interface of P
// pairs holds O(sum of the rows' nonzeros) numbers, B is assembled from them
// directly, and z = B^T u, -B r cost O(nnz(B)). Entries that are exactly zero are
// never stored. The dense AddPair overloads are kept for small models and tests;
// they drop the exact zeros of the given rows.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "lib/core/types.hpp"
#include "materials/normal_law.hpp"
#include "materials/tangential_law.hpp"

namespace abut::contact {

class ContactPair {
 public:
  // b_n: ndof, b_t: ndof x n_t (exact zeros already dropped by Interface::AddPair).
  ContactPair(std::string name, SparseVector b_n, SparseMatrix b_t, double gap,
              std::unique_ptr<materials::NormalLaw> normal, std::unique_ptr<materials::TangentialLaw> tangential);

  [[nodiscard]] const std::string& name() const { return name_; }
  // The normal row b_N (size ndof) and the tangent rows b_T (ndof x n_t), sparse.
  [[nodiscard]] const SparseVector& bN() const { return b_n_; }
  [[nodiscard]] const SparseMatrix& bT() const { return b_t_; }
  [[nodiscard]] int numTangents() const { return static_cast<int>(b_t_.cols()); }
  // Stored entries of b_N and b_T together (the pair's share of nnz(B)).
  [[nodiscard]] int nonZeros() const { return static_cast<int>(b_n_.nonZeros() + b_t_.nonZeros()); }
  [[nodiscard]] double gap() const { return gap_; }
  [[nodiscard]] materials::NormalLaw& normalLaw() { return *normal_; }
  [[nodiscard]] const materials::NormalLaw& normalLaw() const { return *normal_; }
  // Null iff numTangents() == 0.
  [[nodiscard]] materials::TangentialLaw* tangentialLaw() { return tangential_.get(); }
  [[nodiscard]] const materials::TangentialLaw* tangentialLaw() const { return tangential_.get(); }

 private:
  std::string name_;
  SparseVector b_n_;
  SparseMatrix b_t_;
  double gap_;
  std::unique_ptr<materials::NormalLaw> normal_;
  std::unique_ptr<materials::TangentialLaw> tangential_;
};

class Interface {
 public:
  // ndof: size of the DOF space the rows live in (> 0).
  Interface(std::string name, int ndof);

  // Adds a pair; throws InputError (source "<api>", field "interface <name>: pair <pair>.<what>")
  // for: an empty or duplicate name, b_n not of size ndof or zero or non-finite, b_t
  // not ndof x {0,1,2} or non-finite, a non-finite gap, a null normal law, a
  // tangential law missing when n_t > 0 (or given when n_t = 0) or with another
  // number of tangents, or a frictional (f > 0) tangential law with a normal law that
  // allows tension (materials/normal_law.hpp). Cost O(nonzeros of the rows) (O(ndof) for the dense overloads).
  PairId AddPair(std::string name, const SparseVector& b_n, const SparseMatrix& b_t, double gap,
                 std::unique_ptr<materials::NormalLaw> normal, std::unique_ptr<materials::TangentialLaw> tangential);
  PairId AddPair(std::string name, const Vector& b_n, const Matrix& b_t, double gap,
                 std::unique_ptr<materials::NormalLaw> normal, std::unique_ptr<materials::TangentialLaw> tangential);
  // Frictionless pair without tangential rows.
  PairId AddPair(std::string name, const SparseVector& b_n, double gap, std::unique_ptr<materials::NormalLaw> normal);
  PairId AddPair(std::string name, const Vector& b_n, double gap, std::unique_ptr<materials::NormalLaw> normal);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int ndof() const { return ndof_; }
  [[nodiscard]] int numPairs() const { return static_cast<int>(pairs_.size()); }
  [[nodiscard]] int numColumns() const { return num_columns_; }
  // Inline: the contact coupling asks for its pairs at every step (out of line, the
  // calls and checks were 6 % of a two-oscillator step). A bad id throws InputError.
  [[nodiscard]] ContactPair& pair(PairId id) {
    Check(id);
    return pairs_[static_cast<std::size_t>(id.value)];
  }
  [[nodiscard]] const ContactPair& pair(PairId id) const {
    Check(id);
    return pairs_[static_cast<std::size_t>(id.value)];
  }
  // Column of b_N,j in B (its tangents follow): the position of p_j in r.
  [[nodiscard]] int column(PairId id) const {
    Check(id);
    return columns_[static_cast<std::size_t>(id.value)];
  }
  // The pair of a given name (O(1)); throws InputError if none.
  [[nodiscard]] PairId find(const std::string& name) const;

  // Stored entries of all rows (= B().nonZeros()) and the heap bytes the rows
  // occupy (values, indices, column starts): O(nonZeros() + pairs), not O(pairs x ndof).
  [[nodiscard]] long nonZeros() const { return nonzeros_; }
  [[nodiscard]] long rowBytes() const;

  // B (ndof x numColumns), assembled from the sparse rows (O(nnz(B))).
  [[nodiscard]] SparseMatrix B() const;
  // The same, dense (ndof x numColumns): for tests and small models only.
  [[nodiscard]] Matrix denseB() const;
  // z = B^T u; nodal forces -B r; both O(nnz(B) + ndof).
  [[nodiscard]] Vector kinematics(const Vector& u) const;
  [[nodiscard]] Vector nodalForces(const Vector& r) const;

 private:
  void Check(PairId id) const {
    if (id.value < 0 || id.value >= numPairs()) [[unlikely]]
      ThrowBadId(id);
  }
  [[noreturn]] void ThrowBadId(PairId id) const;
  std::string name_;
  int ndof_;
  int num_columns_ = 0;
  long nonzeros_ = 0;
  std::vector<ContactPair> pairs_;
  std::vector<int> columns_;
  std::unordered_map<std::string, int> index_;  // pair name -> id
};

}  // namespace abut::contact
