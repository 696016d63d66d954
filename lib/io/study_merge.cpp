#include "lib/io/study_merge.hpp"

#include <fcntl.h>   // AT_FDCWD
#include <unistd.h>  // getpid
#include <csignal>   // kill(pid, 0)
#include <cstdio>    // renameat2, RENAME_NOREPLACE (glibc >= 2.28, _GNU_SOURCE)

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <map>
#include <optional>

#include "lib/core/errors.hpp"
#include "lib/core/logging.hpp"
#include "lib/io/atomic_output.hpp"
#include "lib/io/study_database.hpp"

namespace abut::inline io {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> g_counter{0};

std::string TemporaryPrefix(const fs::path& out) { return fmt::format(".{}.tmp-", out.filename().string()); }

// SQLite's companion files of a database.
std::vector<fs::path> WithCompanions(const fs::path& db) {
  return {db, fs::path(db.string() + "-wal"), fs::path(db.string() + "-shm"), fs::path(db.string() + "-journal")};
}

void RemoveQuietly(const fs::path& db) {
  std::error_code ec;
  for (const fs::path& p : WithCompanions(db)) fs::remove(p, ec);
}

// Removes ".<name>.tmp-<pid>-<n>[-wal|-shm|-journal]" of processes no longer
// alive (the database's, and the CSV's of WriteFileAtomically).
void RemoveStaleTemporaries(const fs::path& out) {
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const std::string prefix = TemporaryPrefix(out);
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || digits == std::string::npos || rest[digits] != '-') continue;
    long pid = 0;
    try {
      pid = std::stol(rest.substr(0, digits));
    } catch (const std::exception&) {
      continue;
    }
    if (pid > 0 && pid != static_cast<long>(::getpid()) && !processAlive(pid)) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

// Moves `from` to `to` unless `to` exists (atomically where the file system can).
void RenameNoReplace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno == EEXIST)
    throw InputError(to.string(), "(output)", "a file that appeared during the merge", "a path where no file exists");
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw InputError(to.string(), "(output)", std::strerror(errno), "a database file that can be created");
  std::error_code ec;
  if (fs::exists(to, ec))
    throw InputError(to.string(), "(output)", "a file that appeared during the merge", "a path where no file exists");
  fs::rename(from, to, ec);
  if (ec) throw InputError(to.string(), "(output)", ec.message(), "a database file that can be created");
}

std::string columnsText(const std::vector<StudyColumn>& columns) {
  std::string out;
  for (const StudyColumn& c : columns)
    out += fmt::format("{}{} ({})", out.empty() ? "" : ", ", c.name, toString(c.kind));
  return out;
}

// The input `path` is of the same study as `first` (read from `first_path`).
void CheckSameStudy(const fs::path& path, const StudyDatabase& db, const fs::path& first_path,
                    const StudyDatabase& first) {
  const StudyIdentity a = db.identity(), b = first.identity();
  const auto differ = [&](const char* field, const std::string& have, const std::string& want) {
    if (have != want)
      throw InputError(path.string(), field, have,
                       fmt::format("'{}' as in {} (shards of one study only)", want, first_path.string()));
  };
  differ("study_hash", a.study_hash, b.study_hash);
  differ("scene_hash", a.scene_hash, b.scene_hash);
  differ("task_count", std::to_string(a.task_count), std::to_string(b.task_count));
  differ("shards", std::to_string(a.shards), std::to_string(b.shards));
  if (db.columns() != first.columns()) differ("columns", columnsText(db.columns()), columnsText(first.columns()));
}

}  // namespace

fs::path studyCsvPath(const fs::path& database) {
  std::string stem = database.stem().string();
  if (stem.rfind("study", 0) == 0) stem = "runs" + stem.substr(5);
  return database.parent_path() / (stem + ".csv");
}

