// One study task (lib/batch/study_task.hpp): which pointers may change the
// prepared structures, and that tasks of one structural variant do share their
// structural document, so that reusing their prepared structures is sound.
#include "lib/batch/study_task.hpp"
#include "tests/support/temp_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

namespace abut {
namespace study_task_test {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(StudyTask, PointersThatTouchTheStructures) {
  for (const char* p : {"/ground_motions/0/file", "/ground_motions/*/scale", "/analysis/dt", "/output", "/coupled",
                        "/name", "/interfaces/*/pairs/*/gap", "/interfaces/0/pairs/1/normal_law/kc",
                        "/interfaces/0/pairs/0/tangential_law"})
    EXPECT_FALSE(touchesStructures(p)) << p;
  for (const char* p : {"", "/structures/0/nodes/1/mass", "/sections", "/damping", "/pdelta", "/assembly",
                        "/interfaces/0", "/interfaces/*/pairs/*/normal", "/interfaces/0/pairs/0/a",
                        "/interfaces/0/name", "/interfaces/*/pairs"})
    EXPECT_TRUE(touchesStructures(p)) << p;
}

TEST(StudyTask, TasksOfOneVariantShareTheirStructuralDocument) {
  const abut::testing::TempFolder dir("abut-study-task-test");
  const json study = {
      {"format", "abut-study-1"},
      {"scene", fs::path(ABUT_SOURCE_DIR) / "scenes" / "liolios-two-buildings.json"},
      {"axes",
       {{{"name", "gap"}, {"pointer", "/interfaces/*/pairs/*/gap"}, {"values", {0.0, 0.01}}},
        {{"name", "pdelta"}, {"pointer", "/pdelta"}, {"values", {true, false}}},
        {{"name", "u0"}, {"pointer", "/ground_motions/0/u0"}, {"values", {0.01, 0.02}}},
        {{"name", "kc"}, {"pointer", "/interfaces/0/pairs/0/normal_law"}, {"values", {json{{"type", "linear"}, {"kc", 1e6}}}}}}}};
  std::ofstream(dir / "s.json") << study.dump();
  const Study s = ReadStudyFile((dir / "s.json").string());
  ASSERT_EQ(s.taskCount(), 8);
  for (std::int64_t a = 0; a < 8; ++a)
    for (std::int64_t b = 0; b < 8; ++b) {
      const bool same_variant = structuralVariantOf(s, a) == structuralVariantOf(s, b);
      EXPECT_EQ(same_variant, s.tasks[a][1] == s.tasks[b][1]) << a << " " << b;  // only pdelta touches them
      if (same_variant) EXPECT_EQ(structuralKey(taskSceneDocument(s, a)), structuralKey(taskSceneDocument(s, b)));
    }
  EXPECT_NE(structuralKey(taskSceneDocument(s, 0)), structuralKey(taskSceneDocument(s, 2)));
  // A runner prepares once per variant and reuses the rest.
  StudyTaskRunner runner(s);
  for (std::int64_t t = 0; t < 8; ++t) EXPECT_TRUE(runner.Run(t).ok);
  EXPECT_EQ(runner.preparations(), 2u);
  EXPECT_EQ(runner.reuses(), 6u);
}

}  // namespace study_task_test
}  // namespace abut
