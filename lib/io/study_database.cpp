#include "lib/io/study_database.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <set>
#include <utility>

#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"
#include "lib/io/atomic_output.hpp"

namespace abut::inline io {

namespace fs = std::filesystem;

namespace {

constexpr int kApplicationId = 0x61627574;  // "abut"
constexpr int kFormat = 1;                  // PRAGMA user_version
constexpr int kBusyTimeoutMs = 10000;

// Identifiers compare case-blind in SQLite (ASCII only).
std::string folded(std::string_view name) {
  std::string out(name);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

void CheckIdentity(const StudyIdentity& identity) {
  if (identity.task_count < 0)
    throw InputError("<api>", "task_count", std::to_string(identity.task_count), "a number of tasks >= 0");
  if (identity.shards < 1) throw InputError("<api>", "shards", std::to_string(identity.shards), "a number >= 1");
  if (identity.shard < 0 || identity.shard >= identity.shards)
    throw InputError("<api>", "shard", std::to_string(identity.shard),
                     fmt::format("a shard index in [0, {}) (shards = {})", identity.shards, identity.shards));
}

void CheckColumns(const std::vector<StudyColumn>& columns) {
  std::set<std::string> seen{"task"};
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& name = columns[i].name;
    const std::string field = fmt::format("columns[{}]", i);
    if (name.empty()) throw InputError("<api>", field, "\"\"", "a column name that is not empty");
    if (name.find('\0') != std::string::npos)
      throw InputError("<api>", field, name, "a column name without NUL characters");
    if (!seen.insert(folded(name)).second)
      throw InputError("<api>", field, name,
                       "a column name other than 'task' and the names before it (compared ignoring ASCII case, "
                       "as SQLite does)");
  }
}

const char* DeclaredType(StudyColumn::Kind kind) {
  switch (kind) {
    case StudyColumn::Kind::kInteger:
      return "INTEGER";
    case StudyColumn::Kind::kReal:
      return "BLOB";  // no affinity: -0.0 stays -0.0 (see the header)
    case StudyColumn::Kind::kText:
      return "TEXT";
  }
  return "BLOB";
}

StudyColumn::Kind kindOf(const std::string& text, const fs::path& path) {
  if (text == "integer") return StudyColumn::Kind::kInteger;
  if (text == "real") return StudyColumn::Kind::kReal;
  if (text == "text") return StudyColumn::Kind::kText;
  throw InputError(path.string(), "columns.kind", text, "integer, real or text");
}

std::string InsertSql(const std::vector<StudyColumn>& columns) {
  std::string names = "task", values = "?1";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    names += ", " + quotedIdentifier(columns[i].name);
    values += fmt::format(", ?{}", i + 2);
  }
  return fmt::format("INSERT INTO runs ({}) VALUES ({})", names, values);
}

void Configure(const SqliteConnection& c) {
  c.SetBusyTimeout(kBusyTimeoutMs);
  SqliteStatement wal = c.prepare("PRAGMA journal_mode=WAL");
  const std::string mode = wal.Step() ? folded(wal.textColumn(0)) : std::string();
  if (mode != "wal")
    throw InputError(c.path().string(), "journal_mode", mode, "WAL (a file system with shared memory and locks)");
  // NORMAL, not FULL: see the header (a killed process loses nothing either way).
  c.Execute("PRAGMA synchronous=NORMAL");
}

long long PragmaInteger(const SqliteConnection& c, const char* pragma) {
  SqliteStatement s = c.prepare(fmt::format("PRAGMA {}", pragma));
  return s.Step() ? s.integerColumn(0) : 0;
}

void CreateSchema(const SqliteConnection& c, const StudyIdentity& id, const std::vector<StudyColumn>& columns) {
  c.Execute(
      "CREATE TABLE study (id INTEGER PRIMARY KEY CHECK (id = 1), study_file TEXT NOT NULL, study_text TEXT NOT NULL,"
      " study_hash TEXT NOT NULL, scene_hash TEXT NOT NULL, abut_version TEXT NOT NULL, task_count INTEGER NOT NULL,"
      " shard INTEGER NOT NULL, shards INTEGER NOT NULL, created TEXT NOT NULL);"
      "CREATE TABLE columns (position INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,"
      " kind TEXT NOT NULL CHECK (kind IN ('integer', 'real', 'text')));");
  std::string runs = "CREATE TABLE runs (task INTEGER PRIMARY KEY";
  for (const StudyColumn& column : columns) {
    const std::string name = quotedIdentifier(column.name);
    runs += fmt::format(", {} {} CHECK (typeof({}) IN ('{}', 'null'))", name, DeclaredType(column.kind), name,
                        toString(column.kind));
  }
  c.Execute(runs + ")");
  SqliteStatement put_column = c.prepare("INSERT INTO columns (position, name, kind) VALUES (?1, ?2, ?3)");
  for (std::size_t i = 0; i < columns.size(); ++i) {
    put_column.Bind(1, static_cast<long long>(i));
    put_column.Bind(2, std::string_view(columns[i].name));
    put_column.Bind(3, std::string_view(toString(columns[i].kind)));
    put_column.Run();
    put_column.Reset();
  }
  SqliteStatement put_study = c.prepare(
      "INSERT INTO study (id, study_file, study_text, study_hash, scene_hash, abut_version, task_count, shard, shards,"
      " created) VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
  put_study.Bind(1, std::string_view(id.study_file));
  put_study.Bind(2, std::string_view(id.study_text));
  put_study.Bind(3, std::string_view(id.study_hash));
  put_study.Bind(4, std::string_view(id.scene_hash));
  put_study.Bind(5, std::string_view(id.abut_version));
  put_study.Bind(6, id.task_count);
  put_study.Bind(7, static_cast<long long>(id.shard));
  put_study.Bind(8, static_cast<long long>(id.shards));
  put_study.Run();
  c.Execute(fmt::format("PRAGMA application_id = {}; PRAGMA user_version = {}", kApplicationId, kFormat));
}

struct Stored {
  StudyIdentity identity;
  std::vector<StudyColumn> columns;
  std::string created;
};

// Reads what the database holds (inside a transaction), checking that it is a study database.
Stored ReadStored(const SqliteConnection& c) {
  const std::string where = c.path().string();
  const long long format = PragmaInteger(c, "user_version");
  if (format != kFormat)
    throw InputError(where, "user_version", std::to_string(format),
                     fmt::format("the study database format {} (written by another version of abut?)", kFormat));
  Stored stored;
  SqliteStatement study = c.prepare(
      "SELECT study_file, study_text, study_hash, scene_hash, abut_version, task_count, shard, shards, created"
      " FROM study");
  int count = 0;
  while (study.Step()) {
    ++count;
    StudyIdentity& id = stored.identity;
    id.study_file = study.textColumn(0);
    id.study_text = study.textColumn(1);
    id.study_hash = study.textColumn(2);
    id.scene_hash = study.textColumn(3);
    id.abut_version = study.textColumn(4);
    id.task_count = study.integerColumn(5);
    id.shard = static_cast<int>(study.integerColumn(6));
    id.shards = static_cast<int>(study.integerColumn(7));
    stored.created = study.textColumn(8);
  }
  if (count != 1) throw InputError(where, "study", fmt::format("{} rows", count), "one row (the study's identity)");
  SqliteStatement columns = c.prepare("SELECT name, kind FROM columns ORDER BY position");
  while (columns.Step()) stored.columns.push_back({columns.textColumn(0), kindOf(columns.textColumn(1), c.path())});
  // The table itself must have these columns (a database edited by hand might not).
  std::vector<std::string> names;
  SqliteStatement info = c.prepare("SELECT name FROM pragma_table_info('runs') ORDER BY cid");
  while (info.Step()) names.push_back(info.textColumn(0));
  std::vector<std::string> expected{"task"};
  for (const StudyColumn& column : stored.columns) expected.push_back(column.name);
  if (names != expected)
    throw InputError(where, "runs", fmt::format("columns {}", fmt::join(names, ", ")),
                     fmt::format("the columns task, then those of table 'columns' ({})", fmt::join(expected, ", ")));
  return stored;
}

std::string Describe(const std::vector<StudyColumn>& columns, std::size_t i) {
  if (i >= columns.size()) return fmt::format("no column {} ({} columns)", i + 1, columns.size());
  return fmt::format("column {} '{}' ({})", i + 1, columns[i].name, toString(columns[i].kind));
}

void CompareColumns(const fs::path& path, const std::vector<StudyColumn>& stored,
                    const std::vector<StudyColumn>& wanted) {
  if (stored == wanted) return;
  std::size_t i = 0;
  while (i < stored.size() && i < wanted.size() && stored[i] == wanted[i]) ++i;
  throw InputError(path.string(), "columns", Describe(stored, i),
                   fmt::format("{} as in this study (the results of another study, or of another version of it, are "
                               "in this database: use another output folder or remove it)",
                               Describe(wanted, i)));
}

void CompareIdentity(const fs::path& path, const StudyIdentity& stored, const StudyIdentity& wanted) {
  const std::string advice =
      "as in this study (the database holds the results of another study: use another output folder or remove it)";
  const auto differ = [&](const char* field, const std::string& have, const std::string& want) {
    if (have != want) throw InputError(path.string(), field, have, fmt::format("'{}' {}", want, advice));
  };
  differ("study_hash", stored.study_hash, wanted.study_hash);
  differ("scene_hash", stored.scene_hash, wanted.scene_hash);
  differ("task_count", std::to_string(stored.task_count), std::to_string(wanted.task_count));
  differ("shards", std::to_string(stored.shards), std::to_string(wanted.shards));
  differ("shard", std::to_string(stored.shard), std::to_string(wanted.shard));
}

// The value as text for the messages.
std::string valueText(const StudyValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          return "NULL";
        else if constexpr (std::is_same_v<T, std::string>)
          return fmt::format("\"{}\" (text)", v);
        else if constexpr (std::is_same_v<T, double>)
          return fmt::format("{} (real)", v);
        else
          return fmt::format("{} (integer)", v);
      },
      value);
}

