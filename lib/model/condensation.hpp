#pragma once
// Static condensation of a symmetric positive definite stiffness.
//
// Partition the DOFs into retained r and condensed c. With no load on c,
// K_cc u_c + K_cr u_r = 0 gives u_c = -K_cc^{-1} K_cr u_r, so
//
//     u = T u_r,   T = P [I; -K_cc^{-1} K_cr],   K_red = T^T K T = K_rr - K_rc K_cc^{-1} K_cr
//
// (P puts the rows back into the original order). K_cc is factored with a
// sparse LDL^T (Eigen SimplicialLDLT, AMD ordering); the solve K_cc^{-1} K_cr is
// dense in r (r is small: 3 per storey for rigid-slab buildings).
// Used by assemble (lib/model/assembly.hpp) to condense massless DOFs, which is exact
// for the dynamics because a massless DOF has a zero mass row.
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>

#include "lib/core/types.hpp"

namespace abut::inline model {

// Index (in the factored matrix) of the first pivot of a sparse LDL^T that is not
// clearly positive (below n eps times the largest pivot before it), -1 if the
// matrix is positive definite. n: the matrix size.
int firstBadPivot(const Eigen::SimplicialLDLT<SparseMatrix>& ldlt, int n);

struct CondensationResult {
  Matrix T;                   // n x r, dense
  std::vector<int> retained;  // the r retained indices, ascending
};

// K: n x n symmetric; retained: indices in [0, n) (any order, no repeats).
// what(i): a name of DOF i for messages (e.g. "node 12 uz").
// Throws NumericalError naming `structure` and the DOF of the first non-positive
// pivot if K_cc is not positive definite (a mechanism among the condensed DOFs).
CondensationResult staticCondensation(const SparseMatrix& K, std::vector<int> retained, const std::string& structure,
                                      const std::vector<std::string>& dof_names = {});

}  // namespace abut::model
