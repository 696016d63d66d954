// StudyDatabase (lib/io/study_database.hpp): the result store of a parameter
// study. Created and reopened with its identity checked field by field, rows
// stored once, values back bit for bit, the CSV exact, and a writer killed by
// SIGKILL in the middle of its inserts leaves a sound database holding a prefix
// of complete rows.
#include "lib/io/study_database.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <sstream>

#include "lib/core/errors.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::io {
namespace study_database_test {

namespace fs = std::filesystem;
using Kind = StudyColumn::Kind;

class StudyDatabaseTest : public ::testing::Test {
 protected:
  abut::testing::TempFolder folder_{"abut-study-db-test"};
  const fs::path dir_ = folder_.path();

  static StudyIdentity identity() {
    StudyIdentity id;
    id.study_file = "studies/gap.json";
    id.study_text = "{\"scene\": \"paper.json\", \"axes\": {\"/pairs/0/gap\": [0.01, 0.02]}}\n";
    id.study_hash = "3f2a";
    id.scene_hash = "9b1c";
    id.abut_version = "0.1.0";
    id.task_count = 20;
    return id;
  }
  static std::vector<StudyColumn> columns() {
    return {{"gap", Kind::kReal},
            {"steps", Kind::kInteger},
            {"A.Hx", Kind::kReal},
            {"J-J y=14.25.N", Kind::kReal},
            {"message", Kind::kText}};
  }
  static StudyRow row(long long task) {
    return {task,
            {0.01 * static_cast<double>(task), task * 100, 1.0 / (1.0 + static_cast<double>(task)), std::monostate{},
             fmt::format("task {}", task)}};
  }
};

// Bit-for-bit equality of rows (== would take -0.0 for +0.0).
bool sameBits(const StudyValue& a, const StudyValue& b) {
  if (a.index() != b.index()) return false;
  if (const double* x = std::get_if<double>(&a)) {
    const double y = std::get<double>(b);
    return std::memcmp(x, &y, sizeof y) == 0;
  }
  return a == b;
}

TEST_F(StudyDatabaseTest, CreatesReopensAndListsFinishedTasks) {
  const fs::path path = dir_ / "study.sqlite";
  std::string created;
  {
    StudyDatabase db = StudyDatabase::Open(path, identity(), columns());
    EXPECT_TRUE(db.finishedTasks().empty());
    db.Insert(row(5));
    db.Insert(row(1));
    db.InsertMany({row(3), row(19), row(0)});
    EXPECT_EQ(db.finishedTasks(), (std::vector<long long>{0, 1, 3, 5, 19}));
    created = db.created();
    EXPECT_EQ(created.size(), 20u) << created;  // 2024-05-01T12:34:56Z
  }
  EXPECT_TRUE(fs::exists(path));
  StudyDatabase db = StudyDatabase::Open(path, identity(), columns());
  EXPECT_EQ(db.finishedTasks(), (std::vector<long long>{0, 1, 3, 5, 19}));
  EXPECT_EQ(db.rows(), (std::vector<StudyRow>{row(0), row(1), row(3), row(5), row(19)}));
  EXPECT_EQ(db.rowCount(), 5);
  EXPECT_EQ(db.identity(), identity());
  EXPECT_EQ(db.columns(), columns());
  EXPECT_EQ(db.created(), created);
  EXPECT_EQ(db.connection().integrityCheck(), "ok");
  // The same, opened as it is (for merging and reading).
  db.Close();
  StudyDatabase existing = StudyDatabase::OpenExisting(path);
  EXPECT_EQ(existing.identity(), identity());
  EXPECT_EQ(existing.columns(), columns());
  EXPECT_EQ(existing.rows().size(), 5u);
}

TEST_F(StudyDatabaseTest, AnotherIdentityIsAnInputErrorNamingFieldAndFile) {
  StudyIdentity base = identity();
  base.shards = 2;
  base.shard = 1;
  const fs::path path = dir_ / "shard1.sqlite";
  StudyDatabase::Open(path, base, columns()).Insert(row(3));
  const auto expectRefused = [&](const std::string& field, const StudyIdentity& other) {
    try {
      (void)StudyDatabase::Open(path, other, columns());
      ADD_FAILURE() << field << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string()) << e.what();
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  StudyIdentity other = base;
  other.study_hash = "3f2b";
  expectRefused("study_hash", other);
  other = base;
  other.scene_hash = "";
  expectRefused("scene_hash", other);
  other = base;
  other.task_count = 21;
  expectRefused("task_count", other);
  other = base;
  other.shard = 0;
  expectRefused("shard", other);
  other = base;
  other.shards = 3;
  expectRefused("shards", other);
  // Nothing changed by the refused opens.
  StudyDatabase db = StudyDatabase::Open(path, base, columns());
  EXPECT_EQ(db.identity(), base);
  EXPECT_EQ(db.finishedTasks(), std::vector<long long>{3});
}

TEST_F(StudyDatabaseTest, InformationalFieldsMayDifferOnResume) {
  const fs::path path = dir_ / "study.sqlite";
  StudyDatabase::Open(path, identity(), columns()).Insert(row(2));
  StudyIdentity resumed = identity();
  resumed.abut_version = "0.2.0";  // a warning in the log
  resumed.study_file = "../elsewhere/gap.json";
  resumed.study_text = "the same study, formatted differently";
  StudyDatabase db = StudyDatabase::Open(path, resumed, columns());
  EXPECT_EQ(db.identity(), identity());  // as stored at the first open
  EXPECT_EQ(db.finishedTasks(), std::vector<long long>{2});
}

TEST_F(StudyDatabaseTest, OtherColumnsAreAnInputError) {
  const fs::path path = dir_ / "study.sqlite";
  (void)StudyDatabase::Open(path, identity(), columns());
  const auto expectRefused = [&](const std::vector<StudyColumn>& other, const std::string& mentions) {
    try {
      (void)StudyDatabase::Open(path, identity(), other);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string()) << e.what();
      EXPECT_EQ(e.field(), "columns") << e.what();
      EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
    }
  };
  std::vector<StudyColumn> other = columns();
  other[2].name = "A.Hy";
  expectRefused(other, "column 3 'A.Hx' (real)");
  other = columns();
  other[1].kind = Kind::kReal;
  expectRefused(other, "column 2 'steps' (integer)");
  other = columns();
  std::swap(other[2], other[3]);
  expectRefused(other, "column 3 'A.Hx'");
  other = columns();
  other.push_back({"B.Hx", Kind::kReal});
  expectRefused(other, "no column 6 (5 columns)");
  other = columns();
  other.pop_back();
  expectRefused(other, "column 5 'message' (text)");
}

TEST_F(StudyDatabaseTest, NonsenseIdentityOrColumnsAreRefusedBeforeAnyFile) {
  const fs::path path = dir_ / "study.sqlite";
  StudyIdentity id = identity();
  id.shard = 1;  // of 1
  EXPECT_THROW((void)StudyDatabase::Open(path, id, columns()), InputError);
  id = identity();
  id.shards = 0;
  EXPECT_THROW((void)StudyDatabase::Open(path, id, columns()), InputError);
  id = identity();
  id.task_count = -1;
  EXPECT_THROW((void)StudyDatabase::Open(path, id, columns()), InputError);
  for (const std::vector<StudyColumn>& bad :
       {std::vector<StudyColumn>{{"", Kind::kReal}}, std::vector<StudyColumn>{{"task", Kind::kInteger}},
        std::vector<StudyColumn>{{"TASK", Kind::kInteger}},
        std::vector<StudyColumn>{{"A.Hx", Kind::kReal}, {"a.hx", Kind::kReal}}}) {
    try {
      (void)StudyDatabase::Open(path, identity(), bad);
      ADD_FAILURE() << "no error for " << bad.back().name;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "<api>");
      EXPECT_EQ(e.field(), fmt::format("columns[{}]", bad.size() - 1));
    }
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(StudyDatabaseTest, AFileThatIsNoStudyDatabaseIsRefused) {
  const fs::path text = dir_ / "notes.sqlite";
  std::ofstream(text) << "not a database\n" << std::string(2000, 'x');
  try {
    (void)StudyDatabase::Open(text, identity(), columns());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), text.string()) << e.what();
  }
  const fs::path other = dir_ / "other.sqlite";
  SqliteConnection::Open(other, SqliteConnection::Mode::kReadWriteCreate).Execute("CREATE TABLE t (x)");
  try {
    (void)StudyDatabase::Open(other, identity(), columns());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), other.string()) << e.what();
    EXPECT_EQ(e.field(), "application_id") << e.what();
  }
  EXPECT_THROW((void)StudyDatabase::OpenExisting(dir_ / "absent.sqlite"), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "absent.sqlite"));
  EXPECT_THROW((void)StudyDatabase::OpenExisting(other), InputError);
}

