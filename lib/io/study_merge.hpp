#pragma once
// Joining the shard databases of one study (lib/io/study_database.hpp) into one.
//
// MergeStudyDatabases(shards, out): the inputs must be study databases of the
// same study (study_hash, scene_hash, task_count, shards and columns as in the
// first one), each shard index at most once, no task twice; any violation is an
// InputError naming the offending file and field (and the file it differs from).
// Not every shard need be given and not every task need be finished: the tasks
// missing from the merge are listed in the summary. The result is a new study
// database at `out` (shard 0 of 1; the identity's other fields from the first
// input) and its CSV beside it (`out` with the extension ".csv").
// `out` must not exist (InputError: the merge never replaces a database); its
// folder is created if missing. The database is built in a temporary file in
// out's folder (".<name>.tmp-<pid>-<n>") and renamed onto `out` (without
// replacing a file that appeared meanwhile) after the CSV was written
// atomically: a merge killed at any moment leaves no `out` or a complete one
// (whose CSV is complete too; a CSV without its database may be left, complete);
// temporary files of a killed merge (the database's and the CSV's) are removed
// by the next merge into the same folder.
#include <filesystem>
#include <vector>

namespace abut::inline io {

struct MergeSummary {
  long long rows = 0;                         // rows in the merged database
  long long task_count = 0;                   // tasks of the study
  std::vector<long long> missing;             // tasks in no input, ascending
  std::vector<std::filesystem::path> inputs;  // the shard databases, as given
  std::filesystem::path database;             // `out`
  std::filesystem::path csv;                  // the CSV written beside it
};

MergeSummary MergeStudyDatabases(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out);

// The CSV file that belongs to the database `database`: in its folder, its name with
// a leading "study" replaced by "runs" and the extension by ".csv" (study.sqlite ->
// runs.csv, study-shard-1-of-4.sqlite -> runs-shard-1-of-4.csv, other.db -> other.csv).
[[nodiscard]] std::filesystem::path studyCsvPath(const std::filesystem::path& database);

}  // namespace abut::io
