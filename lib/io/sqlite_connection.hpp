#pragma once
// A thin RAII layer over the SQLite C API (sqlite3.h stays out of this header).
//
// SqliteConnection: one open database file (closed by the destructor; movable,
// not copyable). SqliteStatement: one prepared statement of a connection
// (finalized by its destructor; it must not outlive the connection's handle,
// which moves with the connection object).
// SqliteTransaction: BEGIN IMMEDIATE in the constructor, ROLLBACK in the
// destructor unless Commit() was called (so an exception leaves nothing half
// written).
//
// Every failure throws SqliteError, an InputError whose source is the database
// path, whose field says what was being done (the SQL, "open", "bind ?3", ...)
// and whose value is SQLite's own message with its extended result code.
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>

#include "lib/core/errors.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace abut::inline io {

// A cell as SQLite stores it: NULL, integer, real or text (no blobs here).
using SqliteValue = std::variant<std::monostate, long long, double, std::string>;

class SqliteError : public InputError {
 public:
  SqliteError(const std::string& database, const std::string& doing, const std::string& message, int code);
  // SQLite's extended result code (SQLITE_CONSTRAINT_PRIMARYKEY, SQLITE_BUSY, ...).
  int code() const { return code_; }
  // The primary result code (code() & 0xff).
  int primaryCode() const { return code_ & 0xff; }

 private:
  int code_;
};

class SqliteStatement;

class SqliteConnection final {
 public:
  enum class Mode { kReadWriteCreate, kReadWrite, kReadOnly };

  // Opens (kReadWriteCreate: creates if missing) the database file `path`.
  static SqliteConnection Open(const std::filesystem::path& path, Mode mode);

  SqliteConnection(SqliteConnection&& other) noexcept;
  SqliteConnection& operator=(SqliteConnection&& other) noexcept;
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;
  ~SqliteConnection();

  // Runs one or more SQL statements that return no rows of interest.
  void Execute(std::string_view sql) const;
  // Prepares one SQL statement.
  [[nodiscard]] SqliteStatement prepare(std::string_view sql) const;
  // Waits up to `milliseconds` for a lock held by another connection.
  void SetBusyTimeout(int milliseconds) const;
  // Closes the database (also done by the destructor); an error is thrown, not
  // swallowed as in the destructor. The connection is empty afterwards.
  void Close();

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] bool isOpen() const { return db_ != nullptr; }
  // The result of PRAGMA integrity_check: "ok" or SQLite's list of problems.
  [[nodiscard]] std::string integrityCheck() const;
  // The message of SQLite's last error on this connection.
  [[nodiscard]] std::string lastMessage() const;
  [[nodiscard]] sqlite3* handle() const { return db_; }

  // Throws SqliteError(path, doing, SQLite's message) if `code` is not SQLITE_OK.
  void Check(int code, std::string_view doing) const;

 private:
  SqliteConnection(std::filesystem::path path, sqlite3* db) : path_(std::move(path)), db_(db) {}

  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

class SqliteStatement final {
 public:
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  ~SqliteStatement();

  // Parameters count from 1 (SQLite's convention). A NaN binds as NULL (SQLite's rule).
  void BindNull(int index);
  void Bind(int index, long long value);
  void Bind(int index, double value);
  void Bind(int index, std::string_view value);
  void Bind(int index, const SqliteValue& value);
  // Runs to the next row: true when a row is available, false when done.
  bool Step();
  // Runs a statement that returns no row (throws if one comes back).
  void Run();
  // Ready to Step() again from the start; the bindings stay.
  void Reset();
  void ClearBindings();

  // Columns of the current row count from 0 (SQLite's convention).
  [[nodiscard]] int columnCount() const;
  [[nodiscard]] bool isNull(int column) const;
  [[nodiscard]] long long integerColumn(int column) const;
  [[nodiscard]] double realColumn(int column) const;
  [[nodiscard]] std::string textColumn(int column) const;
  // The cell as stored (a blob comes back as its bytes in a string).
  [[nodiscard]] SqliteValue column(int column) const;
  [[nodiscard]] std::string sql() const;

 private:
  friend class SqliteConnection;
  SqliteStatement(sqlite3* db, std::string path, sqlite3_stmt* statement)
      : db_(db), path_(std::move(path)), statement_(statement) {}
  void Check(int code, std::string_view doing) const;

  sqlite3* db_ = nullptr;
  std::string path_;  // for the errors
  sqlite3_stmt* statement_ = nullptr;
};

class SqliteTransaction final {
 public:
  // BEGIN IMMEDIATE: takes the write lock now (waiting up to the busy timeout).
  explicit SqliteTransaction(const SqliteConnection& connection);
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  ~SqliteTransaction();
  void Commit();

 private:
  const SqliteConnection& connection_;
  bool open_ = true;
};

// `name` as an SQL identifier: in double quotes, inner quotes doubled.
[[nodiscard]] std::string quotedIdentifier(std::string_view name);

}  // namespace abut::io