bool hasKind(const StudyValue& value, StudyColumn::Kind kind) {
  switch (kind) {
    case StudyColumn::Kind::kInteger:
      return std::holds_alternative<long long>(value);
    case StudyColumn::Kind::kReal:
      return std::holds_alternative<double>(value);
    case StudyColumn::Kind::kText:
      return std::holds_alternative<std::string>(value);
  }
  return false;
}

// A CSV field: quoted when it holds a separator, a quote, a line break or edge spaces.
void AppendField(std::string& out, std::string_view text) {
  const bool quote = text.empty() || text.find_first_of(",\"\r\n") != std::string_view::npos || text.front() == ' ' ||
                     text.back() == ' ';
  if (!quote) {
    out += text;
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void AppendValue(std::string& out, const StudyValue& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          // NULL: an empty field
        } else if constexpr (std::is_same_v<T, std::string>) {
          AppendField(out, v);
        } else if constexpr (std::is_same_v<T, double>) {
          // The shortest text that reads back to the same double (std::to_chars).
          char buffer[32];
          out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
        } else {
          out += std::to_string(v);
        }
      },
      value);
}

}  // namespace

const char* toString(StudyColumn::Kind kind) {
  switch (kind) {
    case StudyColumn::Kind::kInteger:
      return "integer";
    case StudyColumn::Kind::kReal:
      return "real";
    case StudyColumn::Kind::kText:
      return "text";
  }
  return "unknown";
}

