#pragma once
// Lognormal fragility functions fitted by maximum likelihood:
//
//     P(limit exceeded | IM = x) = Phi((ln x - ln theta) / beta)          (1)
//
// theta the median intensity, beta the dispersion (Baker 2015, "Efficient analytical
// fragility function fitting using dynamic structural analysis", Earthquake Spectra 31).
// Two kinds of data:
//  - stripes (multiple-stripe analysis): at intensity x_j, n_j runs of which z_j
//    exceeded the limit; the likelihood is the product of binomials,
//        ln L = sum_j z_j ln Phi(eta_j) + (n_j - z_j) ln Phi(-eta_j);
//  - limit intensities (incremental dynamic analysis): per record the intensity at
//    which it first exceeded the limit, or, for a record that never did, the largest
//    intensity it was run at (right-censored: its limit intensity lies above);
//        ln L = sum_reached [ln phi(eta_i) + ln b] + sum_censored ln Phi(-eta_i).
// Both are maximised in the probit parameters eta = b ln x - a (b = 1 / beta,
// a = ln theta / beta), in which both log-likelihoods are concave (the censored one
// by Olsen 1978), by Newton's method with a backtracking line search: the maximum,
// when it exists, is unique and found from any start. The confidence intervals are
// Wald intervals from the observed information (the inverse of -Hessian at the
// maximum) for ln theta and ln beta by the delta method; for uncensored limit
// intensities the closed forms are used instead: ln theta = mean(ln x), beta the
// (1/n) standard deviation (the MLE), the median's interval from Student's t and
// beta's from the chi-square distribution of n beta^2 / sigma^2 (exact for lognormal data).
//
// When the maximum does not exist (the likelihood grows without bound as beta -> 0 or
// theta -> infinity) the fit throws InputError saying which: no exceedance at all (a
// limit never reached), exceedance everywhere, or data that separate (every stripe
// below some intensity has no exceedance and every stripe above it all: no dispersion
// can be estimated; fewer than two distinct limit intensities for IDA).
#include <string>
#include <vector>

namespace abut::inline studies {

struct FragilityStripe {
  double intensity = 0.0;  // x_j > 0
  int runs = 0;            // n_j >= 1
  int exceeded = 0;        // 0 <= z_j <= n_j
};

struct LimitIntensity {
  double intensity = 0.0;  // > 0: where the limit was first exceeded, or the largest run (censored)
  bool reached = true;     // false: right-censored
};

struct LognormalFragility {
  double median = 0.0;  // theta
  double beta = 0.0;
  double median_low = 0.0, median_high = 0.0;  // confidence interval of theta
  double beta_low = 0.0, beta_high = 0.0;      // confidence interval of beta
  double confidence = 0.95;
  std::string interval_method;  // "wald" or "exact"
  double log_likelihood = 0.0;  // at the maximum (binomial coefficients omitted)
  int iterations = 0;           // Newton iterations (0 for the closed form)

  // P(exceeded | IM = x) by (1).
  [[nodiscard]] double probability(double intensity) const;
};

// InputError (source "<api>", field "stripes" / "limit intensities" / "confidence")
// for invalid data or when the maximum does not exist (above). confidence in (0, 1).
[[nodiscard]] LognormalFragility fitStripes(const std::vector<FragilityStripe>& stripes, double confidence = 0.95);
[[nodiscard]] LognormalFragility fitLimitIntensities(const std::vector<LimitIntensity>& records,
                                                     double confidence = 0.95);

}  // namespace abut::studies
