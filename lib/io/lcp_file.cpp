#include "lib/io/lcp_file.hpp"

#include <cctype>
#include <cmath>
#include <charconv>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline io {

namespace {

struct Token {
  std::string text;
  int line;
  size_t end;  // offset just past the token
};

std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      const size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      tokens.push_back({text.substr(start, i - start), line, i});
    }
  }
  return tokens;
}

bool parseDouble(const std::string& s, double& x) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+'
  const auto [ptr, ec] = std::from_chars(first, last, x);
  return ec == std::errc() && ptr == last && std::isfinite(x);
}

bool parseInt(const std::string& s, long& x) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// A token for a message: garbage (a binary file) can be one 64 MiB token.
std::string excerpt(const std::string& token) { return token.size() <= 64 ? token : token.substr(0, 64) + "..."; }

class TokenReader {
 public:
  TokenReader(const std::string& text, std::string source) : text_(text), tokens_(tokenize(text)), source_(std::move(source)) {}

  long integer(const std::string& field, long lo, long hi, const std::string& expected = "") {
    const std::string what = expected.empty() ? fmt::format("an integer in [{}, {}]", lo, hi) : expected;
    const Token& t = next(field, what);
    long x = 0;
    if (!parseInt(t.text, x) || x < lo || x > hi) throw error(t.line, field, excerpt(t.text), what);
    return x;
  }

  double real(const std::string& field) {
    const Token& t = next(field, "a finite real number");
    double x = 0;
    if (!parseDouble(t.text, x)) throw error(t.line, field, excerpt(t.text), "a finite real number");
    return x;
  }

  int lastLine() const { return pos_ > 0 ? tokens_[pos_ - 1].line : 1; }

  std::string rest() const {
    const size_t from = pos_ > 0 ? tokens_[pos_ - 1].end : 0;
    std::string r = text_.substr(std::min(from, text_.size()));
    const auto b = r.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return {};
    const auto e = r.find_last_not_of(" \t\r\n");
    return r.substr(b, e - b + 1);
  }

  InputError error(int line, const std::string& field, const std::string& value, const std::string& expected) const {
    return InputError(source_, fmt::format("line {}: {}", line, field), value, expected);
  }

 private:
  const Token& next(const std::string& field, const std::string& expected) {
    if (pos_ >= tokens_.size()) throw error(lastLine(), field, "<end of file>", expected);
    return tokens_[pos_++];
  }
  const std::string& text_;
  std::vector<Token> tokens_;
  std::string source_;
  size_t pos_ = 0;
};

// How to raise the order limit, for the messages.
std::string orderExpected(const LcpReadLimits& limits) {
  return fmt::format("an integer in [1, {}] (the order limit; raise it with abut lcp --max-order)", limits.max_order);
}

