#pragma once
// TempFolder: a fresh empty folder under the system's temporary directory for one
// test (test helper, not library code). Its name is unique per object (the prefix,
// the process id and a counter), so tests running in parallel processes or one
// after another never share it; the destructor removes it with everything in it.
//
//   TempFolder dir("abut-scene-file-test");
//   std::ofstream(dir.path() / "scene.json") << text;
//
// As a fixture member (declared first, so it outlives the members that use it):
//   abut::testing::TempFolder folder_{"abut-sqlite-test"};
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <system_error>

namespace abut::testing {

class TempFolder {
 public:
  explicit TempFolder(const std::string& prefix = "abut-test") {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() / fmt::format("{}-{}-{}", prefix, ::getpid(), counter++);
    std::filesystem::remove_all(path_);  // a folder a killed run of this process id left
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // path() / name.
  [[nodiscard]] std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace abut::testing
