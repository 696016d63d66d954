#include "lib/io/lcp_file.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include "lib/core/errors.hpp"

namespace abut::contact {
namespace lcp_file_test {

std::string siconos(const char* file) { return std::string(ABUT_SHARED_DIR) + "/lcp-cases/siconos/" + file; }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LcpFile, SiconosDenseIsColumnMajor) {
  // README: the lines of lcp_CPS_2.dat are the COLUMNS of M.
  const LcpProblem p = ReadLcpFile(siconos("lcp_CPS_2.dat"));
  Matrix M(3, 3);
  M << 0, -1, 2, 2, 0, -2, -1, 1, 0;
  EXPECT_EQ(p.M, M);
  EXPECT_EQ(p.q, (Vector(3) << -3, 6, -1).finished());
  EXPECT_EQ(p.remark, "Example 4.4.7 CPS 2009");
}

TEST(LcpFile, SparseBlockFilesEqualTheirDenseTwins) {
  for (const char* name : {"lcp_deudeu", "lcp_ortiz", "lcp_trivial"}) {
    const LcpProblem dense = ReadLcpFile(siconos((std::string(name) + ".dat").c_str()));
    const LcpProblem block = ReadLcpFile(siconos((std::string(name) + "_block.dat").c_str()));
    EXPECT_EQ(dense.M, block.M) << name;
    EXPECT_EQ(dense.q, block.q) << name;
  }
  // lcp_ortiz_block: four 2x2 blocks, the first [[3, 1], [-1, 2]] (column-major 3 -1 1 2).
  const LcpProblem o = ReadLcpFile(siconos("lcp_ortiz_block.dat"));
  EXPECT_EQ(o.M(0, 0), 3.0);
  EXPECT_EQ(o.M(1, 0), -1.0);
  EXPECT_EQ(o.M(0, 1), 1.0);
  EXPECT_EQ(o.M(1, 1), 2.0);
  EXPECT_EQ(ReadLcpFile(siconos("lcp_trivial_block.dat")).M, Vector::LinSpaced(9, 1, 9).asDiagonal().toDenseMatrix());
}

TEST(LcpFile, FormatFromExtension) {
  EXPECT_EQ(lcpFormatFromExtension("a/b/c.dat"), LcpFileFormat::kSiconos);
  EXPECT_EQ(lcpFormatFromExtension("c.txt"), LcpFileFormat::kPlain);
  EXPECT_EQ(lcpFormatFromExtension("dir.dat/c"), LcpFileFormat::kPlain);
  EXPECT_EQ(parseLcpFormat("plain", "x", "--format"), LcpFileFormat::kPlain);
  EXPECT_NE(errorOf([] { parseLcpFormat("csv", "<command line>", "--format"); }).find("'--format' has value 'csv'"),
            std::string::npos);
}

TEST(LcpFile, PlainFormatRoundTrips) {
  Matrix M(2, 2);
  M << 2.0, 1.0 / 3.0, -1e-300, 4.0;
  const Vector q = (Vector(2) << -1.0, 0.1).finished();
  std::stringstream ss;
  WritePlainLcp(ss, M, q);
  const LcpProblem p = ParsePlainLcp(ss, "mem");
  EXPECT_EQ(p.M, M);  // 17 significant digits: exact
  EXPECT_EQ(p.q, q);
  std::istringstream commented("# a comment\n2\n\n1 0\n0 1\n# q next\n-1 +2\n");
  EXPECT_EQ(ParsePlainLcp(commented, "mem").q, (Vector(2) << -1, 2).finished());
}

TEST(LcpFile, PlainErrorsNameFileLineAndField) {
  const auto parse = [](const std::string& text) {
    return errorOf([&] {
      std::istringstream in(text);
      (void)ParsePlainLcp(in, "case.txt");
    });
  };
  EXPECT_NE(parse("").find("case.txt: field 'line 1: n'"), std::string::npos);
  EXPECT_NE(parse("two\n").find("line 1: n"), std::string::npos);
  EXPECT_NE(parse("2\n1 0\n0 1 5\n1 1\n").find("field 'line 3: row 1 of M' has value '3 numbers'"), std::string::npos);
  EXPECT_NE(parse("2\n1 0\n0 x\n1 1\n").find("line 3: row 1 of M entry 1' has value 'x'"), std::string::npos);
  EXPECT_NE(parse("2\n1 0\n0 1\n").find("line 3: q"), std::string::npos);
  EXPECT_NE(parse("2\n1 0\n0 1\n1 1\n7\n").find("line 5: after q"), std::string::npos);
  EXPECT_NE(parse("1\nnan\n1\n").find("a finite real number"), std::string::npos);
}

TEST(LcpFile, SiconosErrorsNameFileLineAndField) {
  const auto parse = [](const std::string& text) {
    return errorOf([&] {
      std::istringstream in(text);
      (void)ParseSiconosLcp(in, "bad.dat");
    });
  };
  EXPECT_NE(parse("2\n0\n2\n3\n").find("bad.dat: field 'line 4: size1 (columns of M)' has value '3'"), std::string::npos);
  EXPECT_NE(parse("2\n0\n2\n2\n2 2\n1 0\n0 1\n-1\n").find("line 8: q(1)' has value '<end of file>'"), std::string::npos);
  EXPECT_NE(parse("2\n0\n2\n2\n2 2\n1 0\n0 y\n-1 1\n").find("M(1,1) (value 3, column-major)' has value 'y'"),
            std::string::npos);
  EXPECT_NE(parse("2\n2\n2\n2\n").find("2 (sparse) is not supported"), std::string::npos);
  // SBM with a block number out of sequence.
  EXPECT_NE(parse("2 1 2 2 1 1 1 2 2 2 1 0 1 0 5 1 0 0 1 -1 -1").find("block number of block 0' has value '5'"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)ReadLcpFile("/nonexistent/x.dat"); }).find("/nonexistent/x.dat"), std::string::npos);
}

}  // namespace lcp_file_test
}  // namespace abut::contact

