// Registry and Parameters: creation by name, options checked and consumed, the
// errors naming source, field and value; ParameterSet as a stored source.
#include "lib/core/registry.hpp"

#include <gtest/gtest.h>

#include <string>

#include "lib/core/errors.hpp"
#include "lib/core/parameter_set.hpp"

namespace abut {
namespace registry_test {

struct Shape {
  virtual ~Shape() = default;
  virtual double area() const = 0;
};
struct Square final : Shape {
  explicit Square(double a) : a(a) {}
  double area() const override { return a * a; }
  double a;
};
struct Disc final : Shape {
  explicit Disc(double r) : r(r) {}
  double area() const override { return 3.0 * r * r; }
  double r;
};

Registry<Shape> shapes() {
  Registry<Shape> r("shape");
  r.Add("square", "a square of side a (1)", [](Parameters& p) {
    const double a = p.number("a", 1.0);
    p.Check(a > 0.0, "a", "a side > 0");
    return std::make_unique<Square>(a);
  });
  r.Add("disc", [](Parameters& p) { return std::make_unique<Disc>(p.number("r")); });
  return r;
}

// The InputError's field and message of f().
template <class F>
std::pair<std::string, std::string> inputError(F&& f) {
  try {
    (void)f();
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"(no error)", ""};
}

TEST(Registry, NamesKeepTheirRegistrationOrder) {
  const auto r = shapes();
  EXPECT_EQ(r.names(), (std::vector<std::string>{"square", "disc"}));
  EXPECT_EQ(r.list(), "square, disc");
  EXPECT_EQ(r.entries()[0].description, "a square of side a (1)");
  EXPECT_TRUE(r.contains("disc"));
  EXPECT_FALSE(r.contains("triangle"));
}

TEST(Registry, CreatesByNameWithDefaultsAndOptions) {
  const auto r = shapes();
  EXPECT_EQ(r.Create("square")->area(), 1.0);
  EXPECT_EQ(r.Create("square", ParameterSet().Set("a", 3.0))->area(), 9.0);
  EXPECT_EQ(r.Create("disc", ParameterSet().Set("r", 2.0))->area(), 12.0);
}

TEST(Registry, ErrorsNameTheSourceFieldAndValue) {
  const auto r = shapes();
  const ParameterSet stored("model.json", "/shape/");
  auto [f1, m1] = inputError([&] { return r.Create("triangle", stored); });
  EXPECT_EQ(f1, "/shape/type");
  EXPECT_NE(m1.find("model.json"), std::string::npos) << m1;
  EXPECT_NE(m1.find("a registered shape: square, disc"), std::string::npos) << m1;
  auto [f2, m2] = inputError([&] { return r.Create("triangle", stored, "/shape/name"); });
  EXPECT_EQ(f2, "/shape/name");
  auto [f3, m3] = inputError([&] { return r.Create("disc", stored); });  // r is required
  EXPECT_EQ(f3, "/shape/r");
  EXPECT_NE(m3.find("required by shape 'disc'"), std::string::npos) << m3;
  auto [f4, m4] = inputError([&] { return r.Create("square", ParameterSet(stored).Set("a", -1.0)); });
  EXPECT_EQ(f4, "/shape/a");
  EXPECT_NE(m4.find("'-1'"), std::string::npos) << m4;
  auto [f5, m5] = inputError([&] { return r.Create("square", ParameterSet(stored).Set("side", 2.0)); });
  EXPECT_EQ(f5, "/shape/side");  // not read by the factory: a typo
  EXPECT_NE(m5.find("no such parameter for shape 'square'"), std::string::npos) << m5;
  auto [f6, m6] = inputError([&] { return r.Create("square", ParameterSet(stored).Set("a", std::string("big"))); });
  EXPECT_EQ(f6, "/shape/a");
  EXPECT_NE(m6.find("a number"), std::string::npos) << m6;
}

TEST(Registry, AStoredSetIsNeverMarkedRead) {
  // Every create reads a copy: the same stored set is checked in full each time.
  const auto r = shapes();
  const ParameterSet stored = ParameterSet().Set("a", 2.0).Set("typo", 1.0);
  EXPECT_THROW((void)r.Create("square", stored), InputError);
  EXPECT_THROW((void)r.Create("square", stored), InputError);
}

TEST(Registry, RefusesEmptyNullAndRepeatedRegistrations) {
  auto r = shapes();
  const auto square = [](Parameters&) { return std::make_unique<Square>(1.0); };
  EXPECT_THROW(r.Add("", square), InputError);
  EXPECT_THROW(r.Add("square", square), InputError);
  EXPECT_THROW(r.Add("cube", Registry<Shape>::Factory()), InputError);
  r.Add("unit", square);
  EXPECT_EQ(r.names().back(), "unit");
}

TEST(Parameters, TypedAccessorsCheckIntegersChoicesAndPairs) {
  ParameterSet p("f", "/x/", "test");
  p.Set("n", 3.0).Set("half", 2.5).Set("huge", 1e12).Set("mode", std::string("fast")).Set("flag", true);
  p.Set("points", std::vector<std::array<double, 2>>{{0.0, 0.0}, {1.0, 2.0}});
  EXPECT_EQ(p.integer("n"), 3);
  EXPECT_THROW((void)p.integer("half"), InputError);
  EXPECT_THROW((void)p.integer("huge"), InputError);
  EXPECT_EQ(p.integer("missing", 7), 7);
  EXPECT_EQ(p.choice("mode", {"slow", "fast"}, "slow"), "fast");
  EXPECT_THROW((void)p.choice("flag", {"slow", "fast"}, "slow"), InputError);
  EXPECT_TRUE(p.boolean("flag", false));
  EXPECT_EQ(p.pairs("points", "pairs")[1][1], 2.0);
  EXPECT_THROW((void)p.pairs("n", "pairs"), InputError);
  EXPECT_NO_THROW(p.RejectUnread());  // every key was read
}

}  // namespace registry_test
}  // namespace abut
