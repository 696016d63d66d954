#include "materials/normal_law_piecewise_linear.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

namespace {
std::string pointsText(const std::vector<PiecewiseLinearLaw::Point>& points) {
  std::string s = "[";
  // Cut short: a message about a curve of 100000 points need not hold them all.
  size_t j = 0;
  for (; j < points.size() && s.size() < 200; ++j) s += fmt::format("{}[{}, {}]", j ? ", " : "", points[j].d, points[j].p);
  return s + (j < points.size() ? ", ...]" : "]");
}
}  // namespace

PiecewiseLinearLaw::PiecewiseLinearLaw(std::vector<Point> points, const Options& options, const std::string& source,
                                       const std::string& field_prefix)
    : points_(std::move(points)), options_(options) {
  const std::string field = field_prefix + "points";
  const auto fail = [&](const std::string& expected) {
    throw InputError(source, field, pointsText(points_), expected);
  };
  if (points_.size() < 2) fail("at least 2 points (penetration [m], force [kN])");
  for (const Point& q : points_)
    if (!std::isfinite(q.d) || !std::isfinite(q.p)) fail("finite penetrations and forces");
  if (points_[0].d != 0.0 || points_[0].p != 0.0) fail("a first point exactly (0, 0)");
  bool any_positive = false;
  for (size_t j = 0; j < points_.size(); ++j) {
    if (points_[j].p < 0.0) fail(fmt::format("forces >= 0 (no tension); point {} has {}", j, points_[j].p));
    if (j > 0 && !(points_[j].d > points_[j - 1].d))
      fail(fmt::format("strictly increasing penetrations; point {} has {} after {}", j, points_[j].d, points_[j - 1].d));
    any_positive = any_positive || points_[j].p > 0.0;
  }
  if (!any_positive) fail("at least one point with a positive force");

  const size_t m = points_.size() - 1;
  const double last_slope = (points_[m].p - points_[m - 1].p) / (points_[m].d - points_[m - 1].d);
  if (options_.beyond == Beyond::kExtend && last_slope < 0.0)
    throw InputError(source, field_prefix + "beyond", "extend",
                     fmt::format("'hold' when the last segment softens (slope {} kN/m would give tension)", last_slope));
  if (!std::isfinite(options_.damping) || options_.damping < 0.0)
    throw InputError(source, field_prefix + "damping", fmt::format("{}", options_.damping),
                     "a finite contact damping coefficient c_n >= 0 [kN s/m]");
  if (options_.fracture_memory) {
    if (points_[m].p != 0.0 || options_.beyond != Beyond::kHold)
      throw InputError(source, field_prefix + "fracture_memory", "true",
                       fmt::format("false unless the curve ends at zero force held beyond (last point {}, {})",
                                   points_[m].d, points_[m].p));
    size_t first_zero = m;
    while (first_zero > 0 && points_[first_zero - 1].p == 0.0) --first_zero;
    d_break_ = points_[first_zero].d;
  }

  std::vector<double> d, p;
  for (const Point& q : points_) {
    d.push_back(q.d);
    p.push_back(q.p);
  }
  form_ = PiecewiseLinearForm::fromPoints(d, p, options_.beyond == Beyond::kExtend ? last_slope : 0.0);
}

PiecewiseLinearLaw PiecewiseLinearLaw::crushing(double Fc, double d1, double d2, const Options& options) {
  return PiecewiseLinearLaw({{0.0, 0.0}, {d1, Fc}, {d2, 0.0}}, options);
}

std::unique_ptr<NormalLaw> PiecewiseLinearLaw::clone() const { return std::make_unique<PiecewiseLinearLaw>(*this); }

}  // namespace abut::materials