namespace abut::contact {
namespace lcp_file_test {

TEST(LcpFile, OrderAndSizeBeyondTheLimitsAreRefusedBeforeAllocating) {
  // n = 100000 was accepted: a dense M of 80 GB (std::bad_alloc or the OOM killer).
  const auto siconos = [](const std::string& text, const io::LcpReadLimits& limits) {
    return errorOf([&] {
      std::istringstream in(text);
      (void)ParseSiconosLcp(in, "big.dat", limits);
    });
  };
  const std::string huge = "100000 0 100000 100000\n100000 100000\n1 2 3\n";
  EXPECT_NE(siconos(huge, {}).find("big.dat: field 'line 1: n (problem size)' has value '100000'; expected an "
                                   "integer in [1, 2000] (the order limit; raise it with abut lcp --max-order)"),
            std::string::npos)
      << siconos(huge, {});
  EXPECT_NE(siconos("3 0 3 3 3 3\n1 0 0 0 1 0 0 0 1\n-1 -1 -1\n", {.max_order = 2}).find("[1, 2]"), std::string::npos);
  EXPECT_EQ(siconos("3 0 3 3 3 3\n1 0 0 0 1 0 0 0 1\n-1 -1 -1\n", {.max_order = 3}), "no error");
  std::istringstream plain("100000\n");
  EXPECT_NE(errorOf([&] { (void)ParsePlainLcp(plain, "big.txt"); }).find("--max-order"), std::string::npos);
  // The size: read no further than the limit.
  std::istringstream big(std::string(5000, ' ') + "1 1 1\n");
  EXPECT_NE(errorOf([&] { (void)ParseSiconosLcp(big, "pad.dat", {.max_bytes = 4096}); })
                .find("at most 0.00390625 MiB (raise the limit with abut lcp --max-file-mb)"),
            std::string::npos);
}

}  // namespace lcp_file_test
}  // namespace abut::contact
