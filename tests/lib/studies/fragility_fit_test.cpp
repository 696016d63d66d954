#include "lib/studies/fragility_fit.hpp"

#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <random>

#include "lib/core/errors.hpp"

namespace abut {
namespace fragility_fit_test {

double inverseNormal(double p) { return boost::math::quantile(boost::math::normal(), p); }

// Two stripes: the model has two parameters, so the maximum fits both observed
// fractions exactly and theta, beta follow in closed form.
TEST(FragilityFit, TwoStripesFitTheirFractionsExactly) {
  const auto f = fitStripes({{0.4, 20, 5}, {0.8, 20, 15}});
  const double beta = (std::log(0.8) - std::log(0.4)) / (inverseNormal(0.75) - inverseNormal(0.25));
  const double log_median = std::log(0.4) - beta * inverseNormal(0.25);
  EXPECT_NEAR(f.beta, beta, 1e-9 * beta);
  EXPECT_NEAR(std::log(f.median), log_median, 1e-9);
  EXPECT_NEAR(f.probability(0.4), 0.25, 1e-9);
  EXPECT_NEAR(f.probability(0.8), 0.75, 1e-9);
  EXPECT_NEAR(f.probability(f.median), 0.5, 1e-15);
  EXPECT_EQ(f.interval_method, "wald");
  EXPECT_LT(f.median_low, f.median);
  EXPECT_GT(f.median_high, f.median);
  EXPECT_LT(f.beta_low, f.beta);
  EXPECT_GT(f.beta_high, f.beta);
}

// The maximum does not depend on where Newton starts, nor on the order of the stripes.
TEST(FragilityFit, StripeOrderDoesNotMatter) {
  const auto a = fitStripes({{0.2, 10, 0}, {0.4, 10, 2}, {0.8, 10, 7}, {1.6, 10, 10}});
  const auto b = fitStripes({{1.6, 10, 10}, {0.8, 10, 7}, {0.2, 10, 0}, {0.4, 10, 2}});
  EXPECT_NEAR(a.median, b.median, 1e-12 * a.median);
  EXPECT_NEAR(a.beta, b.beta, 1e-12 * a.beta);
  // The gradient vanishes at the maximum: a small change of either parameter lowers ln L.
  const auto logL = [](double median, double beta) {
    double l = 0.0;
    for (const auto& s : std::vector<FragilityStripe>{{0.2, 10, 0}, {0.4, 10, 2}, {0.8, 10, 7}, {1.6, 10, 10}}) {
      const double p = 0.5 * std::erfc(-(std::log(s.intensity / median) / beta) / std::sqrt(2.0));
      l += s.exceeded * std::log(p) + (s.runs - s.exceeded) * std::log1p(-p);
    }
    return l;
  };
  EXPECT_NEAR(logL(a.median, a.beta), a.log_likelihood, 1e-9);
  for (const double h : {1e-4, -1e-4}) {
    EXPECT_LT(logL(a.median * (1 + h), a.beta), a.log_likelihood);
    EXPECT_LT(logL(a.median, a.beta * (1 + h)), a.log_likelihood);
  }
}

// Uncensored limit intensities: the closed-form MLE, with exact intervals.
TEST(FragilityFit, UncensoredLimitIntensitiesUseTheClosedForm) {
  const std::vector<double> x = {0.31, 0.52, 0.44, 0.9, 0.61, 0.38};
  std::vector<LimitIntensity> data;
  double mean = 0.0;
  for (const double v : x) data.push_back({v, true}), mean += std::log(v) / 6.0;
  double ss = 0.0;
  for (const double v : x) ss += (std::log(v) - mean) * (std::log(v) - mean);
  const auto f = fitLimitIntensities(data);
  EXPECT_EQ(f.interval_method, "exact");
  EXPECT_NEAR(f.median, std::exp(mean), 1e-14);
  EXPECT_NEAR(f.beta, std::sqrt(ss / 6.0), 1e-14);
  // t_{0.975, 5} = 2.570582, chi2_{5} quantiles 0.831212 and 12.832502 (tables).
  const double s = std::sqrt(ss / 5.0);
  EXPECT_NEAR(f.median_high, std::exp(mean + 2.570582 * s / std::sqrt(6.0)), 1e-6);
  EXPECT_NEAR(f.beta_low, std::sqrt(ss / 12.832502), 1e-6);
  EXPECT_NEAR(f.beta_high, std::sqrt(ss / 0.831212), 1e-6);

  // A record known only not to have reached the limit up to an intensity far below all
  // the others adds nothing to the likelihood (ln Phi(-eta) = 0 to round-off there):
  // Newton on the censored likelihood must land on the closed form.
  data.push_back({1e-6, false});
  const auto g = fitLimitIntensities(data);
  EXPECT_EQ(g.interval_method, "wald");
  EXPECT_NEAR(g.median, f.median, 1e-9 * f.median);
  EXPECT_NEAR(g.beta, f.beta, 1e-9 * f.beta);
}

// Synthetic multiple-stripe data from a known fragility: the estimates centre on the
// truth and the 95 % intervals cover it in about 95 % of 400 data sets. With 400
// sets the binomial standard deviation of the coverage is 1.1 %, so [0.91, 0.985]
// is about -3.6 to +3.2 of them; an interval of the wrong width misses it by far
// (the same data with z = 1 instead of 1.96 cover 68 %).
TEST(FragilityFit, StripesRecoverAKnownFragilityWithinItsConfidenceInterval) {
  const double median = 0.6, beta = 0.45;
  std::mt19937_64 rng(20261219);
  int median_covered = 0, beta_covered = 0;
  double mean_log_median = 0.0;
  const int sets = 400;
  for (int k = 0; k < sets; ++k) {
    std::vector<FragilityStripe> stripes;
    for (const double im : {0.2, 0.3, 0.45, 0.6, 0.8, 1.1, 1.6}) {
      const double p = 0.5 * std::erfc(-(std::log(im / median) / beta) / std::sqrt(2.0));
      stripes.push_back({im, 30, std::binomial_distribution<int>(30, p)(rng)});
    }
    const auto f = fitStripes(stripes);
    median_covered += f.median_low <= median && median <= f.median_high;
    beta_covered += f.beta_low <= beta && beta <= f.beta_high;
    mean_log_median += std::log(f.median) / sets;
  }
  EXPECT_GE(median_covered, 0.91 * sets);
  EXPECT_LE(median_covered, 0.985 * sets);
  EXPECT_GE(beta_covered, 0.91 * sets);
  EXPECT_LE(beta_covered, 0.985 * sets);
  // The standard error of ln theta-hat is about 0.03 here; of its mean over 400 sets 0.0015.
  EXPECT_NEAR(mean_log_median, std::log(median), 0.006);
}

// IDA limit intensities censored at the largest intensity run (records that never
// reach the limit): the censored fit recovers the truth, the naive mean of the
// reached ones alone would not (it is biased low).
TEST(FragilityFit, CensoredLimitIntensitiesRecoverAKnownFragility) {
  const double median = 0.8, beta = 0.4, largest = 1.0;  // about 30 % censored
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(std::log(median), beta);
  int median_covered = 0, beta_covered = 0;
  double mean_log_median = 0.0, mean_naive = 0.0;
  const int sets = 400;
  for (int k = 0; k < sets; ++k) {
    std::vector<LimitIntensity> records;
    double naive = 0.0;
    int reached = 0;
    for (int r = 0; r < 40; ++r) {
      const double x = std::exp(normal(rng));
      records.push_back({std::min(x, largest), x < largest});
      if (x < largest) naive += std::log(x), ++reached;
    }
    const auto f = fitLimitIntensities(records);
    median_covered += f.median_low <= median && median <= f.median_high;
    beta_covered += f.beta_low <= beta && beta <= f.beta_high;
    mean_log_median += std::log(f.median) / sets;
    mean_naive += naive / reached / sets;
  }
  EXPECT_GE(median_covered, 0.91 * sets);
  EXPECT_LE(median_covered, 0.985 * sets);
  EXPECT_GE(beta_covered, 0.90 * sets);  // the Wald interval of beta is a little short at n = 40
  EXPECT_LE(beta_covered, 0.985 * sets);
  EXPECT_NEAR(mean_log_median, std::log(median), 0.01);
  EXPECT_LT(mean_naive, std::log(median) - 0.1);
}

TEST(FragilityFit, DataWithoutAMaximumAreRefusedSayingWhy) {
  const auto message = [](auto fit) {
    try {
      fit();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message([] { (void)fitStripes({}); }).find("at least one intensity"), std::string::npos);
  EXPECT_NE(message([] { (void)fitStripes({{0.5, 10, 0}, {1.0, 10, 0}}); }).find("never reached"), std::string::npos);
  EXPECT_NE(message([] { (void)fitStripes({{0.5, 10, 10}, {1.0, 10, 10}}); }).find("every one of 20"), std::string::npos);
  // Separated: all below 0.5 none, all above every one; one mixed stripe is no better.
  EXPECT_NE(message([] { (void)fitStripes({{0.25, 10, 0}, {0.5, 10, 0}, {1.0, 10, 10}}); }).find("dispersion"),
            std::string::npos);
  EXPECT_NE(message([] { (void)fitStripes({{0.25, 10, 0}, {0.5, 10, 4}, {1.0, 10, 10}}); }).find("dispersion"),
            std::string::npos);
  EXPECT_NE(message([] { (void)fitStripes({{0.0, 10, 1}, {1.0, 10, 4}}); }).find("intensity > 0"), std::string::npos);
  EXPECT_NE(message([] { (void)fitStripes({{0.5, 10, 11}, {1.0, 10, 4}}); }).find("exceeded <= runs"),
            std::string::npos);
  EXPECT_NE(message([] { (void)fitStripes({{0.5, 10, 1}, {1.0, 10, 4}}, 1.0); }).find("confidence"), std::string::npos);
  EXPECT_NE(message([] { (void)fitLimitIntensities({{0.5, false}, {1.0, false}}); }).find("no record of 2"),
            std::string::npos);
  EXPECT_NE(message([] { (void)fitLimitIntensities({{0.5, true}, {1.0, false}}); }).find("two or more records"),
            std::string::npos);
  EXPECT_NE(message([] { (void)fitLimitIntensities({{-0.5, true}, {1.0, true}}); }).find("intensity > 0"),
            std::string::npos);
  // Two mixed stripes that overlap do have a maximum.
  EXPECT_NO_THROW((void)fitStripes({{0.25, 10, 0}, {0.5, 10, 3}, {1.0, 10, 9}}));
}

}  // namespace fragility_fit_test
}  // namespace abut
