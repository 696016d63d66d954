#pragma once
// Output that is complete or absent, never half-written, and whose files change
// together.
//
// WriteFileAtomically(path, content): writes a temporary file in the target's
// folder (".<name>.tmp-<pid>-<n>") and rename(2)s it onto the target, so a
// reader sees either the old file or the whole new one. The folder must exist.
//
// AtomicOutput: the set of files of one output folder DIR, kept in memory until
// Commit(). The constructor checks the target before any computing (InputError
// naming the path: a file of that name, a folder or parent that cannot be
// written, a folder holding sub-folders abut did not write, the working
// directory or a folder above it) and removes what a killed run left (below).
// Commit() writes every file into a staging folder beside DIR,
// "<parent>/.abut-staging-<DIR name>-<pid>-<n>", with a manifest ".abut-output"
// (the names of the files of this set, one a line), then
//  - DIR does not exist: renames the staging folder to DIR (missing parent
//    folders are created at that moment);
//  - DIR exists: carries over (hard link, else copy) the files of DIR that are
//    not part of abut's output (neither in this set nor in DIR's manifest: files
//    the user put there), swaps the two folders in one renameat2(RENAME_EXCHANGE)
//    and removes the old set, now under the staging name.
// What a reader of DIR sees at every moment: the complete old set until the one
// rename, the complete new set from then on; the files of an old set that the new
// one lacks are gone with it (no old gap-sweep.png beside a new summary.json). A
// reader that must read several files of one set opens DIR once (a directory fd)
// and reads them relative to it (openat). A crash or SIGKILL at any point leaves
// DIR as the old or the new set; a staging folder it leaves behind carries the
// dead process's id and is removed by the next AtomicOutput for DIR. On a file
// system without RENAME_EXCHANGE the swap is two renames (DIR to the staging
// name, then the staging folder to DIR): between them DIR is briefly absent.
// Crash safety is against the process dying, not the machine (no fsync).
// Commit() checks for SIGINT / SIGTERM (lib/core/interrupt.hpp) before the swap:
// interrupted, it removes the staging folder and throws Interrupted. On any
// failure the staging folder is removed and InputError(folder, ...) is thrown.
// Not safe against two processes committing to the same folder at the same time.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace abut::inline io {

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

class AtomicOutput final {
 public:
  // Checks the target and removes stale staging folders (see above); writes nothing else.
  explicit AtomicOutput(std::filesystem::path folder);

  // name: a plain file name (no folder part), not added before.
  void Add(const std::string& name, std::string content);
  // Writes every file as described above; at most once.
  void Commit();

  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
  [[nodiscard]] bool committed() const { return committed_; }

  static constexpr const char* kManifest = ".abut-output";
  static constexpr const char* kStagingPrefix = ".abut-staging-";

 private:
  void CheckTarget() const;
  void RemoveStaleStaging() const;

  std::filesystem::path folder_;
  std::vector<std::pair<std::string, std::string>> files_;
  bool committed_ = false;
};

// Whether the process `pid` is alive (on this machine): what a dead one left behind
// (staging files, shard locks) may be removed.
[[nodiscard]] bool processAlive(long pid);

}  // namespace abut::io
