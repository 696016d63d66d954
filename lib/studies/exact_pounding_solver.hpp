#pragma once
// Event-driven exact response of a linear multi-DOF system with unilateral
// linear gap springs: the reference solution for pounding oscillators.
//
//     M u'' + C u' + K u = -M iota a_g(t) - sum_j b_j k_j max(0, b_j^T u - g_j)
//
// With the set S of closed springs fixed the system is linear with constant
// coefficients, and for a ground motion a_g(t) = Im(c e^{s t}) (the paper's
// u_g = u0 e^{-2t} sin(4 pi t) has s = -2 + 4 pi i, c = u0 s^2) the state
// x = (u, u') is known in closed form:
//
//     x(t) = e^{A_S (t - t0)} (x(t0) - x_p(t0)) + x_p(t),
//     x_p(t) = Im(X e^{s t}) + x_c,  X = (s I - A_S)^{-1} b_g,  A_S x_c = -b_c.
//
// Events (a spring closing or opening: b_j^T u - g_j = 0) are located by sampling
// each phase at a fraction of its shortest period and polishing the sign change
// with TOMS 748 to round-off; peaks of |u_i| and of the spring forces are
// polished the same way on the derivative. A grazing contact shorter than the
// sampling step could be missed: the sampling step is an Options knob.
#include <complex>
#include <vector>

#include "lib/core/types.hpp"

namespace abut::inline studies {

struct GapSpring {
  Vector b;          // approach = b^T u (positive closes the gap)
  double gap = 0.0;  // m
  double k = 0.0;    // kN/m
};

struct ExactPoundingOptions {
  double duration = 5.0;            // s
  double samples_per_period = 64;   // sampling of each phase per shortest period (>= 8)
  double time_tolerance = 1e-13;    // s, event and peak polishing
};

struct ExactPoundingResult {
  struct Event {
    double t;
    int spring;
    bool closing;
  };
  std::vector<Event> events;
  Vector peak_abs_u;          // max_t |u_i(t)|
  Vector peak_abs_u_time;
  std::vector<double> peak_force;  // per spring, max over t of k max(0, d)
  std::vector<double> peak_force_time;
  std::vector<int> impacts;        // contact episodes per spring
  std::vector<double> contact_time;  // total closed time per spring, s
};

class ExactPoundingSolver final {
 public:
  // ground motion a_g(t) = Im(c e^{s t}); iota: influence vector.
  ExactPoundingSolver(Matrix M, Matrix C, Matrix K, Vector iota, std::vector<GapSpring> springs,
                      std::complex<double> s, std::complex<double> c);

  // The paper's ground displacement u0 exp(-decay t) sin(omega t).
  static ExactPoundingSolver decayingSine(Matrix M, Matrix C, Matrix K, Vector iota, std::vector<GapSpring> springs,
                                          double u0 = 0.01, double decay = 2.0, double omega = 4.0 * 3.14159265358979323846);

  ExactPoundingResult Solve(const ExactPoundingOptions& options) const;

  // State (u, u') at the times requested (sorted ascending), from rest at t = 0.
  std::vector<Vector> statesAt(const std::vector<double>& times, const ExactPoundingOptions& options) const;

 private:
  struct Phase;
  template <class Visitor>
  void Integrate(const ExactPoundingOptions& options, Visitor&& visit) const;

  Matrix M_, C_, K_;
  Vector iota_;
  std::vector<GapSpring> springs_;
  std::complex<double> s_, c_;
};

}  // namespace abut::studies
