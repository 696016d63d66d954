#pragma once
// JSON pointer patterns: an RFC 6901 pointer in which a token "*" stands for
// every item of an array, e.g. "/interfaces/*/pairs/*/gap" names the gap of every
// pair of every interface. A study axis (lib/io/study_file.hpp) sets the value at
// each pointer the pattern expands to.
//
// The expansion follows the document: "*" needs an array there (with at least one
// item), every other token an existing array item or object member, except the
// last, which may name a new member of an existing object (as SceneOverride does).
// Errors: InputError(source, field, pattern, what is missing where).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace abut::inline io {

// The concrete pointers of `pattern` in `document`, in document order.
[[nodiscard]] std::vector<nlohmann::json::json_pointer> expandPointerPattern(const nlohmann::json& document,
                                                                             const std::string& pattern,
                                                                             const std::string& source,
                                                                             const std::string& field);

}  // namespace abut::io
