#include "materials/elastic_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::materials {

namespace {
void RequirePositive(const std::string& where, const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw InputError("<api>", fmt::format("{}.{}", where, field), fmt::format("{}", value), "a finite value > 0");
}
}  // namespace

void ElasticSection::Validate(const std::string& where) const {
  RequirePositive(where, "E", E);
  RequirePositive(where, "G", G);
  RequirePositive(where, "A", A);
  RequirePositive(where, "Iy", Iy);
  RequirePositive(where, "Iz", Iz);
  RequirePositive(where, "J", J);
}

double rectangleTorsionConstant(double s1, double s2) {
  RequirePositive("rectangleTorsionConstant", "s1", s1);
  RequirePositive("rectangleTorsionConstant", "s2", s2);
  const double a = std::max(s1, s2);
  const double b = std::min(s1, s2);
  const double r = b / a;
  return a * b * b * b * (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0));
}

ElasticSection rectangularSection(double dy, double dz, double E, double G) {
  RequirePositive("rectangularSection", "dy", dy);
  RequirePositive("rectangularSection", "dz", dz);
  ElasticSection s;
  s.E = E;
  s.G = G;
  s.A = dy * dz;
  s.Iz = dz * dy * dy * dy / 12.0;
  s.Iy = dy * dz * dz * dz / 12.0;
  s.J = rectangleTorsionConstant(dy, dz);
  s.Validate("rectangularSection");
  return s;
}

}  // namespace abut::materials
