#pragma once
// Reading LCP(M, q) (find v >= 0, w = M v + q >= 0, v^T w = 0) from text files.
//
// Siconos format (.dat; written by Siconos' linearComplementarity_printInFile; see
// shared/lcp-cases/siconos/README.md): a stream of numbers, line breaks irrelevant,
//     n  storageType  size0  size1
//     storageType 0 (dense):  size0 size1, then the n*n entries of M in COLUMN-MAJOR
//                             order (value k is M(k % n, k / n)), then q (n values);
//     storageType 1 (sparse block, SBM): nbblocks blocknumber0 blocknumber1,
//                             blocksize0[blocknumber0] blocksize1[blocknumber1] (cumulative),
//                             filled1 filled2, index1_data[filled1] (block-row pointers),
//                             index2_data[filled2] (block columns), then per block its
//                             number and its entries column-major; then q (n values).
// Any text after q is a free remark (kept in LcpProblem::remark).
//
// Plain format (the issue's): first line n, then n lines each a row of M (n
// numbers), then one line with q (n numbers). Blank lines and lines starting with
// '#' are skipped; anything else after q is an error.
//
// Errors are InputError naming the file, the line and the field.
//
// Limits (LcpReadLimits), checked before anything is allocated: the order n (M
// is n x n dense: 2000 is 32 MB) and the file size (read at most that many bytes:
// `abut lcp /dev/urandom` is refused, not read for ever). `abut lcp --max-order N
// --max-file-mb M` raises them.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "lib/core/types.hpp"

namespace abut::inline io {

enum class LcpFileFormat { kSiconos, kPlain };

struct LcpProblem {
  Matrix M;
  Vector q;
  std::string remark;  // Siconos: the text after q (trimmed); plain: empty
};

struct LcpReadLimits {
  long max_order = 2000;                                // largest n accepted, >= 1
  std::uintmax_t max_bytes = std::uintmax_t{64} << 20;  // largest file accepted [bytes]
};

// ".dat" -> kSiconos, anything else -> kPlain.
LcpFileFormat lcpFormatFromExtension(const std::string& path);

// Parses "siconos" or "plain" (InputError otherwise, naming `source` and `field`).
LcpFileFormat parseLcpFormat(const std::string& text, const std::string& source, const std::string& field);

// Reads a file; without `format`, it is taken from the extension.
LcpProblem ReadLcpFile(const std::string& path, std::optional<LcpFileFormat> format = std::nullopt,
                       const LcpReadLimits& limits = {});

// The parsers; `source` names the input in errors.
LcpProblem ParseSiconosLcp(std::istream& in, const std::string& source, const LcpReadLimits& limits = {});
LcpProblem ParsePlainLcp(std::istream& in, const std::string& source, const LcpReadLimits& limits = {});

// Writes the plain format (17 significant digits: reads back exactly).
void WritePlainLcp(std::ostream& out, const Matrix& M, const Vector& q);

}  // namespace abut::io
