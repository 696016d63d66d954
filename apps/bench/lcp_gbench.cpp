// LCP solver timings (Google Benchmark): time per solve of LCP(M, q) for
// n = 2 ... 256 and three kinds of M, every solver, cold and warm-started.
//
//   spd       symmetric positive definite: A A^T / n + 0.1 I, A standard normal
//   nonsym_p  non-symmetric P: A A^T / n + 0.1 I + (S - S^T), S standard normal
//             (positive definite symmetric part, hence P)
//   friction  the contact problem's structure (DESIGN.md section 2): per pair the
//             rows (lambda, s+, s-) with a linear normal law p = k_N lambda, elastic
//             stick q_T = k_T (z_T - s+ + s-), w_plus = f p - q_T, w_minus = f p + q_T,
//             built from a random SPD compliance W of the pairs (normal and tangent);
//             n = 3 x pairs (pairs = round(n/3), at least 1). Not a P-matrix: the
//             columns of s+ and s- are opposite (only the forces are unique).
//
// Each benchmark cycles over 8 problems of the same kind and size (different q,
// so different active sets). "warm" passes the active set of the solution of a
// slightly perturbed q (q + 1e-3 |q| noise), as a time step passes the previous
// step's. Counters: iters (pivots / LU solves / sweeps per solve), solved
// (fraction of solves that ended kSolved).
//
// Run:  build/bin/lcp_gbench --benchmark_min_time=0.05 --benchmark_repetitions=5
//         --benchmark_report_aggregates_only=true   (the "_min" rows are the table's)
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "contact/lcp_solver_registry.hpp"

