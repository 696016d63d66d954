#include "lib/io/law_spec.hpp"

#include "lib/core/errors.hpp"
#include "lib/io/json_excerpt.hpp"
#include "lib/io/json_parameters.hpp"

namespace abut::inline io {

using nlohmann::json;

template <class Law>
std::unique_ptr<Law> createLaw(const materials::LawRegistry<Law>& registry, const std::string& name,
                               const json& params, const std::string& source, const std::string& prefix) {
  JsonParameters p(params, source, prefix, "law '" + name + "'");
  return registry.Create(name, p);
}

template <class Law>
std::unique_ptr<Law> createLawFromSpec(const materials::LawRegistry<Law>& registry, const json& spec,
                                       const std::string& source, const std::string& prefix) {
  if (!spec.is_object() || !spec.contains("type") || !spec.at("type").is_string())
    throw InputError(source, prefix.empty() ? "law" : prefix, jsonExcerpt(spec),
                     "an object {\"type\": <law name>, <parameters>...}");
  json params = spec;
  params.erase("type");
  return createLaw(registry, spec.at("type").get<std::string>(), params, source, prefix);
}

template std::unique_ptr<materials::NormalLaw> createLaw(const materials::NormalLawRegistry&, const std::string&,
                                                         const json&, const std::string&, const std::string&);
template std::unique_ptr<materials::TangentialLaw> createLaw(const materials::TangentialLawRegistry&,
                                                             const std::string&, const json&, const std::string&,
                                                             const std::string&);
template std::unique_ptr<materials::NormalLaw> createLawFromSpec(const materials::NormalLawRegistry&, const json&,
                                                                 const std::string&, const std::string&);
template std::unique_ptr<materials::TangentialLaw> createLawFromSpec(const materials::TangentialLawRegistry&,
                                                                     const json&, const std::string&,
                                                                     const std::string&);

}  // namespace abut::io
