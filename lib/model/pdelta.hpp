#pragma once
// P-Delta stability: positive definiteness of K + G and the critical load factor.
//
// G is the geometric stiffness of the gravity axial forces (elements/frame_element.hpp;
// compression makes it negative semi-definite). Scaling the gravity load by lambda
// scales G by lambda; buckling is the smallest lambda > 0 with
//
//     (K + lambda G) x = 0   <=>   (-G) x = mu K x,  mu = 1 / lambda,
//
// i.e. lambda_cr = 1 / mu_max over the generalized symmetric eigenproblem with the
// positive definite K as the "mass" (Eigen GeneralizedSelfAdjointEigenSolver,
// dense: the per-structure sizes here are small). lambda_cr < 1 means the
// gravity load exceeds the buckling load and K + G is indefinite;
// lambda_cr = +inf when no mu is positive (e.g. G = 0 or all tension).
//
// Reference: W. McGuire, R. Gallagher, R. Ziemian, Matrix Structural Analysis,
// 2nd ed., ch. 9 (linearized buckling).
#include <string>

#include "lib/core/types.hpp"

namespace abut::inline model {

// Cholesky (dense LLT) of a symmetric matrix succeeds.
bool isPositiveDefinite(const Matrix& a);

// lambda_cr as above. Throws LossOfDefinitenessError (factor 0, naming
// `structure`) if K itself is not positive definite (a mechanism).
double criticalLoadFactor(const Matrix& K, const Matrix& G, const std::string& structure = "<unnamed>");

// Throws LossOfDefinitenessError naming `structure` and lambda_cr unless K + G is
// positive definite (also when K alone is not: then the factor is reported as 0).
void CheckPositiveDefinite(const Matrix& K, const Matrix& G, const std::string& structure);

}  // namespace abut::model