TEST_F(StudyDatabaseTest, ATaskIsStoredOnce) {
  const fs::path path = dir_ / "study.sqlite";
  StudyDatabase db = StudyDatabase::Open(path, identity(), columns());
  db.Insert(row(3));
  try {
    db.Insert(row(3));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string()) << e.what();
    EXPECT_EQ(e.field(), "task") << e.what();
    EXPECT_EQ(e.value(), "3") << e.what();
  }
  // A batch with a stored task stores nothing of the batch.
  EXPECT_THROW(db.InsertMany({row(4), row(3)}), InputError);
  EXPECT_THROW(db.InsertMany({row(6), row(6)}), InputError);
  EXPECT_EQ(db.finishedTasks(), std::vector<long long>{3});
  db.Insert(row(4));  // the database is still usable
  EXPECT_EQ(db.finishedTasks(), (std::vector<long long>{3, 4}));
}

TEST_F(StudyDatabaseTest, RowsOfAnotherShardOrShapeAreRefused) {
  StudyIdentity id = identity();
  id.shards = 3;
  id.shard = 2;
  StudyDatabase db = StudyDatabase::Open(dir_ / "s2.sqlite", id, columns());
  db.Insert(row(17));
  EXPECT_THROW(db.Insert(row(3)), InputError);   // shard 0
  EXPECT_THROW(db.Insert(row(20)), InputError);  // beyond task_count
  EXPECT_THROW(db.Insert(row(-1)), InputError);
  StudyRow short_row = row(2);
  short_row.values.pop_back();
  EXPECT_THROW(db.Insert(short_row), InputError);
  StudyRow wrong = row(2);
  wrong.values[1] = 1.0;  // steps: an integer column
  try {
    db.Insert(wrong);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "runs.steps of task 2") << e.what();
  }
  wrong = row(2);
  wrong.values[0] = 1LL;  // gap: a real column (no silent conversion)
  EXPECT_THROW(db.Insert(wrong), InputError);
  wrong = row(2);
  wrong.values[4] = 1.5;  // message: a text column
  EXPECT_THROW(db.InsertMany({row(5), wrong}), InputError);
  EXPECT_EQ(db.finishedTasks(), std::vector<long long>{17});
}

