#include "lib/batch/mpi_transport.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <mutex>
#include <vector>

namespace abut::inline batch {

namespace {

struct Loaded {
  const AbutMpiTransport* transport = nullptr;
  std::string reason;
};

Loaded Load() {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("ABUT_MPI_MODULE"); env != nullptr && *env != '\0') paths.emplace_back(env);
#ifdef ABUT_MPI_MODULE_INSTALLED
  // An installed abut moved elsewhere: the module beside it, then where it was installed.
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((exe.parent_path().parent_path() / "lib" / "abut" / "libabut_mpi.so").string());
  paths.emplace_back(ABUT_MPI_MODULE_INSTALLED);
#endif
#ifdef ABUT_MPI_MODULE_BUILT
  paths.emplace_back(ABUT_MPI_MODULE_BUILT);
#endif
  Loaded result;
  if (paths.empty()) {
    result.reason = "this abut was built without MPI (no MPI library was found)";
    return result;
  }
  for (const auto& path : paths) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle == nullptr) {
      const char* e = dlerror();
      result.reason += fmt::format("{}{}: {}", result.reason.empty() ? "" : "; ", path, e ? e : "not loadable");
      continue;
    }
    using Entry = const AbutMpiTransport* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "abut_mpi_transport"));
    const AbutMpiTransport* t = entry != nullptr ? entry() : nullptr;
    if (t == nullptr || t->version != kAbutMpiTransportVersion) {
      result.reason += fmt::format("{}{}: not an abut MPI module of version {}", result.reason.empty() ? "" : "; ",
                                   path, kAbutMpiTransportVersion);
      continue;
    }
    result.transport = t;
    result.reason.clear();
    return result;
  }
  return result;
}

}  // namespace

const AbutMpiTransport* loadMpiTransport(std::string* reason) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = Load(); });
  if (reason != nullptr) *reason = loaded.reason;
  return loaded.transport;
}

}  // namespace abut::batch