bool ownsTask(const StudyIdentity& identity, long long task) {
  return task >= 0 && task < identity.task_count && task % identity.shards == identity.shard;
}

StudyDatabase::StudyDatabase(SqliteConnection connection, StudyIdentity identity, std::vector<StudyColumn> columns,
                             std::string created)
    : connection_(std::move(connection)),
      identity_(std::move(identity)),
      columns_(std::move(columns)),
      created_(std::move(created)) {
  insert_.emplace(connection_.prepare(InsertSql(columns_)));
}

StudyDatabase StudyDatabase::Open(const fs::path& path, const StudyIdentity& identity,
                                  const std::vector<StudyColumn>& columns) {
  CheckIdentity(identity);
  CheckColumns(columns);
  SqliteConnection c = SqliteConnection::Open(path, SqliteConnection::Mode::kReadWriteCreate);
  Configure(c);
  Stored stored;
  {
    // One transaction: two processes creating the same file cannot both create
    // the tables, and a process killed while creating leaves an empty database.
    SqliteTransaction transaction(c);
    const long long application_id = PragmaInteger(c, "application_id");
    SqliteStatement tables = c.prepare("SELECT count(*) FROM sqlite_schema");
    const long long table_count = tables.Step() ? tables.integerColumn(0) : 0;
    if (application_id == 0 && table_count == 0) {
      CreateSchema(c, identity, columns);
      transaction.Commit();
      stored = ReadStored(c);
      return StudyDatabase(std::move(c), std::move(stored.identity), std::move(stored.columns),
                           std::move(stored.created));
    }
    if (application_id != kApplicationId)
      throw InputError(path.string(), "application_id", fmt::format("{:#x}", application_id),
                       fmt::format("an abut study database (application_id {:#x})", kApplicationId));
    stored = ReadStored(c);
    transaction.Commit();
  }
  CompareIdentity(path, stored.identity, identity);
  CompareColumns(path, stored.columns, columns);
  if (stored.identity.abut_version != identity.abut_version)
    abut::log().warn("{}: the study was begun by abut {} and is resumed by abut {}", path.string(),
                     stored.identity.abut_version, identity.abut_version);
  return StudyDatabase(std::move(c), std::move(stored.identity), std::move(stored.columns), std::move(stored.created));
}

