// summaryJson (lib/io/summary_json.hpp): every documented key, with the values of
// the SceneResult it came from.
#include "lib/io/summary_json.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace abut {
namespace summary_json_test {

TEST(summaryJson, HasTheDocumentedKeysAndValues) {
  SceneResult r;
  r.scene = "s";
  r.integrator = "houbolt";
  r.dt = 0.001;
  r.coupled = true;
  StructureResult a;
  a.name = "A";
  a.Hx = {"HxA", "kN", 902.0, 0.45, 800.0, -902.0};
  a.Rz = {"RzA", "rad", std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0};
  a.periods = Vector::LinSpaced(3, 0.1, 0.3);
  a.centre = Vec3(1, 2, 3);
  a.mass = 305.5;
  r.structures.push_back(a);
  PairResult p;
  p.name = "J-J 1";
  p.N = {"N1", "kN", 1125.0, 2.17, 1125.0, 0.0};
  p.impacts = 7;
  p.contact_time = 0.25;
  r.pairs.push_back(p);
  r.stats.steps = 5000;
  r.stats.lcp_solves = 5001;
  r.stats.lcp_rescues.by_method = {0, 3, 0, 2};  // murty 3, enum 2
  r.stats.lcp_step_splits = 1;
  r.cpu_seconds = 0.5;

  const nlohmann::json j = summaryJson(r);
  for (const char* key : {"scene", "integrator", "dt", "coupled", "units", "structures", "pairs", "statistics",
                          "cpu_seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["dt"], 0.001);
  EXPECT_EQ(j["coupled"], true);
  const auto& A = j["structures"]["A"];
  for (const char* q : {"Hx", "Hy", "Mz", "Ux", "Uy", "Rz"}) {
    EXPECT_TRUE(A[q].contains("peak")) << q;
    EXPECT_TRUE(A[q].contains("time")) << q;
  }
  EXPECT_EQ(A["Hx"]["peak"], 902.0);
  EXPECT_EQ(A["Hx"]["time"], 0.45);
  EXPECT_EQ(A["Hx"]["min"], -902.0);
  EXPECT_TRUE(A["Rz"]["peak"].is_null());  // non-finite -> null, valid JSON
  EXPECT_EQ(A["periods"].size(), 3u);
  EXPECT_EQ(A["periods"][2], 0.3);
  EXPECT_EQ(A["mass"], 305.5);
  const auto& P = j["pairs"]["J-J 1"];
  EXPECT_EQ(P["N"]["peak"], 1125.0);
  EXPECT_EQ(P["N"]["time"], 2.17);
  EXPECT_EQ(P["impacts"], 7);
  EXPECT_EQ(P["contact_time"], 0.25);
  EXPECT_TRUE(P.contains("T"));
  EXPECT_TRUE(P.contains("penetration"));
  EXPECT_EQ(j["statistics"]["steps"], 5000);
  EXPECT_EQ(j["statistics"]["lcp_solves"], 5001);
  const auto& fb = j["statistics"]["lcp_fallback"];
  EXPECT_EQ(fb["rescued"], 5);
  EXPECT_EQ(fb["rescued_by"]["murty"], 3);
  EXPECT_EQ(fb["rescued_by"]["enum"], 2);
  EXPECT_EQ(fb["rescued_by"]["lemke"], 0);
  EXPECT_EQ(fb["step_splits"], 1);
  // Round trip through text.
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

}  // namespace summary_json_test
}  // namespace abut
