#pragma once
// Output that is complete or absent, never half-written.
//
// WriteFileAtomically(path, content): writes a temporary file in the target's
// folder (".<name>.tmp-<pid>-<n>") and rename(2)s it onto the target, so a
// reader sees either the old file or the whole new one. The folder must exist.
//
// AtomicOutput: a set of files for one output folder, kept in memory until
// Commit():
//  - the folder does not exist: everything is written into a temporary sibling
//    folder (".<folder>.tmp-<pid>-<n>") that is then renamed to the folder, so
//    the folder appears complete or not at all (missing parent folders are
//    created at that moment);
//  - the folder exists (a rerun): each file is written to a temporary file in
//    it and only when all were written are they renamed over their targets.
// On any failure the temporaries are removed and InputError(folder, ...) is
// thrown (an unwritable --out is the user's to fix). Nothing is created before
// Commit(): a run that fails leaves no trace. Not safe against two processes
// committing to the same folder at the same time.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace abut::inline io {

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

class AtomicOutput final {
 public:
  explicit AtomicOutput(std::filesystem::path folder);

  // name: a plain file name (no folder part), not added before.
  void Add(const std::string& name, std::string content);
  // Writes every file as described above; at most once.
  void Commit();

  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
  [[nodiscard]] bool committed() const { return committed_; }

 private:
  std::filesystem::path folder_;
  std::vector<std::pair<std::string, std::string>> files_;
  bool committed_ = false;
};

}  // namespace abut::io