TEST_F(StudyDatabaseTest, ValuesRoundTripBitForBit) {
  const std::vector<StudyColumn> cols{{"r", Kind::kReal}, {"i", Kind::kInteger}, {"t", Kind::kText}};
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> reals{0.1 + 0.2,
                                  1e-300,
                                  -0.0,
                                  0.0,
                                  4.9406564584124654e-324,  // the smallest subnormal
                                  std::numeric_limits<double>::max(),
                                  -std::numeric_limits<double>::min(),
                                  inf,
                                  -inf,
                                  3.0,  // integral: must stay a real
                                  -123456789.125};
  const std::vector<long long> integers{
      0, -1, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max(), 1LL << 53, (1LL << 53) + 1};
  const std::vector<std::string> texts{"",
                                       "plain",
                                       "a,b",
                                       "say \"hi\"",
                                       "line\nbreak\r\n",
                                       "\xce\xbb = 0.5",
                                       "{\"law\": \"hertz-damp\", \"k\": [1.5e6, 2]}",
                                       " edge "};
  StudyIdentity id = identity();
  id.task_count = 100;
  std::vector<StudyRow> rows;
  const std::size_t n = std::max({reals.size(), integers.size(), texts.size()});
  for (std::size_t k = 0; k < n; ++k) {
    StudyRow r{static_cast<long long>(k), {std::monostate{}, std::monostate{}, std::monostate{}}};
    if (k < reals.size()) r.values[0] = reals[k];
    if (k < integers.size()) r.values[1] = integers[k];
    if (k < texts.size()) r.values[2] = texts[k];
    rows.push_back(r);
  }
  rows.push_back({static_cast<long long>(n), {std::nan(""), std::monostate{}, std::monostate{}}});
  const fs::path path = dir_ / "values.sqlite";
  {
    StudyDatabase db = StudyDatabase::Open(path, id, cols);
    for (std::size_t k = 0; k < rows.size(); ++k) k % 2 ? db.Insert(rows[k]) : db.InsertMany({rows[k]});
  }
  const std::vector<StudyRow> back = StudyDatabase::Open(path, id, cols).rows();
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    EXPECT_EQ(back[k].task, rows[k].task);
    for (std::size_t c = 0; c < cols.size(); ++c)
      EXPECT_TRUE(sameBits(back[k].values[c], rows[k].values[c])) << "task " << k << " column " << cols[c].name;
  }
  // NaN is stored as NULL (SQLite's rule for a bound NaN; documented).
  EXPECT_TRUE(std::holds_alternative<std::monostate>(back.back().values[0]));
  // The sign of -0.0 survived (the reason real columns have no REAL affinity).
  EXPECT_TRUE(std::signbit(std::get<double>(back[2].values[0])));
  EXPECT_TRUE(std::holds_alternative<double>(back[9].values[0]));
}

