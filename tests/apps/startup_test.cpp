// A lean start-up (issue 16): every abut process loads only what most commands use.
// Open MPI and the six libraries it pulls in were about 30 % of the dynamic loading
// of each process; they now live in a module opened by `mpirun ... abut study` alone
// (lib/batch/mpi_transport.hpp), whose runs StudyCommandTest.MpiRanks... checks.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "lib/batch/mpi_transport.hpp"
#include "lib/batch/mpi_workers.hpp"

namespace abut {
namespace startup_test {

std::string Output(const std::string& command) {
  std::string text;
  const std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return text;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0;) text.append(buffer.data(), n);
  return text;
}

TEST(Startup, TheExecutableDoesNotLinkMpi) {
  const std::string needed = Output(std::string("readelf -d ") + ABUT_EXE + " 2>&1");
  if (needed.find("NEEDED") == std::string::npos) GTEST_SKIP() << "readelf unavailable: " << needed;
  EXPECT_NE(needed.find("libc.so"), std::string::npos) << needed;  // the listing is what it should be
  EXPECT_EQ(needed.find("libmpi"), std::string::npos) << needed;
  EXPECT_EQ(needed.find("libopen-"), std::string::npos) << needed;
}

TEST(Startup, TheMpiModuleLoadsWhenTheBuildHasMpi) {
#if ABUT_TEST_BUILD_HAS_MPI
  std::string reason;
  EXPECT_NE(loadMpiTransport(&reason), nullptr) << reason;
  EXPECT_TRUE(mpiAvailable());
#else
  EXPECT_FALSE(mpiAvailable());
#endif
}

}  // namespace startup_test
}  // namespace abut
