// AtomicOutput / WriteFileAtomically (lib/io/atomic_output.hpp): the output folder
// appears complete or not at all, and no temporary is left behind.
#include "lib/io/atomic_output.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "lib/core/errors.hpp"

namespace abut {
namespace {

namespace fs = std::filesystem;

class AtomicOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    root_ = fs::temp_directory_path() / fmt::format("abut-atomic-output-test-{}-{}", ::getpid(), counter++);
    fs::create_directories(root_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(root_ / "locked", fs::perms::owner_all, ec);
    fs::remove_all(root_, ec);
  }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // Names in a folder (temporaries start with '.').
  static std::vector<std::string> Entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path root_;
};

TEST_F(AtomicOutputTest, NothingExistsBeforeCommitEverythingAfter) {
  const fs::path dir = root_ / "parent" / "out";
  AtomicOutput out(dir);
  out.Add("summary.json", "{}\n");
  out.Add("history.csv", std::string(100000, 'x'));
  EXPECT_FALSE(fs::exists(root_ / "parent"));  // not even the parent folder
  out.Commit();
  EXPECT_TRUE(out.committed());
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"history.csv", "summary.json"}));
  EXPECT_EQ(Read(dir / "summary.json"), "{}\n");
  EXPECT_EQ(Read(dir / "history.csv").size(), 100000u);
  EXPECT_EQ(Entries(root_ / "parent"), (std::vector<std::string>{"out"}));  // no temporary folder left
}

TEST_F(AtomicOutputTest, AnAbandonedOutputWritesNothing) {
  const fs::path dir = root_ / "out";
  {
    AtomicOutput out(dir);
    out.Add("summary.json", "{}");
    // the run fails here: Commit() is never called
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_TRUE(Entries(root_).empty());
}

TEST_F(AtomicOutputTest, AnExistingFolderGetsItsFilesReplacedAndKeepsOthers) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "old";
  std::ofstream(dir / "notes.txt") << "mine";
  AtomicOutput out(dir / "");  // a trailing slash names the same folder
  out.Add("summary.json", "new");
  out.Commit();
  EXPECT_EQ(Read(dir / "summary.json"), "new");
  EXPECT_EQ(Read(dir / "notes.txt"), "mine");
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"notes.txt", "summary.json"}));
}

TEST_F(AtomicOutputTest, AnUnwritableFolderIsBadInputAndLeavesNoTemporaries) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  const fs::path locked = root_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  AtomicOutput out(locked / "out");
  out.Add("summary.json", "{}");
  EXPECT_THROW(out.Commit(), InputError);
  EXPECT_FALSE(out.committed());
  EXPECT_TRUE(Entries(locked).empty());
}

TEST_F(AtomicOutputTest, AParentThatCannotBeCreatedIsBadInputAndCreatesNothing) {
  std::ofstream(root_ / "plain-file") << "x";
  AtomicOutput out(root_ / "plain-file" / "sub" / "out");
  out.Add("summary.json", "{}");
  EXPECT_THROW(out.Commit(), InputError);
  EXPECT_EQ(Entries(root_), (std::vector<std::string>{"plain-file"}));
  EXPECT_EQ(Read(root_ / "plain-file"), "x");
}

TEST_F(AtomicOutputTest, AFileInTheWayIsBadInput) {
  std::ofstream(root_ / "out") << "a file";
  AtomicOutput out(root_ / "out");
  out.Add("summary.json", "{}");
  try {
    out.Commit();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out"), std::string::npos);
  }
  EXPECT_EQ(Read(root_ / "out"), "a file");
}

TEST_F(AtomicOutputTest, FileNamesArePlainAndUnique) {
  AtomicOutput out(root_ / "out");
  out.Add("a.txt", "1");
  EXPECT_THROW(out.Add("a.txt", "2"), InputError);
  EXPECT_THROW(out.Add("sub/b.txt", "2"), InputError);
  EXPECT_THROW(out.Add("", "2"), InputError);
  EXPECT_THROW(AtomicOutput(""), InputError);
}

TEST_F(AtomicOutputTest, WriteFileAtomicallyReplacesTheWholeFile) {
  const fs::path p = root_ / "f.txt";
  std::ofstream(p) << "a much longer old content";
  WriteFileAtomically(p, "new");
  EXPECT_EQ(Read(p), "new");
  EXPECT_EQ(Entries(root_), (std::vector<std::string>{"f.txt"}));
  EXPECT_THROW(WriteFileAtomically(root_ / "missing-folder" / "f.txt", "x"), InputError);
}

}  // namespace
}  // namespace abut