TEST_F(StudyDatabaseTest, CsvIsExact) {
  const std::vector<StudyColumn> cols{{"gap", Kind::kReal},
                                      {"n", Kind::kInteger},
                                      {"J-J y=14.25.N", Kind::kReal},
                                      {"say \"x\", y", Kind::kReal},
                                      {"message", Kind::kText}};
  StudyIdentity id = identity();
  StudyDatabase db = StudyDatabase::Open(dir_ / "csv.sqlite", id, cols);
  db.Insert({2, {0.1 + 0.2, -7LL, -0.0, std::monostate{}, std::string("diverged at t = 1.5 s, pair \"A-B\"")}});
  db.Insert({0, {0.01, 3LL, 1e-300, 2.5, std::string("ok")}});
  db.Insert({1,
             {std::monostate{}, std::monostate{}, std::numeric_limits<double>::infinity(), 100.0,
              std::string("two\nlines")}});
  db.Insert({3, {1e21, 0LL, 5e-324, -1.0, std::string()}});
  db.Insert({4, {0.5, 1LL, 2.0, 3.0, std::monostate{}}});
  const std::string expected =
      "task,gap,n,J-J y=14.25.N,\"say \"\"x\"\", y\",message\n"
      "0,0.01,3,1e-300,2.5,ok\n"
      "1,,,inf,100,\"two\nlines\"\n"
      "2,0.30000000000000004,-7,-0,,\"diverged at t = 1.5 s, pair \"\"A-B\"\"\"\n"
      "3,1e+21,0,5e-324,-1,\"\"\n"
      "4,0.5,1,2,3,\n";
  EXPECT_EQ(db.csv(), expected);
  const fs::path csv = dir_ / "out" / "study.csv";
  fs::create_directories(csv.parent_path());
  db.WriteCsv(csv);
  std::ifstream in(csv, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected);
  EXPECT_EQ(std::distance(fs::directory_iterator(csv.parent_path()), fs::directory_iterator()), 1);  // no temp left
  // The CSV's numbers read back to the same double.
  for (const double x : {0.1 + 0.2, 1e-300, 5e-324, 1.0 / 3.0, -2.0 / 7.0e200}) {
    StudyDatabase one = StudyDatabase::Open(dir_ / "one.sqlite", id, {{"x", Kind::kReal}});
    one.Insert({0, {x}});
    const std::string text = one.csv();
    const double back = std::strtod(text.c_str() + text.rfind(',') + 1, nullptr);
    EXPECT_EQ(std::memcmp(&back, &x, sizeof x), 0) << text;
    one.Close();
    fs::remove(dir_ / "one.sqlite");
  }
}

