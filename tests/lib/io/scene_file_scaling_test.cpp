// Ground motions scaled to a target intensity in scene files ("scale_to",
// docs/scene-format.md): the scaled record hits its target PGA or Sa(T, zeta) to 1e-9,
// summary.json and the run's peak columns report the factor, and bad targets name
// the file and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "lib/ground/ground_motion_tabulated_acceleration.hpp"
#include "lib/ground/record_scaling.hpp"
#include "lib/ground/response_spectrum.hpp"
#include "lib/io/ground_motion_io.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/io/summary_json.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/run_peaks.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace scene_file_scaling_test {

namespace fs = std::filesystem;
using nlohmann::json;
using abut::testing::TempFolder;

const std::string kElCentro = std::string(ABUT_SHARED_DIR) + "/ground-motions/elCentro.AT2";

// One oscillator (T = 2 pi sqrt(100 / 40000) = 0.314 s) under `motion`.
json oscillatorDocument(const json& motion) {
  return json{{"format", "abut-scene-1"},
              {"units", {{"force", "kN"}, {"length", "m"}, {"time", "s"}, {"mass", "t"}}},
              {"structures",
               {{{"name", "A"},
                 {"nodes",
                  {{{"id", "base"}, {"xyz", {0, 0, 0}}, {"ndof", 3}, {"fix", "all"}},
                   {{"id", "roof"}, {"xyz", {0, 0, 0}}, {"ndof", 3}, {"fix", {"uy", "rz"}}, {"mass", {100, 0, 0}}}}},
                 {"springs", {{{"id", "storey"}, {"nodes", {"base", "roof"}}, {"k", {40000, 0, 0}}}}}}}},
              {"pdelta", false},
              {"damping", {{"type", "none"}}},
              {"ground_motions", {motion}},
              {"analysis", {{"integrator", "newmark"}, {"dt", 0.005}, {"duration", 1.0}}},
              {"output", {{"history", false}}}};
}

Scene read(const json& document, const TempFolder& dir) {
  const fs::path file = dir.path() / "scaled-scene.json";
  std::ofstream(file) << document.dump(2);
  return ReadSceneFile(file.string());
}

void ExpectBadInput(const json& motion, const std::string& field, const std::string& value) {
  TempFolder dir("abut-scene-scaling-test");
  try {
    (void)read(oscillatorDocument(motion), dir);
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scaled-scene.json"), std::string::npos) << what;
    EXPECT_EQ(e.field(), field) << what;
    EXPECT_NE(e.value().find(value), std::string::npos) << "value '" << e.value() << "' in: " << what;
  }
}

const TabulatedAcceleration& recordOf(const Scene& s) {
  return dynamic_cast<const TabulatedAcceleration&>(*s.ground.at(0).motion);
}

TEST(SceneFileScaling, RecordScaledToATargetPga) {
  TempFolder dir("abut-scene-scaling-test");
  const Scene s = read(oscillatorDocument({{"type", "at2"}, {"file", kElCentro}, {"scale_to", {{"pga", 3.0}}},
                                          {"direction", "x"}}),
                       dir);
  ASSERT_NE(s.ground[0].scaling, nullptr);
  const RecordScaling& k = *s.ground[0].scaling;
  EXPECT_NEAR(peakGroundAcceleration(recordOf(s)), 3.0, 1e-9 * 3.0);
  EXPECT_NEAR(k.achieved, 3.0, 1e-9 * 3.0);
  const auto unscaled = ReadAt2(kElCentro);
  EXPECT_NEAR(k.unscaled, peakGroundAcceleration(*unscaled), 1e-15);
  EXPECT_NEAR(k.factor, 3.0 / peakGroundAcceleration(*unscaled), 1e-15);
  for (double t : {0.5, 2.02, 7.3}) EXPECT_NEAR(recordOf(s).acceleration(t), k.factor * unscaled->acceleration(t), 1e-14);
  EXPECT_EQ(s.ground[0].file, fs::path(kElCentro).lexically_normal().string());
}

TEST(SceneFileScaling, RecordScaledToATargetSpectralAcceleration) {
  TempFolder dir("abut-scene-scaling-test");
  for (double period : {0.1, 0.314, 1.5}) {
    for (double damping : {0.0, 0.05}) {
      const Scene s = read(oscillatorDocument({{"type", "at2"},
                                               {"file", kElCentro},
                                               {"scale_to", {{"sa", 4.0}, {"period", period}, {"damping", damping}}},
                                               {"direction", "x"}}),
                           dir);
      EXPECT_NEAR(spectralAcceleration(recordOf(s), period, damping), 4.0, 1e-9 * 4.0) << period << " " << damping;
      EXPECT_EQ(s.ground[0].scaling->target.measure, IntensityTarget::Measure::kSa);
      EXPECT_EQ(s.ground[0].scaling->target.damping, damping);
    }
  }
  // The damping defaults to 5 %.
  const Scene s = read(oscillatorDocument({{"type", "table"},
                                           {"dt", 0.01},
                                           {"values", {0.0, 1.0, -2.0, 0.5, 0.0}},
                                           {"scale_to", {{"sa", 2.0}, {"period", 0.2}}},
                                           {"direction", "x"}}),
                       dir);
  EXPECT_EQ(s.ground[0].scaling->target.damping, 0.05);
  EXPECT_NEAR(spectralAcceleration(recordOf(s), 0.2, 0.05), 2.0, 1e-9 * 2.0);
}

