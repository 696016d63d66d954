#include "lib/studies/fragility_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "lib/core/errors.hpp"

namespace abut::inline studies {

namespace {

constexpr double kLogSqrt2Pi = 0.91893853320467274178;  // ln sqrt(2 pi)

// ln Phi(eta), accurate in the far lower tail (Phi underflows below eta = -37).
double logPhi(double eta) {
  if (eta > -30.0) return std::log(0.5 * std::erfc(-eta / std::numbers::sqrt2));
  // Mills' ratio asymptotics: Phi(eta) ~ phi(eta) / -eta (1 - 1/eta^2 + 3/eta^4).
  const double r = 1.0 / (eta * eta);
  return -0.5 * eta * eta - kLogSqrt2Pi - std::log(-eta) + std::log1p(-r + 3.0 * r * r);
}

// lambda(eta) = phi(eta) / Phi(eta) (the inverse Mills ratio), the same tail care.
double millsRatio(double eta) {
  if (eta > -30.0) return std::exp(-0.5 * eta * eta - kLogSqrt2Pi) / (0.5 * std::erfc(-eta / std::numbers::sqrt2));
  const double r = 1.0 / (eta * eta);
  return -eta / (1.0 - r + 3.0 * r * r);
}

// One observation's contribution to ln L and its first and second derivatives in eta.
struct Term {
  double value = 0.0, d1 = 0.0, d2 = 0.0;
};

// ln Phi(eta) and its derivatives: lambda, -lambda (eta + lambda).
Term logPhiTerm(double eta) {
  const double l = millsRatio(eta);
  return {logPhi(eta), l, -l * (eta + l)};
}

// The log-likelihood in the probit parameters (a, b), eta = b y - a, with its gradient
// and Hessian; `add(y, weight, term, kind)` accumulates one observation.
struct Likelihood {
  double value = 0.0;
  double ga = 0.0, gb = 0.0;             // gradient
  double haa = 0.0, hab = 0.0, hbb = 0.0;  // Hessian

  // An observation whose ln L depends on eta only (through t) at y = ln x, weight w.
  void Add(double y, double w, const Term& t) {
    value += w * t.value;
    ga -= w * t.d1;  // d eta / d a = -1
    gb += w * t.d1 * y;
    haa += w * t.d2;
    hab -= w * t.d2 * y;
    hbb += w * t.d2 * y * y;
  }
  // The + ln b of an uncensored density, w times.
  void AddLogB(double b, double w) {
    value += w * std::log(b);
    gb += w / b;
    hbb -= w / (b * b);
  }
};

template <class Evaluate>
LognormalFragility MaximiseProbit(double a, double b, double confidence, const std::string& field, Evaluate evaluate) {
  Likelihood at = evaluate(a, b);
  int iterations = 0;
  for (; iterations < 200; ++iterations) {
    // Newton direction on the concave ln L: solve (-H) s = g.
    const double det = at.haa * at.hbb - at.hab * at.hab;
    double sa = 0.0, sb = 0.0;
    if (at.haa < 0.0 && det > 0.0) {
      sa = (-at.hbb * at.ga + at.hab * at.gb) / det;
      sb = (at.hab * at.ga - at.haa * at.gb) / det;
    } else {  // not strictly concave here (round-off at a flat start): a gradient step
      sa = at.ga, sb = at.gb;
    }
    double step = 1.0;
    Likelihood next;
    for (int halving = 0;; ++halving) {
      if (halving == 60)
        throw InputError("<api>", field, "(the likelihood has no maximum)",
                         "data whose likelihood has a maximum (add intensities where some runs exceed and some do not)");
      const double nb = b + step * sb;
      if (nb > 0.0) {
        next = evaluate(a + step * sa, nb);
        if (std::isfinite(next.value) && next.value >= at.value - 1e-12 * std::abs(at.value)) break;
      }
      step *= 0.5;
    }
    const double change = std::abs(step * sa) + std::abs(step * sb) * (1.0 + std::abs(a / b));
    a += step * sa, b += step * sb;
    at = next;
    if (change < 1e-12 * (1.0 + std::abs(a)) + 1e-12 * b) break;
    if (b > 1e8)  // beta -> 0: the data separate (checked beforehand; a guard against a hang)
      throw InputError("<api>", field, "(dispersion -> 0)", "data that do not separate at one intensity");
  }
  const double det = at.haa * at.hbb - at.hab * at.hab;
  if (!(at.haa < 0.0 && det > 0.0))
    throw InputError("<api>", field, "(singular information matrix)", "data that determine a median and a dispersion");
  // Covariance = (-H)^-1.
  const double caa = -at.hbb / det, cab = at.hab / det, cbb = -at.haa / det;
  // ln theta = a / b: gradient (1/b, -a/b^2); ln beta = -ln b: gradient (0, -1/b).
  const double g1 = 1.0 / b, g2 = -a / (b * b);
  const double var_log_median = g1 * g1 * caa + 2.0 * g1 * g2 * cab + g2 * g2 * cbb;
  const double var_log_beta = cbb / (b * b);
  const double z = boost::math::quantile(boost::math::normal(), 0.5 * (1.0 + confidence));
  LognormalFragility f;
  f.median = std::exp(a / b);
  f.beta = 1.0 / b;
  f.median_low = f.median * std::exp(-z * std::sqrt(var_log_median));
  f.median_high = f.median * std::exp(z * std::sqrt(var_log_median));
  f.beta_low = f.beta * std::exp(-z * std::sqrt(var_log_beta));
  f.beta_high = f.beta * std::exp(z * std::sqrt(var_log_beta));
  f.confidence = confidence;
  f.interval_method = "wald";
  f.log_likelihood = at.value;
  f.iterations = iterations + 1;
  return f;
}

void CheckConfidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("<api>", "confidence", fmt::format("{}", confidence), "a confidence level in (0, 1)");
}

// A start for Newton: ln theta and beta from the mean and spread of the intensities.
std::pair<double, double> StartFrom(double mean_log, double spread) {
  const double beta = std::max(spread, 0.1);
  return {mean_log / beta, 1.0 / beta};
}

}  // namespace

