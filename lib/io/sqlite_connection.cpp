#include "lib/io/sqlite_connection.hpp"

#include <sqlite3.h>

#include <fmt/format.h>
#include <utility>

namespace abut::inline io {

namespace {

// SQLite's message for `code` on `db` ("out of memory" when there is no handle).
std::string messageOf(sqlite3* db, int code) {
  const char* text = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(code);
  return fmt::format("{} (SQLite code {})", text != nullptr ? text : sqlite3_errstr(code), code);
}

void ThrowIfError(sqlite3* db, const std::string& path, int code, std::string_view doing) {
  if (code == SQLITE_OK || code == SQLITE_ROW || code == SQLITE_DONE) return;
  throw SqliteError(path, std::string(doing), messageOf(db, code), code);
}

// Long SQL is cut in the messages (the start says which statement it was).
std::string sqlExcerpt(std::string_view sql) {
  constexpr std::size_t kMax = 120;
  return sql.size() <= kMax ? std::string(sql) : std::string(sql.substr(0, kMax)) + "...";
}

}  // namespace

SqliteError::SqliteError(const std::string& database, const std::string& doing, const std::string& message, int code)
    : InputError(database, doing, message, "an SQLite database abut can read and write"), code_(code) {}

// ---- SqliteConnection

SqliteConnection SqliteConnection::Open(const std::filesystem::path& path, Mode mode) {
  int flags = SQLITE_OPEN_NOMUTEX;  // one connection per thread (the study's writer)
  switch (mode) {
    case Mode::kReadWriteCreate:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
    case Mode::kReadWrite:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case Mode::kReadOnly:
      flags |= SQLITE_OPEN_READONLY;
      break;
  }
  sqlite3* db = nullptr;
  const int code = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
  if (code != SQLITE_OK) {
    const std::string message = messageOf(db, code);
    sqlite3_close(db);  // a handle is returned even on failure (NULL only without memory)
    throw SqliteError(path.string(), "open", message, code);
  }
  sqlite3_extended_result_codes(db, 1);
  return SqliteConnection(path, db);
}

SqliteConnection::SqliteConnection(SqliteConnection&& other) noexcept
    : path_(std::move(other.path_)), db_(std::exchange(other.db_, nullptr)) {}

SqliteConnection& SqliteConnection::operator=(SqliteConnection&& other) noexcept {
  if (this != &other) {
    if (db_ != nullptr) sqlite3_close_v2(db_);
    path_ = std::move(other.path_);
    db_ = std::exchange(other.db_, nullptr);
  }
  return *this;
}

SqliteConnection::~SqliteConnection() {
  // close_v2: a statement still alive (a bug) defers the close instead of leaking the file.
  if (db_ != nullptr) sqlite3_close_v2(db_);
}

void SqliteConnection::Close() {
  if (db_ == nullptr) return;
  const int code = sqlite3_close(db_);
  if (code != SQLITE_OK) ThrowIfError(db_, path_.string(), code, "close");
  db_ = nullptr;
}

void SqliteConnection::Check(int code, std::string_view doing) const { ThrowIfError(db_, path_.string(), code, doing); }

void SqliteConnection::Execute(std::string_view sql) const {
  ABUT_ASSERT(db_ != nullptr, "SQL on a closed connection to {}", path_.string());
  const std::string text(sql);
  Check(sqlite3_exec(db_, text.c_str(), nullptr, nullptr, nullptr), sqlExcerpt(sql));
}

SqliteStatement SqliteConnection::prepare(std::string_view sql) const {
  ABUT_ASSERT(db_ != nullptr, "SQL on a closed connection to {}", path_.string());
  sqlite3_stmt* statement = nullptr;
  const char* tail = nullptr;
  Check(sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &statement, &tail), sqlExcerpt(sql));
  ABUT_ASSERT(statement != nullptr, "no SQL statement in '{}'", sql);
  return SqliteStatement(db_, path_.string(), statement);
}

void SqliteConnection::SetBusyTimeout(int milliseconds) const {
  Check(sqlite3_busy_timeout(db_, milliseconds), "busy timeout");
}

std::string SqliteConnection::integrityCheck() const {
  SqliteStatement check = prepare("PRAGMA integrity_check");
  std::string result;
  while (check.Step()) {
    if (!result.empty()) result += "\n";
    result += check.textColumn(0);
  }
  return result;
}

std::string SqliteConnection::lastMessage() const { return db_ != nullptr ? sqlite3_errmsg(db_) : "closed"; }