MergeSummary MergeStudyDatabases(const std::vector<fs::path>& shards, const fs::path& out) {
  if (shards.empty()) throw InputError("<api>", "shards", "none", "at least one shard database");
  MergeSummary summary;
  summary.inputs = shards;
  summary.database = out;
  summary.csv = studyCsvPath(out);
  if (summary.csv == out)
    throw InputError(out.string(), "(output)", out.extension().string(), "a database name not ending in .csv");
  std::error_code ec;
  for (const fs::path& p : WithCompanions(out))
    if (fs::exists(fs::symlink_status(p, ec)))
      throw InputError(out.string(), "(output)", fmt::format("{} exists", p.string()),
                       "a path where no database exists (the merge writes a new one; remove the old one first)");

  // Read and check every input (each is read in its own transaction: a
  // consistent snapshot even while a study is still writing it).
  struct Sourced {
    StudyRow row;
    std::size_t input;  // index into shards
  };
  std::vector<Sourced> all;
  std::map<int, fs::path> shard_of;  // shard index -> its file
  std::optional<StudyDatabase> first;
  std::string version;
  for (std::size_t input = 0; input < shards.size(); ++input) {
    const fs::path& path = shards[input];
    StudyDatabase db = StudyDatabase::OpenExisting(path);
    if (first) CheckSameStudy(path, db, shards.front(), *first);
    const StudyIdentity id = db.identity();
    if (const auto [it, fresh] = shard_of.emplace(id.shard, path); !fresh)
      throw InputError(path.string(), "shard", fmt::format("{} of {}", id.shard, id.shards),
                       fmt::format("a shard not given before ({} is shard {} too)", it->second.string(), id.shard));
    if (first && id.abut_version != first->identity().abut_version)
      abut::log().warn("{}: written by abut {}, {} by abut {}", path.string(), id.abut_version, shards.front().string(),
                       first->identity().abut_version);
    for (StudyRow& row : db.rows()) {
      if (!ownsTask(id, row.task))
        throw InputError(path.string(), "runs.task", std::to_string(row.task),
                         fmt::format("a task of shard {} of {} (0 <= task < {})", id.shard, id.shards, id.task_count));
      all.push_back({std::move(row), input});
    }
    if (!first) first.emplace(std::move(db));
  }
  // A task in two inputs can only come from databases edited by hand (the shard
  // indices differ and each row belongs to its shard), but is checked all the same.
  std::stable_sort(all.begin(), all.end(), [](const Sourced& a, const Sourced& b) { return a.row.task < b.row.task; });
  for (std::size_t i = 1; i < all.size(); ++i)
    if (all[i].row.task == all[i - 1].row.task)
      throw InputError(shards[all[i].input].string(), "runs.task", std::to_string(all[i].row.task),
                       fmt::format("a task in one input only ({} holds it too)", shards[all[i - 1].input].string()));
  std::vector<StudyRow> rows;
  rows.reserve(all.size());
  for (Sourced& s : all) rows.push_back(std::move(s.row));
  all.clear();

  StudyIdentity merged = first->identity();
  merged.shard = 0;
  merged.shards = 1;
  const std::vector<StudyColumn> columns = first->columns();
  first.reset();

  summary.task_count = merged.task_count;
  summary.rows = static_cast<long long>(rows.size());
  std::size_t next = 0;
  for (long long t = 0; t < merged.task_count; ++t) {
    if (next < rows.size() && rows[next].task == t)
      ++next;
    else
      summary.missing.push_back(t);
  }

  // Build the new database in a temporary file, then its CSV, then rename.
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(out.string(), "(output)", ec.message(), "a folder that can be created");
  RemoveStaleTemporaries(out);
  RemoveStaleTemporaries(summary.csv);
  const fs::path temporary =
      dir / fmt::format("{}{}-{}", TemporaryPrefix(out), static_cast<long>(::getpid()), g_counter++);
  try {
    StudyDatabase db = StudyDatabase::Open(temporary, merged, columns);
    db.InsertMany(rows);
    db.WriteCsv(summary.csv);
    db.Close();  // checkpoints the WAL into the file and removes it
    for (const char* suffix : {"-wal", "-journal"})
      if (const fs::path p(temporary.string() + suffix); fs::exists(p, ec))
        throw InputError(temporary.string(), "(output)", fmt::format("{} left after closing", p.string()),
                         "a database without a write-ahead log to rename");
    RenameNoReplace(temporary, out);
    fs::remove(temporary.string() + "-shm", ec);  // if SQLite left it: an index of the (gone) WAL
  } catch (...) {
    RemoveQuietly(temporary);
    throw;
  }
  return summary;
}

}  // namespace abut::io
