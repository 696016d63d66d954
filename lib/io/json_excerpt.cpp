#include "lib/io/json_excerpt.hpp"

namespace abut::inline io {

namespace {

constexpr int kMaxDepth = 8;

// Appends `value` to `out` until `out` reaches `limit` characters; recursion is
// bounded by kMaxDepth, so any nesting depth is safe.
void Append(const nlohmann::json& value, std::string& out, std::size_t limit, int depth) {
  if (out.size() >= limit) return;
  if (!value.is_structured()) {
    out += value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return;
  }
  const bool object = value.is_object();
  out += object ? '{' : '[';
  if (depth >= kMaxDepth && !value.empty()) {
    out += "...";
  } else {
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (out.size() >= limit) break;
      if (!first) out += ',';
      first = false;
      if (object) out += nlohmann::json(it.key()).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + ':';
      Append(*it, out, limit, depth + 1);
    }
  }
  out += object ? '}' : ']';
}

}  // namespace

std::string jsonExcerpt(const nlohmann::json& value, std::size_t limit) {
  std::string out;
  Append(value, out, limit, 0);
  if (out.size() > limit) {
    out.resize(limit);
    out += "...";
  }
  return out;
}

}  // namespace abut::io