void ReadSbm(TokenReader& r, long n, Matrix& M) {
  const long nbblocks = r.integer("nbblocks", 0, n * n);
  const long bn0 = r.integer("blocknumber0", 1, n);
  const long bn1 = r.integer("blocknumber1", 1, n);
  std::vector<long> bs0(static_cast<size_t>(bn0)), bs1(static_cast<size_t>(bn1));
  for (long i = 0; i < bn0; ++i) {
    const long lo = i == 0 ? 1 : bs0[static_cast<size_t>(i - 1)] + 1;
    bs0[static_cast<size_t>(i)] = r.integer(fmt::format("blocksize0[{}] (cumulative rows)", i), lo, n);
  }
  if (bs0.back() != n) throw r.error(r.lastLine(), fmt::format("blocksize0[{}]", bn0 - 1), fmt::format("{}", bs0.back()), fmt::format("{} (= n)", n));
  for (long i = 0; i < bn1; ++i) {
    const long lo = i == 0 ? 1 : bs1[static_cast<size_t>(i - 1)] + 1;
    bs1[static_cast<size_t>(i)] = r.integer(fmt::format("blocksize1[{}] (cumulative columns)", i), lo, n);
  }
  if (bs1.back() != n) throw r.error(r.lastLine(), fmt::format("blocksize1[{}]", bn1 - 1), fmt::format("{}", bs1.back()), fmt::format("{} (= n)", n));
  r.integer("filled1", bn0 + 1, bn0 + 1);
  r.integer("filled2", nbblocks, nbblocks);
  std::vector<long> index1(static_cast<size_t>(bn0 + 1)), index2(static_cast<size_t>(nbblocks));
  for (long i = 0; i <= bn0; ++i) {
    const long lo = i == 0 ? 0 : index1[static_cast<size_t>(i - 1)];
    const long hi = i == 0 ? 0 : nbblocks;  // index1_data[0] = 0, nondecreasing
    index1[static_cast<size_t>(i)] = r.integer(fmt::format("index1_data[{}]", i), lo, hi);
  }
  if (index1.back() != nbblocks)
    throw r.error(r.lastLine(), fmt::format("index1_data[{}]", bn0), fmt::format("{}", index1.back()), fmt::format("{} (= nbblocks)", nbblocks));
  for (long b = 0; b < nbblocks; ++b) index2[static_cast<size_t>(b)] = r.integer(fmt::format("index2_data[{}]", b), 0, bn1 - 1);
  M.setZero(n, n);
  for (long row = 0; row < bn0; ++row) {
    const long r0 = row == 0 ? 0 : bs0[static_cast<size_t>(row - 1)];
    const long nr = bs0[static_cast<size_t>(row)] - r0;
    for (long b = index1[static_cast<size_t>(row)]; b < index1[static_cast<size_t>(row + 1)]; ++b) {
      r.integer(fmt::format("block number of block {}", b), b, b);
      const long bc = index2[static_cast<size_t>(b)];
      const long c0 = bc == 0 ? 0 : bs1[static_cast<size_t>(bc - 1)];
      const long nc = bs1[static_cast<size_t>(bc)] - c0;
      for (long c = 0; c < nc; ++c)
        for (long i = 0; i < nr; ++i)
          M(r0 + i, c0 + c) = r.real(fmt::format("block {} entry ({},{}) = M({},{})", b, i, c, r0 + i, c0 + c));
    }
  }
}

// The whole stream, refused past limits.max_bytes (read in chunks: an endless
// stream stops there).
std::string Slurp(std::istream& in, const std::string& source, const LcpReadLimits& limits) {
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limits.max_bytes)
      throw InputError(source, "file", fmt::format("more than {} bytes", limits.max_bytes),
                       fmt::format("a problem file of at most {:g} MiB (raise the limit with abut lcp --max-file-mb)",
                                   static_cast<double>(limits.max_bytes) / (1 << 20)));
  }
  return text;
}

}  // namespace

LcpFileFormat lcpFormatFromExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash) && path.substr(dot) == ".dat")
    return LcpFileFormat::kSiconos;
  return LcpFileFormat::kPlain;
}

LcpFileFormat parseLcpFormat(const std::string& text, const std::string& source, const std::string& field) {
  if (text == "siconos") return LcpFileFormat::kSiconos;
  if (text == "plain") return LcpFileFormat::kPlain;
  throw InputError(source, field, text, "siconos or plain");
}

LcpProblem ParseSiconosLcp(std::istream& in, const std::string& source, const LcpReadLimits& limits) {
  const std::string text = Slurp(in, source, limits);
  TokenReader r(text, source);
  LcpProblem p;
  const long n = r.integer("n (problem size)", 1, limits.max_order, orderExpected(limits));
  const long storage = r.integer("storageType (0 dense, 1 sparse block)", 0, 2);
  if (storage == 2) throw r.error(r.lastLine(), "storageType", "2", "0 (dense) or 1 (sparse block); 2 (sparse) is not supported");
  r.integer("size0 (rows of M)", n, n);
  r.integer("size1 (columns of M)", n, n);
  if (storage == 0) {
    r.integer("size0 (repeated)", n, n);
    r.integer("size1 (repeated)", n, n);
    p.M.resize(n, n);
    for (long k = 0; k < n * n; ++k) p.M(k % n, k / n) = r.real(fmt::format("M({},{}) (value {}, column-major)", k % n, k / n, k));
  } else {
    ReadSbm(r, n, p.M);
  }
  p.q.resize(n);
  for (long i = 0; i < n; ++i) p.q[i] = r.real(fmt::format("q({})", i));
  p.remark = r.rest();
  return p;
}

