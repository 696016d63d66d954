// AtomicOutput / WriteFileAtomically (lib/io/atomic_output.hpp): the output folder
// appears complete or not at all, its files change together (a new set replaces the
// old one as a whole, the user's own files stay), the target is checked before any
// computing, an interrupted commit leaves the old set, and staging folders of dead
// processes are removed.
#include "lib/io/atomic_output.hpp"

#include <gtest/gtest.h>
#include <linux/fs.h>  // FS_IOC_SETFLAGS, FS_IMMUTABLE_FL
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <csignal>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/interrupt.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace atomic_output_test {

namespace fs = std::filesystem;

class AtomicOutputTest : public ::testing::Test {
 protected:
  abut::testing::TempFolder folder_{"abut-atomic-output-test"};
  const fs::path root_ = folder_.path();

  // The locked folder is unlocked so that folder_ can remove it.
  void TearDown() override {
    std::error_code ec;
    if (immutable_) SetImmutable(root_ / "locked", false);
    fs::permissions(root_ / "locked", fs::perms::owner_all, ec);
  }
  // A folder nobody may write in: permissions for a user, the immutable
  // attribute for root (who ignores permissions). False if neither is possible.
  bool MakeLocked(const fs::path& dir) {
    fs::create_directories(dir);
    if (::geteuid() != 0) {
      fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
      return true;
    }
    immutable_ = SetImmutable(dir, true);
    return immutable_;
  }
  static bool SetImmutable(const fs::path& dir, bool on) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return false;
    int flags = 0;
    bool ok = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
    flags = on ? (flags | FS_IMMUTABLE_FL) : (flags & ~FS_IMMUTABLE_FL);
    ok = ok && ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
    ::close(fd);
    return ok;
  }
  bool immutable_ = false;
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
};

TEST_F(AtomicOutputTest, NothingExistsBeforeCommitEverythingAfter) {
  const fs::path dir = root_ / "parent" / "out";
  AtomicOutput out(dir);
  out.Add("summary.json", "{}\n");
  out.Add("history.csv", std::string(100000, 'x'));
  EXPECT_FALSE(fs::exists(root_ / "parent"));  // not even the parent folder
  out.Commit();
  EXPECT_TRUE(out.committed());
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{".abut-output", "history.csv", "summary.json"}));
  EXPECT_EQ(Read(dir / ".abut-output"), "summary.json\nhistory.csv\n");  // the manifest of the set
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
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{".abut-output", "notes.txt", "summary.json"}));
  EXPECT_EQ(Entries(root_), (std::vector<std::string>{"out"}));  // the old set is gone, no staging left
}

// The second run writes no plot: the old plot goes with the old set (it would lie
// beside the new summary), the user's file stays, and the set is swapped in one
// rename: an open directory handle on the old folder still sees the old set whole.
TEST_F(AtomicOutputTest, ANewSetReplacesTheOldOneAsAWhole) {
  const fs::path dir = root_ / "out";
  {
    AtomicOutput first(dir);
    first.Add("summary.json", "old summary");
    first.Add("history.csv", "old history");
    first.Add("plot.png", "old plot");
    first.Commit();
  }
  std::ofstream(dir / "notes.txt") << "mine";
  const int old_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(old_fd, 0);
  AtomicOutput second(dir);
  second.Add("summary.json", "new summary");
  second.Add("history.csv", "new history");
  second.Commit();
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{".abut-output", "history.csv", "notes.txt", "summary.json"}));
  EXPECT_EQ(Read(dir / "summary.json"), "new summary");
  EXPECT_EQ(Read(dir / "history.csv"), "new history");
  EXPECT_EQ(Read(dir / "notes.txt"), "mine");
  EXPECT_EQ(Entries(root_), (std::vector<std::string>{"out"}));
  // The old folder was moved away whole and then removed, not rewritten file by file.
  struct stat st {};
  ASSERT_EQ(::fstat(old_fd, &st), 0);
  EXPECT_EQ(st.st_nlink, 0u);
  ::close(old_fd);
}

TEST_F(AtomicOutputTest, AnInterruptedCommitLeavesTheOldSetAndNoStaging) {
  const fs::path dir = root_ / "out";
  {
    AtomicOutput first(dir);
    first.Add("summary.json", "old");
    first.Commit();
  }
  AtomicOutput second(dir);
  second.Add("summary.json", "new");
  RequestInterrupt(SIGTERM);
  EXPECT_THROW(second.Commit(), Interrupted);
  ClearInterrupt();
  EXPECT_FALSE(second.committed());
  EXPECT_EQ(Read(dir / "summary.json"), "old");
  EXPECT_EQ(Entries(root_), (std::vector<std::string>{"out"}));
  AtomicOutput fresh(root_ / "fresh");
  fresh.Add("a", "1");
  RequestInterrupt(SIGINT);
  EXPECT_THROW(fresh.Commit(), Interrupted);
  ClearInterrupt();
  EXPECT_EQ(Entries(root_), (std::vector<std::string>{"out"}));
}

// What a SIGKILL leaves (a staging folder named after a dead process) is removed by
// the next output into that folder; a live process's staging and other folders' are not.
TEST_F(AtomicOutputTest, StagingLeftByADeadProcessIsRemovedByTheNextRun) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // a pid that is dead now
  const fs::path dead = root_ / fmt::format(".abut-staging-out-{}-7", child);
  const fs::path live = root_ / fmt::format(".abut-staging-out-{}-0", ::getppid());
  const fs::path other = root_ / fmt::format(".abut-staging-out-b-{}-1", child);  // folder "out-b"
  for (const auto& p : {dead, live, other}) {
    fs::create_directories(p);
    std::ofstream(p / "summary.json") << "half";
  }
  AtomicOutput out(root_ / "out");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
}

TEST_F(AtomicOutputTest, TheTargetIsCheckedBeforeAnyComputing) {
  // Each of these throws in the constructor, i.e. before the analysis runs.
  fs::create_directories(root_ / "with-sub" / "sub");
  EXPECT_THROW(AtomicOutput(root_ / "with-sub"), InputError);  // a sub-folder abut did not write
  EXPECT_THROW(AtomicOutput("."), InputError);                // the working directory is never swapped
  EXPECT_THROW(AtomicOutput(".."), InputError);
  EXPECT_TRUE(fs::exists(root_ / "with-sub" / "sub"));
}

TEST_F(AtomicOutputTest, AnUnwritableFolderIsBadInputAtOnceAndLeavesNoTemporaries) {
  const fs::path locked = root_ / "locked";
  if (!MakeLocked(locked)) GTEST_SKIP() << "cannot make a folder read-only here";
  try {
    AtomicOutput out(locked / "out");  // a parent that cannot be written
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((locked / "out").string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(AtomicOutput{locked}, InputError);  // a read-only output folder
  EXPECT_TRUE(Entries(locked).empty());
}

TEST_F(AtomicOutputTest, AParentThatCannotBeCreatedIsBadInputAndCreatesNothing) {
  std::ofstream(root_ / "plain-file") << "x";
  EXPECT_THROW(AtomicOutput(root_ / "plain-file" / "sub" / "out"), InputError);
  EXPECT_EQ(Entries(root_), (std::vector<std::string>{"plain-file"}));
  EXPECT_EQ(Read(root_ / "plain-file"), "x");
}

TEST_F(AtomicOutputTest, AFileInTheWayIsBadInput) {
  std::ofstream(root_ / "out") << "a file";
  try {
    AtomicOutput out(root_ / "out");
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

}  // namespace atomic_output_test
}  // namespace abut
