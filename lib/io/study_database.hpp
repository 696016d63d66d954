#pragma once
// The result store of a parameter study (`abut study`): one SQLite file per
// shard, one row per finished task, so that a study killed at any moment (even
// by SIGKILL) resumes where it stopped.
//
// Tables:
//   runs    (task INTEGER PRIMARY KEY, then one column per result/axis in the
//           given order, named as given in double quotes: "A.Hx", "J-J y=14.25.N")
//   study   (one row: the StudyIdentity fields, a created time (UTC, ISO 8601))
//   columns (position, name, kind 'integer' | 'real' | 'text': the column kinds)
// PRAGMA application_id is 0x61627574 ("abut"), PRAGMA user_version the format (1).
//
// Values: a cell is NULL, an integer (64 bits), a real (IEEE double) or a text;
// an axis value that is a JSON object or array is stored as its JSON text. A
// column holds its kind or NULL (InputError on Insert otherwise: no silent
// conversion). Reals come back bit for bit, -0.0, subnormals and +-inf included:
// the real columns are declared BLOB (no type affinity) with a CHECK on the
// stored type, because a REAL column lets SQLite store an integral double as an
// integer and -0.0 would come back as +0.0. A NaN is stored as NULL (SQLite's
// own rule for binding a NaN) and comes back as NULL: a study writes NaN for "no
// value" only.
//
// Durability: journal_mode=WAL, synchronous=NORMAL, one transaction per Insert
// (or per InsertMany). A process killed at any moment leaves a database that
// opens, is consistent, and holds every row whose Insert returned; a row is
// there whole or not at all. NORMAL, not FULL: in WAL mode NORMAL loses no
// committed transaction when the process dies (the log is in the page cache),
// only - possibly - the last ones when the machine loses power, and a study
// re-runs those on resume. FULL adds an fsync per commit; measured by
// StudyDatabaseTest.InsertCostNormalAndFull (100 rows of 40 reals, one
// transaction per row, ext4 on a virtual disk shared with other jobs): NORMAL
// 23-24 us per row, FULL 0.22-3.9 ms per row (10 to 160 times more, as the
// disk is busy; an fsync each), one transaction for all 100 rows 5 us per row.
// Another connection (the sqlite3 shell, a progress reader) may read while the
// study writes; a writer waits up to 10 s for a lock (busy timeout). One
// StudyDatabase is used by one thread at a time (the study's writer); two
// processes writing one shard's database are not prevented, but a task stored
// twice is refused.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/sqlite_connection.hpp"

namespace abut::inline io {

// A cell: NULL, integer, real or text.
using StudyValue = SqliteValue;

struct StudyColumn {
  enum class Kind { kInteger, kReal, kText };
  std::string name;  // not empty, not "task", unique in a study
  Kind kind = Kind::kReal;
  bool operator==(const StudyColumn&) const = default;
};
// "integer", "real", "text".
[[nodiscard]] const char* toString(StudyColumn::Kind kind);

// What makes two databases the same study: checked on every open.
struct StudyIdentity {
  std::string study_file;    // the study file's path as given (informational, stored)
  std::string study_text;    // the study file's full text (stored)
  std::string study_hash;    // hash of the canonical study (compared)
  std::string scene_hash;    // hash of the base scene document (compared)
  std::string abut_version;  // stored; another version on resume is a warning (logged), not an error
  long long task_count = 0;  // all tasks of the study (compared)
  int shard = 0;             // this database holds the tasks t with t % shards == shard (compared)
  int shards = 1;            // (compared)
  bool operator==(const StudyIdentity&) const = default;
};

struct StudyRow {
  long long task = 0;
  std::vector<StudyValue> values;  // in column order (the columns after `task`)
  bool operator==(const StudyRow&) const = default;
};

// Does `task` belong to the shard of `identity` (0 <= task < task_count, task % shards == shard)?
[[nodiscard]] bool ownsTask(const StudyIdentity& identity, long long task);

class StudyDatabase final {
 public:
  // Creates the database file `path` (its folder must exist) with the tables
  // above, or opens an existing one and checks it: a different study_hash,
  // scene_hash, task_count, shard, shards or columns (names, kinds, order) is an
  // InputError naming the database file and the differing field (the stored
  // value, and the expected one), never a silent mix; a file that is not a
  // study database is an InputError too. The identity and columns are checked
  // for sense first (InputError with source "<api>").
  static StudyDatabase Open(const std::filesystem::path& path, const StudyIdentity& identity,
                            const std::vector<StudyColumn>& columns);
  // Opens an existing study database as it is (identity and columns as stored):
  // for merging and reading results. InputError if it is missing or not a study database.
  static StudyDatabase OpenExisting(const std::filesystem::path& path);

  StudyDatabase(StudyDatabase&&) noexcept = default;
  StudyDatabase& operator=(StudyDatabase&&) noexcept = default;
  ~StudyDatabase() = default;

  // The tasks stored, ascending.
  [[nodiscard]] std::vector<long long> finishedTasks() const;
  // Stores one row in one transaction. InputError (source "<api>", or the
  // database for a duplicate) when the task is not this shard's, is stored
  // already, the number of values differs from the columns or a value has
  // another kind than its column; nothing is stored then.
  void Insert(const StudyRow& row);
  // Stores the rows in one transaction: all of them or (on an error) none.
  void InsertMany(const std::vector<StudyRow>& rows);
  // Every row, ordered by task.
  [[nodiscard]] std::vector<StudyRow> rows() const;
  [[nodiscard]] long long rowCount() const;
  [[nodiscard]] const std::vector<StudyColumn>& columns() const { return columns_; }
  // As stored (for Open: the identity given, but study_file, study_text and
  // abut_version of the first open).
  [[nodiscard]] StudyIdentity identity() const { return identity_; }
  // When the database was created (UTC, "2024-05-01T12:34:56Z").
  [[nodiscard]] const std::string& created() const { return created_; }
  [[nodiscard]] const std::filesystem::path& path() const { return connection_.path(); }
  [[nodiscard]] const SqliteConnection& connection() const { return connection_; }

  // Writes the rows as CSV: header "task,<column names>", one line per row by
  // task, "\n" line ends; integers in decimal, reals with %.17g (they read back
  // bit for bit; "inf", "-inf", "-0"), NULL as an empty field, the empty text
  // as "" (to tell it from NULL); a field (name or text) with a comma, a double
  // quote, a CR or an LF, or beginning or ending with a space, is quoted
  // (RFC 4180: in double quotes, inner quotes doubled). Written atomically
  // (a temporary file renamed onto `path`).
  void WriteCsv(const std::filesystem::path& path) const;
  // The CSV text WriteCsv writes.
  [[nodiscard]] std::string csv() const;

  // Closes the database (the WAL is checkpointed into the file and removed).
  void Close();

 private:
  StudyDatabase(SqliteConnection connection, StudyIdentity identity, std::vector<StudyColumn> columns,
                std::string created);
  void CheckRow(const StudyRow& row) const;
  void InsertPrepared(const StudyRow& row);

  SqliteConnection connection_;
  StudyIdentity identity_;
  std::vector<StudyColumn> columns_;
  std::string created_;
  std::optional<SqliteStatement> insert_;  // after connection_: finalized before it closes
};

}  // namespace abut::io
