#pragma once
// Laws from JSON: a law's name and its parameter object, or one spec object
// {"type": name, parameters...} as scene files write it (docs/scene-format.md).
// Errors are InputError on field prefix + key (prefix + "type" for the name).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "materials/law_registry.hpp"

namespace abut::inline io {

template <class Law>
[[nodiscard]] std::unique_ptr<Law> createLaw(const materials::LawRegistry<Law>& registry, const std::string& name,
                                             const nlohmann::json& params, const std::string& source = "<api>",
                                             const std::string& prefix = "");

template <class Law>
[[nodiscard]] std::unique_ptr<Law> createLawFromSpec(const materials::LawRegistry<Law>& registry,
                                                     const nlohmann::json& spec, const std::string& source = "<api>",
                                                     const std::string& prefix = "");

extern template std::unique_ptr<materials::NormalLaw> createLaw(const materials::NormalLawRegistry&,
                                                                const std::string&, const nlohmann::json&,
                                                                const std::string&, const std::string&);
extern template std::unique_ptr<materials::TangentialLaw> createLaw(const materials::TangentialLawRegistry&,
                                                                    const std::string&, const nlohmann::json&,
                                                                    const std::string&, const std::string&);
extern template std::unique_ptr<materials::NormalLaw> createLawFromSpec(const materials::NormalLawRegistry&,
                                                                        const nlohmann::json&, const std::string&,
                                                                        const std::string&);
extern template std::unique_ptr<materials::TangentialLaw> createLawFromSpec(const materials::TangentialLawRegistry&,
                                                                            const nlohmann::json&,
                                                                            const std::string&, const std::string&);

}  // namespace abut::io