double LognormalFragility::probability(double intensity) const {
  if (!(intensity > 0.0)) return 0.0;
  return 0.5 * std::erfc(-(std::log(intensity / median) / beta) / std::numbers::sqrt2);
}

LognormalFragility fitStripes(const std::vector<FragilityStripe>& stripes_in, double confidence) {
  CheckConfidence(confidence);
  if (stripes_in.empty()) throw InputError("<api>", "stripes", "(none)", "at least one intensity with runs");
  std::vector<FragilityStripe> stripes = stripes_in;
  std::sort(stripes.begin(), stripes.end(), [](const auto& l, const auto& r) { return l.intensity < r.intensity; });
  long long runs = 0, exceeded = 0;
  for (const auto& s : stripes) {
    if (!(s.intensity > 0.0) || !std::isfinite(s.intensity))
      throw InputError("<api>", "stripes/intensity", fmt::format("{}", s.intensity), "an intensity > 0");
    if (s.runs < 1 || s.exceeded < 0 || s.exceeded > s.runs)
      throw InputError("<api>", "stripes", fmt::format("{} of {} runs at {}", s.exceeded, s.runs, s.intensity),
                       "1 or more runs, 0 <= exceeded <= runs");
    runs += s.runs, exceeded += s.exceeded;
  }
  if (exceeded == 0)
    throw InputError("<api>", "stripes", fmt::format("no exceedance in {} runs", runs),
                     "a limit reached by some runs (it is never reached: raise the intensities or lower the limit)");
  if (exceeded == runs)
    throw InputError("<api>", "stripes", fmt::format("every one of {} runs exceeds", runs),
                     "some runs below the limit (lower the intensities or raise the limit)");
  // Separation: the fractions step from 0 to 1 at one intensity (at most one mixed stripe
  // between all-zero and all-one stripes): ln L grows as beta -> 0, no maximum.
  std::size_t first_nonzero = 0, last_nonfull = 0;
  while (stripes[first_nonzero].exceeded == 0) ++first_nonzero;
  for (std::size_t j = 0; j < stripes.size(); ++j)
    if (stripes[j].exceeded < stripes[j].runs) last_nonfull = j;
  const bool separated = last_nonfull < first_nonzero ||
                         (last_nonfull == first_nonzero) ||
                         stripes[first_nonzero].intensity == stripes[last_nonfull].intensity;
  if (separated)
    throw InputError("<api>", "stripes",
                     fmt::format("no exceedance below IM = {} and exceedance by every run above it",
                                 stripes[std::min(first_nonzero, last_nonfull)].intensity),
                     "stripes where the fraction exceeding lies between 0 and 1 at two or more intensities, or "
                     "overlaps (a dispersion cannot be estimated otherwise)");
  double mean_log = 0.0, spread = 0.0;
  for (const auto& s : stripes) mean_log += std::log(s.intensity) / static_cast<double>(stripes.size());
  for (const auto& s : stripes) spread = std::max(spread, std::abs(std::log(s.intensity) - mean_log));
  const auto [a0, b0] = StartFrom(mean_log, 0.5 * spread);
  return MaximiseProbit(a0, b0, confidence, "stripes", [&](double a, double b) {
    Likelihood l;
    for (const auto& s : stripes) {
      const double y = std::log(s.intensity), eta = b * y - a;
      if (s.exceeded > 0) l.Add(y, s.exceeded, logPhiTerm(eta));
      if (s.runs > s.exceeded) {
        const Term t = logPhiTerm(-eta);  // ln Phi(-eta): derivatives in eta change sign once
        l.Add(y, s.runs - s.exceeded, {t.value, -t.d1, t.d2});
      }
    }
    return l;
  });
}

