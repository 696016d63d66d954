#pragma once
// Linear elastic no-tension normal law (the classical penalty spring of
// Anagnostopoulos):
//
//     p(d) = k_c max(d, 0)        k_c > 0 [kN/m], d [m], p [kN]
//
// i.e. (1) of normal_law.hpp with one kink d_0 = 0, k_0 = k_c. Optional viscous
// contact damping c_n [kN s/m] while in contact (see normal_law.hpp).
#include <string>

#include "materials/normal_law.hpp"

namespace abut::materials {

class LinearElasticLaw final : public NormalLaw {
 public:
  struct Options {
    double damping = 0.0;  // c_n [kN s/m], >= 0
  };
  // Throws InputError(source, field_prefix + "kc" | "damping", ...) for kc <= 0 or
  // non-finite, damping < 0 or non-finite.
  LinearElasticLaw(double kc, const Options& options, const std::string& source = "<api>",
                   const std::string& field_prefix = "");
  explicit LinearElasticLaw(double kc) : LinearElasticLaw(kc, Options()) {}

  [[nodiscard]] std::string name() const override { return "linear"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<LinearElasticLaw>(*this); }
  [[nodiscard]] double stiffness() const { return kc_; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  [[nodiscard]] double doDampingCoefficient() const override { return options_.damping; }

  double kc_;
  Options options_;
  PiecewiseLinearForm form_;
};

}  // namespace abut::materials
