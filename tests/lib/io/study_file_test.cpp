// Study files (lib/io/study_file.hpp): the runs of a product, an explicit list and
// a Latin-hypercube sample; the task documents (pointer patches, "*", file names
// resolved against the right folder); the identity hashes; bad study files named
// by file and pointer.
#include "lib/io/study_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <set>

#include "lib/core/errors.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace study_file_test {

namespace fs = std::filesystem;
using nlohmann::json;

class StudyFileTest : public ::testing::Test {
 protected:
  abut::testing::TempFolder folder_{"abut-study-file-test"};
  const fs::path root_ = folder_.path();

  void SetUp() override {
    fs::create_directories(root_ / "scenes");
    fs::create_directories(root_ / "studies" / "records");
    json scene = json::parse(std::ifstream(fs::path(ABUT_SOURCE_DIR) / "scenes" / "two-oscillators.json"));
    scene["ground_motions"][0] = {{"type", "at2"}, {"file", "base.AT2"}, {"direction", "x"}};
    std::ofstream(root_ / "scenes" / "osc.json") << scene.dump(1);
  }
  // Writes the study (its "scene" defaulted) and reads it.
  Study Read(json study) {
    if (!study.contains("format")) study["format"] = "abut-study-1";
    if (!study.contains("scene")) study["scene"] = "../scenes/osc.json";
    const fs::path path = root_ / "studies" / "s.json";
    std::ofstream(path) << study.dump(2);
    return ReadStudyFile(path.string());
  }
  // The InputError of reading `study`, checked to name the study file.
  InputError Error(const json& study) {
    try {
      (void)Read(study);
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), (root_ / "studies" / "s.json").string());
      return e;
    }
    ADD_FAILURE() << "accepted: " << study.dump();
    return InputError("", "", "", "");
  }
};

TEST_F(StudyFileTest, ProductVariesTheLastAxisFastest) {
  const Study s = Read({{"axes",
                         {{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.01}}},
                          {{"name", "dt"}, {"pointer", "/analysis/dt"}, {"values", {1e-3, 5e-4, 2.5e-4}}}}}});
  EXPECT_EQ(s.mode, "product");
  ASSERT_EQ(s.taskCount(), 6);
  EXPECT_EQ(s.tasks[0], (std::vector<json>{0.0, 1e-3}));
  EXPECT_EQ(s.tasks[1], (std::vector<json>{0.0, 5e-4}));
  EXPECT_EQ(s.tasks[3], (std::vector<json>{0.01, 1e-3}));
  EXPECT_EQ(s.tasks[5], (std::vector<json>{0.01, 2.5e-4}));
  EXPECT_EQ(s.taskLabel(4), "task 4 (gap = 0.01, dt = 0.0005)");
  const json doc = s.taskDocument(4);
  EXPECT_EQ(doc["interfaces"][0]["pairs"][0]["gap"], 0.01);
  EXPECT_EQ(doc["analysis"]["dt"], 5e-4);
  EXPECT_EQ(doc["structures"], s.scene["structures"]);  // the rest untouched
}

TEST_F(StudyFileTest, FileNamesResolveAgainstTheFolderTheyWereWrittenIn) {
  const Study s = Read(
      {{"axes",
        {{{"name", "record"}, {"pointer", "/ground_motions/0/file"}, {"values", {"records/a.AT2", "/abs/b.AT2"}}}}}});
  const Study m = Read({{"axes",
                         {{{"name", "motion"},
                           {"pointer", "/ground_motions/0"},
                           {"values", {json{{"type", "at2"}, {"file", "records/c.AT2"}, {"direction", "y"}}}}}}}});
  ASSERT_EQ(s.taskCount(), 2);
  const fs::path studies = fs::canonical(root_ / "studies"), scenes = fs::canonical(root_ / "scenes");
  EXPECT_EQ(s.scene["ground_motions"][0]["file"], (scenes / "base.AT2").string());  // the base scene's own
  const json d0 = s.taskDocument(0), d1 = s.taskDocument(1);
  EXPECT_EQ(d0["ground_motions"][0]["file"], (studies / "records" / "a.AT2").string());
  EXPECT_EQ(d1["ground_motions"][0]["file"], "/abs/b.AT2");
  const json dm = m.taskDocument(0);  // a "file" inside an object value
  EXPECT_EQ(dm["ground_motions"][0]["file"], (studies / "records" / "c.AT2").string());
  EXPECT_EQ(dm["ground_motions"][0]["direction"], "y");
}

