// ReadInputFile: a file is read whole up to its limit and refused beyond it,
// even when it never ends (/dev/zero).
#include "lib/io/input_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "lib/core/errors.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::io {
namespace input_file_test {

namespace fs = std::filesystem;

TEST(InputFile, ReadsAFileWholeUpToTheLimit) {
  const abut::testing::TempFolder dir("abut-input-file-test");
  const fs::path p = dir / "input.txt";
  std::ofstream(p, std::ios::binary) << std::string(1000, 'x');
  EXPECT_EQ(ReadInputFile(p.string(), 1000).size(), 1000u);  // exactly the limit
  try {
    (void)ReadInputFile(p.string(), 999, "--max-file-mb");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), p.string());
    EXPECT_NE(std::string(e.what()).find("at most 999 bytes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-file-mb"), std::string::npos) << e.what();
  }
}

TEST(InputFile, AnEndlessFileIsRefusedAtTheLimit) {
  // Read to its end, /dev/zero would fill the memory (as `abut lcp /dev/urandom` did).
  EXPECT_THROW((void)ReadInputFile("/dev/zero", std::uintmax_t{1} << 20), InputError);
  EXPECT_THROW((void)ReadInputFile("/nonexistent/file.json"), InputError);
}

}  // namespace input_file_test
}  // namespace abut::io
