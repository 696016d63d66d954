#pragma once
// jsonExcerpt: a JSON value as text for an error message, cut to about `limit`
// characters and to a few levels of nesting ("..." marks what was left out). Error
// messages never dump a value whole: a value may be megabytes long or nested
// 100000 deep, which nlohmann's recursive dump() cannot print.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace abut::inline io {

[[nodiscard]] std::string jsonExcerpt(const nlohmann::json& value, std::size_t limit = 200);

}  // namespace abut::io