TEST_F(StudyFileTest, ExplicitRunsAndFixedSettings) {
  const Study s = Read({{"set", {{"/analysis/duration", 1.0}}},
                        {"axes",
                         {{{"name", "gap"}, {"pointer", {"/interfaces/0/pairs/0/gap"}}},
                          {{"name", "kc"}, {"pointer", "/interfaces/0/pairs/0/normal_law/kc"}}}},
                        {"runs", {{{"gap", 0.0}, {"kc", 1e5}}, {{"kc", 2e5}, {"gap", 0.02}}}}});
  EXPECT_EQ(s.mode, "runs");
  ASSERT_EQ(s.taskCount(), 2);
  EXPECT_EQ(s.tasks[1], (std::vector<json>{0.02, 2e5}));
  const json d = s.taskDocument(1);
  EXPECT_EQ(d["analysis"]["duration"], 1.0);
  EXPECT_EQ(d["interfaces"][0]["pairs"][0]["normal_law"]["kc"], 2e5);
}

TEST_F(StudyFileTest, LatinHypercubePutsOneSampleInEveryStratumOfEveryAxis) {
  const int n = 40;
  const json study = {{"axes",
                       {{{"name", "gap"}, {"pointer", "/interfaces/0/pairs/0/gap"}, {"range", {0.0, 0.02}}},
                        {{"name", "scale"}, {"pointer", "/ground_motions/0/scale"}, {"range", {0.5, 1.5}}},
                        {{"name", "dt"}, {"pointer", "/analysis/dt"}, {"values", {1e-3, 5e-4}}}}},
                      {"sample", {{"count", n}, {"seed", 7}}}};
  const Study s = Read(study);
  ASSERT_EQ(s.taskCount(), n);
  for (int a = 0; a < 2; ++a) {
    const double low = a == 0 ? 0.0 : 0.5, high = a == 0 ? 0.02 : 1.5;
    std::set<int> strata;
    for (const auto& t : s.tasks) {
      const double x = t[static_cast<std::size_t>(a)].get<double>();
      ASSERT_GE(x, low);
      ASSERT_LT(x, high);
      strata.insert(static_cast<int>((x - low) / (high - low) * n));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "axis " << a;
  }
  int coarse = 0;  // a discrete axis: its values in equal shares
  for (const auto& t : s.tasks) coarse += t[2] == 1e-3;
  EXPECT_EQ(coarse, n / 2);
  EXPECT_EQ(Read(study).tasks, s.tasks);  // the seed fixes the sample
  json other = study;
  other["sample"]["seed"] = 8;
  EXPECT_NE(Read(other).tasks, s.tasks);
}

TEST_F(StudyFileTest, HashesFollowTheContentNotTheLayout) {
  const json study = {{"axes", {{{"name", "gap"}, {"pointer", "/interfaces/0/pairs/0/gap"}, {"values", {0.0}}}}}};
  const Study a = Read(study);
  json spaced = study;
  spaced["description"] = "same study, described";
  EXPECT_NE(Read(spaced).studyHash(), a.studyHash());
  EXPECT_EQ(Read(study).studyHash(), a.studyHash());
  json with_set = study;
  with_set["set"] = {{"/analysis/dt", 0.002}};
  EXPECT_EQ(Read(with_set).sceneHash(), a.sceneHash());  // the base scene's, not the study's changes
  EXPECT_NE(Read(with_set).studyHash(), a.studyHash());
  EXPECT_EQ(Read(with_set).scene["analysis"]["dt"], 0.002);
  EXPECT_EQ(fnv1aHex(""), "cbf29ce484222325");  // the FNV-1a 64 offset basis
  EXPECT_EQ(fnv1aHex("a"), "af63dc4c8601ec8c");  // published test vector
}

TEST_F(StudyFileTest, BadStudiesNameTheFieldAndValue) {
  const json axis = {{"name", "gap"}, {"pointer", "/interfaces/0/pairs/0/gap"}, {"values", {0.0}}};
  EXPECT_EQ(Error({{"format", "abut-study-2"}, {"axes", {axis}}}).field(), "/format");
  EXPECT_EQ(Error({{"scene", "missing.json"}, {"axes", {axis}}}).field(), "/scene");
  EXPECT_EQ(Error({{"axes", json::array()}}).field(), "/axes");
  json bad = axis;
  bad["name"] = "gap3";
  bad["pointer"] = "/interfaces/3/pairs/0/gap";
  EXPECT_EQ(Error({{"axes", {axis, bad}}}).field(), "/axes/1/pointer");
  bad = axis;
  bad["name"] = "status";
  EXPECT_EQ(Error({{"axes", {bad}}}).field(), "/axes/0/name");
  EXPECT_EQ(Error({{"axes", {axis, axis}}}).field(), "/axes/1/name");
  bad = axis;
  bad["values"] = json::array();
  EXPECT_EQ(Error({{"axes", {bad}}}).field(), "/axes/0/values");
  bad = axis;
  bad["valuez"] = {1};
  EXPECT_EQ(Error({{"axes", {bad}}}).field(), "/axes/0/valuez");
  json named = axis;
  named.erase("values");
  EXPECT_EQ(Error({{"axes", {named}}, {"runs", {{{"gap", 0}, {"extra", 1}}}}}).field(), "/runs/0/extra");
  EXPECT_EQ(Error({{"axes", {named}}, {"runs", {json::object()}}}).field(), "/runs/0/gap");
  EXPECT_EQ(Error({{"axes", {axis}}, {"sample", {{"count", 0}}}}).field(), "/sample/count");
  EXPECT_EQ(Error({{"axes", {axis}}, {"runs", json::array()}, {"sample", {{"count", 1}}}}).field(), "/sample");
  EXPECT_EQ(Error({{"axes", {axis}}, {"set", {{"/nowhere/x", 1}}}}).field(), "/set/~1nowhere~1x");
}

// A parse on a prepared model reads everything but the model: the task document
// without it is the full one less "sections" and "structures", for axes inside and
// outside the model and for an axis that replaces the whole scene.
TEST_F(StudyFileTest, TaskDocumentWithoutModelIsTheFullOneLessTheModel) {
  const Study s = Read({{"axes",
                         {{{"name", "mass"}, {"pointer", "/structures/*/nodes/1/mass/0"}, {"values", {50.0, 100.0}}},
                          {{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.01}}},
                          {{"name", "dt"}, {"pointer", "/analysis/dt"}, {"values", {1e-3, 5e-4}}}}}});
  ASSERT_EQ(s.taskCount(), 8);
  for (std::int64_t t = 0; t < s.taskCount(); ++t) {
    json full = s.taskDocument(t);
    ASSERT_TRUE(full.contains("structures"));
    full.erase("structures");
    EXPECT_EQ(s.taskDocumentWithoutModel(t), full) << "task " << t;
  }
  json whole = s.scene;
  whole["name"] = "replaced";
  const Study w = Read({{"axes", {{{"name", "scene"}, {"pointer", ""}, {"values", {whole}}}}}});
  json expected = w.taskDocument(0);
  expected.erase("structures");
  EXPECT_EQ(w.taskDocumentWithoutModel(0), expected);
  EXPECT_EQ(w.taskDocumentWithoutModel(0).at("name"), "replaced");
}

}  // namespace study_file_test
}  // namespace abut