namespace {

using abut::Matrix;
using abut::Vector;
using namespace abut::contact;

constexpr int kProblems = 8;

struct Problem {
  Matrix M;
  Vector q;
  std::vector<bool> warm;  // active set of the solution for a perturbed q
};

Matrix normalMatrix(int r, int c, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Matrix A(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) A(i, j) = g(rng);
  return A;
}

Vector normalVector(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = g(rng);
  return v;
}

// The friction LCP of `pairs` pairs (one tangent each). Unknowns per pair j:
// (lambda_j, s+_j, s-_j) at rows 3j, 3j+1, 3j+2. With p = K lambda, K = k_N I,
// and A = (I + k_T W_TT)^-1 k_T, c = A z_hat_T (committed slips zero):
//   q_T     = c - A W_TN K lambda - A s+ + A s-
//   w_lambda = lambda - (z_hat_N - g) + W_NN p + W_NT q_T
//   w_plus   = f p - q_T,   w_minus = f p + q_T.
void FrictionProblem(int pairs, std::mt19937& rng, Matrix& M, Vector& q) {
  const int P = pairs;
  const Matrix R = normalMatrix(2 * P, 2 * P, rng);
  const Matrix W = R * R.transpose() / (2.0 * P) + 0.5 * Matrix::Identity(2 * P, 2 * P);  // [N; T] blocks
  const Matrix Wnn = W.topLeftCorner(P, P), Wnt = W.topRightCorner(P, P), Wtn = W.bottomLeftCorner(P, P),
               Wtt = W.bottomRightCorner(P, P);
  const double kN = 2.0, kT = 1.0, f = 0.3;
  const Matrix A = (Matrix::Identity(P, P) + kT * Wtt).partialPivLu().solve(kT * Matrix::Identity(P, P));
  const Vector gap_minus_zN = normalVector(P, rng);  // g - z_hat_N: negative = penetrating
  const Vector zT = normalVector(P, rng);
  const Vector c = A * zT;
  // Blocks in the (lambda, s+, s-) variable order; interleave per pair below.
  const Matrix Kl = kN * Matrix::Identity(P, P);
  const Matrix qT_l = -A * Wtn * Kl;  // d q_T / d lambda
  const Matrix qT_sp = -A, qT_sm = A;
  Matrix B(3 * P, 3 * P);
  B.block(0, 0, P, P) = Matrix::Identity(P, P) + Wnn * Kl + Wnt * qT_l;
  B.block(0, P, P, P) = Wnt * qT_sp;
  B.block(0, 2 * P, P, P) = Wnt * qT_sm;
  B.block(P, 0, P, P) = f * Kl - qT_l;
  B.block(P, P, P, P) = -qT_sp;
  B.block(P, 2 * P, P, P) = -qT_sm;
  B.block(2 * P, 0, P, P) = f * Kl + qT_l;
  B.block(2 * P, P, P, P) = qT_sp;
  B.block(2 * P, 2 * P, P, P) = qT_sm;
  Vector b(3 * P);
  b << gap_minus_zN + Wnt * c, -c, c;
  std::vector<int> order(static_cast<size_t>(3 * P));  // interleaved row -> blocked row
  for (int j = 0; j < P; ++j)
    for (int k = 0; k < 3; ++k) order[static_cast<size_t>(3 * j + k)] = k * P + j;
  M.resize(3 * P, 3 * P);
  q.resize(3 * P);
  for (int r = 0; r < 3 * P; ++r) {
    q[r] = b[order[static_cast<size_t>(r)]];
    for (int s = 0; s < 3 * P; ++s) M(r, s) = B(order[static_cast<size_t>(r)], order[static_cast<size_t>(s)]);
  }
}

void MakeMatrix(const std::string& kind, int n, std::mt19937& rng, Matrix& M, Vector& q) {
  if (kind == "friction") {
    FrictionProblem(std::max(1, static_cast<int>(std::lround(n / 3.0))), rng, M, q);
    return;
  }
  const Matrix A = normalMatrix(n, n, rng);
  M = A * A.transpose() / n + 0.1 * Matrix::Identity(n, n);
  if (kind == "nonsym_p") {
    const Matrix S = normalMatrix(n, n, rng);
    M += S - S.transpose();
  }
  q = normalVector(n, rng);
}

const std::vector<Problem>& problems(const std::string& kind, int n) {
  static std::map<std::pair<std::string, int>, std::vector<Problem>> cache;
  auto& list = cache[{kind, n}];
  if (!list.empty()) return list;
  std::mt19937 rng(static_cast<unsigned>(1000 * n + kind.size()));
  const LemkeSolver reference;
  for (int k = 0; k < kProblems; ++k) {
    Problem p;
    MakeMatrix(kind, n, rng, p.M, p.q);
    Vector dq = normalVector(static_cast<int>(p.q.size()), rng);
    const Vector perturbed = p.q + 1e-3 * p.q.cwiseAbs().cwiseProduct(dq);
    const LcpResult r = reference.Solve(p.M, perturbed);
    p.warm = r.active;
    list.push_back(std::move(p));
  }
  return list;
}

void SolveBenchmark(benchmark::State& state, const std::string& kind, const std::string& solver_name, bool warm) {
  const int n = static_cast<int>(state.range(0));
  const auto& list = problems(kind, n);
  const auto solver = makeLcpSolver(solver_name);
  const std::vector<bool> none;
  LcpResult result;
  int k = 0;
  double iterations = 0, solved = 0, count = 0;
  for (auto _ : state) {
    const Problem& p = list[static_cast<size_t>(k)];
    solver->Solve(p.M, p.q, warm ? p.warm : none, result);
    benchmark::DoNotOptimize(result.v.data());
    iterations += result.iterations;
    solved += result.solved() ? 1 : 0;
    count += 1;
    k = (k + 1) % kProblems;
  }
  state.counters["n"] = static_cast<double>(list.front().q.size());
  state.counters["iters"] = iterations / count;
  state.counters["solved"] = solved / count;
}

void RegisterAll() {
  const std::vector<int> sizes = {2, 4, 8, 16, 32, 64, 128, 256};
  for (const std::string kind : {"spd", "nonsym_p", "friction"})
    for (const std::string& solver : contact::lcpSolverNames())
      for (bool warm : {false, true}) {
        if (warm && (solver == "lemke" || solver == "enum")) continue;  // they ignore warm starts
        auto* b = benchmark::RegisterBenchmark(
            (kind + "/" + solver + (warm ? "/warm" : "/cold")).c_str(),
            [=](benchmark::State& s) { SolveBenchmark(s, kind, solver, warm); });
        for (int n : sizes)
          if (solver != "enum" || n <= 8) b->Arg(n);
        b->Unit(benchmark::kMicrosecond);
        // Under a shared machine the minimum over repetitions is the best estimate.
        b->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
      }
}

}  // namespace

int main(int argc, char** argv) {
  RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
