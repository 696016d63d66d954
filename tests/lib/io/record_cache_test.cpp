// The record cache (lib/io/record_cache.hpp): a record file is parsed once, a
// changed file again, a bad one reports its error every time, and a motion built
// from cached samples is the motion read from the file, bit for bit.
#include "lib/io/record_cache.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "lib/core/errors.hpp"
#include "lib/io/ground_motion_io.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace record_cache_test {

namespace fs = std::filesystem;

TEST(RecordCache, ParsesEachFileOnceAndAChangedFileAgain) {
  const abut::testing::TempFolder dir("abut-record-cache-test");
  const fs::path file = dir / "record.AT2";
  std::ofstream(file) << "title\nevent\nunits g\nNPTS=  3, DT= .01 SEC\n 0.1 0.2 0.3\n";
  RecordCache cache;
  const RecordSamples& a = cache.Samples(file.string(), [&] { return ParseAt2File(file.string()); });
  EXPECT_EQ(a.values, (std::vector<double>{0.1, 0.2, 0.3}));
  (void)cache.Samples(file.string(), [&] { return ParseAt2File(file.string()); });
  EXPECT_EQ(cache.reads(), 1u);
  std::ofstream(file) << "title\nevent\nunits g\nNPTS=  4, DT= .01 SEC\n 0.1 0.2 0.3 0.4\n";  // another size
  EXPECT_EQ(cache.Samples(file.string(), [&] { return ParseAt2File(file.string()); }).values.size(), 4u);
  EXPECT_EQ(cache.reads(), 2u);
  std::ofstream(file) << "title\nNPTS=  4, DT= .01 SEC\n 0.1 x\n";
  for (int k = 0; k < 2; ++k)
    EXPECT_THROW((void)cache.Samples(file.string(), [&] { return ParseAt2File(file.string()); }), InputError);
  fs::remove(file);
  EXPECT_THROW((void)cache.Samples(file.string(), [&] { return ParseAt2File(file.string()); }), InputError);
}

TEST(RecordCache, AMotionFromCachedSamplesIsTheMotionFromTheFile) {
  const std::string file = std::string(ABUT_SHARED_DIR) + "/ground-motions/TAK000.AT2";
  RecordCache cache;
  AccelerationFileOptions o;
  o.scale = 0.7;
  const auto direct = ReadAt2(file, o);
  (void)ReadAt2(file, o, &cache);
  const auto cached = ReadAt2(file, o, &cache);
  EXPECT_EQ(cache.reads(), 1u);
  for (double t = 0.0; t < 41.0; t += 0.0037) ASSERT_EQ(cached->acceleration(t), direct->acceleration(t)) << t;
}

}  // namespace record_cache_test
}  // namespace abut