StudyDatabase StudyDatabase::OpenExisting(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path.string(), "(file)", fs::exists(path, ec) ? "not a file" : "missing",
                     "an existing study database");
  SqliteConnection c = SqliteConnection::Open(path, SqliteConnection::Mode::kReadWrite);
  Configure(c);
  Stored stored;
  {
    SqliteTransaction transaction(c);
    const long long application_id = PragmaInteger(c, "application_id");
    if (application_id != kApplicationId)
      throw InputError(path.string(), "application_id", fmt::format("{:#x}", application_id),
                       fmt::format("an abut study database (application_id {:#x})", kApplicationId));
    stored = ReadStored(c);
    transaction.Commit();
  }
  CheckIdentity(stored.identity);
  return StudyDatabase(std::move(c), std::move(stored.identity), std::move(stored.columns), std::move(stored.created));
}

std::vector<long long> StudyDatabase::finishedTasks() const {
  std::vector<long long> tasks;
  SqliteStatement s = connection_.prepare("SELECT task FROM runs ORDER BY task");
  while (s.Step()) tasks.push_back(s.integerColumn(0));
  return tasks;
}

long long StudyDatabase::rowCount() const {
  SqliteStatement s = connection_.prepare("SELECT count(*) FROM runs");
  return s.Step() ? s.integerColumn(0) : 0;
}

void StudyDatabase::CheckRow(const StudyRow& row) const {
  const std::string where = path().string();
  if (!ownsTask(identity_, row.task))
    throw InputError(where, "task", std::to_string(row.task),
                     fmt::format("a task of shard {} of {} (0 <= task < {}, task % {} == {})", identity_.shard,
                                 identity_.shards, identity_.task_count, identity_.shards, identity_.shard));
  if (row.values.size() != columns_.size())
    throw InputError(where, fmt::format("values of task {}", row.task), fmt::format("{} values", row.values.size()),
                     fmt::format("{} values, one per column", columns_.size()));
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (!std::holds_alternative<std::monostate>(row.values[i]) && !hasKind(row.values[i], columns_[i].kind))
      throw InputError(where, fmt::format("runs.{} of task {}", columns_[i].name, row.task), valueText(row.values[i]),
                       fmt::format("a {} or NULL", toString(columns_[i].kind)));
}

void StudyDatabase::InsertPrepared(const StudyRow& row) {
  SqliteStatement& s = *insert_;
  s.Reset();
  s.Bind(1, row.task);
  for (std::size_t i = 0; i < row.values.size(); ++i) s.Bind(static_cast<int>(i) + 2, row.values[i]);
  try {
    s.Run();
  } catch (const SqliteError& e) {
    s.Reset();
    if (e.code() == SQLITE_CONSTRAINT_PRIMARYKEY)
      throw InputError(path().string(), "task", std::to_string(row.task), "a task not stored before");
    throw;
  }
  s.Reset();
}

void StudyDatabase::Insert(const StudyRow& row) {
  ABUT_ASSERT(insert_.has_value(), "insert into the closed database {}", path().string());
  CheckRow(row);
  InsertPrepared(row);  // one statement: its own transaction (autocommit), no BEGIN / COMMIT to parse
}

void StudyDatabase::InsertMany(const std::vector<StudyRow>& rows) {
  ABUT_ASSERT(insert_.has_value(), "insert into the closed database {}", path().string());
  for (const StudyRow& row : rows) CheckRow(row);
  SqliteTransaction transaction(connection_);
  for (const StudyRow& row : rows) InsertPrepared(row);
  transaction.Commit();
}

std::vector<StudyRow> StudyDatabase::rows() const {
  std::string names = "task";
  for (const StudyColumn& column : columns_) names += ", " + quotedIdentifier(column.name);
  SqliteStatement s = connection_.prepare(fmt::format("SELECT {} FROM runs ORDER BY task", names));
  std::vector<StudyRow> out;
  while (s.Step()) {
    StudyRow& row = out.emplace_back();
    row.task = s.integerColumn(0);
    row.values.reserve(columns_.size());
    for (std::size_t i = 0; i < columns_.size(); ++i) row.values.push_back(s.column(static_cast<int>(i) + 1));
  }
  return out;
}

std::string StudyDatabase::csv() const {
  std::string out = "task";
  for (const StudyColumn& column : columns_) {
    out += ',';
    AppendField(out, column.name);
  }
  out += '\n';
  for (const StudyRow& row : rows()) {
    out += std::to_string(row.task);
    for (const StudyValue& value : row.values) {
      out += ',';
      AppendValue(out, value);
    }
    out += '\n';
  }
  return out;
}

void StudyDatabase::WriteCsv(const fs::path& path) const { WriteFileAtomically(path, csv()); }

void StudyDatabase::Close() {
  insert_.reset();
  connection_.Close();
}

}  // namespace abut::io
