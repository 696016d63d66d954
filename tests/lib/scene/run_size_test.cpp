// The run size (lib/scene/run_size.hpp): even history intervals (whole multiples
// of dt up to rounding), the history rows at and above dt, the columns of coupled
// and uncoupled runs, and no values without a history.
#include "lib/scene/run_size.hpp"

#include <gtest/gtest.h>

#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "materials/normal_law_linear_elastic.hpp"

namespace abut {
namespace run_size_test {

TEST(RunSize, evenHistoryInterval) {
  EXPECT_TRUE(evenHistoryInterval(0.0, 0.001));     // every step
  EXPECT_TRUE(evenHistoryInterval(0.0005, 0.001));  // below dt: every step
  EXPECT_TRUE(evenHistoryInterval(0.001, 0.001));
  EXPECT_TRUE(evenHistoryInterval(0.002, 0.0005));  // 4 only approximately in floating point
  EXPECT_TRUE(evenHistoryInterval(0.01, 0.001));
  EXPECT_FALSE(evenHistoryInterval(0.0015, 0.001));
  EXPECT_FALSE(evenHistoryInterval(0.0025, 0.001));
  EXPECT_FALSE(evenHistoryInterval(0.002 * (1 + 1e-6), 0.001));
}

// Two structures with a node each, one interface of two pairs, one ground motion.
Scene twoStructures() {
  Scene s;
  for (const char* name : {"A", "B"}) {
    const StructureId id = s.domain.AddStructure(name);
    s.domain.AddNode(id, Vec3::Zero());
  }
  InterfaceSpec itf;
  itf.name = "AB";
  for (const char* name : {"south", "north"}) {
    PairSpec p;
    p.name = name;
    p.normal_law = std::make_unique<materials::LinearElasticLaw>(1e6);
    itf.pairs.push_back(std::move(p));
  }
  s.interfaces.push_back(std::move(itf));
  GroundExcitation g;
  g.motion = std::make_shared<AnalyticDecayingSine>();
  s.ground.push_back(g);
  s.analysis.transient.duration = 1.0;
  s.output.history_interval = 0.002;
  return s;
}

TEST(RunSize, HistoryRowsPerIntervalOrPerStep) {
  Scene s = twoStructures();
  // 1 s at dt = 0.5 ms, every 2 ms: the initial row and 500 more (1 / 0.002 ~ 500 - eps).
  EXPECT_EQ(historyRows(s, 0.0005), 501.0);
  // Interval at or below dt: one row per step.
  EXPECT_EQ(historyRows(s, 0.002), 501.0);
  EXPECT_EQ(historyRows(s, 0.004), 251.0);
  s.analysis.transient.duration = 0.3;
  s.output.history_interval = 0.0;
  EXPECT_EQ(historyRows(s, 0.0001), 3001.0);  // 0.3 / 0.0001 is 3000 only approximately
  EXPECT_EQ(historyRows(s, 0.0007), 1.0 + 429.0);  // ceil(428.57): the last step is partial
}

TEST(RunSize, HistoryColumnsCountPairsOnlyWhenCoupled) {
  Scene s = twoStructures();
  // t, 1 ground acceleration, 6 per structure, 3 per pair.
  EXPECT_EQ(historyColumns(s), 1.0 + 1.0 + 12.0 + 6.0);
  s.coupled = false;
  EXPECT_EQ(historyColumns(s), 1.0 + 1.0 + 12.0);
  s.ground.push_back(s.ground.front());
  EXPECT_EQ(historyColumns(s), 1.0 + 2.0 + 12.0);
}

TEST(RunSize, HistoryValuesAreRowsTimesColumnsOrNone) {
  Scene s = twoStructures();
  s.output.record_history = true;
  EXPECT_EQ(historyValues(s, 0.0005), 501.0 * 20.0);
  s.output.record_history = false;
  EXPECT_EQ(historyValues(s, 0.0005), 0.0);
}

}  // namespace run_size_test
}  // namespace abut
