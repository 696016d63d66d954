#include "lib/io/atomic_output.hpp"

#include <unistd.h>

#include <atomic>
#include <fmt/format.h>
#include <fstream>

#include "lib/core/errors.hpp"

namespace abut::inline io {

namespace fs = std::filesystem;

namespace {

// A name no other writer (thread or process) uses at the same time.
std::string TemporaryName(const std::string& base) {
  static std::atomic<unsigned> counter{0};
  return fmt::format(".{}.tmp-{}-{}", base, static_cast<long>(::getpid()), counter++);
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

fs::path Normalised(fs::path folder) {
  folder = folder.lexically_normal();
  if (folder.filename().empty() && folder.has_parent_path()) folder = folder.parent_path();
  return folder;
}

}  // namespace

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

AtomicOutput::AtomicOutput(fs::path folder) : folder_(Normalised(std::move(folder))) {
  if (folder_.empty()) throw InputError("<output>", "folder", "\"\"", "an output folder name");
}

void AtomicOutput::Add(const std::string& name, std::string content) {
  if (name.empty() || fs::path(name).has_parent_path() || name == "." || name == "..")
    throw InputError(folder_.string(), "file name", name, "a plain file name without a folder part");
  for (const auto& f : files_)
    if (f.first == name) throw InputError(folder_.string(), "file name", name, "a file name not added before");
  files_.emplace_back(name, std::move(content));
}

void AtomicOutput::Commit() {
  ABUT_ASSERT(!committed_, "AtomicOutput::Commit() called twice for {}", folder_.string());
  std::error_code ec;
  const bool exists = fs::exists(folder_, ec);
  if (exists && !fs::is_directory(folder_, ec))
    throw InputError(folder_.string(), "(output)", "a file", "an output folder (a file of that name exists)");

  if (!exists) {
    const fs::path parent = folder_.has_parent_path() ? folder_.parent_path() : fs::path(".");
    fs::create_directories(parent, ec);
    if (ec) throw InputError(folder_.string(), "(output)", ec.message(), "a parent folder that can be created");
    const fs::path tmp = parent / TemporaryName(folder_.filename().string());
    try {
      if (!fs::create_directory(tmp, ec) || ec)
        throw InputError(folder_.string(), "(output)", ec ? ec.message() : tmp.string(), "a writable parent folder");
      for (const auto& [name, content] : files_) WriteWhole(tmp / name, content, folder_);
      fs::rename(tmp, folder_, ec);
      if (ec) throw InputError(folder_.string(), "(output)", ec.message(), "an output folder that can be created");
    } catch (...) {
      RemoveQuietly(tmp);
      throw;
    }
    committed_ = true;
    return;
  }

  // Existing folder: write all temporaries first, then rename them in place.
  std::vector<std::pair<fs::path, fs::path>> staged;
  try {
    for (const auto& [name, content] : files_) {
      const fs::path tmp = folder_ / TemporaryName(name);
      staged.emplace_back(tmp, folder_ / name);
      WriteWhole(tmp, content, folder_);
    }
    for (const auto& [tmp, target] : staged) {
      fs::rename(tmp, target, ec);
      if (ec) throw InputError(target.string(), "(output)", ec.message(), "a file that can be replaced");
    }
  } catch (...) {
    for (const auto& [tmp, target] : staged) RemoveQuietly(tmp);
    throw;
  }
  committed_ = true;
}

}  // namespace abut::io
