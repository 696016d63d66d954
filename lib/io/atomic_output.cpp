#include "lib/io/atomic_output.hpp"

#include <fcntl.h>   // AT_FDCWD
#include <unistd.h>  // getpid, access
#include <csignal>   // kill(pid, 0)
#include <cstdio>    // renameat2, RENAME_EXCHANGE (glibc >= 2.28, _GNU_SOURCE)

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/interrupt.hpp"

namespace abut::inline io {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> g_counter{0};

// A name no other writer (thread or process) uses at the same time.
std::string TemporaryName(const std::string& base) {
  return fmt::format(".{}.tmp-{}-{}", base, static_cast<long>(::getpid()), g_counter++);
}

std::string StagingName(const std::string& folder_name) {
  return fmt::format("{}{}-{}-{}", AtomicOutput::kStagingPrefix, folder_name, static_cast<long>(::getpid()),
                     g_counter++);
}

// Writes the whole content or throws; the file is closed on return.
void WriteWhole(const fs::path& path, std::string_view content, const fs::path& target) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(target.string(), "(output)", path.string(), "a writable location for the output");
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw InputError(target.string(), "(output)", path.string(), "room to write the output (write failed)");
}

void RemoveQuietly(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

fs::path normalised(fs::path folder) {
  folder = folder.lexically_normal();
  if (folder.filename().empty() && folder.has_parent_path()) folder = folder.parent_path();
  return folder;
}

fs::path parentOf(const fs::path& folder) { return folder.has_parent_path() ? folder.parent_path() : fs::path("."); }

std::string errnoText() { return std::strerror(errno); }

// The files of the set abut last wrote into `folder` (its manifest), if any.
std::set<std::string> ReadManifest(const fs::path& folder) {
  std::set<std::string> names;
  std::ifstream in(folder / AtomicOutput::kManifest);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) names.insert(line);
  return names;
}

// "<pid>-<n>", both decimal; the pid, else 0.
long stagingPid(const std::string& rest) {
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size()) return 0;
  const auto digits = [](const std::string& s) { return std::all_of(s.begin(), s.end(), ::isdigit); };
  if (!digits(rest.substr(0, dash)) || !digits(rest.substr(dash + 1))) return 0;
  try {
    return std::stol(rest.substr(0, dash));
  } catch (const std::exception&) {
    return 0;
  }
}


}  // namespace

bool processAlive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

void WriteFileAtomically(const fs::path& path, std::string_view content) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const fs::path tmp = dir / TemporaryName(path.filename().string());
  try {
    WriteWhole(tmp, content, path);
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw InputError(path.string(), "(output)", ec.message(), "a file that can be replaced");
  } catch (...) {
    RemoveQuietly(tmp);
    throw;
  }
}

AtomicOutput::AtomicOutput(fs::path folder) : folder_(normalised(std::move(folder))) {
  if (folder_.empty()) throw InputError("<output>", "folder", "\"\"", "an output folder name");
  CheckTarget();
  RemoveStaleStaging();
}

void AtomicOutput::CheckTarget() const {
  const std::string where = folder_.string();
  std::error_code ec;
  // The folder is swapped as a whole: never the working directory or one above it.
  const fs::path absolute = normalised(fs::absolute(folder_, ec));
  const fs::path cwd = fs::current_path(ec);
  if (std::mismatch(absolute.begin(), absolute.end(), cwd.begin(), cwd.end()).first == absolute.end())
    throw InputError(where, "(output)", absolute.string(),
                     "an output folder that is neither the working directory nor a folder above it");
  const auto writable = [&](const fs::path& p, const std::string& what) {
    if (::access(p.c_str(), W_OK | X_OK) != 0)
      throw InputError(where, "(output)", fmt::format("{}: {}", p.string(), errnoText()), what);
  };
  if (fs::exists(folder_, ec)) {
    if (!fs::is_directory(folder_, ec))
      throw InputError(where, "(output)", "a file", "an output folder (a file of that name exists)");
    writable(folder_, "an output folder abut may write in (it is not writable)");
    writable(parentOf(folder_), "a parent folder abut may write in (the new set is staged beside the folder)");
    const std::set<std::string> ours = ReadManifest(folder_);
    for (const auto& e : fs::directory_iterator(folder_, ec)) {
      const std::string name = e.path().filename().string();
      if (e.is_directory(ec) && !e.is_symlink(ec) && !ours.count(name))
        throw InputError(where, "(output)", fmt::format("{} (a folder)", e.path().string()),
                         "an output folder without sub-folders (it is replaced as a whole)");
    }
    return;
  }
  fs::path ancestor = parentOf(absolute);
  while (!fs::exists(ancestor, ec) && ancestor.has_parent_path() && ancestor != ancestor.parent_path())
    ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec))
    throw InputError(where, "(output)", fmt::format("{} (a file)", ancestor.string()),
                     "a path whose parent folders are folders or can be created");
  writable(ancestor, "a parent folder abut may create the output folder in (it is not writable)");
}

