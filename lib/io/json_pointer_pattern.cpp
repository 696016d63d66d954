#include "lib/io/json_pointer_pattern.hpp"

#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline io {

namespace {

using json = nlohmann::json;
using Pointer = json::json_pointer;

// RFC 6901 tokens of a pointer ("" is the whole document), unescaped.
std::vector<std::string> patternTokens(const std::string& pattern, const std::string& source, const std::string& field) {
  if (pattern.empty()) return {};
  if (pattern.front() != '/')
    throw InputError(source, field, pattern, "a JSON pointer (RFC 6901) starting with '/', e.g. \"/analysis/dt\"");
  std::vector<std::string> tokens;
  std::size_t start = 1;
  while (true) {
    const std::size_t end = pattern.find('/', start);
    std::string token = pattern.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::string unescaped;
    for (std::size_t i = 0; i < token.size(); ++i) {
      if (token[i] != '~') {
        unescaped += token[i];
      } else if (i + 1 < token.size() && (token[i + 1] == '0' || token[i + 1] == '1')) {
        unescaped += token[++i] == '0' ? '~' : '/';
      } else {
        throw InputError(source, field, pattern, "a JSON pointer whose '~' is followed by 0 or 1 (RFC 6901)");
      }
    }
    tokens.push_back(std::move(unescaped));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return tokens;
}

bool isIndex(const std::string& token) {
  return !token.empty() && token.size() <= 9 && token.find_first_not_of("0123456789") == std::string::npos &&
         (token == "0" || token.front() != '0');
}

void Expand(const json& node, const Pointer& at, const std::vector<std::string>& tokens, std::size_t k,
            std::vector<Pointer>& out, const std::string& pattern, const std::string& source,
            const std::string& field) {
  if (k == tokens.size()) {
    out.push_back(at);
    return;
  }
  const std::string& token = tokens[k];
  const bool last = k + 1 == tokens.size();
  const auto missing = [&](const std::string& what) {
    throw InputError(source, field, pattern,
                     fmt::format("a pointer into the scene; at '{}' {}", at.to_string().empty() ? "/" : at.to_string(),
                                 what));
  };
  if (token == "*") {
    if (!node.is_array()) missing(fmt::format("'*' needs an array, the scene has {}", node.type_name()));
    if (node.empty()) missing("'*' needs an array with at least one item, the scene's is empty");
    for (std::size_t i = 0; i < node.size(); ++i)
      Expand(node[i], at / i, tokens, k + 1, out, pattern, source, field);
  } else if (node.is_array()) {
    if (!isIndex(token)) missing(fmt::format("an array, indexed by a number or '*', not '{}'", token));
    const std::size_t i = std::stoul(token);
    if (i >= node.size()) missing(fmt::format("an array of {} items, no item {}", node.size(), i));
    Expand(node[i], at / i, tokens, k + 1, out, pattern, source, field);
  } else if (node.is_object()) {
    const auto it = node.find(token);
    if (it == node.end()) {
      if (last) {
        out.push_back(at / token);  // a new member of an existing object
        return;
      }
      missing(fmt::format("no member '{}'", token));
    }
    Expand(*it, at / token, tokens, k + 1, out, pattern, source, field);
  } else {
    missing(fmt::format("a {} value, which has no member '{}'", node.type_name(), token));
  }
}

}  // namespace

std::vector<Pointer> expandPointerPattern(const json& document, const std::string& pattern, const std::string& source,
                                          const std::string& field) {
  const std::vector<std::string> tokens = patternTokens(pattern, source, field);
  std::vector<Pointer> out;
  Expand(document, Pointer(), tokens, 0, out, pattern, source, field);
  return out;
}

}  // namespace abut::io