// ---- SqliteStatement

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_), path_(std::move(other.path_)), statement_(std::exchange(other.statement_, nullptr)) {}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
  if (this != &other) {
    if (statement_ != nullptr) sqlite3_finalize(statement_);
    db_ = other.db_;
    path_ = std::move(other.path_);
    statement_ = std::exchange(other.statement_, nullptr);
  }
  return *this;
}

SqliteStatement::~SqliteStatement() {
  if (statement_ != nullptr) sqlite3_finalize(statement_);
}

void SqliteStatement::Check(int code, std::string_view doing) const {
  if (code == SQLITE_OK || code == SQLITE_ROW || code == SQLITE_DONE) return;
  ThrowIfError(db_, path_, code, fmt::format("{}: {}", doing, sqlExcerpt(sqlite3_sql(statement_))));
}

void SqliteStatement::BindNull(int index) {
  Check(sqlite3_bind_null(statement_, index), fmt::format("bind ?{}", index));
}

void SqliteStatement::Bind(int index, long long value) {
  Check(sqlite3_bind_int64(statement_, index, static_cast<sqlite3_int64>(value)), fmt::format("bind ?{}", index));
}

void SqliteStatement::Bind(int index, double value) {
  Check(sqlite3_bind_double(statement_, index, value), fmt::format("bind ?{}", index));
}

void SqliteStatement::Bind(int index, std::string_view value) {
  Check(sqlite3_bind_text64(statement_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
        fmt::format("bind ?{}", index));
}

void SqliteStatement::Bind(int index, const SqliteValue& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          BindNull(index);
        else if constexpr (std::is_same_v<T, std::string>)
          Bind(index, std::string_view(v));
        else
          Bind(index, v);
      },
      value);
}

bool SqliteStatement::Step() {
  const int code = sqlite3_step(statement_);
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  // The error code of the step is also the one reset would report; reset so the
  // statement can be used again after the caller handled the error.
  const std::string message = messageOf(db_, code);
  const std::string doing = sqlExcerpt(sqlite3_sql(statement_));
  sqlite3_reset(statement_);
  throw SqliteError(path_, doing, message, code);
}

void SqliteStatement::Run() {
  if (Step()) throw SqliteError(path_, sqlExcerpt(sqlite3_sql(statement_)), "returned a row", SQLITE_MISUSE);
}

void SqliteStatement::Reset() { sqlite3_reset(statement_); }

void SqliteStatement::ClearBindings() { sqlite3_clear_bindings(statement_); }

int SqliteStatement::columnCount() const { return sqlite3_column_count(statement_); }

bool SqliteStatement::isNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

long long SqliteStatement::integerColumn(int column) const {
  return static_cast<long long>(sqlite3_column_int64(statement_, column));
}

double SqliteStatement::realColumn(int column) const { return sqlite3_column_double(statement_, column); }

std::string SqliteStatement::textColumn(int column) const {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(statement_, column));
  const int bytes = sqlite3_column_bytes(statement_, column);  // after _text (SQLite's rule)
  return text != nullptr ? std::string(text, static_cast<std::size_t>(bytes)) : std::string();
}

SqliteValue SqliteStatement::column(int column) const {
  switch (sqlite3_column_type(statement_, column)) {
    case SQLITE_NULL:
      return std::monostate{};
    case SQLITE_INTEGER:
      return integerColumn(column);
    case SQLITE_FLOAT:
      return realColumn(column);
    case SQLITE_BLOB: {
      const auto* bytes = static_cast<const char*>(sqlite3_column_blob(statement_, column));
      const int n = sqlite3_column_bytes(statement_, column);
      return bytes != nullptr ? std::string(bytes, static_cast<std::size_t>(n)) : std::string();
    }
    default:
      return textColumn(column);
  }
}

std::string SqliteStatement::sql() const { return sqlite3_sql(statement_); }

// ---- SqliteTransaction

SqliteTransaction::SqliteTransaction(const SqliteConnection& connection) : connection_(connection) {
  connection_.Execute("BEGIN IMMEDIATE");
}

SqliteTransaction::~SqliteTransaction() {
  if (!open_) return;
  // After some errors (SQLITE_FULL, IOERR, ...) SQLite has already rolled back; this is then a no-op.
  sqlite3_exec(connection_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void SqliteTransaction::Commit() {
  ABUT_ASSERT(open_, "transaction on {} committed twice", connection_.path().string());
  connection_.Execute("COMMIT");
  open_ = false;
}

std::string quotedIdentifier(std::string_view name) {
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace abut::io