LcpProblem ParsePlainLcp(std::istream& in, const std::string& source, const LcpReadLimits& limits) {
  std::istringstream text(Slurp(in, source, limits));
  std::vector<std::pair<int, std::vector<std::string>>> lines;  // (line number, fields)
  std::string line;
  for (int number = 1; std::getline(text, line); ++number) {
    std::istringstream ls(line);
    std::vector<std::string> fields;
    for (std::string f; ls >> f;) fields.push_back(f);
    if (fields.empty() || fields.front()[0] == '#') continue;
    lines.emplace_back(number, std::move(fields));
  }
  const auto err = [&](int ln, const std::string& field, const std::string& value, const std::string& expected) {
    return InputError(source, fmt::format("line {}: {}", ln, field), value, expected);
  };
  if (lines.empty()) throw err(1, "n", "<end of file>", "the problem size n on the first line");
  const auto& [ln0, first] = lines.front();
  long n = 0;
  if (first.size() != 1 || !parseInt(first[0], n) || n < 1 || n > limits.max_order)
    throw err(ln0, "n", excerpt(first[0]) + (first.size() > 1 ? " ..." : ""), "alone on its line " + orderExpected(limits));
  if (static_cast<long>(lines.size()) < n + 2) {
    const int ln = lines.back().first;
    throw err(ln, static_cast<long>(lines.size()) < n + 1 ? fmt::format("row {} of M", lines.size() - 1) : "q",
              "<end of file>", fmt::format("{} rows of M and a line with q", n));
  }
  if (static_cast<long>(lines.size()) > n + 2)
    throw err(lines[static_cast<size_t>(n + 2)].first, "after q", excerpt(lines[static_cast<size_t>(n + 2)].second[0]), "the end of the file");
  LcpProblem p;
  p.M.resize(n, n);
  p.q.resize(n);
  const auto readRow = [&](size_t index, const std::string& what, auto&& store) {
    const auto& [ln, fields] = lines[index];
    if (static_cast<long>(fields.size()) != n)
      throw err(ln, what, fmt::format("{} numbers", fields.size()), fmt::format("{} numbers", n));
    for (long j = 0; j < n; ++j) {
      double x = 0;
      if (!parseDouble(fields[static_cast<size_t>(j)], x))
        throw err(ln, fmt::format("{} entry {}", what, j), excerpt(fields[static_cast<size_t>(j)]), "a finite real number");
      store(j, x);
    }
  };
  for (long i = 0; i < n; ++i) readRow(static_cast<size_t>(i + 1), fmt::format("row {} of M", i), [&](long j, double x) { p.M(i, j) = x; });
  readRow(static_cast<size_t>(n + 1), "q", [&](long j, double x) { p.q[j] = x; });
  return p;
}

LcpProblem ReadLcpFile(const std::string& path, std::optional<LcpFileFormat> format, const LcpReadLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", path, "a readable file");
  const LcpFileFormat f = format ? *format : lcpFormatFromExtension(path);
  return f == LcpFileFormat::kSiconos ? ParseSiconosLcp(in, path, limits) : ParsePlainLcp(in, path, limits);
}

void WritePlainLcp(std::ostream& out, const Matrix& M, const Vector& q) {
  out << q.size() << "\n";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) out << (j ? " " : "") << fmt::format("{:.17g}", M(i, j));
    out << "\n";
  }
  for (Eigen::Index j = 0; j < q.size(); ++j) out << (j ? " " : "") << fmt::format("{:.17g}", q[j]);
  out << "\n";
}

}  // namespace abut::io
