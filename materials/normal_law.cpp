#include "materials/normal_law.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

PiecewiseLinearForm PiecewiseLinearForm::fromPoints(const std::vector<double>& d, const std::vector<double>& p,
                                                    double slope_beyond) {
  ABUT_ASSERT(d.size() == p.size() && d.size() >= 2, "{} penetrations, {} forces", d.size(), p.size());
  PiecewiseLinearForm form;
  double previous = 0.0;  // slope of the segment left of the kink
  for (size_t j = 0; j < d.size(); ++j) {
    const double next = j + 1 < d.size() ? (p[j + 1] - p[j]) / (d[j + 1] - d[j]) : slope_beyond;
    const double change = next - previous;
    // The kink at d_0 = 0 always stays (the contact problem's chain starts there).
    if (j == 0 || change != 0.0) {
      form.kinks.push_back(d[j]);
      form.slope_changes.push_back(change);
    }
    previous = next;
  }
  return form;
}

PiecewiseLinearForm PiecewiseLinearForm::powerLawSecants(double k, double n, double d_max, int segments) {
  ABUT_ASSERT(k > 0.0 && n > 0.0 && d_max > 0.0 && segments >= 1, "k {}, n {}, d_max {}, {} segments", k, n, d_max,
              segments);
  const auto count = static_cast<size_t>(segments);
  std::vector<double> d(count + 1), p(count + 1);
  for (size_t j = 0; j <= count; ++j) {
    d[j] = d_max * static_cast<double>(j) / segments;
    p[j] = j == 0 ? 0.0 : k * std::pow(d[j], n);
  }
  return fromPoints(d, p, (p[count] - p[count - 1]) / (d[count] - d[count - 1]));
}

double PiecewiseLinearForm::force(double d) const {
  double p = 0.0;
  for (size_t i = 0; i < kinks.size() && d > kinks[i]; ++i) p += slope_changes[i] * (d - kinks[i]);
  return p;
}

int PiecewiseLinearForm::segment(double d) const {
  if (d <= 0.0) return -1;
  int r = -1;
  for (size_t i = 0; i < kinks.size() && d > kinks[i]; ++i) r = static_cast<int>(i);
  return r;
}

double PiecewiseLinearForm::slope(int r) const {
  ABUT_ASSERT(r >= 0 && r < numKinks(), "segment {} of a law with {} kinks", r, numKinks());
  double s = 0.0;
  for (int i = 0; i <= r; ++i) s += slope_changes[static_cast<size_t>(i)];
  return s;
}

double PiecewiseLinearForm::minSlope() const {
  double s = 0.0, m = 0.0;
  for (size_t i = 0; i < slope_changes.size(); ++i) {
    s += slope_changes[i];
    m = i == 0 ? s : std::min(m, s);
  }
  return m;
}

double PiecewiseLinearForm::maxAbsSlope() const {
  double s = 0.0, m = 0.0;
  for (double k : slope_changes) {
    s += k;
    m = std::max(m, std::abs(s));
  }
  return m;
}

const PiecewiseLinearForm& NormalLaw::piecewise() const {
  static const PiecewiseLinearForm kBroken{};
  return broken() ? kBroken : doPiecewise();
}

double NormalLaw::force(double d) const {
  if (!std::isfinite(d)) throw InputError("<api>", fmt::format("{}: penetration", name()), fmt::format("{}", d), "a finite number [m]");
  return piecewise().force(d);
}

void NormalLaw::SetTrialPenetration(double d) {
  if (!std::isfinite(d)) throw InputError("<api>", fmt::format("{}: penetration", name()), fmt::format("{}", d), "a finite number [m]");
  DoSetTrialPenetration(d);
}

}  // namespace abut::materials