void AtomicOutput::RemoveStaleStaging() const {
  const std::string prefix = std::string(kStagingPrefix) + folder_.filename().string() + "-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parentOf(folder_), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = stagingPid(name.substr(prefix.size()));
    // Only what a dead process left: a live one (another run) may be writing it.
    if (pid > 0 && pid != static_cast<long>(::getpid()) && !processAlive(pid)) RemoveQuietly(e.path());
  }
}

void AtomicOutput::Add(const std::string& name, std::string content) {
  if (name.empty() || fs::path(name).has_parent_path() || name == "." || name == ".." || name == kManifest)
    throw InputError(folder_.string(), "file name", name, "a plain file name without a folder part");
  for (const auto& f : files_)
    if (f.first == name) throw InputError(folder_.string(), "file name", name, "a file name not added before");
  files_.emplace_back(name, std::move(content));
}

void AtomicOutput::Commit() {
  ABUT_ASSERT(!committed_, "AtomicOutput::Commit() called twice for {}", folder_.string());
  CheckTarget();  // again: the folder may have changed during the run
  std::error_code ec;
  const fs::path parent = parentOf(folder_);
  fs::create_directories(parent, ec);
  if (ec) throw InputError(folder_.string(), "(output)", ec.message(), "a parent folder that can be created");
  const fs::path staging = parent / StagingName(folder_.filename().string());
  try {
    if (!fs::create_directory(staging, ec) || ec)
      throw InputError(folder_.string(), "(output)", ec ? ec.message() : staging.string(), "a writable parent folder");
    std::set<std::string> names;
    std::ostringstream manifest;
    for (const auto& [name, content] : files_) {
      WriteWhole(staging / name, content, folder_);
      names.insert(name);
      manifest << name << "\n";
    }
    WriteWhole(staging / kManifest, manifest.str(), folder_);

    if (!fs::exists(folder_, ec)) {
      ThrowIfInterrupted();
      fs::rename(staging, folder_, ec);
      if (ec) throw InputError(folder_.string(), "(output)", ec.message(), "an output folder that can be created");
      committed_ = true;
      return;
    }
    // The user's own files stay: linked into the new set (no copy, no window).
    const std::set<std::string> previous = ReadManifest(folder_);
    for (const auto& e : fs::directory_iterator(folder_)) {
      const std::string name = e.path().filename().string();
      if (name == kManifest || names.count(name) || previous.count(name)) continue;
      fs::create_hard_link(e.path(), staging / name, ec);
      if (ec) fs::copy(e.path(), staging / name, fs::copy_options::copy_symlinks);
    }
    ThrowIfInterrupted();
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
        throw InputError(folder_.string(), "(output)", errnoText(), "an output folder that can be replaced");
      // No RENAME_EXCHANGE here: two renames, DIR briefly absent (see the header).
      const fs::path retired = parent / StagingName(folder_.filename().string());
      fs::rename(folder_, retired, ec);
      if (ec) throw InputError(folder_.string(), "(output)", ec.message(), "an output folder that can be replaced");
      fs::rename(staging, folder_, ec);
      if (ec) {
        std::error_code back;
        fs::rename(retired, folder_, back);
        throw InputError(folder_.string(), "(output)", ec.message(), "an output folder that can be replaced");
      }
      RemoveQuietly(retired);
      committed_ = true;
      return;
    }
  } catch (...) {
    RemoveQuietly(staging);
    throw;
  }
  RemoveQuietly(staging);  // now the old set
  committed_ = true;
}

}  // namespace abut::io