TEST(SceneFileScaling, SummaryAndPeakColumnsReportTheScaling) {
  TempFolder dir("abut-scene-scaling-test");
  const Scene s = read(oscillatorDocument({{"type", "at2"},
                                           {"file", kElCentro},
                                           {"scale_to", {{"sa", 5.0}, {"period", 0.314}}},
                                           {"direction", "x"}}),
                       dir);
  const SceneResult r = PreparedScene(s).Run();
  const json g = summaryJson(r)["ground_motions"];
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0]["file"], s.ground[0].file);
  EXPECT_EQ(g[0]["name"], "elCentro.AT2");
  EXPECT_DOUBLE_EQ(g[0]["pga"].get<double>(), peakGroundAcceleration(recordOf(s)));
  EXPECT_EQ(g[0]["scaling"]["target"]["measure"], "sa");
  EXPECT_EQ(g[0]["scaling"]["target"]["value"], 5.0);
  EXPECT_EQ(g[0]["scaling"]["target"]["period"], 0.314);
  EXPECT_EQ(g[0]["scaling"]["target"]["damping"], 0.05);
  EXPECT_DOUBLE_EQ(g[0]["scaling"]["factor"].get<double>(), s.ground[0].scaling->factor);
  EXPECT_NEAR(g[0]["scaling"]["achieved"].get<double>(), 5.0, 5e-9);

  const auto columns = runPeakColumnsOf(s);
  const auto peaks = runPeaksOf(r);
  ASSERT_EQ(columns.size(), peaks.size());
  for (std::size_t k = 0; k < columns.size(); ++k) EXPECT_EQ(columns[k].name, peaks[k].name);
  const auto find = [&](const std::string& name) {
    for (const auto& p : peaks)
      if (p.name == name) return p.value;
    ADD_FAILURE() << "no peak " << name;
    return 0.0;
  };
  EXPECT_EQ(find("ground0.scale_factor"), s.ground[0].scaling->factor);
  EXPECT_EQ(find("ground0.target"), 5.0);
  EXPECT_EQ(find("ground0.pga"), peakGroundAcceleration(recordOf(s)));
  // An unscaled motion has no such columns.
  const Scene plain = read(oscillatorDocument({{"type", "at2"}, {"file", kElCentro}, {"direction", "x"}}), dir);
  EXPECT_EQ(plain.ground[0].scaling, nullptr);
  EXPECT_EQ(runPeakColumnsOf(plain).size(), columns.size() - 3);
  EXPECT_FALSE(summaryJson(PreparedScene(plain).Run())["ground_motions"][0].contains("scaling"));
}

TEST(SceneFileScalingBadInput, TargetsAndConflicts) {
  const json at2 = {{"type", "at2"}, {"file", kElCentro}, {"direction", "x"}};
  const auto with = [&](const json& scale_to) {
    json m = at2;
    m["scale_to"] = scale_to;
    return m;
  };
  ExpectBadInput(with({{"pga", 0.0}}), "/ground_motions/0/scale_to/pga", "0");
  ExpectBadInput(with({{"pga", -2.0}}), "/ground_motions/0/scale_to/pga", "-2");
  ExpectBadInput(with({{"sa", -1.0}, {"period", 0.5}}), "/ground_motions/0/scale_to/sa", "-1");
  ExpectBadInput(with({{"sa", 3.0}, {"period", 0.0}}), "/ground_motions/0/scale_to/period", "0");
  ExpectBadInput(with({{"sa", 3.0}, {"period", -0.5}}), "/ground_motions/0/scale_to/period", "-0.5");
  ExpectBadInput(with({{"sa", 3.0}}), "/ground_motions/0/scale_to/period", "(missing)");
  ExpectBadInput(with({{"sa", 3.0}, {"period", 0.5}, {"damping", 1.0}}), "/ground_motions/0/scale_to/damping", "1");
  ExpectBadInput(with({{"pga", 3.0}, {"sa", 3.0}, {"period", 0.5}}), "/ground_motions/0/scale_to", "pga");
  ExpectBadInput(with({{"pga", 3.0}, {"period", 0.5}}), "/ground_motions/0/scale_to/period", "0.5");
  ExpectBadInput(with(json::object()), "/ground_motions/0/scale_to", "{}");
  ExpectBadInput(with(3.0), "/ground_motions/0/scale_to", "3");
  json both = with({{"pga", 3.0}});
  both["scale"] = 2.0;
  ExpectBadInput(both, "/ground_motions/0/scale", "2");
  ExpectBadInput({{"type", "decaying_sine"}, {"scale_to", {{"pga", 3.0}}}, {"direction", "x"}},
                 "/ground_motions/0/scale_to", "pga");
  // A record of zeros has no intensity to scale.
  ExpectBadInput({{"type", "table"}, {"dt", 0.01}, {"values", {0, 0, 0}}, {"scale_to", {{"pga", 3.0}}}, {"direction", "x"}},
                 "/ground_motions/0/scale_to", "pga");
}

