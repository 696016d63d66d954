// SqliteConnection / SqliteStatement / SqliteTransaction (lib/io/sqlite_connection.hpp):
// errors carry the database path and SQLite's message, values round-trip, an
// unfinished transaction rolls back.
#include "lib/io/sqlite_connection.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "lib/core/errors.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::io {
namespace sqlite_connection_test {

namespace fs = std::filesystem;

class SqliteConnectionTest : public ::testing::Test {
 protected:
  abut::testing::TempFolder folder_{"abut-sqlite-test"};
  const fs::path dir_ = folder_.path();
};

TEST_F(SqliteConnectionTest, ErrorsNameTheDatabaseAndCarrySqlitesMessage) {
  const fs::path db = dir_ / "a.sqlite";
  SqliteConnection c = SqliteConnection::Open(db, SqliteConnection::Mode::kReadWriteCreate);
  try {
    c.Execute("CREATE TABLE t (x INTEGER PRIMARY KEY); SELEC 1");
    ADD_FAILURE() << "no error";
  } catch (const SqliteError& e) {
    EXPECT_EQ(e.source(), db.string());
    EXPECT_NE(e.value().find("syntax error"), std::string::npos) << e.what();
    EXPECT_NE(e.field().find("SELEC"), std::string::npos) << e.what();
  }
  try {
    (void)c.prepare("SELECT * FROM missing_table");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {  // SqliteError is an InputError
    EXPECT_EQ(e.source(), db.string());
    EXPECT_NE(e.value().find("no such table: missing_table"), std::string::npos) << e.what();
  }
  // A step error (a constraint) carries the extended code.
  SqliteStatement insert = c.prepare("INSERT INTO t (x) VALUES (?1)");
  insert.Bind(1, 7LL);
  insert.Run();
  insert.Reset();
  try {
    insert.Run();
    ADD_FAILURE() << "no error";
  } catch (const SqliteError& e) {
    EXPECT_EQ(e.primaryCode(), 19);      // SQLITE_CONSTRAINT
    EXPECT_EQ(e.code(), 19 | (6 << 8));  // SQLITE_CONSTRAINT_PRIMARYKEY
    EXPECT_NE(e.value().find("UNIQUE constraint failed: t.x"), std::string::npos) << e.what();
  }
}

TEST_F(SqliteConnectionTest, OpeningFailsWithThePath) {
  const fs::path missing = dir_ / "no-such-folder" / "a.sqlite";
  try {
    (void)SqliteConnection::Open(missing, SqliteConnection::Mode::kReadWriteCreate);
    ADD_FAILURE() << "no error";
  } catch (const SqliteError& e) {
    EXPECT_EQ(e.source(), missing.string());
    EXPECT_EQ(e.field(), "open");
    EXPECT_NE(e.value().find("unable to open database file"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)SqliteConnection::Open(dir_ / "absent.sqlite", SqliteConnection::Mode::kReadWrite), SqliteError);
  EXPECT_FALSE(fs::exists(dir_ / "absent.sqlite"));
  // A file that is not a database: the first statement says so.
  const fs::path text = dir_ / "text.sqlite";
  std::ofstream(text) << std::string(4096, 'x');
  SqliteConnection c = SqliteConnection::Open(text, SqliteConnection::Mode::kReadWrite);
  try {
    c.Execute("SELECT count(*) FROM sqlite_schema");
    ADD_FAILURE() << "no error";
  } catch (const SqliteError& e) {
    EXPECT_EQ(e.source(), text.string());
    EXPECT_EQ(e.primaryCode(), 26);  // SQLITE_NOTADB
  }
}

TEST_F(SqliteConnectionTest, ValuesComeBackAsBound) {
  SqliteConnection c = SqliteConnection::Open(dir_ / "v.sqlite", SqliteConnection::Mode::kReadWriteCreate);
  c.Execute("CREATE TABLE t (k INTEGER PRIMARY KEY, v)");
  SqliteStatement insert = c.prepare("INSERT INTO t (k, v) VALUES (?1, ?2)");
  const std::vector<SqliteValue> values{std::monostate{}, -9223372036854775807LL - 1, 0.1 + 0.2, std::string(),
                                        std::string("x,\"y\"\n\xc3\xa9")};
  for (std::size_t i = 0; i < values.size(); ++i) {
    insert.Reset();
    insert.Bind(1, static_cast<long long>(i));
    insert.Bind(2, values[i]);
    insert.Run();
  }
  SqliteStatement select = c.prepare("SELECT k, v FROM t ORDER BY k");
  std::vector<SqliteValue> back;
  while (select.Step()) {
    EXPECT_EQ(select.integerColumn(0), static_cast<long long>(back.size()));
    back.push_back(select.column(1));
  }
  EXPECT_EQ(back, values);
  EXPECT_EQ(c.integrityCheck(), "ok");
}

TEST_F(SqliteConnectionTest, AnUnfinishedTransactionRollsBack) {
  SqliteConnection c = SqliteConnection::Open(dir_ / "t.sqlite", SqliteConnection::Mode::kReadWriteCreate);
  c.Execute("CREATE TABLE t (x INTEGER PRIMARY KEY)");
  try {
    SqliteTransaction transaction(c);
    c.Execute("INSERT INTO t VALUES (1); INSERT INTO t VALUES (2)");
    c.Execute("INSERT INTO t VALUES (1)");  // fails: the whole transaction goes
    transaction.Commit();
    ADD_FAILURE() << "no error";
  } catch (const SqliteError&) {
  }
  {
    SqliteTransaction transaction(c);
    c.Execute("INSERT INTO t VALUES (3)");
    transaction.Commit();
  }
  SqliteStatement count = c.prepare("SELECT group_concat(x) FROM t");
  ASSERT_TRUE(count.Step());
  EXPECT_EQ(count.textColumn(0), "3");
}

TEST(SqliteIdentifier, IsQuotedWithInnerQuotesDoubled) {
  EXPECT_EQ(quotedIdentifier("A.Hx"), "\"A.Hx\"");
  EXPECT_EQ(quotedIdentifier("J-J y=14.25.N"), "\"J-J y=14.25.N\"");
  EXPECT_EQ(quotedIdentifier("a\"b"), "\"a\"\"b\"");
}

}  // namespace sqlite_connection_test
}  // namespace abut::io