// A writer killed by SIGKILL while inserting: the database opens, passes
// PRAGMA integrity_check and holds the rows 0..n-1 complete, n at least the rows
// the writer reported stored; the next writer resumes at n.
TEST_F(StudyDatabaseTest, AWriterKilledMidInsertLeavesAPrefixOfCompleteRows) {
  std::vector<StudyColumn> cols;
  for (int c = 0; c < 40; ++c) cols.push_back({fmt::format("q{}", c), Kind::kReal});
  cols.push_back({"message", Kind::kText});
  StudyIdentity id = identity();
  id.task_count = 1'000'000;
  const auto rowFor = [&](long long t) {
    StudyRow r{t, {}};
    for (int c = 0; c < 40; ++c) r.values.emplace_back(static_cast<double>(t) * 1.0000001 + c / 7.0);
    r.values.emplace_back(fmt::format("task {}, \"quoted\"\n{}", t, std::string(3000 + t % 97, 'x')));
    return r;
  };
  const fs::path path = dir_ / "killed.sqlite";
  (void)StudyDatabase::Open(path, id, cols);  // created, closed
  long long reported_total = 0;
  for (int round = 0; round < 6; ++round) {
    int pipe_fd[2];
    ASSERT_EQ(::pipe(pipe_fd), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(pipe_fd[0]);
      try {
        StudyDatabase db = StudyDatabase::Open(path, id, cols);
        for (long long t = db.rowCount();;) {
          if (round % 2 == 0) {
            db.Insert(rowFor(t));
            t += 1;
          } else {  // batches of 7: all or nothing
            std::vector<StudyRow> batch;
            for (int k = 0; k < 7; ++k) batch.push_back(rowFor(t + k));
            db.InsertMany(batch);
            t += 7;
          }
          const char byte = 1;
          if (::write(pipe_fd[1], &byte, 1) != 1) ::_exit(3);
        }
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(pipe_fd[1]);
    const int wanted = 20 + 13 * round;  // commits reported before the kill
    int reported = 0;
    char byte = 0;
    while (reported < wanted && ::read(pipe_fd[0], &byte, 1) == 1) ++reported;
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ::close(pipe_fd[0]);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "round " << round << ": the writer ended by itself (status " << status << ")";
    reported_total += round % 2 == 0 ? reported : 7 * reported;
    // Killed before closing: the write-ahead log is still there, recovery is tested.
    EXPECT_TRUE(fs::exists(path.string() + "-wal")) << "round " << round;

    StudyDatabase db = StudyDatabase::Open(path, id, cols);
    EXPECT_EQ(db.connection().integrityCheck(), "ok") << "round " << round;
    const std::vector<StudyRow> rows = db.rows();
    EXPECT_GE(static_cast<long long>(rows.size()), reported_total) << "round " << round;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      ASSERT_EQ(rows[k].task, static_cast<long long>(k)) << "round " << round << ": not a prefix";
      ASSERT_EQ(rows[k], rowFor(rows[k].task)) << "round " << round << ": row " << k << " incomplete";
    }
    reported_total = static_cast<long long>(rows.size());
  }
}

// The cost of one row (40 reals) in its own transaction with synchronous=NORMAL
// (what StudyDatabase uses) and FULL, and of 100 rows in one transaction.
// A measurement (printed): it fails only if the rows are not stored.
TEST_F(StudyDatabaseTest, InsertCostNormalAndFull) {
  std::vector<StudyColumn> cols;
  for (int c = 0; c < 40; ++c) cols.push_back({fmt::format("q{}", c), Kind::kReal});
  StudyIdentity id = identity();
  id.task_count = 1000;
  const auto rowFor = [](long long t) {
    StudyRow r{t, {}};
    for (int c = 0; c < 40; ++c) r.values.emplace_back(static_cast<double>(t) + c / 7.0);
    return r;
  };
  const auto measure = [&](const char* name, const char* synchronous, bool batch) {
    StudyDatabase db = StudyDatabase::Open(dir_ / fmt::format("{}.sqlite", name), id, cols);
    db.connection().Execute(fmt::format("PRAGMA synchronous={}", synchronous));
    std::vector<StudyRow> rows;
    for (long long t = 0; t < 100; ++t) rows.push_back(rowFor(t));
    const auto start = std::chrono::steady_clock::now();
    if (batch) {
      db.InsertMany(rows);
    } else {
      for (const StudyRow& r : rows) db.Insert(r);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(db.rowCount(), 100);
    std::printf("[ measure  ] 100 rows x 40 reals, synchronous=%s, %s: %.2f ms (%.1f us per row)\n", synchronous,
                batch ? "one transaction" : "one transaction per row", 1e3 * seconds, 1e4 * seconds);
    ::testing::Test::RecordProperty(fmt::format("{}_us_per_row", name), static_cast<int>(1e4 * seconds));
  };
  measure("normal", "NORMAL", false);
  measure("full", "FULL", false);
  measure("normal_batch", "NORMAL", true);
}

}  // namespace study_database_test
}  // namespace abut::io