// "period": {"structure": "A", "mode": 1}: the target Sa at the structure's own T1,
// taken from its modal analysis when the scene is prepared.
TEST(SceneFileScaling, TargetAtAStructuresFundamentalPeriod) {
  TempFolder dir("abut-scene-scaling-test");
  // 5 % modal damping, the whole record and a fine step: the run's peak is Sd.
  json doc = oscillatorDocument({{"type", "at2"},
                                 {"file", kElCentro},
                                 {"scale_to", {{"sa", 6.0}, {"period", {{"structure", "A"}}}}},
                                 {"direction", "x"}});
  doc["damping"] = {{"type", "modal"}, {"ratios", 0.05}};
  doc["analysis"] = {{"integrator", "newmark"}, {"dt", 0.001}, {"duration", 32.0}};
  const Scene s = read(doc, dir);
  ASSERT_NE(s.ground[0].deferred_target, nullptr);
  EXPECT_EQ(s.ground[0].scaling, nullptr);  // not before the periods are known
  const PreparedScene prepared(s);
  const double t1 = prepared.periods()[0](0);
  EXPECT_NEAR(t1, 2 * std::numbers::pi * std::sqrt(100.0 / 40000.0), 1e-12);
  ASSERT_NE(prepared.ground()[0].scaling, nullptr);
  const RecordScaling& k = *prepared.ground()[0].scaling;
  EXPECT_EQ(k.target.period, t1);
  EXPECT_EQ(k.target.structure, "A");
  const auto& scaled = dynamic_cast<const TabulatedAcceleration&>(*prepared.ground()[0].motion);
  EXPECT_NEAR(spectralAcceleration(scaled, t1, 0.05), 6.0, 1e-9 * 6.0);
  const SceneResult r = prepared.Run();
  const json target = summaryJson(r)["ground_motions"][0]["scaling"]["target"];
  EXPECT_EQ(target["structure"], "A");
  EXPECT_EQ(target["mode"], 1);
  EXPECT_EQ(target["period"].get<double>(), t1);
  // The run felt the scaled record: the oscillator's peak displacement is Sd = Sa / omega^2
  // to the integrator's error (Newmark average acceleration, dt = T1/314: period error
  // 1e-5, peak sampled every step: 2e-4), and a run of the unscaled record is smaller by
  // the factor.
  const double sd = 6.0 / std::pow(2 * std::numbers::pi / t1, 2);
  EXPECT_NEAR(r.structure("A").Ux.peak, sd, 2e-3 * sd);
  doc["ground_motions"][0].erase("scale_to");
  const Scene plain = read(doc, dir);
  EXPECT_NEAR(r.structure("A").Ux.peak, k.factor * PreparedScene(plain).Run().structure("A").Ux.peak,
              1e-9 * r.structure("A").Ux.peak);
}

TEST(SceneFileScalingBadInput, StructurePeriods) {
  const auto with = [](const json& period) {
    return json{{"type", "at2"}, {"file", kElCentro}, {"direction", "x"}, {"scale_to", {{"sa", 3.0}, {"period", period}}}};
  };
  ExpectBadInput(with({{"structure", "Z"}}), "/ground_motions/0/scale_to/period/structure", "Z");
  ExpectBadInput(with({{"structure", "A"}, {"mode", 0}}), "/ground_motions/0/scale_to/period/mode", "0");
  ExpectBadInput(with({{"structure", "A"}, {"modes", 1}}), "/ground_motions/0/scale_to/period/modes", "1");
  // The oscillator has one mode: mode 2 is found out when the scene is prepared.
  TempFolder dir("abut-scene-scaling-test");
  const fs::path file = dir.path() / "scaled-scene.json";
  std::ofstream(file) << oscillatorDocument(with({{"structure", "A"}, {"mode", 2}})).dump(2);
  const Scene s = ReadSceneFile(file.string());
  try {
    (void)GuardSceneFile(file.string(), [&] { return PreparedScene(s).periods().size(); });
    ADD_FAILURE() << "no InputError for mode 2";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), file.string()) << e.what();
    EXPECT_EQ(e.field(), "/ground_motions/0/scale_to/period/mode") << e.what();
    EXPECT_EQ(e.value(), "2");
  }
}

}  // namespace scene_file_scaling_test
}  // namespace abut