LognormalFragility fitLimitIntensities(const std::vector<LimitIntensity>& records, double confidence) {
  CheckConfidence(confidence);
  std::vector<double> reached;
  for (const auto& r : records) {
    if (!(r.intensity > 0.0) || !std::isfinite(r.intensity))
      throw InputError("<api>", "limit intensities", fmt::format("{}", r.intensity), "an intensity > 0");
    if (r.reached) reached.push_back(std::log(r.intensity));
  }
  if (reached.empty())
    throw InputError("<api>", "limit intensities", fmt::format("no record of {} reaches the limit", records.size()),
                     "a limit reached by some records (raise the intensities or lower the limit)");
  const auto [lo, hi] = std::minmax_element(reached.begin(), reached.end());
  if (*lo == *hi)
    throw InputError("<api>", "limit intensities",
                     fmt::format("{} record(s) reaching the limit, all at IM = {}", reached.size(), std::exp(*lo)),
                     "two or more records reaching the limit at different intensities (to estimate a dispersion)");
  const auto n = static_cast<double>(reached.size());
  double mean = 0.0, ss = 0.0;
  for (const double y : reached) mean += y / n;
  for (const double y : reached) ss += (y - mean) * (y - mean);
  if (reached.size() == records.size()) {  // uncensored: the closed form and exact intervals
    LognormalFragility f;
    f.median = std::exp(mean);
    f.beta = std::sqrt(ss / n);
    const double s = std::sqrt(ss / (n - 1.0));  // the unbiased standard deviation
    const double alpha = 1.0 - confidence;
    const double t = boost::math::quantile(boost::math::students_t(n - 1.0), 1.0 - 0.5 * alpha);
    f.median_low = std::exp(mean - t * s / std::sqrt(n));
    f.median_high = std::exp(mean + t * s / std::sqrt(n));
    const boost::math::chi_squared chi2(n - 1.0);
    f.beta_low = std::sqrt(ss / boost::math::quantile(chi2, 1.0 - 0.5 * alpha));
    f.beta_high = std::sqrt(ss / boost::math::quantile(chi2, 0.5 * alpha));
    f.confidence = confidence;
    f.interval_method = "exact";
    f.log_likelihood = -n * (kLogSqrt2Pi + std::log(f.beta) + 0.5);
    return f;
  }
  const auto [a0, b0] = StartFrom(mean, std::sqrt(ss / n));
  return MaximiseProbit(a0, b0, confidence, "limit intensities", [&](double a, double b) {
    Likelihood l;
    for (const auto& r : records) {
      const double y = std::log(r.intensity), eta = b * y - a;
      if (r.reached) {
        l.Add(y, 1.0, {-0.5 * eta * eta - kLogSqrt2Pi, -eta, -1.0});
        l.AddLogB(b, 1.0);
      } else {
        const Term t = logPhiTerm(-eta);
        l.Add(y, 1.0, {t.value, -t.d1, t.d2});
      }
    }
    return l;
  });
}

}  // namespace abut::studies
